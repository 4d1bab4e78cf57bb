/* ompl_manip — quasi-static stability criteria as differentiable functions (thesis Sec. 2.3,
 * Eq. 2.3–2.9, Appendix B), for the hierarchical Newton-Raphson solver.
 *
 * A contact is a point P_i on a link with a unit normal n_i, both fixed in the link frame: the
 * direction of the force f_i n_i (f_i ≥ 0) the environment can push the robot with at P_i
 * (frictionless). A foot documented by its sole polygon gives its vertices with n = minus the
 * polygon's outward normal (affordance::contactPoints). G is the centre of mass of the robot
 * (the subtree of its root link: objects and the environment in the same device do not count),
 * m its mass, g = 9.81 m/s².
 *
 *  - ComAboveCenter (R²): G_xy − c_xy, c the mean of the contact points (the criterion of
 *    Dalibard et al. 2013 that the thesis compares against; with the points of one foot, Appendix
 *    B's "CoM above the foot"). Validation: = 0.
 *  - ComAboveLine (R³, Appendix B, Eq. B.1–B.3): with r_l, r_r the means of a left and a right
 *    set, u = r_r − r_l and e = G − (r_l + r_r)/2,
 *        [ ⟨e × u, z⟩,  ⟨G − r_l, u⟩,  ⟨r_r − G, u⟩ ]  compared (=, ≥, ≥) with 0
 *    (comAboveLineComparisons): G in the vertical plane through both feet, between them. u is not
 *    normalized (as in the thesis: the Jacobian stays cheap and defined at u = 0).
 *  - StaticEquilibrium (R¹, Eq. 2.3–2.6): φ(q) ∈ R^{6×n} has the columns (n_i ; (G − P_i) × n_i)
 *    (Eq. 2.4: the wrench of a unit force at P_i, its moment about G); the robot can stand iff
 *    some f ≥ 0 gives φ f + m 𝐆 = 0 (𝐆 = (0, 0, −g, 0, 0, 0)). Forces are measured in units of
 *    m g, so with b = (0, 0, 1, 0, 0, 0) the problem is the non-negative least squares
 *    f* = argmin_{f ≥ 0} ‖φ f − b‖ (NonNegativeLeastSquares; the QP of Eq. 2.6 with H = φᵀφ,
 *    g = −φᵀb differs from ½‖φ f − b‖² by a constant, Eq. 2.5). With r = φ f* − b the value is
 *      Output::Residual  ‖r‖        (dimensionless force rows, moment rows in metres: the residual
 *                                     lever arm of gravity, e.g. how far G is outside the support)
 *      Output::Cost      ½ ‖r‖²     (the thesis's C(f*) shifted by ½ so that it is 0 when stable)
 *    and the Jacobian is Eq. 2.9 (the envelope theorem: f* is optimal, so only φ's derivative
 *    counts): dCost/dq = rᵀ (∂φ/∂q) f*, dResidual/dq = dCost/dq / ‖r‖. With d_i = G − P_i and
 *    J_ω(L), J_v(L), J_G the angular and origin Jacobians of P_i's link and G's Jacobian,
 *      rᵀ (∂φ/∂q) f* = Σ_i f_i [ (n_i × r_f − (r_m × d_i) × n_i)ᵀ J_ω(L_i) + (n_i × r_m)ᵀ (J_G − J_{P_i}) ]
 *    (r_f, r_m: the force and moment rows of r; dn_i = ω × n_i, d(d_i) = J_G − J_{P_i}).
 *    It holds where strict complementarity holds: each contact is either pushing (f_i > 0) or
 *    strictly unwanted (dual < 0); where a contact is at the threshold (f_i = 0 and dual = 0) the
 *    value is continuous but only one-sided differentiable, and the Jacobian given is the one of
 *    the active set found. piece() is that active set. Where the robot is stable (‖r‖ within the
 *    NNLS rounding threshold) the value and Jacobian are 0: the criterion is satisfied on a set
 *    with interior, not on a manifold.
 *    Residual is the default: the cost's Jacobian vanishes at the boundary of the stable set (it is
 *    ‖r‖ times the residual's), so Newton-Raphson converges only linearly onto it, and a tolerance
 *    ε on the cost admits a residual of √(2ε) (1.4 cm of lever arm for ε = 10⁻⁴).
 *
 * Lipschitz constants of the Jacobians (for the continuity certificate of the path projectors).
 * ComAboveCenter's is proven: G and c are convex combinations of link points, so their Jacobians
 * change by at most the largest Appendix A bound of those points' chains (CenterOfMass's bound for
 * G, DeviceFunction::pointLipschitzBound for the contact points), and K = K_G + K_c. ComAboveLine's
 * rows are products of such points, and StaticEquilibrium's Jacobian changes with the active set:
 * both carry a sampled estimate (estimateLipschitzConstant over the configuration space, 100
 * samples, made once by the constructor) marked as an estimate, which the projectors use only
 * with their a-posteriori Jacobian check.
 */
#ifndef OMPL_MANIP_STABILITY_STABILITY_FUNCTIONS_
#define OMPL_MANIP_STABILITY_STABILITY_FUNCTIONS_

