#include "ompl_manip/model/LieGroup.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_manip
{
    namespace model
    {
        Transform Transform::fromXyzRpy(const Eigen::Vector3d &xyz, const Eigen::Vector3d &rpy)
        {
            const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                       Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                       Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                          .toRotationMatrix();
            return Transform(R, xyz);
        }

        Eigen::Matrix3d skew(const Eigen::Vector3d &v)
        {
            Eigen::Matrix3d S;
            S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
            return S;
        }

        Eigen::Matrix3d so3Exp(const Eigen::Vector3d &omega)
        {
            const double t2 = omega.squaredNorm();
            const Eigen::Matrix3d W = skew(omega);
            double a, b;  // R = I + a W + b W²
            if (t2 < 1e-12)
            {
                a = 1.0 - t2 / 6.0;
                b = 0.5 - t2 / 24.0;
            }
            else
            {
                const double t = std::sqrt(t2);
                a = std::sin(t) / t;
                b = (1.0 - std::cos(t)) / t2;
            }
            return Eigen::Matrix3d::Identity() + a * W + b * W * W;
        }

        Eigen::Vector3d so3Log(const Eigen::Matrix3d &R)
        {
            const double cosTheta = std::min(1.0, std::max(-1.0, 0.5 * (R.trace() - 1.0)));
            const Eigen::Vector3d axisTimesSin(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sinθ u
            if (cosTheta > 0.0)
            {
                // θ < π/2: sin θ is a good denominator; θ / sin θ by a series near 0.
                const double theta = std::acos(cosTheta);
                const double s = std::sin(theta);
                const double factor = theta < 1e-6 ? 0.5 * (1.0 + theta * theta / 6.0) : 0.5 * theta / s;
                return factor * axisTimesSin;
            }
            // θ ≥ π/2: use the symmetric part, R + Rᵀ = 2 cosθ I + 2 (1 - cosθ) u uᵀ.
            // θ from atan2(sin θ, cos θ): acos loses half the digits near π (θ = π - ε gives
            // cos θ = -1 + ε²/2, which rounds to -1 for ε < 1e-8).
            const double theta = std::atan2(0.5 * axisTimesSin.norm(), cosTheta);
            const Eigen::Matrix3d B = 0.5 * (R + R.transpose()) - cosTheta * Eigen::Matrix3d::Identity();
            // B = (1 - cosθ) u uᵀ: take the column of largest diagonal.
            int k = 0;
            B.diagonal().maxCoeff(&k);
            Eigen::Vector3d u = B.col(k) / std::sqrt(std::max(B(k, k), 1e-300) * (1.0 - cosTheta));
            u.normalize();
            // Fix the sign of u with the antisymmetric part (2 sinθ u); at θ = π either sign is right.
            if (u.dot(axisTimesSin) < 0.0)
                u = -u;
            return theta * u;
        }

        Eigen::Matrix3d so3LeftJacobian(const Eigen::Vector3d &omega)
        {
            const double t2 = omega.squaredNorm();
            const Eigen::Matrix3d W = skew(omega);
            double a, b;  // J = I + a W + b W²
            if (t2 < 1e-10)
            {
                a = 0.5 - t2 / 24.0;
                b = 1.0 / 6.0 - t2 / 120.0;
            }
            else
            {
                const double t = std::sqrt(t2);
                const double sh = std::sin(0.5 * t);
                a = 2.0 * sh * sh / t2;  // (1 - cos t) / t², without the cancellation near 0
                b = (t - std::sin(t)) / (t2 * t);
            }
            return Eigen::Matrix3d::Identity() + a * W + b * W * W;
        }

        Eigen::Matrix3d so3LeftJacobianInverse(const Eigen::Vector3d &omega)
        {
            const double t2 = omega.squaredNorm();
            const Eigen::Matrix3d W = skew(omega);
            double b;  // J⁻¹ = I - W/2 + b W²
            if (t2 < 1e-10)
                b = 1.0 / 12.0 + t2 / 720.0;
            else
            {
                // t sin t / (2 (1 - cos t)) = (t/2) cot(t/2), without the cancellation of 1 - cos t
                // (which made J⁻¹ wrong by up to ~1e-6 for t ≈ 1e-5).
                const double h = 0.5 * std::sqrt(t2);
                b = (1.0 - h * std::cos(h) / std::sin(h)) / t2;
            }
            return Eigen::Matrix3d::Identity() - 0.5 * W + b * W * W;
        }

        double so3LeftJacobianInverseNormBound(double theta)
        {
            const double t = std::max(theta, 0.0);
            if (!(t < 2.0 * M_PI))
                return std::numeric_limits<double>::infinity();
            if (t < 1e-4)
                return 1.0 + t * t / 24.0 + 1e-12;  // (t/2)/sin(t/2) = 1 + t²/24 + 7t⁴/5760 + …
            const double h = 0.5 * t;
            return std::max(1.0, h / std::sin(h));
        }

        double so3LeftJacobianInverseLipschitz(double theta)
        {
            const double t = std::max(theta, 0.0);
            if (!(t < 2.0 * M_PI))
                return std::numeric_limits<double>::infinity();
            double b, db;
            if (t < 1e-2)
            {
                // b = 1/12 + t²/720 + t⁴/30240 + …, b' = t/360 + t³/7560 + …: the next terms are
                // positive and smaller than the doubled last one kept.
                b = 1.0 / 12.0 + t * t / 720.0 + t * t * t * t / 15120.0;
                db = t / 360.0 + t * t * t / 3780.0;
            }
            else
            {
                const double h = 0.5 * t, cot = std::cos(h) / std::sin(h), csc = 1.0 / std::sin(h);
                const double u = 1.0 - h * cot;               // b = u / t²
                const double du = 0.5 * (h * csc * csc - cot);  // du/dt
                b = u / (t * t);
                db = du / (t * t) - 2.0 * u / (t * t * t);
            }
            return 0.5 + std::abs(db) * t * t + 2.0 * std::abs(b) * t;
        }

        Eigen::Quaterniond quaternionIntegrate(const Eigen::Quaterniond &q, const Eigen::Vector3d &omega)
        {
            const double t = omega.norm();
            Eigen::Quaterniond e;
            if (t < 1e-12)
            {
                e.w() = 1.0 - t * t / 8.0;
                e.vec() = 0.5 * omega;
            }
            else
            {
                e.w() = std::cos(0.5 * t);
                e.vec() = (std::sin(0.5 * t) / t) * omega;
            }
            Eigen::Quaterniond r = e * q;
            r.normalize();
            return r;
        }

        Eigen::Vector3d quaternionDifference(const Eigen::Quaterniond &q0, const Eigen::Quaterniond &q1)
        {
            Eigen::Quaterniond d = q1 * q0.conjugate();
            if (d.w() < 0.0)
                d.coeffs() = -d.coeffs();  // the shorter of q1 and -q1
            const double vn = d.vec().norm();
            if (vn < 1e-12)
                return 2.0 * d.vec();  // 2 asin(|v|)/|v| → 2
            const double angle = 2.0 * std::atan2(vn, d.w());
            return (angle / vn) * d.vec();
        }
    }  // namespace model
}  // namespace ompl_manip
