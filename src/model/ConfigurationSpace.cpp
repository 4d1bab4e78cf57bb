#include "ompl_manip/model/ConfigurationSpace.h"

#include "ompl_manip/model/LieGroup.h"

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ompl_manip
{
    namespace model
    {
        namespace
        {
            constexpr double pi = boost::math::constants::pi<double>();

            using QuatMap = Eigen::Map<Eigen::Quaterniond>;
            using ConstQuatMap = Eigen::Map<const Eigen::Quaterniond>;

            inline double so2Angle(double c, double s)
            {
                return std::atan2(s, c);
            }

            inline void so2Integrate(double c, double s, double dtheta, double &co, double &so)
            {
                const double cd = std::cos(dtheta), sd = std::sin(dtheta);
                const double cn = c * cd - s * sd;
                const double sn = s * cd + c * sd;
                co = cn;
                so = sn;
            }

            inline double so2Difference(double c0, double s0, double c1, double s1)
            {
                // angle of (p1 · conj(p0)) in ]-π, π]
                return std::atan2(s1 * c0 - c1 * s0, c1 * c0 + s1 * s0);
            }

            /* The components that hold a rotation: offsets of the rotation part inside the component. */
            inline int rotationOffsetQ(const Component &c)
            {
                switch (c.type)
                {
                    case ComponentType::Planar:
                        return 2;
                    case ComponentType::SE3:
                        return 3;
                    default:
                        return 0;
                }
            }
            inline int translationSize(const Component &c)
            {
                switch (c.type)
                {
                    case ComponentType::RealVector:
                        return c.nq;
                    case ComponentType::Planar:
                        return 2;
                    case ComponentType::SE3:
                        return 3;
                    default:
                        return 0;
                }
            }
        }  // namespace

        const char *componentTypeName(ComponentType type)
        {
            switch (type)
            {
                case ComponentType::RealVector:
                    return "RealVector";
                case ComponentType::SO2:
                    return "SO2";
                case ComponentType::Planar:
                    return "Planar";
                case ComponentType::SO3:
                    return "SO3";
                case ComponentType::SE3:
                    return "SE3";
            }
            return "unknown";
        }

        std::size_t ConfigurationSpace::add(Component c)
        {
            for (const auto &other : components_)
                if (other.name == c.name)
                    throw std::invalid_argument("ConfigurationSpace: duplicate component name '" + c.name + "'");
            for (int i = 0; i < c.lower.size(); ++i)
                if (!(c.lower[i] <= c.upper[i]) || !std::isfinite(c.lower[i]) || !std::isfinite(c.upper[i]))
                {
                    std::ostringstream msg;
                    msg << "ConfigurationSpace: component '" << c.name << "' has invalid bounds [" << c.lower[i]
                        << ", " << c.upper[i] << "] on coordinate " << i << " (bounds must be finite, lower <= upper)";
                    throw std::invalid_argument(msg.str());
                }
            c.iq = nq_;
            c.iv = nv_;
            nq_ += c.nq;
            nv_ += c.nv;
            components_.push_back(std::move(c));
            weights_.conservativeResize(nv_);
            weights_.tail(components_.back().nv).setOnes();
            return components_.size() - 1;
        }

        std::size_t ConfigurationSpace::addRealVector(const std::string &name, const Eigen::VectorXd &lower,
                                                      const Eigen::VectorXd &upper, bool angular)
        {
            if (lower.size() != upper.size() || lower.size() == 0)
                throw std::invalid_argument("ConfigurationSpace: component '" + name +
                                            "' needs lower and upper bounds of the same, non-zero size");
            const int n = static_cast<int>(lower.size());
            return add(Component{ComponentType::RealVector, name, 0, 0, n, n, lower, upper, angular});
        }

        std::size_t ConfigurationSpace::addSO2(const std::string &name)
        {
            return add(Component{ComponentType::SO2, name, 0, 0, 2, 1, Eigen::VectorXd(), Eigen::VectorXd()});
        }

        std::size_t ConfigurationSpace::addPlanar(const std::string &name, const Eigen::Vector2d &lower,
                                                  const Eigen::Vector2d &upper)
        {
            return add(Component{ComponentType::Planar, name, 0, 0, 4, 3, lower, upper});
        }

        std::size_t ConfigurationSpace::addSO3(const std::string &name)
        {
            return add(Component{ComponentType::SO3, name, 0, 0, 4, 3, Eigen::VectorXd(), Eigen::VectorXd()});
        }

        std::size_t ConfigurationSpace::addSE3(const std::string &name, const Eigen::Vector3d &lower,
                                               const Eigen::Vector3d &upper)
        {
            return add(Component{ComponentType::SE3, name, 0, 0, 7, 6, lower, upper});
        }

        void ConfigurationSpace::append(const ConfigurationSpace &other, const std::string &prefix)
        {
            const int first = nv_;
            for (Component c : other.components_)
            {
                c.name = prefix + c.name;
                add(std::move(c));
            }
            weights_.segment(first, other.nv_) = other.weights_;
        }

        std::size_t ConfigurationSpace::componentIndex(const std::string &name) const
        {
            for (std::size_t i = 0; i < components_.size(); ++i)
                if (components_[i].name == name)
                    return i;
            throw std::invalid_argument("ConfigurationSpace: no component named '" + name + "'");
        }

        bool ConfigurationSpace::isVectorSpace() const
        {
            for (const auto &c : components_)
                if (c.type != ComponentType::RealVector)
                    return false;
            return true;
        }

        ConfigurationSpace::Vector ConfigurationSpace::neutral() const
        {
            Vector q(nq_);
            neutral(q);
            return q;
        }

        void ConfigurationSpace::neutral(Ref q) const
        {
            for (const auto &c : components_)
            {
                auto qc = q.segment(c.iq, c.nq);
                qc.setZero();
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                    qc[i] = std::min(std::max(0.0, c.lower[i]), c.upper[i]);
                switch (c.type)
                {
                    case ComponentType::SO2:
                        qc[0] = 1.0;
                        break;
                    case ComponentType::Planar:
                        qc[2] = 1.0;
                        break;
                    case ComponentType::SO3:
                        qc[3] = 1.0;
                        break;
                    case ComponentType::SE3:
                        qc[6] = 1.0;
                        break;
                    default:
                        break;
                }
            }
        }

        void ConfigurationSpace::integrate(ConstRef q, ConstRef v, Ref out) const
        {
            for (const auto &c : components_)
            {
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                    out[c.iq + i] = q[c.iq + i] + v[c.iv + i];
                const int rq = c.iq + rotationOffsetQ(c);
                const int rv = c.iv + nt;
                switch (c.type)
                {
                    case ComponentType::SO2:
                    case ComponentType::Planar:
                        so2Integrate(q[rq], q[rq + 1], v[rv], out[rq], out[rq + 1]);
                        break;
                    case ComponentType::SO3:
                    case ComponentType::SE3:
                    {
                        const Eigen::Quaterniond q0(ConstQuatMap(q.data() + rq));
                        const Eigen::Vector3d w = v.segment<3>(rv);
                        QuatMap(out.data() + rq) = quaternionIntegrate(q0, w);
                        break;
                    }
                    default:
                        break;
                }
            }
        }

        void ConfigurationSpace::difference(ConstRef q0, ConstRef q1, Ref v) const
        {
            for (const auto &c : components_)
            {
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                    v[c.iv + i] = q1[c.iq + i] - q0[c.iq + i];
                const int rq = c.iq + rotationOffsetQ(c);
                const int rv = c.iv + nt;
                switch (c.type)
                {
                    case ComponentType::SO2:
                    case ComponentType::Planar:
                        v[rv] = so2Difference(q0[rq], q0[rq + 1], q1[rq], q1[rq + 1]);
                        break;
                    case ComponentType::SO3:
                    case ComponentType::SE3:
                        v.segment<3>(rv) =
                            quaternionDifference(Eigen::Quaterniond(ConstQuatMap(q0.data() + rq)),
                                                 Eigen::Quaterniond(ConstQuatMap(q1.data() + rq)));
                        break;
                    default:
                        break;
                }
            }
        }

        void ConfigurationSpace::interpolate(ConstRef q0, ConstRef q1, double t, Ref out) const
        {
            // Component by component so that out may alias q0 or q1 without a temporary vector.
            for (const auto &c : components_)
            {
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                    out[c.iq + i] = q0[c.iq + i] + t * (q1[c.iq + i] - q0[c.iq + i]);
                const int rq = c.iq + rotationOffsetQ(c);
                switch (c.type)
                {
                    case ComponentType::SO2:
                    case ComponentType::Planar:
                    {
                        const double d = so2Difference(q0[rq], q0[rq + 1], q1[rq], q1[rq + 1]);
                        so2Integrate(q0[rq], q0[rq + 1], t * d, out[rq], out[rq + 1]);
                        break;
                    }
                    case ComponentType::SO3:
                    case ComponentType::SE3:
                    {
                        const Eigen::Quaterniond a(ConstQuatMap(q0.data() + rq));
                        const Eigen::Quaterniond b(ConstQuatMap(q1.data() + rq));
                        QuatMap(out.data() + rq) = quaternionIntegrate(a, t * quaternionDifference(a, b));
                        break;
                    }
                    default:
                        break;
                }
            }
        }

        double ConfigurationSpace::distance(ConstRef q0, ConstRef q1) const
        {
            double s = 0.0;
            for (const auto &c : components_)
            {
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                {
                    const double d = q1[c.iq + i] - q0[c.iq + i];
                    s += weights_[c.iv + i] * d * d;
                }
                const int rq = c.iq + rotationOffsetQ(c);
                const int rv = c.iv + nt;
                switch (c.type)
                {
                    case ComponentType::SO2:
                    case ComponentType::Planar:
                    {
                        const double d = so2Difference(q0[rq], q0[rq + 1], q1[rq], q1[rq + 1]);
                        s += weights_[rv] * d * d;
                        break;
                    }
                    case ComponentType::SO3:
                    case ComponentType::SE3:
                    {
                        const Eigen::Vector3d w =
                            quaternionDifference(Eigen::Quaterniond(ConstQuatMap(q0.data() + rq)),
                                                 Eigen::Quaterniond(ConstQuatMap(q1.data() + rq)));
                        s += weights_.segment<3>(rv).dot(w.cwiseAbs2());
                        break;
                    }
                    default:
                        break;
                }
            }
            return std::sqrt(s);
        }

        double ConfigurationSpace::norm(ConstRef v) const
        {
            return std::sqrt(weights_.dot(v.cwiseAbs2()));
        }

        void ConfigurationSpace::setDistanceWeights(const Eigen::VectorXd &weights)
        {
            if (weights.size() != nv_ || (weights.array() < 0.0).any() || !weights.allFinite())
                throw std::invalid_argument("ConfigurationSpace::setDistanceWeights: expected " +
                                            std::to_string(nv_) + " finite non-negative weights");
            weights_ = weights;
        }

        double ConfigurationSpace::maximumExtent() const
        {
            double s = 0.0;
            for (const auto &c : components_)
            {
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                {
                    const double d = c.upper[i] - c.lower[i];
                    s += weights_[c.iv + i] * d * d;
                }
                const int rv = c.iv + nt;
                if (c.type == ComponentType::SO2 || c.type == ComponentType::Planar)
                    s += weights_[rv] * pi * pi;
                else if (c.type == ComponentType::SO3 || c.type == ComponentType::SE3)
                    s += weights_.segment<3>(rv).maxCoeff() * pi * pi;  // ‖ω‖ ≤ π
            }
            return std::sqrt(s);
        }

        void ConfigurationSpace::sampleUniform(ompl::RNG &rng, Ref q) const
        {
            for (const auto &c : components_)
            {
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                    q[c.iq + i] = rng.uniformReal(c.lower[i], c.upper[i]);
                const int rq = c.iq + rotationOffsetQ(c);
                switch (c.type)
                {
                    case ComponentType::SO2:
                    case ComponentType::Planar:
                    {
                        const double theta = rng.uniformReal(-pi, pi);
                        q[rq] = std::cos(theta);
                        q[rq + 1] = std::sin(theta);
                        break;
                    }
                    case ComponentType::SO3:
                    case ComponentType::SE3:
                    {
                        double value[4];
                        rng.quaternion(value);  // (x, y, z, w), our storage order
                        for (int i = 0; i < 4; ++i)
                            q[rq + i] = value[i];
                        break;
                    }
                    default:
                        break;
                }
            }
        }

        void ConfigurationSpace::sampleUniformNear(ompl::RNG &rng, ConstRef near, double distance, Ref q) const
        {
            Eigen::VectorXd v(nv_);
            for (int i = 0; i < nv_; ++i)
                v[i] = rng.uniformReal(-distance, distance);
            integrate(near, v, q);
            enforceBounds(q);
        }

        void ConfigurationSpace::normalize(Ref q) const
        {
            for (const auto &c : components_)
            {
                const int rq = c.iq + rotationOffsetQ(c);
                int n = 0;
                if (c.type == ComponentType::SO2 || c.type == ComponentType::Planar)
                    n = 2;
                else if (c.type == ComponentType::SO3 || c.type == ComponentType::SE3)
                    n = 4;
                if (n == 0)
                    continue;
                auto r = q.segment(rq, n);
                const double len = r.norm();
                if (len > 0.0 && std::isfinite(len))
                    r /= len;
                else
                {
                    // A zero or non-finite rotation has no direction: fall back to the identity.
                    r.setZero();
                    r[n == 2 ? 0 : 3] = 1.0;
                }
            }
        }

        bool ConfigurationSpace::checkBounds(ConstRef q, double tolerance, std::string *why) const
        {
            // The message is only formatted when there is a violation to report.
            auto fail = [why](auto &&write) {
                if (why)
                {
                    std::ostringstream msg;
                    write(msg);
                    *why = msg.str();
                }
                return false;
            };
            if (q.size() != nq_)
                return fail([&](std::ostream &m) { m << "configuration has " << q.size() << " coordinates, expected " << nq_; });
            for (int i = 0; i < nq_; ++i)
                if (!std::isfinite(q[i]))
                    return fail([&](std::ostream &m) { m << "coordinate " << i << " is " << q[i]; });
            for (const auto &c : components_)
            {
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                {
                    const double x = q[c.iq + i];
                    if (x < c.lower[i] - tolerance || x > c.upper[i] + tolerance)
                        return fail([&](std::ostream &m) {
                            m << "component '" << c.name << "' coordinate " << i << " = " << x << " outside ["
                              << c.lower[i] << ", " << c.upper[i] << "]";
                        });
                }
                const int rq = c.iq + rotationOffsetQ(c);
                int n = 0;
                if (c.type == ComponentType::SO2 || c.type == ComponentType::Planar)
                    n = 2;
                else if (c.type == ComponentType::SO3 || c.type == ComponentType::SE3)
                    n = 4;
                if (n > 0)
                {
                    const double len = q.segment(rq, n).norm();
                    if (std::abs(len - 1.0) > std::max(tolerance, 1e-9) * 10.0)
                        return fail([&](std::ostream &m) {
                            m << "component '" << c.name << "' rotation has norm " << len << ", expected 1";
                        });
                }
            }
            return true;
        }

        std::string ConfigurationSpace::boundsViolation(ConstRef q, double tolerance) const
        {
            std::string why;
            checkBounds(q, tolerance, &why);
            return why;
        }

        bool ConfigurationSpace::satisfiesBounds(ConstRef q, double tolerance) const
        {
            return checkBounds(q, tolerance, nullptr);
        }

        double ConfigurationSpace::maxStepWithinBounds(ConstRef q, ConstRef v) const
        {
            double t = std::numeric_limits<double>::infinity();
            for (const auto &c : components_)
            {
                if (c.angular)
                    continue;
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                {
                    const double x = q[c.iq + i], dx = v[c.iv + i];
                    if (dx > 0.0)
                        t = std::min(t, std::max(0.0, (c.upper[i] - x) / dx));
                    else if (dx < 0.0)
                        t = std::min(t, std::max(0.0, (c.lower[i] - x) / dx));
                }
            }
            return t;
        }

        void ConfigurationSpace::blockedDirections(ConstRef q, ConstRef v, std::vector<int> &blocked,
                                                   double tolerance) const
        {
            blocked.clear();
            for (const auto &c : components_)
            {
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                {
                    if (c.angular && c.upper[i] - c.lower[i] >= 2.0 * pi)
                        continue;
                    const double x = q[c.iq + i], dx = v[c.iv + i];
                    if ((dx > 0.0 && x >= c.upper[i] - tolerance) || (dx < 0.0 && x <= c.lower[i] + tolerance))
                        blocked.push_back(c.iv + i);
                }
            }
        }

        void ConfigurationSpace::enforceBounds(Ref q) const
        {
            for (const auto &c : components_)
            {
                const int nt = translationSize(c);
                for (int i = 0; i < nt; ++i)
                {
                    double &x = q[c.iq + i];
                    if (std::isnan(x))
                        x = 0.5 * (c.lower[i] + c.upper[i]);
                    if (c.angular && std::isfinite(x) && (x < c.lower[i] || x > c.upper[i]))
                    {
                        // The same rotation, shifted by whole turns toward the interval.
                        const double turns = std::ceil((c.lower[i] - x) / (2.0 * pi));
                        const double shifted = x + turns * 2.0 * pi;  // smallest shift ≥ lower
                        if (shifted <= c.upper[i])
                            x = shifted;
                    }
                    x = std::min(std::max(x, c.lower[i]), c.upper[i]);
                }
            }
            normalize(q);
        }

        template <typename RotationBlock>
        void ConfigurationSpace::blockDiagonalJacobian(MatrixRef J, double sign, RotationBlock rotationBlock) const
        {
            // Every group here is a product whose translation part and SO(2) part have (±) identity
            // Jacobians; only SO(3) parts differ, given by rotationBlock(q offset, v offset).
            J.setZero();
            for (const auto &c : components_)
            {
                const int nt = translationSize(c);
                J.block(c.iv, c.iv, c.nv, c.nv).diagonal().setConstant(sign);
                if (c.type == ComponentType::SO3 || c.type == ComponentType::SE3)
                {
                    const int rq = c.iq + rotationOffsetQ(c), rv = c.iv + nt;
                    J.block<3, 3>(rv, rv) = rotationBlock(rq, rv);
                }
            }
        }

        void ConfigurationSpace::dIntegrateDv(ConstRef q, ConstRef v, MatrixRef J) const
        {
            blockDiagonalJacobian(J, 1.0, [&](int, int rv) { return so3LeftJacobian(v.segment<3>(rv)); });
        }

        void ConfigurationSpace::dIntegrateDq(ConstRef q, ConstRef v, MatrixRef J) const
        {
            // exp(v) exp(δ) R = exp(Ad_{exp(v)} δ) exp(v) R, and Ad of a rotation is the rotation.
            blockDiagonalJacobian(J, 1.0, [&](int, int rv) { return so3Exp(v.segment<3>(rv)); });
        }

        void ConfigurationSpace::dDifferenceDq1(ConstRef q0, ConstRef q1, MatrixRef J) const
        {
            // log(exp(δ) R1 R0ᵀ) = ω + J_l⁻¹(ω) δ
            blockDiagonalJacobian(J, 1.0, [&](int rq, int) {
                return so3LeftJacobianInverse(quaternionDifference(Eigen::Quaterniond(ConstQuatMap(q0.data() + rq)),
                                                                   Eigen::Quaterniond(ConstQuatMap(q1.data() + rq))));
            });
        }

        void ConfigurationSpace::dDifferenceDq0(ConstRef q0, ConstRef q1, MatrixRef J) const
        {
            // log(exp(ω) exp(-δ)) = ω - J_r⁻¹(ω) δ, with J_r⁻¹(ω) = J_l⁻¹(-ω)
            blockDiagonalJacobian(J, -1.0, [&](int rq, int) -> Eigen::Matrix3d {
                return -so3LeftJacobianInverse(-quaternionDifference(Eigen::Quaterniond(ConstQuatMap(q0.data() + rq)),
                                                                     Eigen::Quaterniond(ConstQuatMap(q1.data() + rq))));
            });
        }
    }  // namespace model
}  // namespace ompl_manip
