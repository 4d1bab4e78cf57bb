#include "ompl_manip/constraints/Functions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace ompl_manip
{
    namespace constraints
    {
        namespace
        {
            model::ConfigurationSpace se3Space()
            {
                model::ConfigurationSpace s;
                s.addSE3("transformation", Eigen::Vector3d::Constant(-1e300), Eigen::Vector3d::Constant(1e300));
                return s;
            }
            model::ConfigurationSpace so3Space()
            {
                model::ConfigurationSpace s;
                s.addSO3("orientation");
                return s;
            }

            void checkFrame(const model::Device &device, int frame, bool worldAllowed, const std::string &who)
            {
                if ((frame == -1 && worldAllowed) ||
                    (frame >= 0 && frame < static_cast<int>(device.frames().size())))
                    return;
                throw std::invalid_argument(who + ": frame index " + std::to_string(frame) + " is not a frame of the device");
            }

            /* Pose and Jacobian of frame f (-1: world, zero Jacobian). */
            const model::Transform &framePose(const model::DeviceData &data, int f)
            {
                static const model::Transform identity;
                return f < 0 ? identity : data.framePoses[f];
            }

            /* Joints with degrees of freedom between the root and a link, with the length of the
               chain (an upper bound of the distance between any two of its joint centres, and the
               frame origin). */
            struct Chain
            {
                std::set<int> joints;
                double length{0.0};
                int rootJoint{-1};  ///< the root-most joint with degrees of freedom (-1: none)
            };

            /* World position of the centre of a joint whose ancestors are all fixed (static). */
            Eigen::Vector3d staticJointCentre(const model::Device &device, int joint)
            {
                const auto &links = device.links();
                const auto &joints = device.joints();
                model::Transform T = joints[joint].origin;
                for (int link = joints[joint].parentLink; links[link].parentJoint >= 0;
                     link = joints[links[link].parentJoint].parentLink)
                    T = joints[links[link].parentJoint].origin * T;
                return T.p;
            }

            Chain chainOf(const model::Device &device, int frame)
            {
                Chain c;
                if (frame < 0)
                    return c;
                const auto &f = device.frames()[frame];
                c.length = f.placement.p.norm();
                int link = f.link;
                const auto &links = device.links();
                const auto &joints = device.joints();
                // Walk to the root, adding segment lengths until the first (root-most) DoF joint.
                std::vector<int> path;
                while (links[link].parentJoint >= 0)
                {
                    path.push_back(links[link].parentJoint);
                    link = links[link].parentLink;
                }
                // path is leaf → root; segments above the root-most DoF joint do not count.
                int rootMost = -1;
                for (std::size_t i = 0; i < path.size(); ++i)
                    if (joints[path[i]].type != model::JointType::Fixed)
                        rootMost = static_cast<int>(i);
                for (int i = 0; i < rootMost; ++i)
                    c.length += joints[path[i]].origin.p.norm();
                if (rootMost >= 0)
                    c.rootJoint = path[rootMost];
                for (int i = 0; i <= rootMost; ++i)
                {
                    const auto &j = joints[path[i]];
                    if (j.type == model::JointType::Fixed)
                        continue;
                    c.joints.insert(path[i]);
                    const auto &comp = device.configurationSpace().component(j.component);
                    // Translations stretch the chain by at most their range.
                    if (comp.lower.size() > 0 &&
                        (j.type == model::JointType::Prismatic || j.type == model::JointType::Planar ||
                         j.type == model::JointType::Floating))
                        c.length += comp.lower.cwiseAbs().cwiseMax(comp.upper.cwiseAbs()).norm();
                }
                return c;
            }
        }  // namespace

        namespace
        {
            /* Eq. A.4 for a set of joints whose centres are at most L apart. */
            double chainBound(const model::Device &device, const std::set<int> &joints, double L)
            {
                int nR = 0, nT = 0, nS = 0;
                for (int j : joints)
                    switch (device.joints()[j].type)
                    {
                        case model::JointType::Revolute:
                        case model::JointType::Continuous:
                            ++nR;
                            break;
                        case model::JointType::Prismatic:
                            ++nT;
                            break;
                        case model::JointType::Planar:
                            nT += 2;
                            ++nR;
                            break;
                        case model::JointType::Floating:
                            nT += 3;
                            ++nS;
                            break;
                        default:
                            break;
                    }
                return appendixABound(nR, nT, nS, L);
            }
        }  // namespace

        double appendixABound(int nR, int nT, int nS, double L)
        {
            const double R = nR, T = nT, S = nS;
            // 4S² L² where the thesis prints 4S(S−1) L²: the diagonal blocks H^v_{j,j} of a spherical
            // joint are not zero (‖H^v_{j,j}‖² = 4‖O_n O_j‖², a frame at r from a free-floating
            // object's origin has ‖H‖_F = 2‖r‖), so Table A.1's SO(3) × SO(3) entry counts j = k too.
            const double k2 = (R * R + 6.0 * R * S + 4.0 * S * S) * L * L + 6.0 * T * R +
                              6.0 * T * S + R * std::max(0.0, R - 1.0) / 2.0 + R * S;
            return std::sqrt(k2);
        }

        DeviceFunction::DeviceFunction(std::string name, model::DeviceConstPtr device,
                                       model::ConfigurationSpace outputSpace)
          : DifferentiableFunction(std::move(name), device ? device->nq() : 0, device ? device->nv() : 0,
                                   std::move(outputSpace))
          , device_(std::move(device))
        {
        }

        double DeviceFunction::frameLipschitzBound(int frameA, int frameB) const
        {
            const Chain a = chainOf(*device_, frameA), b = chainOf(*device_, frameB);
            // The relative pose depends on the joints of one chain but not of both.
            std::set<int> joints;
            for (int j : a.joints)
                if (!b.joints.count(j))
                    joints.insert(j);
            for (int j : b.joints)
                if (!a.joints.count(j))
                    joints.insert(j);
            // Frames on different chains (two models, two branches below a static link): the joint
            // centres of one chain are also as far as the static distance between the two root-most
            // joints from the other chain's frame.
            double L = a.length + b.length;
            if (a.rootJoint >= 0 && b.rootJoint >= 0 && a.rootJoint != b.rootJoint)
                L += (staticJointCentre(*device_, a.rootJoint) - staticJointCentre(*device_, b.rootJoint)).norm();
            return chainBound(*device_, joints, L);
        }

        double DeviceFunction::pointLipschitzBound(int link, double offset) const
        {
            const Chain c = chainOf(*device_, device_->frameIndex(device_->links().at(static_cast<std::size_t>(link)).name));
            return chainBound(*device_, c.joints, c.length + offset);
        }

        DeviceFunction::FramePairChain DeviceFunction::framePairChain(int frameA, int frameB) const
        {
            FramePairChain c;
            c.frameB = frameB;
            const Chain a = chainOf(*device_, frameA), b = chainOf(*device_, frameB);
            for (int j : b.joints)
                if (!a.joints.count(j))
                    c.joints.push_back({j, false});
            for (int j : a.joints)
                if (!b.joints.count(j))
                    c.joints.push_back({j, true});
            for (const auto &j : c.joints)
                switch (device_->joints()[j.joint].type)
                {
                    case model::JointType::Revolute:
                    case model::JointType::Continuous:
                        ++c.nR;
                        break;
                    case model::JointType::Prismatic:
                        ++c.nT;
                        break;
                    case model::JointType::Planar:
                        c.nT += 2;
                        ++c.nR;
                        break;
                    case model::JointType::Floating:
                        c.nT += 3;
                        ++c.nS;
                        break;
                    default:
                        break;
                }
            // The chain from a to b: a's side from a upwards (reversed, each joint's coordinates too),
            // then b's side from the root down.
            const auto sideOf = [&](int frame) {
                std::vector<int> list;
                if (frame >= 0)
                    list = device_->links()[static_cast<std::size_t>(device_->frames()[static_cast<std::size_t>(frame)].link)]
                               .supportJoints;
                return list;
            };
            const std::vector<int> upA = sideOf(frameA), upB = sideOf(frameB);
            const auto dofsOf = [&](int j) {
                const auto &joint = device_->joints()[static_cast<std::size_t>(j)];
                std::vector<FramePairChain::Dof> d;
                switch (joint.type)
                {
                    case model::JointType::Revolute:
                    case model::JointType::Continuous:
                        d.push_back({joint.iv, true, joint.childLink});
                        break;
                    case model::JointType::Prismatic:
                        d.push_back({joint.iv, false, joint.childLink});
                        break;
                    case model::JointType::Planar:
                        d.push_back({joint.iv, false, joint.childLink});
                        d.push_back({joint.iv + 1, false, joint.childLink});
                        d.push_back({joint.iv + 2, true, joint.childLink});
                        break;
                    case model::JointType::Floating:
                        for (int k = 0; k < 6; ++k)
                            d.push_back({joint.iv + k, k >= 3, joint.childLink});
                        break;
                    default:
                        break;
                }
                return d;
            };
            for (auto it = upA.rbegin(); it != upA.rend(); ++it)
                if (std::find(upB.begin(), upB.end(), *it) == upB.end())
                {
                    const auto d = dofsOf(*it);
                    c.dofs.insert(c.dofs.end(), d.rbegin(), d.rend());
                }
            for (int j : upB)
                if (std::find(upA.begin(), upA.end(), j) == upA.end())
                {
                    const auto d = dofsOf(j);
                    c.dofs.insert(c.dofs.end(), d.begin(), d.end());
                }
            c.boxBound = frameLipschitzBound(frameA, frameB);
            return c;
        }

        namespace
        {
            /* How fast the chord q → q ⊕ v moves the chain: rotation speeds on a's and b's side (‖ω‖ of a
               free joint), translation speeds (‖v‖ of a planar or free joint's translation), and
               ‖v‖² over the chain's coordinates. */
            struct ChainSpeeds
            {
                double rotationA{0.0}, rotationB{0.0}, translation{0.0}, speed2{0.0};
            };

            ChainSpeeds chainSpeeds(const model::Device &device, const DeviceFunction::FramePairChain &chain,
                                    const Eigen::Ref<const Eigen::VectorXd> &v)
            {
                ChainSpeeds s;
                for (const auto &cj : chain.joints)
                {
                    const auto &joint = device.joints()[static_cast<std::size_t>(cj.joint)];
                    s.speed2 += v.segment(joint.iv, joint.nv).squaredNorm();
                    double rotation = 0.0;
                    switch (joint.type)
                    {
                        case model::JointType::Revolute:
                        case model::JointType::Continuous:
                            rotation = std::abs(v[joint.iv]);
                            break;
                        case model::JointType::Prismatic:
                            s.translation += std::abs(v[joint.iv]);
                            break;
                        case model::JointType::Planar:
                            s.translation += v.segment<2>(joint.iv).norm();
                            rotation = std::abs(v[joint.iv + 2]);
                            break;
                        case model::JointType::Floating:
                            s.translation += v.segment<3>(joint.iv).norm();
                            rotation = v.segment<3>(joint.iv + 3).norm();
                            break;
                        default:
                            break;
                    }
                    (cj.sideA ? s.rotationA : s.rotationB) += rotation;
                }
                return s;
            }

            /* Grönwall on L' ≤ (R_b + 2 R_a) L + T (segmentDistanceBound); +∞ if it cannot be bounded. */
            double grownDistance(double L, const ChainSpeeds &s)
            {
                const double growth = s.rotationB + 2.0 * s.rotationA;
                if (!std::isfinite(growth) || !std::isfinite(s.translation) || growth > 50.0)
                    return std::numeric_limits<double>::infinity();
                return (L + s.translation) * std::exp(growth);
            }

            /* The largest distance at q from a rotation centre of the chain (the child link's origin: on
               the axis of a revolute joint, the moving point of a planar or free joint) to b's origin. */
            double centreDistance(const DeviceFunction::FramePairChain &chain, const model::DeviceData &data)
            {
                const Eigen::Vector3d &origin = data.framePoses[static_cast<std::size_t>(chain.frameB)].p;
                double L = 0.0;
                for (const auto &dof : chain.dofs)
                    if (dof.rotation)
                        L = std::max(L, (data.linkPoses[static_cast<std::size_t>(dof.centreLink)].p - origin).norm());
                return L;
            }
        }  // namespace

        double DeviceFunction::segmentDistanceBound(const FramePairChain &chain, const Eigen::Ref<const Eigen::VectorXd> &q,
                                                    const Eigen::Ref<const Eigen::VectorXd> &v, FunctionWorkspace &ws) const
        {
            const model::DeviceData &data = ws.kinematics(*device_, q);
            return grownDistance(centreDistance(chain, data), chainSpeeds(*device_, chain, v));
        }

        double DeviceFunction::frameSegmentBound(const FramePairChain &chain, const Eigen::Ref<const Eigen::VectorXd> &q,
                                                 const Eigen::Ref<const Eigen::VectorXd> &v, FunctionWorkspace &ws) const
        {
            if (chain.nR == 0 && chain.nS == 0)
                return chain.boxBound;  // translations only: the Jacobian is constant
            const ChainSpeeds speeds = chainSpeeds(*device_, chain, v);
            if (!(speeds.speed2 > 0.0))
                return 0.0;  // the segment does not move the chain: J does not change
            const model::DeviceData &data = ws.kinematics(*device_, q);
            const double L = grownDistance(centreDistance(chain, data), speeds);
            if (!std::isfinite(L))
                return chain.boxBound;
            const double appendix = std::min(appendixABound(chain.nR, chain.nT, chain.nS, L), chain.boxBound);
            // The directional bound. How far the segment can move a centre relative to b's origin: the
            // rate of Grönwall's bound at its largest L.
            const double drift = (speeds.rotationB + 2.0 * speeds.rotationA) * L + speeds.translation;
            const Eigen::Vector3d &origin = data.framePoses[static_cast<std::size_t>(chain.frameB)].p;
            // From the far end: `deeper` sums d_j² + 1 (rotation) or 1 (translation) over the deeper
            // coordinates, `rotationsUpTo` counts the rotations up to i (included).
            double deeper = 0.0, change = 0.0;
            int rotationsUpTo = chain.nR + 3 * chain.nS;
            for (std::size_t i = chain.dofs.size(); i-- > 0;)
            {
                const auto &dof = chain.dofs[i];
                double B2;
                if (dof.rotation)
                {
                    const double d =
                        (data.linkPoses[static_cast<std::size_t>(dof.centreLink)].p - origin).norm() + drift;
                    B2 = rotationsUpTo * d * d + deeper;
                    --rotationsUpTo;  // now the rotations strictly before i
                    deeper += d * d + 1.0;
                }
                else
                {
                    B2 = rotationsUpTo;  // the rotations before a translation
                    deeper += 1.0;
                }
                change += std::abs(v[dof.iv]) * std::sqrt(B2);
            }
            return std::min(appendix, change / std::sqrt(speeds.speed2));
        }

        // ---------------------------------------------------------------- RelativeTransformation
        FramePairFunction::FramePairFunction(const std::string &name, model::DeviceConstPtr device, int frameA,
                                             int frameB, model::ConfigurationSpace outputSpace)
          : DeviceFunction(name, std::move(device), std::move(outputSpace)), frameA_(frameA), frameB_(frameB)
        {
            checkFrame(*device_, frameA, true, "function '" + name + "'");
            checkFrame(*device_, frameB, false, "function '" + name + "'");
            chain_ = framePairChain(frameA, frameB);
        }

        double FramePairFunction::rotationJacobianNormBound() const
        {
            return std::sqrt(static_cast<double>(chain_.nR + 3 * chain_.nS));
        }

        double FramePairFunction::analyticSegmentLipschitzConstant(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                                   const Eigen::Ref<const Eigen::VectorXd> &v,
                                                                   FunctionWorkspace &ws) const
        {
            return frameSegmentBound(chain_, q, v, ws);
        }

        void DeviceFunction::markFrameDependency(int frame, std::vector<bool> &mask) const
        {
            if (frame < 0)
                return;
            const int link = device_->frames()[static_cast<std::size_t>(frame)].link;
            for (int j : device_->links()[static_cast<std::size_t>(link)].supportJoints)
            {
                const auto &joint = device_->joints()[static_cast<std::size_t>(j)];
                for (int k = 0; k < joint.nv; ++k)
                    mask[static_cast<std::size_t>(joint.iv + k)] = true;
            }
        }

        void FramePairFunction::velocityDependency(std::vector<bool> &mask) const
        {
            mask.assign(static_cast<std::size_t>(inputDerivativeSize()), false);
            markFrameDependency(frameA_, mask);
            markFrameDependency(frameB_, mask);
        }

        double FramePairFunction::analyticLipschitzConstant() const
        {
            return chain_.boxBound;
        }

        RelativeTransformation::RelativeTransformation(const std::string &name, model::DeviceConstPtr device,
                                                       int frameA, int frameB)
          : FramePairFunction(name, std::move(device), frameA, frameB, se3Space())
        {
        }

        namespace
        {
            /* Relative linear (rows 0-2) and angular (rows 3-5) velocity of B in A, expressed in A. */
            void relativeJacobian(const model::Device &device, const model::DeviceData &data, int frameA, int frameB,
                                  FunctionWorkspace &ws, bool linear, bool angular, Eigen::Ref<Eigen::MatrixXd> J)
            {
                const int nv = device.nv();
                Eigen::MatrixXd &JB = ws.matrix(0, 6, nv);
                device.frameJacobian(data, frameB, JB);
                const model::Transform &A = framePose(data, frameA);
                const model::Transform &B = data.framePoses[frameB];
                int row = 0;
                if (frameA < 0)
                {
                    if (linear)
                        J.middleRows<3>(row) = JB.topRows<3>(), row += 3;
                    if (angular)
                        J.middleRows<3>(row) = JB.bottomRows<3>();
                    return;
                }
                Eigen::MatrixXd &JA = ws.matrix(1, 6, nv);
                device.frameJacobian(data, frameA, JA);
                const Eigen::Matrix3d RAt = A.R.transpose();
                if (linear)
                {
                    // d/dt RAᵀ (pB − pA) = RAᵀ (vB − vA + (pB − pA) × ωA)
                    const Eigen::Matrix3d D = model::skew(B.p - A.p);
                    J.middleRows<3>(row).noalias() = RAt * (JB.topRows<3>() - JA.topRows<3>() + D * JA.bottomRows<3>());
                    row += 3;
                }
                if (angular)
                    J.middleRows<3>(row).noalias() = RAt * (JB.bottomRows<3>() - JA.bottomRows<3>());
            }
        }  // namespace

        void RelativeTransformation::compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &ws,
                                             Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            const model::DeviceData &data = ws.kinematics(*device_, q);
            const model::Transform &A = framePose(data, frameA_);
            const model::Transform &B = data.framePoses[frameB_];
            value.head<3>().noalias() = A.R.transpose() * (B.p - A.p);
            const Eigen::Matrix3d R = A.R.transpose() * B.R;
            value.segment<4>(3) = Eigen::Quaterniond(R).coeffs();
            if (jacobian)
                relativeJacobian(*device_, data, frameA_, frameB_, ws, true, true, *jacobian);
        }

        // ---------------------------------------------------------------- RelativePosition
        RelativePosition::RelativePosition(const std::string &name, model::DeviceConstPtr device, int frameA, int frameB)
          : FramePairFunction(name, std::move(device), frameA, frameB, vectorSpace(3, "position"))
        {
        }

        void RelativePosition::compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &ws,
                                       Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            const model::DeviceData &data = ws.kinematics(*device_, q);
            const model::Transform &A = framePose(data, frameA_);
            value.noalias() = A.R.transpose() * (data.framePoses[frameB_].p - A.p);
            if (jacobian)
                relativeJacobian(*device_, data, frameA_, frameB_, ws, true, false, *jacobian);
        }

        // ---------------------------------------------------------------- RelativeOrientation
        RelativeOrientation::RelativeOrientation(const std::string &name, model::DeviceConstPtr device, int frameA,
                                                 int frameB)
          : FramePairFunction(name, std::move(device), frameA, frameB, so3Space())
        {
        }

        void RelativeOrientation::compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &ws,
                                          Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            const model::DeviceData &data = ws.kinematics(*device_, q);
            const Eigen::Matrix3d R = framePose(data, frameA_).R.transpose() * data.framePoses[frameB_].R;
            value = Eigen::Quaterniond(R).coeffs();
            if (jacobian)
                relativeJacobian(*device_, data, frameA_, frameB_, ws, false, true, *jacobian);
        }

        // ---------------------------------------------------------------- CenterOfMass
        CenterOfMass::CenterOfMass(const std::string &name, model::DeviceConstPtr device)
          : DeviceFunction(name, std::move(device), vectorSpace(3, "com"))
        {
            if (!(device_->totalMass() > 0.0))
                throw std::invalid_argument("CenterOfMass '" + name + "': the device has no mass (no URDF <inertial>)");
        }

        void CenterOfMass::compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &ws,
                                   Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            model::DeviceData &data = ws.kinematics(*device_, q);
            device_->centerOfMass(data, jacobian != nullptr);
            value = data.com;
            if (jacobian)
                *jacobian = data.comJacobian;
        }

        double CenterOfMass::analyticLipschitzConstant() const
        {
            // The COM is a mass-weighted mean of link points (weights sum to 1): its Hessian is bounded
            // by the largest bound of the links' chains.
            double K = 0.0;
            const auto &frames = device_->frames();
            for (std::size_t f = 0; f < frames.size(); ++f)
            {
                const auto &link = device_->links()[frames[f].link];
                if (frames[f].identityPlacement && link.mass > 0.0)
                {
                    const Chain c = chainOf(*device_, static_cast<int>(f));
                    K = std::max(K, chainBound(*device_, c.joints, c.length + link.com.norm()));
                }
            }
            return K;
        }

        // ---------------------------------------------------------------- LockedJoint
        namespace
        {
            model::ConfigurationSpace jointSpace(const model::Device &device, int joint)
            {
                const auto &j = device.joints().at(joint);
                if (j.type == model::JointType::Fixed)
                    throw std::invalid_argument("LockedJoint: joint '" + j.name + "' is fixed");
                const auto &c = device.configurationSpace().component(j.component);
                model::ConfigurationSpace s;
                switch (c.type)
                {
                    case model::ComponentType::RealVector:
                        s.addRealVector(c.name, c.lower, c.upper);
                        break;
                    case model::ComponentType::SO2:
                        s.addSO2(c.name);
                        break;
                    case model::ComponentType::Planar:
                        s.addPlanar(c.name, c.lower, c.upper);
                        break;
                    case model::ComponentType::SO3:
                        s.addSO3(c.name);
                        break;
                    case model::ComponentType::SE3:
                        s.addSE3(c.name, c.lower, c.upper);
                        break;
                }
                return s;
            }
        }  // namespace

        LockedJoint::LockedJoint(const std::string &name, model::DeviceConstPtr device, int joint)
          : DeviceFunction(name, device, jointSpace(*device, joint)), joint_(joint)
        {
        }

        void LockedJoint::compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &,
                                  Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            const auto &j = device_->joints()[joint_];
            value = q.segment(j.iq, j.nq);
            if (jacobian)
            {
                jacobian->setZero();
                jacobian->middleCols(j.iv, j.nv).setIdentity();
            }
        }

        // ---------------------------------------------------------------- FunctionStack
        namespace
        {
            model::ConfigurationSpace stackSpace(const std::string &name,
                                                 const std::vector<DifferentiableFunctionConstPtr> &functions)
            {
                if (functions.empty())
                    throw std::invalid_argument("FunctionStack '" + name + "': no function");
                model::ConfigurationSpace s;
                for (std::size_t i = 0; i < functions.size(); ++i)
                {
                    if (!functions[i])
                        throw std::invalid_argument("FunctionStack '" + name + "': null function");
                    if (functions[i]->inputSize() != functions[0]->inputSize() ||
                        functions[i]->inputDerivativeSize() != functions[0]->inputDerivativeSize())
                        throw std::invalid_argument("FunctionStack '" + name + "': function '" + functions[i]->name() +
                                                    "' has another input size than '" + functions[0]->name() + "'");
                    s.append(functions[i]->outputSpace(), std::to_string(i) + ":");
                }
                return s;
            }
        }  // namespace

        void LockedJoint::velocityDependency(std::vector<bool> &mask) const
        {
            mask.assign(static_cast<std::size_t>(inputDerivativeSize()), false);
            const auto &j = device_->joints()[static_cast<std::size_t>(joint_)];
            for (int k = 0; k < j.nv; ++k)
                mask[static_cast<std::size_t>(j.iv + k)] = true;
        }

        void FunctionStack::velocityDependency(std::vector<bool> &mask) const
        {
            mask.assign(static_cast<std::size_t>(inputDerivativeSize()), false);
            std::vector<bool> one;
            for (const auto &f : functions_)
            {
                f->velocityDependency(one);
                for (std::size_t i = 0; i < mask.size() && i < one.size(); ++i)
                    mask[i] = mask[i] || one[i];
            }
        }

        FunctionStack::FunctionStack(const std::string &name, std::vector<DifferentiableFunctionConstPtr> functions)
          : DifferentiableFunction(name, functions.empty() || !functions[0] ? 0 : functions[0]->inputSize(),
                                   functions.empty() || !functions[0] ? 0 : functions[0]->inputDerivativeSize(),
                                   stackSpace(name, functions))
          , functions_(std::move(functions))
        {
        }

        void FunctionStack::compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &ws,
                                    Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            int iq = 0, iv = 0;
            for (const auto &f : functions_)
            {
                auto v = value.segment(iq, f->outputSize());
                if (jacobian)
                {
                    Eigen::Ref<Eigen::MatrixXd> rows = jacobian->middleRows(iv, f->outputDerivativeSize());
                    f->compute(q, ws, v, &rows);
                }
                else
                    f->compute(q, ws, v, nullptr);
                iq += f->outputSize();
                iv += f->outputDerivativeSize();
            }
        }

        bool FunctionStack::analyticLipschitzIsBound() const
        {
            for (const auto &f : functions_)
                if (!f->lipschitzIsBound())
                    return false;
            return true;
        }

        double FunctionStack::analyticSegmentLipschitzConstant(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                               const Eigen::Ref<const Eigen::VectorXd> &v,
                                                               FunctionWorkspace &ws) const
        {
            double s = 0.0;
            for (const auto &f : functions_)
            {
                const double K = f->segmentLipschitzConstant(q, v, ws);
                if (!(K >= 0.0))
                    return -1.0;
                s += K * K;
            }
            return std::sqrt(s);
        }

        double FunctionStack::analyticLipschitzConstant() const
        {
            double s = 0.0;
            for (const auto &f : functions_)
            {
                const double K = f->lipschitzConstant();
                if (K < 0.0)
                    return -1.0;
                s += K * K;
            }
            return std::sqrt(s);
        }

        // ---------------------------------------------------------------- VectorFunction
        VectorFunction::VectorFunction(const std::string &name, int n, int m, Value value, Jacobian jacobian,
                                       double lipschitz)
          : DifferentiableFunction(name, n, n, vectorSpace(m)), value_(std::move(value)), jacobian_(std::move(jacobian))
          , lipschitz_(lipschitz)
        {
            if (!value_ || !jacobian_)
                throw std::invalid_argument("VectorFunction '" + name + "': value and jacobian callables are required");
        }

        void VectorFunction::compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &,
                                     Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            value_(q, value);
            if (jacobian)
                jacobian_(q, *jacobian);
        }
    }  // namespace constraints
}  // namespace ompl_manip
