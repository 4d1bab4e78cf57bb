/* ompl_manip — quasi-static stability criteria (see StabilityFunctions.h for the equations). */
#include "ompl_manip/stability/StabilityFunctions.h"

#include "ompl_manip/stability/NonNegativeLeastSquares.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace ompl_manip
{
    namespace stability
    {
        namespace
        {
            /* Scratch matrix slots of the FunctionWorkspace (0-1: RelativeTransformation, 16-20:
               Constraint / ConstraintSet, 24: OmplConstraint, 26-31: PlacementFunction). */
            constexpr std::size_t kSlotCom = 40;    // 3 × nv: J_G
            constexpr std::size_t kSlotMeanA = 41;  // 3 × nv: a mean point's Jacobian
            constexpr std::size_t kSlotMeanB = 42;
            constexpr std::size_t kSlotPoint = 43;  // 3 × nv scratch of meanPoint
            constexpr std::size_t kSlotPhi = 44;    // 6 × n
            constexpr std::size_t kSlotLink = 45;   // 6 × nv: a link's frame Jacobian
            constexpr std::size_t kSlotLineU = 46;  // 3 × nv: ComAboveLine's J_u and J_e
            constexpr std::size_t kSlotLineE = 47;
            /* Object slot of the NNLS workspace. */
            constexpr std::size_t kObjectNnls = 0;

            /* A residual this small (forces in units of m g, b of norm 1) is rounding: stable. */
            constexpr double kStableResidual = 1e-10;

            /* Links l with `root` on their path to the world (root included). */
            bool inSubtree(const model::Device &d, int l, int root)
            {
                while (l >= 0 && l != root)
                    l = d.links()[static_cast<std::size_t>(l)].parentLink;
                return l == root;
            }
        }  // namespace

        StabilityFunction::StabilityFunction(const std::string &name, model::DeviceConstPtr device, int robotRootLink,
                                             std::vector<ContactPoint> contacts, model::ConfigurationSpace outputSpace)
          : DeviceFunction(name, device, std::move(outputSpace)), contacts_(std::move(contacts)), robotRoot_(robotRootLink)
        {
            const model::Device &d = *device_;
            const int nLinks = static_cast<int>(d.links().size());
            if (robotRoot_ < 0 || robotRoot_ >= nLinks)
                throw std::invalid_argument("stability function '" + name + "': no robot root link " +
                                            std::to_string(robotRoot_));
            if (contacts_.empty())
                throw std::invalid_argument("stability function '" + name + "': no contact point");
            for (std::size_t i = 0; i < contacts_.size(); ++i)
            {
                const ContactPoint &c = contacts_[i];
                const std::string where = "stability function '" + name + "', contact " + std::to_string(i);
                if (c.link < 0 || c.link >= nLinks)
                    throw std::invalid_argument(where + ": no link " + std::to_string(c.link));
                if (!c.point.allFinite())
                    throw std::invalid_argument(where + ": the point is not finite");
                if (!c.normal.allFinite() || std::abs(c.normal.norm() - 1.0) > 1e-9)
                    throw std::invalid_argument(where + ": the normal is not a unit vector (norm " +
                                                std::to_string(c.normal.norm()) + ")");
            }
            mass_ = d.subtreeMass(robotRoot_);
            if (!(mass_ > 0.0))
                throw std::invalid_argument("stability function '" + name + "': the robot (subtree of link '" +
                                            d.links()[static_cast<std::size_t>(robotRoot_)].name + "') has no mass");
        }

        void StabilityFunction::velocityDependency(std::vector<bool> &mask) const
        {
            const model::Device &d = *device_;
            mask.assign(static_cast<std::size_t>(inputDerivativeSize()), false);
            auto markLink = [&](int l) {
                for (int j : d.links()[static_cast<std::size_t>(l)].supportJoints)
                {
                    const model::Joint &joint = d.joints()[static_cast<std::size_t>(j)];
                    for (int k = 0; k < joint.nv; ++k)
                        mask[static_cast<std::size_t>(joint.iv + k)] = true;
                }
            };
            for (int l = 0; l < static_cast<int>(d.links().size()); ++l)
                if (inSubtree(d, l, robotRoot_))
                    markLink(l);
            for (const ContactPoint &c : contacts_)
                markLink(c.link);
        }

        std::vector<StabilityFunction::MeanGroup> StabilityFunction::meanGroups(const std::vector<int> &subset) const
        {
            std::vector<MeanGroup> groups;
            std::map<int, std::size_t> byLink;
            std::vector<int> counts;
            for (int i : subset)
            {
                const ContactPoint &c = contacts_[static_cast<std::size_t>(i)];
                auto it = byLink.find(c.link);
                if (it == byLink.end())
                {
                    it = byLink.emplace(c.link, groups.size()).first;
                    groups.push_back({c.link, Eigen::Vector3d::Zero(), 0.0});
                    counts.push_back(0);
                }
                groups[it->second].local += c.point;
                ++counts[it->second];
            }
            for (std::size_t g = 0; g < groups.size(); ++g)
            {
                groups[g].local /= counts[g];
                groups[g].share = static_cast<double>(counts[g]) / static_cast<double>(subset.size());
            }
            return groups;
        }

        void StabilityFunction::meanPoint(const model::DeviceData &data, const std::vector<MeanGroup> &groups,
                                          Eigen::Vector3d &mean, Eigen::MatrixXd *J,
                                          constraints::FunctionWorkspace &ws) const
        {
            // Σ_i J_{P_i} over a link's points is their count times the Jacobian of their mean.
            const model::Device &d = *device_;
            mean.setZero();
            if (J != nullptr)
                J->setZero();
            for (const MeanGroup &g : groups)
            {
                mean += g.share * data.linkPoses[static_cast<std::size_t>(g.link)].act(g.local);
                if (J != nullptr)
                {
                    Eigen::MatrixXd &Jp = ws.matrix(kSlotPoint, 3, d.nv());
                    d.pointJacobian(data, g.link, g.local, Jp);
                    *J += g.share * Jp;
                }
            }
        }

        // ---------------------------------------------------------------------------------------
        ComAboveCenter::ComAboveCenter(const std::string &name, model::DeviceConstPtr device, int robotRootLink,
                                       std::vector<ContactPoint> contacts)
          : StabilityFunction(name, std::move(device), robotRootLink, std::move(contacts), constraints::vectorSpace(2))
        {
            std::vector<int> all;
            for (int i = 0; i < static_cast<int>(contacts_.size()); ++i)
                all.push_back(i);
            all_ = meanGroups(all);
            double Kc = 0.0;
            for (const MeanGroup &g : all_)
            {
                double offset = 0.0;
                for (const ContactPoint &c : contacts_)
                    if (c.link == g.link)
                        offset = std::max(offset, c.point.norm());
                Kc = std::max(Kc, pointLipschitzBound(g.link, offset));
            }
            bound_ = constraints::CenterOfMass(name + " | com", device_).lipschitzConstant() + Kc;
        }

        void ComAboveCenter::compute(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws,
                                     Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            const model::Device &d = *device_;
            model::DeviceData &data = ws.kinematics(d, q);
            Eigen::Vector3d G, c;
            if (jacobian == nullptr)
            {
                G = d.subtreeCenterOfMass(data, robotRoot_, nullptr);
                meanPoint(data, all_, c, nullptr, ws);
            }
            else
            {
                Eigen::MatrixXd &JG = ws.matrix(kSlotCom, 3, d.nv());
                Eigen::Ref<Eigen::MatrixXd> JGr(JG);
                G = d.subtreeCenterOfMass(data, robotRoot_, &JGr);
                Eigen::MatrixXd &Jc = ws.matrix(kSlotMeanA, 3, d.nv());
                meanPoint(data, all_, c, &Jc, ws);
                *jacobian = (JG - Jc).topRows(2);
            }
            value = (G - c).head<2>();
        }

        // ---------------------------------------------------------------------------------------
        namespace
        {
            std::vector<ContactPoint> concatenate(std::vector<ContactPoint> a, const std::vector<ContactPoint> &b)
            {
                a.insert(a.end(), b.begin(), b.end());
                return a;
            }
        }  // namespace

        ComAboveLine::ComAboveLine(const std::string &name, model::DeviceConstPtr device, int robotRootLink,
                                   std::vector<ContactPoint> left, std::vector<ContactPoint> right)
          : StabilityFunction(name, std::move(device), robotRootLink, concatenate(left, right), constraints::vectorSpace(3))
        {
            if (left.empty() || right.empty())
                throw std::invalid_argument("stability function '" + name + "': the " +
                                            std::string(left.empty() ? "left" : "right") + " contact set is empty");
            std::vector<int> l, r;
            for (int i = 0; i < static_cast<int>(left.size()); ++i)
                l.push_back(i);
            for (int i = 0; i < static_cast<int>(right.size()); ++i)
                r.push_back(static_cast<int>(left.size()) + i);
            left_ = meanGroups(l);
            right_ = meanGroups(r);
            setLipschitzConstant(constraints::estimateLipschitzConstant(*this, device_->configurationSpace(), 100), false);
        }

        std::vector<constraints::ComparisonType> comAboveLineComparisons()
        {
            return {constraints::ComparisonType::Equal, constraints::ComparisonType::GreaterOrEqual,
                    constraints::ComparisonType::GreaterOrEqual};
        }

        void ComAboveLine::compute(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws,
                                   Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            const model::Device &d = *device_;
            model::DeviceData &data = ws.kinematics(d, q);
            Eigen::Vector3d G, rl, rr;
            Eigen::MatrixXd *JG = nullptr, *Jl = nullptr, *Jr = nullptr;
            if (jacobian != nullptr)
            {
                JG = &ws.matrix(kSlotCom, 3, d.nv());
                Jl = &ws.matrix(kSlotMeanA, 3, d.nv());
                Jr = &ws.matrix(kSlotMeanB, 3, d.nv());
                Eigen::Ref<Eigen::MatrixXd> JGr(*JG);
                G = d.subtreeCenterOfMass(data, robotRoot_, &JGr);
            }
            else
                G = d.subtreeCenterOfMass(data, robotRoot_, nullptr);
            meanPoint(data, left_, rl, Jl, ws);
            meanPoint(data, right_, rr, Jr, ws);
            const Eigen::Vector3d u = rr - rl;
            const Eigen::Vector3d e = G - 0.5 * (rl + rr);
            value[0] = e.x() * u.y() - e.y() * u.x();
            value[1] = (G - rl).dot(u);
            value[2] = (rr - G).dot(u);
            if (jacobian == nullptr)
                return;
            Eigen::Ref<Eigen::MatrixXd> &J = *jacobian;
            // J_u = J_r − J_l and J_e = J_G − (J_l + J_r)/2, row by row.
            Eigen::MatrixXd &Ju = ws.matrix(kSlotLineU, 3, d.nv());
            Eigen::MatrixXd &Je = ws.matrix(kSlotLineE, 3, d.nv());
            Ju = *Jr - *Jl;
            Je = *JG - 0.5 * (*Jl + *Jr);
            J.row(0) = u.y() * Je.row(0) + e.x() * Ju.row(1) - u.x() * Je.row(1) - e.y() * Ju.row(0);
            J.row(1) = u.transpose() * (*JG - *Jl) + (G - rl).transpose() * Ju;
            J.row(2) = u.transpose() * (*Jr - *JG) + (rr - G).transpose() * Ju;
        }

        // ---------------------------------------------------------------------------------------
        StaticEquilibrium::StaticEquilibrium(const std::string &name, model::DeviceConstPtr device, int robotRootLink,
                                             std::vector<ContactPoint> contacts, Output output)
          : StabilityFunction(name, std::move(device), robotRootLink, std::move(contacts), constraints::vectorSpace(1))
          , output_(output)
        {
            for (const ContactPoint &c : contacts_)
                if (std::find(links_.begin(), links_.end(), c.link) == links_.end())
                {
                    links_.push_back(c.link);
                    linkFrames_.push_back(device_->frameIndex(device_->links()[static_cast<std::size_t>(c.link)].name));
                }
            setLipschitzConstant(constraints::estimateLipschitzConstant(*this, device_->configurationSpace(), 100), false);
        }

        void StaticEquilibrium::fillWrench(const model::DeviceData &data, const Eigen::Vector3d &G,
                                           Eigen::MatrixXd &phi) const
        {
            for (std::size_t i = 0; i < contacts_.size(); ++i)
            {
                const ContactPoint &c = contacts_[i];
                const model::Transform &T = data.linkPoses[static_cast<std::size_t>(c.link)];
                const Eigen::Vector3d n = T.R * c.normal;
                const Eigen::Vector3d P = T.act(c.point);
                phi.block<3, 1>(0, static_cast<Eigen::Index>(i)) = n;
                phi.block<3, 1>(3, static_cast<Eigen::Index>(i)) = (G - P).cross(n);
            }
        }

        StaticEquilibrium::Forces StaticEquilibrium::solve(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                           constraints::FunctionWorkspace &ws, Eigen::Vector3d *G,
                                                           Eigen::MatrixXd **phiOut) const
        {
            const model::Device &d = *device_;
            model::DeviceData &data = ws.kinematics(d, q);
            const Eigen::Vector3d com = d.subtreeCenterOfMass(data, robotRoot_, nullptr);
            Eigen::MatrixXd &phi = ws.matrix(kSlotPhi, 6, static_cast<int>(contacts_.size()));
            fillWrench(data, com, phi);
            Eigen::Matrix<double, 6, 1> b;
            b << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0;
            NonNegativeLeastSquares &nnls = ws.object<NonNegativeLeastSquares>(kObjectNnls);
            Forces out;
            out.optimal = nnls.solve(phi, b, out.f) == NnlsStatus::Optimal;
            out.dual = nnls.dual();
            out.residual = phi * out.f - b;
            out.stable = out.residual.norm() <= kStableResidual;
            if (G != nullptr)
                *G = com;
            if (phiOut != nullptr)
                *phiOut = &phi;
            return out;
        }

        StaticEquilibrium::Forces StaticEquilibrium::forces(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                            constraints::FunctionWorkspace &workspace) const
        {
            return solve(q, workspace, nullptr, nullptr);
        }

        Eigen::MatrixXd StaticEquilibrium::wrenchMatrix(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                        constraints::FunctionWorkspace &workspace) const
        {
            Eigen::MatrixXd *phi = nullptr;
            solve(q, workspace, nullptr, &phi);
            return *phi;
        }

        int StaticEquilibrium::piece(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws) const
        {
            const Forces s = solve(q, ws, nullptr, nullptr);
            if (s.stable)
                return -1;  // the zero function, whatever forces hold the robot
            unsigned int bits = 0;
            std::size_t hash = 0;
            for (Eigen::Index i = 0; i < s.f.size(); ++i)
            {
                const bool active = s.f[i] > 0.0;
                if (i < 30)
                    bits |= (active ? 1u : 0u) << i;
                hash = hash * 1000003u + (active ? 1u : 2u);
            }
            return s.f.size() <= 30 ? static_cast<int>(bits) : static_cast<int>(hash & 0x3fffffffu);
        }

        void StaticEquilibrium::compute(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws,
                                        Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            const model::Device &d = *device_;
            Eigen::Vector3d G;
            const Forces s = solve(q, ws, &G, nullptr);
            const double norm = s.residual.norm();
            if (s.stable)
            {
                value[0] = 0.0;
                if (jacobian != nullptr)
                    jacobian->setZero();
                return;
            }
            value[0] = output_ == Output::Residual ? norm : 0.5 * norm * norm;
            if (jacobian == nullptr)
                return;
            // Eq. 2.9: rᵀ (∂φ/∂q) f*, gathered as coefficients of J_G and of each link's origin and
            // angular Jacobians (see the file comment of StabilityFunctions.h).
            model::DeviceData &data = ws.kinematics(d, q);
            const Eigen::Vector3d rf = s.residual.head<3>(), rm = s.residual.tail<3>();
            Eigen::Vector3d cG = Eigen::Vector3d::Zero();
            Eigen::Ref<Eigen::MatrixXd> &J = *jacobian;
            J.setZero();
            Eigen::MatrixXd &JL = ws.matrix(kSlotLink, 6, d.nv());
            for (std::size_t k = 0; k < links_.size(); ++k)
            {
                const int link = links_[k];
                const model::Transform &T = data.linkPoses[static_cast<std::size_t>(link)];
                Eigen::Vector3d cv = Eigen::Vector3d::Zero(), cw = Eigen::Vector3d::Zero();
                for (std::size_t i = 0; i < contacts_.size(); ++i)
                {
                    const ContactPoint &c = contacts_[i];
                    const double fi = s.f[static_cast<Eigen::Index>(i)];
                    if (c.link != link || !(fi > 0.0))
                        continue;
                    const Eigen::Vector3d n = T.R * c.normal;
                    const Eigen::Vector3d P = T.act(c.point);
                    const Eigen::Vector3d dist = G - P;
                    const Eigen::Vector3d a = n.cross(rm);
                    cw += fi * (n.cross(rf) - rm.cross(dist).cross(n) + a.cross(P - T.p));
                    cv -= fi * a;
                    cG += fi * a;
                }
                if (cv.isZero(0.0) && cw.isZero(0.0))
                    continue;
                d.frameJacobian(data, linkFrames_[k], JL);
                J.row(0) += cv.transpose() * JL.topRows<3>() + cw.transpose() * JL.bottomRows<3>();
            }
            Eigen::MatrixXd &JG = ws.matrix(kSlotCom, 3, d.nv());
            Eigen::Ref<Eigen::MatrixXd> JGr(JG);
            d.subtreeCenterOfMass(data, robotRoot_, &JGr);
            J.row(0) += cG.transpose() * JG;
            if (output_ == Output::Residual)
                J.row(0) /= norm;
        }
    }  // namespace stability
}  // namespace ompl_manip
