/* ompl_manip — grasp, pre-grasp, placement and pre-placement constraints (thesis Eq. 4.1–4.11).
 *
 * Grasp. With gT_h(q) the pose of the handle frame in the gripper frame, the grasp keeps the
 * rows of (translation, log rotation) that the handle type does not free (Eq. 4.2): all six
 * for a fixed handle; the rotation about Z is free for an axial handle, the translation along Z
 * for a long one, both for a long-axial one. The pre-grasp constraint is the same function with
 * the handle δ = δ_g + δ_h ahead of the gripper along its approach axis X (Eq. 4.3: the gripper
 * backed off along X); both share the parametrization of the freed rows (Eq. 4.4).
 *
 * Placement. Each contact polygon P has a frame R_P: origin at the centroid C_P, X along the
 * outward normal n_P, Y towards the first vertex. For a moving (object) polygon M and a support
 * polygon S, v and ω are the translation and rotation log of the pose of M's frame turned by π
 * about Z (its X then points into the object) in S's frame, so that the two frames coincide, up
 * to a rotation about X and a translation in the plane, when the polygons touch face to face.
 * Over all pairs the closest one by Eq. 4.5–4.7 is used, and
 *
 *   placement  f = [v_x, d_y, d_z, ω_y, ω_z] = [margin, 0, 0, 0, 0]          (Eq. 4.8)
 *   pre-place  f = [v_x, d_y, d_z, ω_y, ω_z] = [margin + δ, 0, 0, 0, 0]      (Eq. 4.9)
 *   param.     f̄ = [c_y, c_z, ω_x]                                          (Eq. 4.10–4.11)
 *
 * where (d_y, d_z) is the vector from the closest point c of S to Q_{M,S} (the projection of C_M
 * onto S's plane): zero when Q is inside S. The thesis takes C_S → Q outside S, which jumps at
 * the polygon's edge; the vector to the closest point is continuous, equal to it in the
 * interior and zero on the whole polygon, which is what the Newton-Raphson projection needs.
 * c is Q clamped to S, so the parametrization [c_y, c_z, ω_x] is the object's position and yaw
 * on the support. A polygon on a moving link (a drawer) is handled the same way: the object
 * placed on it follows it.
 */
#ifndef OMPL_MANIP_AFFORDANCE_MANIPULATION_CONSTRAINTS_
#define OMPL_MANIP_AFFORDANCE_MANIPULATION_CONSTRAINTS_

#include "ompl_manip/affordance/Documentation.h"
#include "ompl_manip/constraints/Constraint.h"
#include "ompl_manip/constraints/Functions.h"
#include "ompl_manip/stability/StabilityFunctions.h"

#include <Eigen/StdVector>

namespace ompl_manip
{
    namespace affordance
    {
        /** \brief Rows kept by a grasp of a handle type, in the order of RelativeTransformation's velocity
            rows (v_x, v_y, v_z, ω_x, ω_y, ω_z): the validation mask; its complement is the parametrization. */
        std::vector<bool> graspMask(HandleType type);

        /** \brief The three constraints of a gripper / handle pair. */
        struct GraspConstraints
        {
            constraints::ConstraintPtr grasp;            ///< Eq. 4.2, right-hand side identity
            constraints::ConstraintPtr pregrasp;         ///< Eq. 4.3, handle at (δ, 0, 0) in the gripper frame
            constraints::ConstraintPtr parametrization;  ///< Eq. 4.4, null for a fixed handle
        };

        /** \brief Grasp constraints between two device frames (gripper frame, handle frame); `name` is the
            pair's name ("ur5/gripper > ball/handle"), the constraints are named after it. A non-negative
            `lipschitz` is set as the Lipschitz constant of the three functions (else their Appendix-A bound). */
        GraspConstraints makeGraspConstraints(const model::DeviceConstPtr &device, const std::string &name,
                                              int gripperFrame, int handleFrame, HandleType type,
                                              double pregraspDistance, double lipschitz = -1.0);

        /** \brief A contact polygon on the device: its frame (origin at the centroid, X the outward
            normal, Y towards the first vertex) and its vertices in that frame's (y, z) plane. */
        struct ContactPolygon
        {
            std::string name;  ///< "model/contact"
            int frame{-1};
            std::vector<Eigen::Vector2d, Eigen::aligned_allocator<Eigen::Vector2d>> vertices;
            double clearance{0.0};
        };

        /** \brief The frame and 2-D polygon of a documented contact surface; adds the frame
            `model/contact` to the device being built (or reuses it if it is already there, with this
            contact's link and placement). The polygon's frame index is the built device's. Throws
            std::invalid_argument naming the contact on a bad polygon, an unknown link or a name clash
            (and then adds nothing). */
        ContactPolygon addContactPolygon(model::DeviceBuilder &builder, const std::string &modelName,
                                         const ContactSurface &contact);
        /** \brief The same polygon on a built device, whose frame `model/contact` was added while
            building (addContactPolygon, addDocumentationFrames); throws std::invalid_argument naming
            the frame if the device has no such frame, or one that is not this contact's. */
        ContactPolygon contactPolygon(const model::Device &device, const std::string &modelName,
                                      const ContactSurface &contact);

