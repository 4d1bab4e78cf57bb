#include "ompl_manip/model/Device.h"

#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ompl_manip
{
    namespace model
    {
        const char *jointTypeName(JointType type)
        {
            switch (type)
            {
                case JointType::Fixed:
                    return "fixed";
                case JointType::Revolute:
                    return "revolute";
                case JointType::Continuous:
                    return "continuous";
                case JointType::Prismatic:
                    return "prismatic";
                case JointType::Planar:
                    return "planar";
                case JointType::Floating:
                    return "floating";
            }
            return "unknown";
        }

        RootJoint RootJoint::fixed(const Transform &pose)
        {
            RootJoint r;
            r.type = JointType::Fixed;
            r.pose = pose;
            return r;
        }

        RootJoint RootJoint::planar(const Eigen::Vector2d &lower, const Eigen::Vector2d &upper, const Transform &pose)
        {
            RootJoint r;
            r.type = JointType::Planar;
            r.pose = pose;
            r.lower << lower, 0.0;
            r.upper << upper, 0.0;
            return r;
        }

        RootJoint RootJoint::floating(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper, const Transform &pose)
        {
            RootJoint r;
            r.type = JointType::Floating;
            r.pose = pose;
            r.lower = lower;
            r.upper = upper;
            return r;
        }

        Device::Device()
        {
            Link world;
            world.name = "world";
            addLink(world);
        }

        int Device::addLink(Link link)
        {
            if (linkByName_.count(link.name) || frameByName_.count(link.name))
                throw std::invalid_argument("Device: duplicate link or frame name '" + link.name + "'");
            const int index = static_cast<int>(links_.size());
            totalMass_ += link.mass;
            linkByName_[link.name] = index;
            frames_.push_back(Frame{link.name, index, Transform(), true});
            frameByName_[link.name] = static_cast<int>(frames_.size()) - 1;
            links_.push_back(std::move(link));
            return index;
        }

        int Device::addJoint(Joint joint, const Eigen::VectorXd &lower, const Eigen::VectorXd &upper)
        {
            if (jointByName_.count(joint.name))
                throw std::invalid_argument("Device: duplicate joint name '" + joint.name + "'");
            if (joint.parentLink < 0 || joint.parentLink >= static_cast<int>(links_.size()) || joint.childLink < 0 ||
                joint.childLink >= static_cast<int>(links_.size()) || links_[joint.childLink].parentJoint != -1)
                throw std::logic_error("Device: joint '" + joint.name + "' connects invalid links");
            const int index = static_cast<int>(joints_.size());
            std::size_t component = 0;
            switch (joint.type)
            {
                case JointType::Fixed:
                    break;
                case JointType::Revolute:
                    component = space_.addRealVector(joint.name, lower, upper, true);
                    break;
                case JointType::Prismatic:
                    component = space_.addRealVector(joint.name, lower, upper);
                    break;
                case JointType::Continuous:
                    component = space_.addSO2(joint.name);
                    break;
                case JointType::Planar:
                    component = space_.addPlanar(joint.name, lower.head<2>(), upper.head<2>());
                    break;
                case JointType::Floating:
                    component = space_.addSE3(joint.name, lower.head<3>(), upper.head<3>());
                    break;
            }
            if (joint.type != JointType::Fixed)
            {
                const Component &c = space_.component(component);
                joint.component = static_cast<int>(component);
                joint.iq = c.iq;
                joint.iv = c.iv;
                joint.nq = c.nq;
                joint.nv = c.nv;
            }
            Link &child = links_[joint.childLink];
            child.parentJoint = index;
            child.parentLink = joint.parentLink;
            child.supportJoints = links_[joint.parentLink].supportJoints;
            if (joint.type != JointType::Fixed)
                child.supportJoints.push_back(index);
            links_[joint.parentLink].childJoints.push_back(index);
            jointByName_[joint.name] = index;
            joints_.push_back(std::move(joint));
            return index;
        }

        int Device::addFrame(const std::string &name, const std::string &linkName, const Transform &placement)
        {
            const int link = findLink(linkName);
            if (link < 0)
                throw std::invalid_argument("DeviceBuilder::addFrame: frame '" + name +
                                            "' is attached to unknown link '" + linkName + "'");
            if (frameByName_.count(name))
                throw std::invalid_argument("DeviceBuilder::addFrame: a frame named '" + name + "' already exists");
            if (!placement.R.allFinite() || !placement.p.allFinite() ||
                (placement.R * placement.R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6)
                throw std::invalid_argument("DeviceBuilder::addFrame: frame '" + name + "' has an invalid placement");
            frames_.push_back(Frame{name, link, placement, placement.isApprox(Transform(), 0.0)});
            frameByName_[name] = static_cast<int>(frames_.size()) - 1;
            return static_cast<int>(frames_.size()) - 1;
        }

        DeviceBuilder::DeviceBuilder() : device_(new Device())
        {
        }

        Device &DeviceBuilder::current() const
        {
            if (!device_)
                throw std::logic_error("DeviceBuilder: no device to build (build() was called, or the builder was "
                                       "moved from): a built device cannot change");
            return *device_;
        }

        int DeviceBuilder::addFrame(const std::string &name, const std::string &linkName, const Transform &placement)
        {
            return current().addFrame(name, linkName, placement);
        }

        void DeviceBuilder::setDistanceWeights(const Eigen::VectorXd &weights)
        {
            current().space_.setDistanceWeights(weights);
        }

        const Device &DeviceBuilder::device() const
        {
            return current();
        }

        DeviceConstPtr DeviceBuilder::build()
        {
            current();  // throws if already built
            return std::move(device_);
        }

        namespace
        {
            int lookup(const std::map<std::string, int> &table, const std::string &name)
            {
                auto it = table.find(name);
                return it == table.end() ? -1 : it->second;
            }
        }  // namespace

        int Device::findLink(const std::string &name) const
        {
            return lookup(linkByName_, name);
        }
        int Device::findJoint(const std::string &name) const
        {
            return lookup(jointByName_, name);
        }
        int Device::findFrame(const std::string &name) const
        {
            return lookup(frameByName_, name);
        }
        int Device::linkIndex(const std::string &name) const
        {
            const int i = findLink(name);
            if (i < 0)
                throw std::invalid_argument("Device: unknown link '" + name + "'");
            return i;
        }
        int Device::jointIndex(const std::string &name) const
        {
            const int i = findJoint(name);
            if (i < 0)
                throw std::invalid_argument("Device: unknown joint '" + name + "'");
            return i;
        }
        int Device::frameIndex(const std::string &name) const
        {
            const int i = findFrame(name);
            if (i < 0)
                throw std::invalid_argument("Device: unknown frame '" + name + "'");
            return i;
        }

        bool Device::rigidlyAttached(int linkA, int linkB) const
        {
            return links_.at(linkA).supportJoints == links_.at(linkB).supportJoints;
        }

        DeviceData::DeviceData(const Device &device)
          : linkPoses(device.links().size())
          , jointFrames(device.joints().size())
          , framePoses(device.frames().size())
          , comJacobian(Eigen::MatrixXd::Zero(3, device.nv()))
          , subtreeMassMoment(device.links().size(), Eigen::Vector3d::Zero())
          , subtreeMass(device.links().size(), 0.0)
          , nq(device.nq())
          , nv(device.nv())
        {
        }

        namespace
        {
            /* Rotation of angle θ (given by c = cos θ, s = sin θ) about the unit axis a (Rodrigues). */
            inline void axisRotation(const Eigen::Vector3d &a, double c, double s, Eigen::Matrix3d &R)
            {
                const double t = 1.0 - c;
                const double x = a.x(), y = a.y(), z = a.z();
                R(0, 0) = c + t * x * x;
                R(0, 1) = t * x * y - s * z;
                R(0, 2) = t * x * z + s * y;
                R(1, 0) = t * x * y + s * z;
                R(1, 1) = c + t * y * y;
                R(1, 2) = t * y * z - s * x;
                R(2, 0) = t * x * z - s * y;
                R(2, 1) = t * y * z + s * x;
                R(2, 2) = c + t * z * z;
            }
        }  // namespace

        void Device::forwardKinematics(const Eigen::Ref<const Eigen::VectorXd> &q, DeviceData &data) const
        {
            // A device never changes once built: data made for it always fits.
            assert(data.linkPoses.size() == links_.size() && data.jointFrames.size() == joints_.size() &&
                   data.framePoses.size() == frames_.size() && "DeviceData of another device");
            if (q.size() != space_.nq())
                throw std::invalid_argument("Device::forwardKinematics: configuration of size " +
                                            std::to_string(q.size()) + ", the device has nq = " +
                                            std::to_string(space_.nq()));
            data.linkPoses[0] = Transform();
            Eigen::Matrix3d M;
            for (std::size_t j = 0; j < joints_.size(); ++j)
            {
                const Joint &joint = joints_[j];
                Transform &F = data.jointFrames[j];
                data.linkPoses[joint.parentLink].composeInto(joint.origin, F);
                Transform &C = data.linkPoses[joint.childLink];
                switch (joint.type)
                {
                    case JointType::Fixed:
                        C = F;
                        break;
                    case JointType::Revolute:
                    {
                        const double theta = q[joint.iq];
                        axisRotation(joint.axis, std::cos(theta), std::sin(theta), M);
                        C.R.noalias() = F.R * M;
                        C.p = F.p;
                        break;
                    }
                    case JointType::Continuous:
                        axisRotation(joint.axis, q[joint.iq], q[joint.iq + 1], M);
                        C.R.noalias() = F.R * M;
                        C.p = F.p;
                        break;
                    case JointType::Prismatic:
                        C.R = F.R;
                        C.p.noalias() = F.R * (q[joint.iq] * joint.axis);
                        C.p += F.p;
                        break;
                    case JointType::Planar:
                    {
                        axisRotation(Eigen::Vector3d::UnitZ(), q[joint.iq + 2], q[joint.iq + 3], M);
                        C.R.noalias() = F.R * M;
                        C.p.noalias() = F.R.leftCols<2>() * q.segment<2>(joint.iq);
                        C.p += F.p;
                        break;
                    }
                    case JointType::Floating:
                    {
                        const Eigen::Quaterniond quat(q[joint.iq + 6], q[joint.iq + 3], q[joint.iq + 4],
                                                      q[joint.iq + 5]);
                        M = quat.toRotationMatrix();
                        C.R.noalias() = F.R * M;
                        C.p.noalias() = F.R * q.segment<3>(joint.iq);
                        C.p += F.p;
                        break;
                    }
                }
            }
            for (std::size_t f = 0; f < frames_.size(); ++f)
            {
                if (frames_[f].identityPlacement)
                    data.framePoses[f] = data.linkPoses[frames_[f].link];
                else
                    data.linkPoses[frames_[f].link].composeInto(frames_[f].placement, data.framePoses[f]);
            }
        }

        void Device::addJointColumns(const DeviceData &data, int j, const Eigen::Vector3d &x,
                                     Eigen::Ref<Eigen::MatrixXd> J, bool withAngular) const
        {
            const Joint &joint = joints_[j];
            const Transform &F = data.jointFrames[j];
            const int iv = joint.iv;
            switch (joint.type)
            {
                case JointType::Fixed:
                    break;
                case JointType::Revolute:
                case JointType::Continuous:
                {
                    const Eigen::Vector3d w = F.R * joint.axis;
                    J.block<3, 1>(0, iv) = w.cross(x - F.p);
                    if (withAngular)
                        J.block<3, 1>(3, iv) = w;
                    break;
                }
                case JointType::Prismatic:
                    J.block<3, 1>(0, iv) = F.R * joint.axis;
                    break;
                case JointType::Planar:
                {
                    const Eigen::Vector3d &c = data.linkPoses[joint.childLink].p;
                    J.block<3, 2>(0, iv) = F.R.leftCols<2>();
                    J.block<3, 1>(0, iv + 2) = F.R.col(2).cross(x - c);
                    if (withAngular)
                        J.block<3, 1>(3, iv + 2) = F.R.col(2);
                    break;
                }
                case JointType::Floating:
                {
                    const Eigen::Vector3d d = x - data.linkPoses[joint.childLink].p;
                    J.block<3, 3>(0, iv) = F.R;
                    for (int k = 0; k < 3; ++k)
                        J.block<3, 1>(0, iv + 3 + k) = F.R.col(k).cross(d);
                    if (withAngular)
                        J.block<3, 3>(3, iv + 3) = F.R;
                    break;
                }
            }
        }

        void Device::frameJacobian(const DeviceData &data, int frame, Eigen::Ref<Eigen::MatrixXd> J) const
        {
            assert(J.rows() == 6 && J.cols() == space_.nv());
            J.setZero();
            const Eigen::Vector3d &x = data.framePoses[frame].p;
            for (int j : links_[frames_[frame].link].supportJoints)
                addJointColumns(data, j, x, J, true);
        }

        void Device::pointJacobian(const DeviceData &data, int link, const Eigen::Vector3d &pointInLink,
                                   Eigen::Ref<Eigen::MatrixXd> J) const
        {
            assert(J.rows() == 3 && J.cols() == space_.nv());
            J.setZero();
            const Eigen::Vector3d x = data.linkPoses[link].act(pointInLink);
            for (int j : links_[link].supportJoints)
                addJointColumns(data, j, x, J, false);
        }

        void Device::centerOfMass(DeviceData &data, bool withJacobian) const
        {
            if (!(totalMass_ > 0.0))
                throw std::logic_error("Device::centerOfMass: the device has no mass (no URDF inertial)");
            // Link 0 is the world: its subtree is the whole device.
            if (withJacobian)
            {
                Eigen::Ref<Eigen::MatrixXd> J(data.comJacobian);
                data.com = subtreeCenterOfMass(data, 0, &J);
            }
            else
                data.com = subtreeCenterOfMass(data, 0, nullptr);
        }

        double Device::subtreeMass(int link) const
        {
            double m = 0.0;
            for (std::size_t l = 0; l < links_.size(); ++l)
            {
                int a = static_cast<int>(l);
                while (a >= 0 && a != link)
                    a = links_[static_cast<std::size_t>(a)].parentLink;
                if (a == link)
                    m += links_[l].mass;
            }
            return m;
        }

        Eigen::Vector3d Device::subtreeCenterOfMass(DeviceData &data, int link, Eigen::Ref<Eigen::MatrixXd> *J) const
        {
            if (link < 0 || link >= static_cast<int>(links_.size()))
                throw std::invalid_argument("Device::subtreeCenterOfMass: no link " + std::to_string(link));
            for (std::size_t l = 0; l < links_.size(); ++l)
            {
                data.subtreeMass[l] = links_[l].mass;
                data.subtreeMassMoment[l] = links_[l].mass * data.linkPoses[l].act(links_[l].com);
            }
            for (std::size_t j = joints_.size(); j-- > 0;)
            {
                const Joint &joint = joints_[j];
                data.subtreeMass[joint.parentLink] += data.subtreeMass[joint.childLink];
                data.subtreeMassMoment[joint.parentLink] += data.subtreeMassMoment[joint.childLink];
            }
            const double M = data.subtreeMass[link];
            if (!(M > 0.0))
                throw std::logic_error("Device::subtreeCenterOfMass: the subtree of link '" + links_[link].name +
                                       "' has no mass (no URDF inertial)");
            const Eigen::Vector3d com = data.subtreeMassMoment[link] / M;
            if (J == nullptr)
                return com;
            Eigen::Ref<Eigen::MatrixXd> &Jc = *J;
            Jc.setZero();
            const double invM = 1.0 / M;
            for (std::size_t j = 0; j < joints_.size(); ++j)
            {
                const Joint &joint = joints_[j];
                if (joint.type == JointType::Fixed)
                    continue;
                // Inside the subtree: the joint moves its child's subtree. Above it (an ancestor of
                // `link`): the whole subtree. Elsewhere: nothing.
                int a = joint.childLink;
                while (link != 0 && a >= 0 && a != link)  // link 0, the world: every joint is inside
                    a = links_[static_cast<std::size_t>(a)].parentLink;
                int moved = -1;
                if (link == 0 || a == link)
                    moved = joint.childLink;
                else
                {
                    for (int s : links_[link].supportJoints)
                        if (s == static_cast<int>(j))
                            moved = link;
                }
                if (moved < 0)
                    continue;
                const double m = data.subtreeMass[moved] * invM;
                const Eigen::Vector3d mc = data.subtreeMassMoment[moved] * invM;
                const Transform &F = data.jointFrames[j];
                const int iv = joint.iv;
                switch (joint.type)
                {
                    case JointType::Revolute:
                    case JointType::Continuous:
                        Jc.col(iv) = (F.R * joint.axis).cross(mc - m * F.p);
                        break;
                    case JointType::Prismatic:
                        Jc.col(iv) = m * (F.R * joint.axis);
                        break;
                    case JointType::Planar:
                    {
                        const Eigen::Vector3d &c = data.linkPoses[joint.childLink].p;
                        Jc.block<3, 2>(0, iv) = m * F.R.leftCols<2>();
                        Jc.col(iv + 2) = F.R.col(2).cross(mc - m * c);
                        break;
                    }
                    case JointType::Floating:
                    {
                        const Eigen::Vector3d &c = data.linkPoses[joint.childLink].p;
                        Jc.block<3, 3>(0, iv) = m * F.R;
                        for (int k = 0; k < 3; ++k)
                            Jc.col(iv + 3 + k) = F.R.col(k).cross(mc - m * c);
                        break;
                    }
                    default:
                        break;
                }
            }
            return com;
        }

        Eigen::VectorXd Device::configuration(const std::map<std::string, double> &jointValues) const
        {
            Eigen::VectorXd q = space_.neutral();
            for (const auto &kv : jointValues)
            {
                const int j = findJoint(kv.first);
                if (j < 0)
                    throw std::invalid_argument("Device::configuration: unknown joint '" + kv.first + "'");
                const Joint &joint = joints_[j];
                switch (joint.type)
                {
                    case JointType::Revolute:
                    case JointType::Prismatic:
                        q[joint.iq] = kv.second;
                        break;
                    case JointType::Continuous:
                        q[joint.iq] = std::cos(kv.second);
                        q[joint.iq + 1] = std::sin(kv.second);
                        break;
                    default:
                    {
                        std::ostringstream msg;
                        msg << "Device::configuration: joint '" << kv.first << "' is " << jointTypeName(joint.type)
                            << " and takes no single value";
                        throw std::invalid_argument(msg.str());
                    }
                }
            }
            return q;
        }
    }  // namespace model
}  // namespace ompl_manip
