/* ompl_manip — Lie-group operations shared by every layer.
 *
 * Conventions (thesis Sec. 2.1.1.1):
 *  - SO(3) tangent vectors are *spatial* angular velocities: integrating ω
 *    from R gives exp([ω]×)·R, and the difference R1 ⊖ R0 = log(R1·R0ᵀ).
 *  - Unit quaternions are stored as (x, y, z, w), the coefficient order of
 *    Eigen::Quaterniond::coeffs().
 *  - A rigid transform is a (rotation, translation) pair; composition
 *    a * b maps b's frame into a's parent frame.
 */
#ifndef OMPL_MANIP_MODEL_LIE_GROUP_
#define OMPL_MANIP_MODEL_LIE_GROUP_

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ompl_manip
{
    namespace model
    {
        /** \brief A rigid transformation: x ↦ R x + p. */
        struct Transform
        {
            Eigen::Matrix3d R{Eigen::Matrix3d::Identity()};
            Eigen::Vector3d p{Eigen::Vector3d::Zero()};

            Transform() = default;
            Transform(const Eigen::Matrix3d &rotation, const Eigen::Vector3d &translation)
              : R(rotation), p(translation)
            {
            }

            static Transform Identity()
            {
                return Transform();
            }

            /** \brief Composition: (this * other)(x) = this(other(x)). */
            Transform operator*(const Transform &other) const
            {
                return Transform(R * other.R, R * other.p + p);
            }

            /** \brief out = this * other, without temporaries (out must not alias). */
            void composeInto(const Transform &other, Transform &out) const
            {
                out.R.noalias() = R * other.R;
                out.p.noalias() = R * other.p;
                out.p += p;
            }

            Eigen::Vector3d act(const Eigen::Vector3d &x) const
            {
                return R * x + p;
            }

            Transform inverse() const
            {
                return Transform(R.transpose(), -(R.transpose() * p));
            }

            Eigen::Isometry3d toIsometry() const
            {
                Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
                T.linear() = R;
                T.translation() = p;
                return T;
            }

            static Transform fromIsometry(const Eigen::Isometry3d &T)
            {
                return Transform(T.linear(), T.translation());
            }

            /** \brief From translation and roll-pitch-yaw (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)). */
            static Transform fromXyzRpy(const Eigen::Vector3d &xyz, const Eigen::Vector3d &rpy);

            bool isApprox(const Transform &other, double tol = 1e-12) const
            {
                return (R - other.R).cwiseAbs().maxCoeff() <= tol && (p - other.p).cwiseAbs().maxCoeff() <= tol;
            }
        };

        /** \brief Skew-symmetric matrix [v]× such that [v]× x = v × x. */
        Eigen::Matrix3d skew(const Eigen::Vector3d &v);

        /** \brief Exponential map of so(3) (Rodrigues). */
        Eigen::Matrix3d so3Exp(const Eigen::Vector3d &omega);

        /** \brief Logarithm of SO(3): the rotation vector of smallest angle, ‖ω‖ ≤ π.
            Numerically robust near the identity and near a rotation of π. */
        Eigen::Vector3d so3Log(const Eigen::Matrix3d &R);

        /** \brief Left Jacobian of SO(3): exp(ω + δ) = exp(J_l(ω) δ) exp(ω) to first order. */
        Eigen::Matrix3d so3LeftJacobian(const Eigen::Vector3d &omega);

        /** \brief Inverse of the left Jacobian: log(exp(δ) exp(ω)) = ω + J_l⁻¹(ω) δ to first order. */
        Eigen::Matrix3d so3LeftJacobianInverse(const Eigen::Vector3d &omega);

        /** \brief A bound of the operator 2-norm of J_l⁻¹(ω) for every ‖ω‖ ≤ θ (θ ∈ [0, π]): the
            singular values of J_l⁻¹(ω) are 1 (along ω) and (t/2) / sin(t/2) (twice, t = ‖ω‖), which
            increases with t. Infinite for θ ≥ 2π. */
        double so3LeftJacobianInverseNormBound(double theta);

        /** \brief A Lipschitz constant of ω ↦ J_l⁻¹(ω) (operator 2-norm) on the ball ‖ω‖ ≤ θ
            (θ ∈ [0, π]). With J_l⁻¹(ω) = I − ½[ω]× + b(t)[ω]×², b(t) = (1 − (t/2) cot(t/2)) / t²,
            the derivative along a unit u is −½[u]× + b'(t)(ω̂·u)[ω]×² + b(t)([u]×[ω]× + [ω]×[u]×),
            of norm at most ½ + b'(t) t² + 2 b(t) t; b and b' are positive and increase on [0, π], so
            the value at θ bounds the ball. Infinite for θ ≥ 2π. */
        double so3LeftJacobianInverseLipschitz(double theta);

        /** \brief Quaternion exponential applied on the left: exp(ω) ⊗ q (thesis Sec. 2.1.1.1). */
        Eigen::Quaterniond quaternionIntegrate(const Eigen::Quaterniond &q, const Eigen::Vector3d &omega);

        /** \brief The smallest spatial rotation vector ω with exp(ω) ⊗ q0 = ±q1 (double cover handled). */
        Eigen::Vector3d quaternionDifference(const Eigen::Quaterniond &q0, const Eigen::Quaterniond &q1);

    }  // namespace model
}  // namespace ompl_manip

#endif
