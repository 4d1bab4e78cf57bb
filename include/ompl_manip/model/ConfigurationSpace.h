/* ompl_manip — the configuration space of a device: a product of Lie groups.
 *
 * A configuration q has nq() coordinates, a velocity (tangent vector) v has
 * nv() coordinates. Component layouts:
 *
 * | component   | q                         | v                    | bounds            |
 * |-------------|---------------------------|----------------------|-------------------|
 * | RealVector  | x ∈ Rⁿ                    | ẋ ∈ Rⁿ               | per coordinate    |
 * | SO2         | (cos θ, sin θ)            | θ̇                    | none              |
 * | Planar      | (x, y, cos θ, sin θ)      | (ẋ, ẏ, θ̇)            | on x, y           |
 * | SO3         | quaternion (x, y, z, w)   | spatial ω ∈ R³       | none              |
 * | SE3         | (x, y, z, qx, qy, qz, qw) | (ẋ, ẏ, ż, ω)         | on x, y, z        |
 *
 * Planar = R² × SO(2) and SE3 = R³ × SO(3): translation and rotation are
 * integrated independently, the rotation about the moving frame's origin.
 * Integration: q ⊕ v; difference: q1 ⊖ q0 (smallest rotation, the quaternion
 * double cover handled as in thesis Sec. 2.1.1.1); straight interpolation
 * q0 ⊕ t (q1 ⊖ q0) (Eq. 2.1).
 */
#ifndef OMPL_MANIP_MODEL_CONFIGURATION_SPACE_
#define OMPL_MANIP_MODEL_CONFIGURATION_SPACE_

