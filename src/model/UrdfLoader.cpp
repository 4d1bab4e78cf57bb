/* URDF → Device, through urdfdom. Every error names the file, the element and the value; what is
 * checked, and the physical ranges, are listed in include/ompl_manip/model/UrdfLoader.h. */
#include "ompl_manip/model/UrdfLoader.h"

#include "ompl_manip/model/Device.h"
#include "ompl_manip/util/Text.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include <boost/filesystem.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ompl_manip
{
    namespace model
    {
        namespace
        {
            using util::parseStrictDouble;
            using util::splitWhitespace;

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

            std::string formatNumber(double v)
            {
                std::ostringstream s;
                s.precision(std::numeric_limits<double>::max_digits10);
                s << v;
                return s.str();
            }

            std::string lineOf(const tinyxml2::XMLElement *e)
            {
                return e && e->GetLineNum() > 0 ? " (line " + std::to_string(e->GetLineNum()) + ")" : std::string();
            }

            /* What our own pass over the XML found, to compare with urdfdom's model. */
            struct XmlLink
            {
                std::string name;
                const tinyxml2::XMLElement *element{nullptr};
                std::size_t collisions{0}, visuals{0};
                bool inertial{false};
            };

            /* The independent check of a URDF document with tinyxml2, before urdfdom sees it. */
            class UrdfChecker
            {
            public:
                using Fail = std::function<void(const std::string &)>;

                explicit UrdfChecker(Fail fail) : fail_(std::move(fail))
                {
                }

                void check(const tinyxml2::XMLElement *robot)
                {
                    const char *robotName = robot->Attribute("name");
                    if (!robotName || std::string(robotName).empty())
                        error("<robot>" + lineOf(robot) + " has no name attribute (urdfdom requires one)");
                    for (const tinyxml2::XMLElement *e = robot->FirstChildElement(); e; e = e->NextSiblingElement())
                    {
                        const std::string tag = e->Name();
                        if (tag == "link")
                            link(e);
                        else if (tag == "joint")
                            joint(e);
                    }
                    if (links.empty())
                        error("<robot> has no <link>");
                    structure();
                }

                std::vector<XmlLink> links;
                std::size_t jointCount{0};
                std::string root;

            private:
                struct XmlJoint
                {
                    std::string name, parent, child;
                    const tinyxml2::XMLElement *element{nullptr};
                };

                [[noreturn]] void error(const std::string &what) const
                {
                    fail_(what);
                    throw std::logic_error("UrdfChecker: the failure callback returned");
                }

                /* The only child <name> of e, null if absent; an error if there are two. */
                const tinyxml2::XMLElement *single(const tinyxml2::XMLElement *e, const char *name,
                                                   const std::string &where) const
                {
                    const tinyxml2::XMLElement *child = e->FirstChildElement(name);
                    if (child)
                        if (const tinyxml2::XMLElement *second = child->NextSiblingElement(name))
                            error(where + " has more than one <" + name + ">" + lineOf(second) +
                                  " (urdfdom would silently read only the first)");
                    return child;
                }

                double number(const tinyxml2::XMLElement *e, const char *attribute, const std::string &where) const
                {
                    const char *text = e->Attribute(attribute);
                    if (!text)
                        error(where + " has no " + attribute + " attribute" + lineOf(e));
                    const std::vector<std::string> tokens = splitWhitespace(text);
                    double value = 0.0;
                    if (tokens.size() != 1 || !parseStrictDouble(tokens[0], value))
                        error(where + " " + attribute + "=\"" + text + "\" is not a finite number" +
                              lineOf(e));
                    return value;
                }

                /* A positive finite number at most `maximum`. */
                double positive(const tinyxml2::XMLElement *e, const char *attribute, const std::string &where,
                                double maximum, const char *unit) const
                {
                    const double value = number(e, attribute, where);
                    if (!(value > 0.0) || value > maximum)
                        error(where + " " + attribute + "=\"" + e->Attribute(attribute) +
                              "\" is out of range: it must be > 0 and <= " + formatNumber(maximum) + unit + lineOf(e));
                    return value;
                }

                bool vector3(const tinyxml2::XMLElement *e, const char *attribute, const std::string &where,
                             Eigen::Vector3d &out) const
                {
                    const char *text = e->Attribute(attribute);
                    if (!text)
                        return false;
                    const std::vector<std::string> tokens = splitWhitespace(text);
                    if (tokens.size() != 3)
                        error(where + " " + attribute + "=\"" + text + "\" must be 3 numbers, it has " +
                              std::to_string(tokens.size()) + lineOf(e));
                    for (int i = 0; i < 3; ++i)
                        if (!parseStrictDouble(tokens[static_cast<std::size_t>(i)], out[i]))
                            error(where + " " + attribute + "=\"" + text + "\": \"" +
                                  tokens[static_cast<std::size_t>(i)] + "\" is not a finite number" + lineOf(e));
                    return true;
                }

                void bounded(const tinyxml2::XMLElement *e, const char *attribute, const std::string &where,
                             const Eigen::Vector3d &v, double maximum, const char *unit) const
                {
                    if (v.cwiseAbs().maxCoeff() > maximum)
                        error(where + " " + attribute + "=\"" + e->Attribute(attribute) +
                              "\" is out of range: every component must be at most " + formatNumber(maximum) + unit +
                              " in magnitude" + lineOf(e));
                }

                void origin(const tinyxml2::XMLElement *parent, const std::string &where) const
                {
                    const tinyxml2::XMLElement *o = single(parent, "origin", where);
                    if (!o)
                        return;
                    const std::string at = where + " <origin>";
                    Eigen::Vector3d v;
                    if (vector3(o, "xyz", at, v))
                        bounded(o, "xyz", at, v, UrdfLimits::maxLength, " m");
                    if (vector3(o, "rpy", at, v))
                        bounded(o, "rpy", at, v, UrdfLimits::maxAngle, " rad");
                }

                void geometry(const tinyxml2::XMLElement *e, const std::string &where) const
                {
                    origin(e, where);
                    const tinyxml2::XMLElement *g = single(e, "geometry", where);
                    if (!g)
                        error(where + " has no <geometry>" + lineOf(e));
                    const tinyxml2::XMLElement *shape = g->FirstChildElement();
                    if (!shape)
                        error(where + " <geometry> is empty: it needs one of <box>, <cylinder>, <sphere>, <mesh>" +
                              lineOf(g));
                    if (const tinyxml2::XMLElement *second = shape->NextSiblingElement())
                        error(where + " <geometry> has two shapes, <" + shape->Name() + "> and <" + second->Name() +
                              ">" + lineOf(second) + " (urdfdom would silently read only the first)");
                    const std::string type = shape->Name();
                    const std::string at = where + " <" + type + ">";
                    if (type == "box")
                    {
                        Eigen::Vector3d size;
                        if (!vector3(shape, "size", at, size))
                            error(at + " has no size attribute" + lineOf(shape));
                        if (!(size.minCoeff() > 0.0) || size.maxCoeff() > UrdfLimits::maxLength)
                            error(at + " size=\"" + shape->Attribute("size") +
                                  "\" is out of range: every side must be > 0 and <= " +
                                  formatNumber(UrdfLimits::maxLength) + " m" + lineOf(shape));
                    }
                    else if (type == "cylinder")
                    {
                        positive(shape, "radius", at, UrdfLimits::maxLength, " m");
                        positive(shape, "length", at, UrdfLimits::maxLength, " m");
                    }
                    else if (type == "sphere")
                        positive(shape, "radius", at, UrdfLimits::maxLength, " m");
                    else if (type == "mesh")
                    {
                        const char *file = shape->Attribute("filename");
                        if (!file || splitWhitespace(file).empty())
                            error(at + " has no filename" + lineOf(shape));
                        Eigen::Vector3d scale;
                        // A negative factor mirrors the mesh (the mesh loader keeps its triangles
                        // facing outwards): allowed, as a magnitude within the range.
                        if (vector3(shape, "scale", at, scale) &&
                            (!(scale.cwiseAbs().minCoeff() >= UrdfLimits::minMeshScale) ||
                             scale.cwiseAbs().maxCoeff() > UrdfLimits::maxMeshScale))
                            error(at + " scale=\"" + shape->Attribute("scale") +
                                  "\" is out of range: every factor must have an absolute value in [" +
                                  formatNumber(UrdfLimits::minMeshScale) + ", " +
                                  formatNumber(UrdfLimits::maxMeshScale) + "] (a negative one mirrors the mesh)" +
                                  lineOf(shape));
                    }
                    else
                        error(at + " is not a known geometry (box, cylinder, sphere, mesh)" + lineOf(shape));
                }

                void inertial(const tinyxml2::XMLElement *e, const std::string &where) const
                {
                    origin(e, where);
                    const tinyxml2::XMLElement *massXml = single(e, "mass", where);
                    if (!massXml)
                        error(where + " has no <mass>" + lineOf(e));
                    const double mass = number(massXml, "value", where + " <mass>");
                    if (mass < 0.0 || mass > UrdfLimits::maxMass)
                        error(where + " <mass> value=\"" + massXml->Attribute("value") +
                              "\" is out of range: it must be >= 0 and <= " + formatNumber(UrdfLimits::maxMass) +
                              " kg" + lineOf(massXml));
                    const tinyxml2::XMLElement *in = single(e, "inertia", where);
                    if (!in)
                        error(where + " has no <inertia>" + lineOf(e));
                    const std::string at = where + " <inertia>";
                    const char *names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
                    double v[6];
                    std::ostringstream text;
                    for (int k = 0; k < 6; ++k)
                    {
                        v[k] = number(in, names[k], at);
                        if (std::abs(v[k]) > UrdfLimits::maxInertia)
                            error(at + " " + names[k] + "=\"" + in->Attribute(names[k]) +
                                  "\" is out of range: at most " + formatNumber(UrdfLimits::maxInertia) +
                                  " kg m^2 in magnitude" + lineOf(in));
                        text << (k ? " " : "") << names[k] << "=" << in->Attribute(names[k]);
                    }
                    Eigen::Matrix3d I;
                    I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
                    if (mass == 0.0)
                    {
                        if (!I.isZero(0.0))
                            error(where + " has mass 0 and a non-zero inertia (" + text.str() +
                                  "): a massless link must have a zero inertia" + lineOf(in));
                        return;
                    }
                    const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
                    const double tolerance = UrdfLimits::inertiaTolerance * m.cwiseAbs().maxCoeff();
                    std::ostringstream moments;
                    moments.precision(6);
                    moments << m[0] << " " << m[1] << " " << m[2];
                    if (m[0] < -tolerance)
                        error(at + " (" + text.str() +
                              ") is not positive semi-definite: its principal moments are " + moments.str() +
                              lineOf(in));
                    // Sorted ascending: m2 <= m0 + m1 is the only triangle inequality that can fail.
                    if (m[2] > m[0] + m[1] + tolerance)
                        error(at + " (" + text.str() + ") violates the triangle inequality: its principal moments " +
                              moments.str() + " have I3 > I1 + I2 (no rigid body has this inertia)" + lineOf(in));
                }

                void link(const tinyxml2::XMLElement *e)
                {
                    const char *name = e->Attribute("name");
                    if (!name || std::string(name).empty())
                        error("a <link>" + lineOf(e) + " has no name");
                    const std::string where = "link '" + std::string(name) + "'";
                    if (!linkIndex_.emplace(name, links.size()).second)
                        error(where + lineOf(e) + " is defined twice (first at line " +
                              std::to_string(links[linkIndex_[name]].element->GetLineNum()) + ")");
                    XmlLink l;
                    l.name = name;
                    l.element = e;
                    if (const tinyxml2::XMLElement *in = single(e, "inertial", where))
                    {
                        l.inertial = true;
                        inertial(in, where + " <inertial>");
                    }
                    for (const tinyxml2::XMLElement *c = e->FirstChildElement("collision"); c;
                         c = c->NextSiblingElement("collision"))
                        geometry(c, where + " <collision> " + std::to_string(++l.collisions));
                    for (const tinyxml2::XMLElement *c = e->FirstChildElement("visual"); c;
                         c = c->NextSiblingElement("visual"))
                        geometry(c, where + " <visual> " + std::to_string(++l.visuals));
                    links.push_back(l);
                }

                void joint(const tinyxml2::XMLElement *e)
                {
                    const char *name = e->Attribute("name");
                    if (!name || std::string(name).empty())
                        error("a <joint>" + lineOf(e) + " has no name");
                    const std::string where = "joint '" + std::string(name) + "'";
                    if (!jointIndex_.emplace(name, joints_.size()).second)
                        error(where + lineOf(e) + " is defined twice (first at line " +
                              std::to_string(joints_[jointIndex_[name]].element->GetLineNum()) + ")");
                    ++jointCount;
                    if (e->FirstChildElement("mimic"))
                        error(where + " is a mimic joint, which is not supported" + lineOf(e));
                    const char *typeText = e->Attribute("type");
                    const std::string type = typeText ? typeText : "";
                    static const std::set<std::string> types = {"fixed",     "revolute", "continuous",
                                                                "prismatic", "floating", "planar"};
                    if (!types.count(type))
                        error(where + " type=\"" + type +
                              "\" is not one of fixed, revolute, continuous, prismatic, floating, planar" + lineOf(e));

                    XmlJoint j;
                    j.name = name;
                    j.element = e;
                    for (const char *end : {"parent", "child"})
                    {
                        const tinyxml2::XMLElement *x = single(e, end, where);
                        const char *link = x ? x->Attribute("link") : nullptr;
                        if (!link || std::string(link).empty())
                            error(where + " has no <" + end + " link=\"...\">" + lineOf(e));
                        (std::string(end) == "parent" ? j.parent : j.child) = link;
                    }
                    if (j.parent == j.child)
                        error(where + " has the same parent and child link '" + j.parent + "'" + lineOf(e) +
                              ": a link cannot be its own parent");

                    origin(e, where);
                    Eigen::Vector3d axis;
                    if (const tinyxml2::XMLElement *a = single(e, "axis", where))
                    {
                        if (!vector3(a, "xyz", where + " <axis>", axis))
                            error(where + " <axis> has no xyz attribute" + lineOf(a));
                        const bool moves = type == "revolute" || type == "continuous" || type == "prismatic" ||
                                           type == "planar";
                        if (moves && !(axis.stableNorm() > 1e-12))
                            error(where + " <axis> xyz=\"" + a->Attribute("xyz") + "\" has zero length" + lineOf(a));
                    }

                    const tinyxml2::XMLElement *limit = single(e, "limit", where);
                    const bool bounded = type == "revolute" || type == "prismatic";
                    if (bounded && !limit)
                        error(where + " (" + type + ") has no <limit>" + lineOf(e));
                    if (limit)
                    {
                        const std::string at = where + " <limit>";
                        for (const char *attribute : {"effort", "velocity"})
                        {
                            if (!limit->Attribute(attribute))
                                error(at + " has no " + attribute + " attribute (urdfdom requires it)" +
                                      lineOf(limit));
                            const double value = number(limit, attribute, at);
                            if (!(value > 0.0))
                                error(at + " " + attribute + "=\"" + limit->Attribute(attribute) +
                                      "\" must be > 0" + lineOf(limit));
                        }
                        const bool hasLower = limit->Attribute("lower"), hasUpper = limit->Attribute("upper");
                        const double lower = hasLower ? number(limit, "lower", at) : 0.0;
                        const double upper = hasUpper ? number(limit, "upper", at) : 0.0;
                        const double maximum = type == "prismatic" ? UrdfLimits::maxLength : UrdfLimits::maxAngle;
                        const char *unit = type == "prismatic" ? " m" : " rad";
                        for (const char *attribute : {"lower", "upper"})
                            if (limit->Attribute(attribute) && bounded &&
                                std::abs(std::string(attribute) == "lower" ? lower : upper) > maximum)
                                error(at + " " + attribute + "=\"" + limit->Attribute(attribute) +
                                      "\" is out of range: at most " + formatNumber(maximum) + unit +
                                      " in magnitude" + lineOf(limit));
                        const std::string range = std::string("lower=\"") +
                                                  (hasLower ? limit->Attribute("lower") : "(absent: 0)") +
                                                  "\" upper=\"" +
                                                  (hasUpper ? limit->Attribute("upper") : "(absent: 0)") + "\"";
                        if (lower > upper)
                            error(at + " " + range + ": lower is greater than upper" + lineOf(limit));
                        if (bounded && !(lower < upper))
                            error(at + " " + range + " is an empty range: lower must be < upper" + lineOf(limit));
                    }
                    joints_.push_back(j);
                }

                /* One root, every link reached from it. */
                void structure()
                {
                    const std::size_t n = links.size();
                    std::vector<int> parentJoint(n, -1);
                    std::vector<std::vector<std::size_t>> childJoints(n);
                    for (std::size_t k = 0; k < joints_.size(); ++k)
                    {
                        const XmlJoint &j = joints_[k];
                        const std::string where = "joint '" + j.name + "'";
                        for (const std::string *link : {&j.parent, &j.child})
                            if (!linkIndex_.count(*link))
                                error(where + lineOf(j.element) + " names the link '" + *link +
                                      "', which is not a <link> of the file");
                        const std::size_t child = linkIndex_.at(j.child);
                        if (parentJoint[child] >= 0)
                            error("link '" + j.child + "' is the child of two joints, '" +
                                  joints_[static_cast<std::size_t>(parentJoint[child])].name + "' and '" + j.name +
                                  "'" + lineOf(j.element) + ": a link has at most one parent");
                        parentJoint[child] = static_cast<int>(k);
                        childJoints[linkIndex_.at(j.parent)].push_back(k);
                    }
                    std::vector<std::size_t> roots;
                    for (std::size_t i = 0; i < n; ++i)
                        if (parentJoint[i] < 0)
                            roots.push_back(i);
                    if (roots.size() > 1)
                        error("two root links, '" + links[roots[0]].name + "'" + lineOf(links[roots[0]].element) +
                              " and '" + links[roots[1]].name + "'" + lineOf(links[roots[1]].element) +
                              " (neither is the child of a joint): the links must form one tree");
                    std::vector<bool> reached(n, false);
                    std::size_t count = 0;
                    if (!roots.empty())
                    {
                        root = links[roots[0]].name;
                        std::vector<std::size_t> stack = {roots[0]};
                        reached[roots[0]] = true;
                        while (!stack.empty())
                        {
                            const std::size_t link = stack.back();
                            stack.pop_back();
                            ++count;
                            for (std::size_t k : childJoints[link])
                            {
                                const std::size_t child = linkIndex_.at(joints_[k].child);
                                if (!reached[child])
                                {
                                    reached[child] = true;
                                    stack.push_back(child);
                                }
                            }
                        }
                    }
                    if (count == n)
                        return;
                    // The first link not reached: its chain of parent joints loops. Name the loop.
                    std::size_t lost = 0;
                    while (reached[lost])
                        ++lost;
                    std::vector<bool> seen(n, false);
                    std::size_t i = lost;
                    while (!seen[i])
                    {
                        seen[i] = true;
                        i = linkIndex_.at(joints_[static_cast<std::size_t>(parentJoint[i])].parent);
                    }
                    std::string loop;
                    std::size_t k = i;
                    do
                    {
                        const XmlJoint &j = joints_[static_cast<std::size_t>(parentJoint[k])];
                        loop += (loop.empty() ? "'" : ", '") + j.name + "' (" + j.parent + " -> " + j.child + ")";
                        k = linkIndex_.at(j.parent);
                    } while (k != i);
                    error("link '" + links[lost].name + "'" + lineOf(links[lost].element) +
                          " is not reachable from " +
                          (roots.empty() ? std::string("any root link (there is none)")
                                         : "the root link '" + root + "'") +
                          ": the joints " + loop + " form a cycle; " + std::to_string(count) + " of the " +
                          std::to_string(n) + " links are reachable");
                }

                Fail fail_;
                std::map<std::string, std::size_t> linkIndex_, jointIndex_;
                std::vector<XmlJoint> joints_;
            };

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
            UrdfLoader(Device &device, const std::string &name, const std::string &source, const std::string &baseDir,
                       const LockedJoints &locked)
              : device_(device), name_(name), source_(source), baseDir_(baseDir), locked_(locked)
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
                // Our own check of every element and value, before urdfdom sees the file.
                UrdfChecker checker([this](const std::string &what) { fail(what); });
                checker.check(doc.RootElement());

                // urdfdom: whatever it logs at WARN or above is an error (it logs, then drops the
                // element). The log level is raised to WARN for the parse if it was set higher.
                urdf::ModelInterfaceSharedPtr model;
                std::string messages;
                {
                    std::lock_guard<std::mutex> lock(parserMutex());
                    CapturingHandler handler;
                    const console_bridge::LogLevel level = console_bridge::getLogLevel();
                    console_bridge::useOutputHandler(&handler);
                    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
                    try
                    {
                        model = urdf::parseURDF(xml);
                    }
                    catch (const std::exception &e)
                    {
                        handler.messages += (handler.messages.empty() ? "" : "; ") + std::string(e.what());
                        model.reset();
                    }
                    console_bridge::setLogLevel(level);
                    console_bridge::restorePreviousOutputHandler();
                    messages = handler.messages;
                }
                if (!model)
                    fail("urdfdom could not parse it: " + (messages.empty() ? std::string("unknown error") : messages));
                if (!messages.empty())
                    fail("urdfdom reported: " + messages);

                // Nothing dropped: urdfdom's model has every element of the file.
                if (model->links_.size() != checker.links.size())
                    fail("urdfdom returned " + std::to_string(model->links_.size()) + " links, the file has " +
                         std::to_string(checker.links.size()) + " <link> elements");
                if (model->joints_.size() != checker.jointCount)
                    fail("urdfdom returned " + std::to_string(model->joints_.size()) + " joints, the file has " +
                         std::to_string(checker.jointCount) + " <joint> elements");
                for (const XmlLink &l : checker.links)
                {
                    auto it = model->links_.find(l.name);
                    if (it == model->links_.end() || !it->second)
                        fail("link '" + l.name + "'" + lineOf(l.element) + " is missing from urdfdom's model");
                    const urdf::Link &ul = *it->second;
                    auto compare = [&](std::size_t got, std::size_t expected, const char *element) {
                        if (got != expected)
                            fail("link '" + l.name + "'" + lineOf(l.element) + ": urdfdom kept " +
                                 std::to_string(got) + " of its " + std::to_string(expected) + " <" + element +
                                 "> elements");
                    };
                    compare(ul.collision_array.size(), l.collisions, "collision");
                    compare(ul.visual_array.size(), l.visuals, "visual");
                    compare(ul.inertial ? 1 : 0, l.inertial ? 1 : 0, "inertial");
                    for (const auto &c : ul.collision_array)
                        if (!c || !c->geometry)
                            fail("link '" + l.name + "'" + lineOf(l.element) +
                                 ": urdfdom returned a <collision> without geometry");
                    linksByName_[l.name] = &ul;
                }
                auto rootLink = model->getRoot();
                if (!rootLink || rootLink->name != checker.root)
                    fail("urdfdom's root link '" + (rootLink ? rootLink->name : std::string()) +
                         "' is not the root link '" + checker.root + "' of the file");

                device_.models_.push_back(name_);
                std::size_t added = 0;
                if (rootLink->name == "world")
                {
                    if (root.type != JointType::Fixed)
                        fail("its root link is 'world': it can only be attached with a fixed root joint, not " +
                             std::string(jointTypeName(root.type)));
                    added = 1 + addTree(*rootLink, 0, &root.pose);
                }
                else
                {
                    const int link = addLink(*rootLink);
                    Joint j;
                    j.name = name_ + "/root_joint";
                    j.model = name_;
                    j.type = root.type;
                    j.parentLink = 0;
                    j.childLink = link;
                    j.origin = root.pose;
                    if (root.type != JointType::Fixed && root.type != JointType::Planar &&
                        root.type != JointType::Floating)
                        fail(std::string("root joint type '") + jointTypeName(root.type) +
                             "' is not allowed (fixed, planar or floating)");
                    addJoint(j, root.lower, root.upper);
                    added = 1 + addTree(*rootLink, link, nullptr);
                }
                if (added != checker.links.size())
                    fail(std::to_string(added) + " links are reachable from the root link '" + rootLink->name +
                         "', the file has " + std::to_string(checker.links.size()));
                for (const auto &l : locked_)
                    if (!lockedUsed_.count(l.first))
                        fail("locked joint '" + l.first + "' (value " + util::shortestDecimal(l.second) + ") is not a joint of the model");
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
                std::size_t number = 0;
                for (const auto &collision : ulink.collision_array)
                {
                    ++number;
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
                                fail("link '" + ulink.name + "' <collision> " + std::to_string(number) + " mesh '" +
                                     m.filename + "' not found (looked for '" + g.meshFile + "')");
                            break;
                        }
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

            /* One joint of the URDF: its child link, then the joint (the child is placed first,
               Device::addJoint needs both links). */
            int addJointAndChild(const urdf::Joint &ujoint, int parentLink, const Transform *prefix)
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
                if (ujoint.limits && ujoint.limits->velocity > 0.0 && std::isfinite(ujoint.limits->velocity) &&
                    (j.type == JointType::Revolute || j.type == JointType::Continuous || j.type == JointType::Prismatic))
                    j.velocityLimit = ujoint.limits->velocity;
                if (j.type == JointType::Revolute || j.type == JointType::Continuous || j.type == JointType::Prismatic)
                {
                    const double n = axis.norm();
                    if (!(n > 1e-12) || !std::isfinite(n))
                        fail("joint '" + ujoint.name + "' has a zero <axis>");
                    j.axis = axis / n;
                }
                const auto lock = locked_.find(ujoint.name);
                if (lock != locked_.end())
                {
                    // A locked joint: fixed, its motion at the value folded into its origin.
                    const double v = lock->second;
                    lockedUsed_.insert(ujoint.name);
                    if (j.type != JointType::Revolute && j.type != JointType::Continuous && j.type != JointType::Prismatic)
                        fail("locked joint '" + ujoint.name + "' (value " + util::shortestDecimal(v) + ") is " + jointTypeName(j.type) +
                             ": only revolute, continuous and prismatic joints can be locked");
                    if (!std::isfinite(v) || (lower.size() == 1 && (v < lower[0] || v > upper[0])))
                    {
                        std::ostringstream msg;
                        msg << "locked joint '" << ujoint.name << "' value " << util::shortestDecimal(v);
                        if (lower.size() == 1)
                            msg << " is outside its <limit> [" << lower[0] << ", " << upper[0] << "]";
                        else
                            msg << " is not a finite number";
                        fail(msg.str());
                    }
                    Transform motion;
                    if (j.type == JointType::Prismatic)
                        motion.p = j.axis * v;
                    else
                        motion.R = Eigen::AngleAxisd(v, j.axis).toRotationMatrix();
                    j.origin = j.origin * motion;
                    j.type = JointType::Fixed;
                    lower.resize(0);
                    upper.resize(0);
                }
                const int childIndex = addLink(*findChild(ujoint));
                j.childLink = childIndex;
                addJoint(j, lower, upper);
                return childIndex;
            }

            /* The subtree under `ulink` (already the device link `linkIndex`), depth first in
               urdfdom's order of child joints, with an explicit stack: a chain of any length
               loads without deep recursion. `prefix` (for the joints of the root link only)
               is applied before their origins. Returns the number of links added. */
            std::size_t addTree(const urdf::Link &ulink, int linkIndex, const Transform *prefix)
            {
                struct Pending
                {
                    const urdf::Joint *joint;
                    int parentLink;
                    const Transform *prefix;
                };
                std::vector<Pending> stack;
                auto pushChildren = [&](const urdf::Link &l, int index, const Transform *p) {
                    // Reversed, so that the first child joint is taken first (as by recursion).
                    for (auto it = l.child_joints.rbegin(); it != l.child_joints.rend(); ++it)
                        stack.push_back({it->get(), index, p});
                };
                pushChildren(ulink, linkIndex, prefix);
                std::size_t added = 0;
                while (!stack.empty())
                {
                    const Pending next = stack.back();
                    stack.pop_back();
                    const int child = addJointAndChild(*next.joint, next.parentLink, next.prefix);
                    ++added;
                    pushChildren(*findChild(*next.joint), child, nullptr);
                }
                return added;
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
            const LockedJoints &locked_;
            std::set<std::string> lockedUsed_;
        };
    }  // namespace model
}  // namespace ompl_manip

