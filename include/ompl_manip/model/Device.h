/* ompl_manip — Device: robots, objects and the environment as one kinematic tree.
 *
 * A Device is built once by a DeviceBuilder (addUrdfModel, addFrame) and then only read:
 * DeviceBuilder::build() hands it out as a DeviceConstPtr, and nothing can change it after
 * that (Device has no public mutator). Every frame a computation needs — gripper, handle and
 * contact frames of the documentation included — is added while building. The results of a
 * computation (joint placements, frame poses, Jacobians, centre of mass) go into a
 * DeviceData, one per thread or per solver: the "model and data" split of docs/ARCHITECTURE.md. Every
 * const method of Device is thread safe.
 *
 * Kinematic conventions (consistent with ConfigurationSpace::integrate):
 *  - every link has a world pose oMl; a joint's frame before motion is
 *    oMparent · origin, and the child link pose is that frame times the joint
 *    motion (rotation about / translation along the URDF axis; Planar and
 *    Floating joints move their child in the joint frame's axes and rotate it
 *    about the child's own origin);
 *  - a frame Jacobian is 6 × nv: rows 0-2 the world-frame linear velocity of
 *    the frame origin, rows 3-5 the world-frame angular velocity.
 */
#ifndef OMPL_MANIP_MODEL_DEVICE_
#define OMPL_MANIP_MODEL_DEVICE_

#include "ompl_manip/model/ConfigurationSpace.h"
#include "ompl_manip/model/LieGroup.h"