#include <ompl/util/ClassForward.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ompl_manip
{
    namespace model
    {
        OMPL_CLASS_FORWARD(ConfigurationSpace);

        /** \brief The Lie group of one component of a configuration space. */
        enum class ComponentType
        {
            RealVector,
            SO2,
            Planar,
            SO3,
            SE3
        };

        /** \brief Name of a component type, for messages. */
        const char *componentTypeName(ComponentType type);

        /** \brief One factor of the product. Bounds apply to the translational coordinates only
            (the whole vector of a RealVector, x-y of Planar, x-y-z of SE3). */
        struct Component
        {
            ComponentType type;
            std::string name;
            int iq;  ///< first configuration coordinate
            int iv;  ///< first velocity coordinate
            int nq;
            int nv;
            Eigen::VectorXd lower;  ///< lower bounds of the translational part
            Eigen::VectorXd upper;  ///< upper bounds of the translational part
            /** RealVector only: the coordinates are angles (bounded revolute joints). enforceBounds
                then first shifts a value by multiples of 2π into the bounds (the same rotation) and
                clamps only if no shift fits. */
            bool angular{false};
        };

        /** \brief A product of Lie groups with its operations. Immutable after construction
            (but for the distance weights); every const method is thread safe. */
        class ConfigurationSpace
        {
        public:
            using Vector = Eigen::VectorXd;
            using ConstRef = const Eigen::Ref<const Eigen::VectorXd> &;
            using Ref = Eigen::Ref<Eigen::VectorXd>;
            using MatrixRef = Eigen::Ref<Eigen::MatrixXd>;

            ConfigurationSpace() = default;

            /** \brief Append Rⁿ with bounds (prismatic joints, bounded revolute joints). Returns the component index. */
            std::size_t addRealVector(const std::string &name, const Eigen::VectorXd &lower, const Eigen::VectorXd &upper,
                                      bool angular = false);
            /** \brief Append SO(2) (unbounded revolute joint). */
            std::size_t addSO2(const std::string &name);
            /** \brief Append R² × SO(2) with bounds on x and y. */
            std::size_t addPlanar(const std::string &name, const Eigen::Vector2d &lower, const Eigen::Vector2d &upper);
            /** \brief Append SO(3). */
            std::size_t addSO3(const std::string &name);
            /** \brief Append R³ × SO(3) with bounds on x, y, z. */
            std::size_t addSE3(const std::string &name, const Eigen::Vector3d &lower, const Eigen::Vector3d &upper);

            /** \brief Append every component of another space (names prefixed with `prefix`). */
            void append(const ConfigurationSpace &other, const std::string &prefix = "");

            int nq() const
            {
                return nq_;
            }
            int nv() const
            {
                return nv_;
            }
            const std::vector<Component> &components() const
            {
                return components_;
            }
            const Component &component(std::size_t i) const
            {
                return components_.at(i);
            }
            /** \brief Index of the component with that name; throws std::invalid_argument if none. */
            std::size_t componentIndex(const std::string &name) const;

            /** \brief Whether every component is a RealVector (then q and v coincide). */
            bool isVectorSpace() const;

            /** \brief The neutral configuration: zero translation, θ = 0, identity rotation
                (translations clamped into their bounds). */
            Vector neutral() const;
            void neutral(Ref q) const;

            /** \brief out = q ⊕ v. out may alias q. */
            void integrate(ConstRef q, ConstRef v, Ref out) const;
            /** \brief v = q1 ⊖ q0, the velocity that goes from q0 to q1 in unit time. */
            void difference(ConstRef q0, ConstRef q1, Ref v) const;
            /** \brief out = q0 ⊕ t (q1 ⊖ q0) (Eq. 2.1). out may alias q0 or q1. */
            void interpolate(ConstRef q0, ConstRef q1, double t, Ref out) const;

            /** \brief Weighted norm √(Σ wᵢ vᵢ²) of v = q1 ⊖ q0 (the thesis's dist_D with diagonal D,
                square-rooted so that it is a metric). */
            double distance(ConstRef q0, ConstRef q1) const;
            /** \brief Weighted norm of a velocity. */
            double norm(ConstRef v) const;
            /** \brief Weights of the distance, one per velocity coordinate (all 1 by default). */
            void setDistanceWeights(const Eigen::VectorXd &weights);
            const Eigen::VectorXd &distanceWeights() const
            {
                return weights_;
            }
            /** \brief Upper bound of the distance between two configurations within bounds
                (used by OMPL's getMaximumExtent). */
            double maximumExtent() const;

            /** \brief Uniform sample: uniform within translational bounds, uniform angle for SO(2),
                uniform (Haar) rotation for SO(3). */
            void sampleUniform(ompl::RNG &rng, Ref q) const;
            /** \brief Sample near: q ⊕ v with v uniform in [-distance, distance] per coordinate, then bounds enforced. */
            void sampleUniformNear(ompl::RNG &rng, ConstRef near, double distance, Ref q) const;

            /** \brief Re-normalise SO(2) and quaternion parts. Idempotent. */
            void normalize(Ref q) const;
            /** \brief Translations within bounds (with tolerance), unit SO(2)/quaternion parts, no NaN. */
            bool satisfiesBounds(ConstRef q, double tolerance = 1e-9) const;
            /** \brief Bring translations into bounds (angles of a bounded revolute joint are first shifted
                by multiples of 2π, then clamped) and normalise rotations. */
            void enforceBounds(Ref q) const;
            /** \brief The largest t ≥ 0 such that the bounded translational coordinates of q ⊕ t v stay
                within bounds (angles of revolute joints are not limited here: enforceBounds shifts them
                by whole turns). Infinity if v leaves no bound; 0 if q is on a bound and v points out. */
            double maxStepWithinBounds(ConstRef q, ConstRef v) const;
            /** \brief The velocity coordinates i along which q lies on a bound (within tolerance) and v
                points out of it (v[i] beyond the bound's side): appended to `blocked`, which is cleared
                first. Translations, and angles of revolute joints whose range is shorter than a turn
                (one whose range holds a whole turn can leave a bound through enforceBounds' shift).
                A Newton step freezes these coordinates (NewtonRaphsonSolver: an active set of bounds). */
            void blockedDirections(ConstRef q, ConstRef v, std::vector<int> &blocked, double tolerance = 1e-9) const;
            /** \brief Human-readable reason why q is not in the space, or "" if it is. */
            std::string boundsViolation(ConstRef q, double tolerance = 1e-9) const;

            /** \brief Jacobian of q ⊕ v with respect to v (nv × nv), in the tangent space at the result. */
            void dIntegrateDv(ConstRef q, ConstRef v, MatrixRef J) const;
            /** \brief Jacobian of q ⊕ v with respect to q (perturbation q ⊕ δ), nv × nv. */
            void dIntegrateDq(ConstRef q, ConstRef v, MatrixRef J) const;
            /** \brief Jacobian of q1 ⊖ q0 with respect to q0 (perturbation q0 ⊕ δ), nv × nv. */
            void dDifferenceDq0(ConstRef q0, ConstRef q1, MatrixRef J) const;
            /** \brief Jacobian of q1 ⊖ q0 with respect to q1 (perturbation q1 ⊕ δ), nv × nv. */
            void dDifferenceDq1(ConstRef q0, ConstRef q1, MatrixRef J) const;

        private:
            std::size_t add(Component c);
            bool checkBounds(ConstRef q, double tolerance, std::string *why) const;
            template <typename RotationBlock>
            void blockDiagonalJacobian(MatrixRef J, double sign, RotationBlock rotationBlock) const;

            std::vector<Component> components_;
            int nq_{0};
            int nv_{0};
            Eigen::VectorXd weights_;
        };
    }  // namespace model
}  // namespace ompl_manip

#endif