namespace ompl_manip
{
    namespace model
    {
        void DeviceBuilder::addUrdfModelFromString(const std::string &name, const std::string &urdfXml,
                                                   const RootJoint &root, const std::string &baseDirectory,
                                                   const std::string &sourceName, const LockedJoints &locked)
        {
            // All or nothing: a model that fails half-way leaves the device as it was.
            Device &device = current();
            Device backup = device;
            try
            {
                UrdfLoader(device, name, sourceName, baseDirectory, locked).load(urdfXml, root);
            }
            catch (...)
            {
                device = std::move(backup);
                throw;
            }
        }

        void DeviceBuilder::addUrdfModel(const std::string &name, const std::string &urdfFile, const RootJoint &root,
                                         const LockedJoints &locked)
        {
            std::ifstream in(urdfFile, std::ios::binary);
            if (!in)
                throw std::runtime_error("URDF '" + urdfFile + "' (model '" + name + "'): cannot open the file");
            std::stringstream buffer;
            buffer << in.rdbuf();
            const std::string base = boost::filesystem::path(urdfFile).parent_path().string();
            addUrdfModelFromString(name, buffer.str(), root, base.empty() ? std::string(".") : base, urdfFile, locked);
        }

        std::string urdfRobotName(const std::string &urdfFile)
        {
            tinyxml2::XMLDocument doc;
            const tinyxml2::XMLError status = doc.LoadFile(urdfFile.c_str());
            if (status != tinyxml2::XML_SUCCESS)
                throw std::runtime_error("URDF '" + urdfFile + "': " +
                                         (status == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
                                                  status == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
                                                  status == tinyxml2::XML_ERROR_FILE_READ_ERROR
                                              ? std::string("cannot open the file")
                                              : "malformed XML at line " + std::to_string(doc.ErrorLineNum()) +
                                                    ": " + doc.ErrorStr()));
            const tinyxml2::XMLElement *root = doc.RootElement();
            if (!root || std::string(root->Name()) != "robot")
                throw std::runtime_error("URDF '" + urdfFile + "': root element is <" +
                                         std::string(root ? root->Name() : "") + ">, expected <robot>");
            const char *name = root->Attribute("name");
            if (!name || std::string(name).empty())
                throw std::runtime_error("URDF '" + urdfFile + "': <robot> has no name attribute");
            return name;
        }
    }  // namespace model
}  // namespace ompl_manip