#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace model
    {
        class Device;
        /** \brief A device is only ever shared read-only (DeviceBuilder::build makes the one pointer). */
        using DeviceConstPtr = std::shared_ptr<const Device>;

        enum class JointType
        {
            Fixed,
            Revolute,    ///< bounded rotation, a RealVector component of dimension 1
            Continuous,  ///< unbounded rotation, an SO2 component
            Prismatic,   ///< translation along the axis, a RealVector component of dimension 1
            Planar,      ///< R² × SO(2) in the joint frame's x-y plane
            Floating     ///< R³ × SO(3)
        };

        const char *jointTypeName(JointType type);

        /** \brief How a model's root link is attached to the world. */
        struct RootJoint
        {
            JointType type{JointType::Fixed};  ///< Fixed, Planar or Floating
            Transform pose;                    ///< placement of the root joint frame in the world
            Eigen::Vector3d lower{-2.0, -2.0, -2.0};  ///< translation bounds (Planar uses x, y)
            Eigen::Vector3d upper{2.0, 2.0, 2.0};

            static RootJoint fixed(const Transform &pose = Transform());
            static RootJoint planar(const Eigen::Vector2d &lower, const Eigen::Vector2d &upper,
                                    const Transform &pose = Transform());
            static RootJoint floating(const Eigen::Vector3d &lower, const Eigen::Vector3d &upper,
                                      const Transform &pose = Transform());
        };

        /** \brief Joints of a URDF model held at a value (by their name in the file, without the model
            prefix): each becomes a fixed joint whose origin includes that motion, so the device has
            no coordinate for it (HPP's locked joints; a humanoid that climbs with its arms still, say).
            Only revolute, continuous and prismatic joints; the value within the joint's limits.
            DeviceBuilder::addUrdfModel refuses, naming the file, the joint and the value, a name
            that is no joint of the model, another type or a value outside the limits. */
        using LockedJoints = std::map<std::string, double>;

        /** \brief A collision (or visual) shape read from URDF. */
        struct GeometrySpec
        {
            enum class Type
            {
                Box,
                Cylinder,
                Sphere,
                Mesh
            };
            Type type{Type::Box};
            Eigen::Vector3d size{Eigen::Vector3d::Zero()};  ///< box: sides; cylinder: (radius, length, 0); sphere: (radius, 0, 0)
            std::string meshFile;                           ///< absolute path of the mesh (Type::Mesh)
            Eigen::Vector3d scale{Eigen::Vector3d::Ones()};  ///< mesh scale
            Transform origin;                                ///< placement in the link frame
            std::string sourceFile;                          ///< the URDF it came from, for messages
        };

        struct Link
        {
            std::string name;   ///< "model/link"
            std::string model;  ///< the model it belongs to ("" for the world)
            int parentJoint{-1};
            int parentLink{-1};
            double mass{0.0};
            Eigen::Vector3d com{Eigen::Vector3d::Zero()};  ///< centre of mass in the link frame
            Eigen::Matrix3d inertia{Eigen::Matrix3d::Zero()};  ///< about the COM, in the link frame axes
            std::vector<GeometrySpec> collisions;
            std::vector<int> childJoints;
            std::vector<int> supportJoints;  ///< joints with degrees of freedom from the root to this link, root first
        };

        struct Joint
        {
            std::string name;  ///< "model/joint"
            std::string model;
            JointType type{JointType::Fixed};
            int parentLink{-1};
            int childLink{-1};
            Transform origin;  ///< joint frame in the parent link frame
            Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};  ///< unit axis in the joint frame
            int component{-1};  ///< configuration-space component, -1 if fixed
            int iq{-1}, iv{-1}, nq{0}, nv{0};
            /** URDF <limit velocity> (rad/s or m/s, for each of the joint's nv velocity coordinates); 0: the
                URDF gives none (floating and planar roots, a continuous joint without <limit>). */
            double velocityLimit{0.0};
        };

        /** \brief A named frame attached to a link (every link is also a frame of the same name). */
        struct Frame
        {
            std::string name;
            int link{0};
            Transform placement;  ///< in the link frame
            bool identityPlacement{false};  ///< placement is exactly the identity (FK copies the link pose)
        };

        class DeviceData;

        /** \brief The kinematic tree of every model, read-only: made by DeviceBuilder::build(). */
        class Device
        {
        public:
            const ConfigurationSpace &configurationSpace() const
            {
                return space_;
            }
            int nq() const
            {
                return space_.nq();
            }
            int nv() const
            {
                return space_.nv();
            }

            const std::vector<Link> &links() const
            {
                return links_;
            }
            const std::vector<Joint> &joints() const
            {
                return joints_;
            }
            const std::vector<Frame> &frames() const
            {
                return frames_;
            }
            const std::vector<std::string> &models() const
            {
                return models_;
            }
            /** \brief Index lookups; -1 when absent (the has/get forms throw std::invalid_argument instead). */
            int findLink(const std::string &name) const;
            int findJoint(const std::string &name) const;
            int findFrame(const std::string &name) const;
            int linkIndex(const std::string &name) const;
            int jointIndex(const std::string &name) const;
            int frameIndex(const std::string &name) const;

            /** \brief Whether the link's pose depends on no degree of freedom. */
            bool isStatic(int link) const
            {
                return links_[link].supportJoints.empty();
            }
            /** \brief Whether two links are rigidly attached (same pose dependence: no joint with
                degrees of freedom between them). */
            bool rigidlyAttached(int linkA, int linkB) const;

            double totalMass() const
            {
                return totalMass_;
            }

            /** \brief Forward kinematics: the world pose of every link and frame. Throws
                std::invalid_argument if q does not have nq coordinates. */
            void forwardKinematics(const Eigen::Ref<const Eigen::VectorXd> &q, DeviceData &data) const;
            /** \brief 6 × nv Jacobian of a frame; needs forwardKinematics(q) on the same data first. */
            void frameJacobian(const DeviceData &data, int frame, Eigen::Ref<Eigen::MatrixXd> J) const;
            /** \brief 3 × nv Jacobian of a point given in a link's frame (world-frame velocity). */
            void pointJacobian(const DeviceData &data, int link, const Eigen::Vector3d &pointInLink,
                               Eigen::Ref<Eigen::MatrixXd> J) const;
            /** \brief Centre of mass in the world (data.com) and, if J is given, its 3 × nv Jacobian
                (data.comJacobian); needs forwardKinematics first. */
            void centerOfMass(DeviceData &data, bool withJacobian = true) const;
            /** \brief The mass of the links of `link`'s subtree (the link and every link below it: a
                model, given its root link). */
            double subtreeMass(int link) const;
            /** \brief Centre of mass of `link`'s subtree in the world (a robot's own, without the objects
                and the environment) and, if J is not null, its 3 × nv Jacobian: the joints above the
                link move the subtree as a whole, the joints inside move their own subtrees. Needs
                forwardKinematics first; fills data.subtreeMass and data.subtreeMassMoment as
                centerOfMass does. Throws std::logic_error if the subtree has no mass. */
            Eigen::Vector3d subtreeCenterOfMass(DeviceData &data, int link, Eigen::Ref<Eigen::MatrixXd> *J) const;

            /** \brief A configuration from joint values by joint name (others from q0, neutral by default). */
            Eigen::VectorXd configuration(const std::map<std::string, double> &jointValues) const;

        private:
            friend class DeviceBuilder;
            friend class UrdfLoader;
            /** An empty device: only the fixed "world" link. */
            Device();
            int addFrame(const std::string &name, const std::string &linkName, const Transform &placement);
            int addLink(Link link);
            /** lower/upper: bounds of the translational part of the joint's component (see ConfigurationSpace). */
            int addJoint(Joint joint, const Eigen::VectorXd &lower, const Eigen::VectorXd &upper);
            void addJointColumns(const DeviceData &data, int joint, const Eigen::Vector3d &point,
                                 Eigen::Ref<Eigen::MatrixXd> J, bool withAngular) const;

            ConfigurationSpace space_;
            std::vector<Link> links_;
            std::vector<Joint> joints_;  ///< in topological order: a joint's parent link is placed before it
            std::vector<Frame> frames_;
            std::vector<std::string> models_;
            std::map<std::string, int> linkByName_, jointByName_, frameByName_;
            double totalMass_{0.0};
        };

        /** \brief Builds a Device: URDF models, then frames (gripper, handle and contact frames
            included), then build(), which freezes it. Indices returned while building (addFrame)
            are the built device's. A builder builds one device: after build() (or once moved from)
            every call throws std::logic_error. Movable, not copyable. */
        class DeviceBuilder
        {
        public:
            /** \brief An empty device: only the fixed "world" link. */
            DeviceBuilder();

            /** \brief Add the robot, object or environment of a URDF file. Link, joint and frame
                names become "name/link". Throws std::runtime_error naming the file and element
                on any bad input (missing file, malformed XML, mimic joint, unknown mesh, ...); the
                device is then left as it was. */
            void addUrdfModel(const std::string &name, const std::string &urdfFile,
                              const RootJoint &root = RootJoint(), const LockedJoints &locked = LockedJoints());
            /** \brief Same, from a URDF string; meshes are resolved relative to baseDirectory. */
            void addUrdfModelFromString(const std::string &name, const std::string &urdfXml,
                                        const RootJoint &root = RootJoint(),
                                        const std::string &baseDirectory = ".",
                                        const std::string &sourceName = "<string>",
                                        const LockedJoints &locked = LockedJoints());

            /** \brief Add a frame attached to a link (gripper, handle and contact frames); returns its
                index. Throws std::invalid_argument if the link is unknown, the name is taken or the
                placement is not a rigid transform. */
            int addFrame(const std::string &name, const std::string &linkName, const Transform &placement);

            /** \brief Distance weights of the configuration space (see ConfigurationSpace). */
            void setDistanceWeights(const Eigen::VectorXd &weights);

            /** \brief The device built so far, read-only, for look-ups while building (build() hands
                out this same object). A DeviceData made from it fits only until the next add call. */
            const Device &device() const;

            /** \brief The device, frozen: nothing can change it any more (the builder is spent). */
            DeviceConstPtr build();

        private:
            Device &current() const;
            std::unique_ptr<Device> device_;
        };

        /** \brief Workspace of Device computations, sized for one device (allocated once; use it only
            with that device: the device cannot change, so it never needs resizing). */
        class DeviceData
        {
        public:
            explicit DeviceData(const Device &device);

            std::vector<Transform> linkPoses;   ///< world pose of each link
            std::vector<Transform> jointFrames;  ///< world pose of each joint frame before its motion
            std::vector<Transform> framePoses;  ///< world pose of each frame
            Eigen::Vector3d com{Eigen::Vector3d::Zero()};
            Eigen::MatrixXd comJacobian;  ///< 3 × nv
            std::vector<Eigen::Vector3d> subtreeMassMoment;  ///< Σ m c over each link's subtree (world)
            std::vector<double> subtreeMass;
            int nq{0}, nv{0};
        };
    }  // namespace model
}  // namespace ompl_manip

#endif
