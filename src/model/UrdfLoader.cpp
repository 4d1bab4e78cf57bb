/* URDF → Device, through urdfdom. Every error names the file and the element. */
#include "ompl_manip/model/Device.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <boost/filesystem.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace ompl_manip
{
    namespace model
    {
        namespace
        {
            /* Collects what urdfdom reports through console_bridge while a model is parsed. */
            class CapturingHandler : public console_bridge::OutputHandler
            {
            public:
                void log(const std::string &text, console_bridge::LogLevel level, const char *, int) override
                {
                    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
                    {
                        if (!messages.empty())
                            messages += "; ";
                        messages += text;
                    }
                }
                std::string messages;
            };

            std::mutex &parserMutex()
            {
                static std::mutex m;
                return m;
            }

            Transform toTransform(const urdf::Pose &pose)
            {
                Transform T;
                T.p = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
                T.R = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                          .normalized()
                          .toRotationMatrix();
                return T;
            }

            std::string resolveMesh(const std::string &uri, const std::string &baseDirectory)
            {
                namespace fs = boost::filesystem;
                const std::string package = "package://", file = "file://";
                if (uri.compare(0, file.size(), file) == 0)
                    return uri.substr(file.size());
                if (uri.compare(0, package.size(), package) == 0)
                {
                    // package://NAME/rest: look for NAME in the folders of OMPL_MANIP_PACKAGE_PATH and
                    // ROS_PACKAGE_PATH, then next to the URDF's own folder and its parents.
                    const std::string rest = uri.substr(package.size());
                    const std::size_t slash = rest.find('/');
                    const std::string name = rest.substr(0, slash);
                    const std::string tail = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
                    std::vector<fs::path> roots;
                    for (const char *var : {"OMPL_MANIP_PACKAGE_PATH", "ROS_PACKAGE_PATH"})
                        if (const char *value = std::getenv(var))
                        {
                            std::stringstream ss(value);
                            std::string item;
                            while (std::getline(ss, item, ':'))
                                if (!item.empty())
                                    roots.emplace_back(item);
                        }
                    for (fs::path p = fs::absolute(baseDirectory); !p.empty(); p = p.parent_path())
                    {
                        roots.push_back(p);
                        if (p == p.parent_path())
                            break;
                    }
                    for (const auto &root : roots)
                    {
                        if (root.filename() == name && fs::exists(root / tail))
                            return (root / tail).string();
                        if (fs::exists(root / name / tail))
                            return (root / name / tail).string();
                    }
                    return (fs::path(baseDirectory) / name / tail).string();
                }
                fs::path p(uri);
                if (p.is_relative())
                    p = fs::path(baseDirectory) / p;
                return p.lexically_normal().string();
            }
        }  // namespace

        class UrdfLoader
        {
        public:
            UrdfLoader(Device &device, const std::string &name, const std::string &source, const std::string &baseDir)
              : device_(device), name_(name), source_(source), baseDir_(baseDir)
            {
            }

            [[noreturn]] void fail(const std::string &what) const
            {
                throw std::runtime_error("URDF '" + source_ + "' (model '" + name_ + "'): " + what);
            }

            void load(const std::string &xml, const RootJoint &root)
            {
                if (name_.empty() || name_.find('/') != std::string::npos)
                    fail("model name must be non-empty and contain no '/'");
                for (const auto &m : device_.models_)
                    if (m == name_)
                        fail("a model with this name is already in the device");
                tinyxml2::XMLDocument doc;
                if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
                {
                    std::ostringstream msg;
                    msg << "malformed XML at line " << doc.ErrorLineNum() << ": " << doc.ErrorStr();
                    fail(msg.str());
                }
                if (!doc.RootElement() || std::string(doc.RootElement()->Name()) != "robot")
                    fail("root element is <" + std::string(doc.RootElement() ? doc.RootElement()->Name() : "") +
                         ">, expected <robot>");
                // Mimic joints are refused by name before urdfdom sees them.
                for (auto *j = doc.RootElement()->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
                    if (j->FirstChildElement("mimic"))
                        fail("joint '" + std::string(j->Attribute("name") ? j->Attribute("name") : "?") +
                             "' is a mimic joint, which is not supported (line " + std::to_string(j->GetLineNum()) +
                             ")");

                urdf::ModelInterfaceSharedPtr model;
                std::string messages;
                {
                    std::lock_guard<std::mutex> lock(parserMutex());
                    CapturingHandler handler;
                    console_bridge::useOutputHandler(&handler);
                    try
                    {
                        model = urdf::parseURDF(xml);
                    }
                    catch (const std::exception &e)
                    {
                        handler.messages += e.what();
                    }
                    console_bridge::restorePreviousOutputHandler();
                    messages = handler.messages;
                }
                if (!model)
                    fail("urdfdom could not parse it: " + (messages.empty() ? std::string("unknown error") : messages));
                for (const auto &kv : model->links_)
                    linksByName_[kv.first] = kv.second.get();
                auto rootLink = model->getRoot();
                if (!rootLink)
                    fail("no root link");

                device_.models_.push_back(name_);
                if (rootLink->name == "world")
                {
                    if (root.type != JointType::Fixed)
                        fail("its root link is 'world': it can only be attached with a fixed root joint, not " +
                             std::string(jointTypeName(root.type)));
                    for (const auto &joint : rootLink->child_joints)
                        addSubtree(*joint, 0, &root.pose);
                    return;
                }
                const int link = addLink(*rootLink);
                Joint j;
                j.name = name_ + "/root_joint";
                j.model = name_;
                j.type = root.type;
                j.parentLink = 0;
                j.childLink = link;
                j.origin = root.pose;
                if (root.type != JointType::Fixed && root.type != JointType::Planar && root.type != JointType::Floating)
                    fail(std::string("root joint type '") + jointTypeName(root.type) +
                         "' is not allowed (fixed, planar or floating)");
                addJoint(j, root.lower, root.upper);
                addChildren(*rootLink, link);
            }

        private:
            void addJoint(Joint &joint, const Eigen::VectorXd &lower, const Eigen::VectorXd &upper)
            {
                try
                {
                    device_.addJoint(joint, lower, upper);
                }
                catch (const std::invalid_argument &e)
                {
                    fail("joint '" + joint.name + "': " + e.what());
                }
            }

            int addLink(const urdf::Link &ulink)
            {
                Link link;
                link.name = name_ + "/" + ulink.name;
                link.model = name_;
                if (ulink.inertial)
                {
                    const auto &in = *ulink.inertial;
                    if (!(in.mass >= 0.0) || !std::isfinite(in.mass))
                    {
                        std::ostringstream msg;
                        msg << "link '" << ulink.name << "' <inertial> has mass " << in.mass;
                        fail(msg.str());
                    }
                    const Transform T = toTransform(in.origin);
                    link.mass = in.mass;
                    link.com = T.p;
                    Eigen::Matrix3d I;
                    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
                    link.inertia = T.R * I * T.R.transpose();
                }
                for (const auto &collision : ulink.collision_array)
                {
                    if (!collision || !collision->geometry)
                        continue;
                    GeometrySpec g;
                    g.origin = toTransform(collision->origin);
                    g.sourceFile = source_;
                    const auto &geom = *collision->geometry;
                    switch (geom.type)
                    {
                        case urdf::Geometry::BOX:
                        {
                            const auto &b = static_cast<const urdf::Box &>(geom);
                            g.type = GeometrySpec::Type::Box;
                            g.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
                            break;
                        }
                        case urdf::Geometry::CYLINDER:
                        {
                            const auto &c = static_cast<const urdf::Cylinder &>(geom);
                            g.type = GeometrySpec::Type::Cylinder;
                            g.size = Eigen::Vector3d(c.radius, c.length, 0.0);
                            break;
                        }
                        case urdf::Geometry::SPHERE:
                        {
                            const auto &s = static_cast<const urdf::Sphere &>(geom);
                            g.type = GeometrySpec::Type::Sphere;
                            g.size = Eigen::Vector3d(s.radius, 0.0, 0.0);
                            break;
                        }
                        case urdf::Geometry::MESH:
                        {
                            const auto &m = static_cast<const urdf::Mesh &>(geom);
                            g.type = GeometrySpec::Type::Mesh;
                            g.meshFile = resolveMesh(m.filename, baseDir_);
                            g.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
                            if (!boost::filesystem::exists(g.meshFile))
                                fail("link '" + ulink.name + "' <collision> mesh '" + m.filename +
                                     "' not found (looked for '" + g.meshFile + "')");
                            break;
                        }
                    }
                    if (g.type != GeometrySpec::Type::Mesh &&
                        ((g.size.array() < 0.0).any() || !g.size.allFinite() || g.size.isZero()))
                    {
                        std::ostringstream msg;
                        msg << "link '" << ulink.name << "' <collision> has invalid size (" << g.size.transpose()
                            << ")";
                        fail(msg.str());
                    }
                    link.collisions.push_back(g);
                }
                try
                {
                    return device_.addLink(link);
                }
                catch (const std::invalid_argument &e)
                {
                    fail("link '" + ulink.name + "': " + e.what());
                }
            }

            void addChildren(const urdf::Link &ulink, int linkIndex)
            {
                for (const auto &joint : ulink.child_joints)
                    addSubtree(*joint, linkIndex, nullptr);
            }

            void addSubtree(const urdf::Joint &ujoint, int parentLink, const Transform *prefix)
            {
                Joint j;
                j.name = name_ + "/" + ujoint.name;
                j.model = name_;
                j.parentLink = parentLink;
                j.origin = toTransform(ujoint.parent_to_joint_origin_transform);
                if (prefix)
                    j.origin = *prefix * j.origin;
                Eigen::Vector3d axis(ujoint.axis.x, ujoint.axis.y, ujoint.axis.z);
                Eigen::VectorXd lower, upper;
                auto requireLimits = [&]() {
                    if (!ujoint.limits)
                        fail("joint '" + ujoint.name + "' has no <limit>");
                    if (!(ujoint.limits->lower < ujoint.limits->upper))
                    {
                        std::ostringstream msg;
                        msg << "joint '" << ujoint.name << "' <limit> lower=" << ujoint.limits->lower
                            << " upper=" << ujoint.limits->upper << " is an empty range";
                        fail(msg.str());
                    }
                    lower = Eigen::VectorXd::Constant(1, ujoint.limits->lower);
                    upper = Eigen::VectorXd::Constant(1, ujoint.limits->upper);
                };
                switch (ujoint.type)
                {
                    case urdf::Joint::FIXED:
                        j.type = JointType::Fixed;
                        break;
                    case urdf::Joint::REVOLUTE:
                        j.type = JointType::Revolute;
                        requireLimits();
                        break;
                    case urdf::Joint::CONTINUOUS:
                        j.type = JointType::Continuous;
                        break;
                    case urdf::Joint::PRISMATIC:
                        j.type = JointType::Prismatic;
                        requireLimits();
                        break;
                    case urdf::Joint::FLOATING:
                        j.type = JointType::Floating;
                        lower = Eigen::Vector3d::Constant(-2.0);
                        upper = Eigen::Vector3d::Constant(2.0);
                        break;
                    case urdf::Joint::PLANAR:
                        if ((axis - Eigen::Vector3d::UnitZ()).norm() > 1e-9)
                        {
                            std::ostringstream msg;
                            msg << "joint '" << ujoint.name << "' is planar with axis (" << axis.transpose()
                                << "); only the axis (0 0 1) is supported: rotate the joint origin instead";
                            fail(msg.str());
                        }
                        j.type = JointType::Planar;
                        lower = Eigen::Vector2d::Constant(-2.0);
                        upper = Eigen::Vector2d::Constant(2.0);
                        break;
                    default:
                        fail("joint '" + ujoint.name + "' has an unsupported type");
                }
                if (j.type == JointType::Revolute || j.type == JointType::Continuous || j.type == JointType::Prismatic)
                {
                    const double n = axis.norm();
                    if (!(n > 1e-12) || !std::isfinite(n))
                        fail("joint '" + ujoint.name + "' has a zero <axis>");
                    j.axis = axis / n;
                }
                const urdf::Link *childLink = findChild(ujoint);
                const int childIndex = addLink(*childLink);
                j.childLink = childIndex;
                addJoint(j, lower, upper);
                addChildren(*childLink, childIndex);
            }

            const urdf::Link *findChild(const urdf::Joint &ujoint) const
            {
                auto it = linksByName_.find(ujoint.child_link_name);
                if (it == linksByName_.end())
                    fail("joint '" + ujoint.name + "' has unknown child link '" + ujoint.child_link_name + "'");
                return it->second;
            }

            Device &device_;
            std::string name_, source_, baseDir_;
            std::map<std::string, const urdf::Link *> linksByName_;
        };
    }  // namespace model
}  // namespace ompl_manip

namespace ompl_manip
{
    namespace model
    {
        void DeviceBuilder::addUrdfModelFromString(const std::string &name, const std::string &urdfXml,
                                                   const RootJoint &root, const std::string &baseDirectory,
                                                   const std::string &sourceName)
        {
            // All or nothing: a model that fails half-way leaves the device as it was.
            Device &device = current();
            Device backup = device;
            try
            {
                UrdfLoader(device, name, sourceName, baseDirectory).load(urdfXml, root);
            }
            catch (...)
            {
                device = std::move(backup);
                throw;
            }
        }

        void DeviceBuilder::addUrdfModel(const std::string &name, const std::string &urdfFile, const RootJoint &root)
        {
            std::ifstream in(urdfFile, std::ios::binary);
            if (!in)
                throw std::runtime_error("URDF '" + urdfFile + "' (model '" + name + "'): cannot open the file");
            std::stringstream buffer;
            buffer << in.rdbuf();
            const std::string base = boost::filesystem::path(urdfFile).parent_path().string();
            addUrdfModelFromString(name, buffer.str(), root, base.empty() ? std::string(".") : base, urdfFile);
        }
    }  // namespace model
}  // namespace ompl_manip