#include "ompl_manip/constraints/Constraint.h"
#include "ompl_manip/constraints/Functions.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ompl_manip
{
    namespace stability
    {
        /** \brief Standard gravity (m/s²). */
        constexpr double kGravity = 9.81;

        /** \brief A frictionless point contact on a link: the point and the unit direction of the force
            the environment may apply to the robot there, both in the link frame. */
        struct ContactPoint
        {
            int link{-1};
            Eigen::Vector3d point{Eigen::Vector3d::Zero()};
            Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
        };

        /** \brief Base of the criteria: the robot (the subtree of `robotRootLink`), its mass and a set
            of contacts. Throws std::invalid_argument naming the function for an unknown link, a
            non-unit or non-finite normal, a non-finite point, an empty contact set or a massless
            robot. */
        class StabilityFunction : public constraints::DeviceFunction
        {
        public:
            StabilityFunction(const std::string &name, model::DeviceConstPtr device, int robotRootLink,
                              std::vector<ContactPoint> contacts, model::ConfigurationSpace outputSpace);
            const std::vector<ContactPoint> &contacts() const
            {
                return contacts_;
            }
            int robotRootLink() const
            {
                return robotRoot_;
            }
            double mass() const
            {
                return mass_;
            }
            /** \brief The joints that move the robot's links and the contacts' links. */
            void velocityDependency(std::vector<bool> &mask) const override;

        protected:
            /** \brief The points of a subset of the contacts grouped by link: the mean of a link's
                points in its frame and its weight (the link's share of the subset's points). */
            struct MeanGroup
            {
                int link;
                Eigen::Vector3d local;
                double share;
            };
            std::vector<MeanGroup> meanGroups(const std::vector<int> &subset) const;
            /** \brief The mean of the points of `groups` (world) and, if J is not null, its 3 × nv
                Jacobian, from one point Jacobian per link. */
            void meanPoint(const model::DeviceData &data, const std::vector<MeanGroup> &groups, Eigen::Vector3d &mean,
                           Eigen::MatrixXd *J, constraints::FunctionWorkspace &ws) const;

            std::vector<ContactPoint> contacts_;
            int robotRoot_;
            double mass_;
        };

        /** \brief G_xy − c_xy, c the mean of the contact points (validation: = 0). */
        class ComAboveCenter : public StabilityFunction
        {
        public:
            ComAboveCenter(const std::string &name, model::DeviceConstPtr device, int robotRootLink,
                           std::vector<ContactPoint> contacts);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;

        protected:
            /** \brief K_G + K_c (see the file comment): a proven bound. */
            double analyticLipschitzConstant() const override
            {
                return bound_;
            }

        private:
            std::vector<MeanGroup> all_;
            double bound_{-1.0};
        };

        /** \brief Appendix B's CoM above the segment between the means of two contact sets:
            [⟨e × u, z⟩, ⟨G − r_l, u⟩, ⟨r_r − G, u⟩], compared (=, ≥, ≥) with 0. */
        class ComAboveLine : public StabilityFunction
        {
        public:
            ComAboveLine(const std::string &name, model::DeviceConstPtr device, int robotRootLink,
                         std::vector<ContactPoint> left, std::vector<ContactPoint> right);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;

        private:
            std::vector<MeanGroup> left_, right_;
        };
        /** \brief The comparisons of ComAboveLine's rows: Equal, GreaterOrEqual, GreaterOrEqual. */
        std::vector<constraints::ComparisonType> comAboveLineComparisons();

        /** \brief The frictionless multi-contact criterion (Eq. 2.3–2.9); see the file comment. */
        class StaticEquilibrium : public StabilityFunction
        {
        public:
            enum class Output
            {
                Residual,  ///< ‖φ f* − b‖ (forces in units of m g)
                Cost       ///< ½ ‖φ f* − b‖² (the thesis's optimal cost, up to its constant)
            };
            StaticEquilibrium(const std::string &name, model::DeviceConstPtr device, int robotRootLink,
                              std::vector<ContactPoint> contacts, Output output = Output::Residual);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;
            Output output() const
            {
                return output_;
            }

            /** \brief The contact forces at q (in units of m g), the dual of each, and the residual r. */
            struct Forces
            {
                Eigen::VectorXd f;       ///< f* ≥ 0
                Eigen::VectorXd dual;    ///< φᵀ(b − φ f*): 0 where f_i > 0, ≤ 0 elsewhere at the optimum
                Eigen::Matrix<double, 6, 1> residual;  ///< r = φ f* − b
                bool optimal{false};     ///< the NNLS proved its KKT conditions
                bool stable{false};      ///< ‖r‖ within the NNLS rounding threshold
            };
            Forces forces(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &workspace) const;
            /** \brief φ(q) (6 × n), for tests and diagnostics. */
            Eigen::MatrixXd wrenchMatrix(const Eigen::Ref<const Eigen::VectorXd> &q,
                                         constraints::FunctionWorkspace &workspace) const;

            /** \brief The active set (bit i: contact i pushes) for n ≤ 30 contacts, else its hash. */
            int piece(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws) const override;
            bool isPiecewise() const override
            {
                return true;
            }
            /** \brief Zero wherever the robot can stand: a region (DifferentiableFunction::isRegion). */
            bool isRegion() const override
            {
                return true;
            }

        private:
            /** \brief φ at the kinematics in `data`, G given; fills the workspace's matrix slot. */
            void fillWrench(const model::DeviceData &data, const Eigen::Vector3d &G, Eigen::MatrixXd &phi) const;
            Forces solve(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws,
                         Eigen::Vector3d *G, Eigen::MatrixXd **phi) const;
            Output output_;
            std::vector<int> links_;       ///< the distinct links of the contacts
            std::vector<int> linkFrames_;  ///< their frames (a link is a frame of the same name)
        };
    }  // namespace stability
}  // namespace ompl_manip

#endif