        /** \brief The point contacts of a documented contact surface on a robot link, for the stability
            criteria: its vertices, each pushed along minus the outward normal (the environment pushes
            the sole up). Throws std::invalid_argument naming the link if the device has no link
            "model/link". */
        std::vector<stability::ContactPoint> contactPoints(const model::Device &device, const std::string &modelName,
                                                           const ContactSurface &contact);

        /** \brief The closest pair of a placement function at a configuration (Eq. 4.7). */
        struct ClosestContact
        {
            int object{-1}, support{-1};  ///< indices into the function's polygon lists
            double distance{0.0};          ///< d(M, S) of Eq. 4.7
            bool inside{false};            ///< Q_{M,S} ∈ S
            Eigen::Vector3d v{Eigen::Vector3d::Zero()};      ///< translation of M's (turned) frame in S's
            Eigen::Vector3d omega{Eigen::Vector3d::Zero()};  ///< rotation log of M's (turned) frame in S's
            Eigen::Vector2d closest{Eigen::Vector2d::Zero()};  ///< c: Q clamped to S, in S's (y, z)
        };

        /** \brief The placement function of Eq. 4.8 (R⁵) or its parametrization of Eq. 4.10 (R³) for
            object polygons against support polygons. Piecewise differentiable; the Jacobian is the
            one of the closest pair (and of the region of S's plane Q lies in). */
        class PlacementFunction : public constraints::DeviceFunction
        {
        public:
            enum class Output
            {
                Placement,       ///< [v_x, d_y, d_z, ω_y, ω_z]
                Parametrization  ///< [c_y, c_z, ω_x]
            };
            PlacementFunction(const std::string &name, model::DeviceConstPtr device,
                              std::vector<ContactPolygon> objectPolygons, std::vector<ContactPolygon> supportPolygons,
                              Output output);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;
            /** \brief The closest pair at q. */
            ClosestContact closestContact(const Eigen::Ref<const Eigen::VectorXd> &q,
                                          constraints::FunctionWorkspace &workspace) const;
            const std::vector<ContactPolygon> &objectPolygons() const
            {
                return objects_;
            }
            const std::vector<ContactPolygon> &supportPolygons() const
            {
                return supports_;
            }
            Output output() const
            {
                return output_;
            }
            /** \brief The joints supporting any of the polygons' frames. */
            void velocityDependency(std::vector<bool> &mask) const override;

        protected:
            /** \brief A constant of each smooth piece (fixed closest pair, clamp region and feature)
                for θ = ‖ω‖ < π: Appendix A of the pair composed with the log (see the segment form). */
            double analyticLipschitzConstant() const override;
            /** \brief On the segment q → q ⊕ v, for the piece of q: Appendix A of the closest pair with
                the distances at q (DeviceFunction::frameSegmentBound), composed with J_l⁻¹(ω):
                g(θ_m) K_T + K_D(θ_m) g(θ_m) N², N = ‖J_ang‖_F, θ_m = ‖ω(q)‖ + N ‖v‖ (+∞ if θ_m ≥ π,
                where the log jumps). Valid while the segment stays on the piece of q. */
            double analyticSegmentLipschitzConstant(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                   const Eigen::Ref<const Eigen::VectorXd> &v,
                                                   constraints::FunctionWorkspace &ws) const override;

        public:
            /** \brief The piece of q: closest pair, then the region of Q (inside, which edge, which vertex). */
            int piece(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws) const override;
            bool isPiecewise() const override
            {
                return true;
            }
            /** \brief The closest pair (object polygon × support polygon): which surface the object stands
                on, which the parametrization's coordinates do not tell. */
            int leafPiece(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws) const override;
            /** \brief Another PlacementFunction on the same object and support polygons (any output). */
            bool sharesLeafPiecesWith(const constraints::DifferentiableFunction &other) const override;
            /** \brief The same output on one (object polygon, support polygon) pair. */
            std::shared_ptr<const constraints::DifferentiableFunction> restrictedToLeafPiece(int piece) const override;

        private:
            std::vector<ContactPolygon> objects_, supports_;
            Output output_;
            std::vector<FramePairChain> pairChains_;  ///< per (object, support): objects × supports, support fastest
        };

        /** \brief The three constraints of an object's placement on a set of supports. */
        struct PlacementConstraints
        {
            constraints::ConstraintPtr placement;        ///< Eq. 4.8, right-hand side [margin, 0, 0, 0, 0]
            constraints::ConstraintPtr preplacement;     ///< Eq. 4.9, right-hand side [margin + δ, 0, 0, 0, 0]
            constraints::ConstraintPtr parametrization;  ///< Eq. 4.10
            std::shared_ptr<const PlacementFunction> function;  ///< the placement function itself
        };

        /** \brief Placement constraints of `objectPolygons` on `supportPolygons`; `margin` is the gap
            kept between the polygons when placed (so that resting is not a collision), δ is the
            largest object clearance plus the largest support clearance. `name` is the object's. */
        PlacementConstraints makePlacementConstraints(const model::DeviceConstPtr &device, const std::string &name,
                                                      const std::vector<ContactPolygon> &objectPolygons,
                                                      const std::vector<ContactPolygon> &supportPolygons,
                                                      double margin);
    }  // namespace affordance
}  // namespace ompl_manip

#endif
