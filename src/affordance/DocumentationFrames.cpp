#include "ompl_manip/affordance/DocumentationFrames.h"

#include "ompl_manip/collision/MeshLoader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace ompl_manip
{
    namespace affordance
    {
        namespace
        {
            std::string formatVector(const Eigen::Vector3d &v)
            {
                std::ostringstream s;
                s.precision(6);
                // + 0.0 prints -0 as 0.
                s << "(" << v.x() + 0.0 << " " << v.y() + 0.0 << " " << v.z() + 0.0 << ")";
                return s.str();
            }

            /* An axis-aligned box in a link frame: the bound of one collision element. */
            struct Bounds
            {
                Eigen::Vector3d lower, upper;
                std::string what;  ///< "collision element 2 (box)", for messages

                Eigen::Vector3d centre() const
                {
                    return 0.5 * (lower + upper);
                }
                double distance(const Eigen::Vector3d &p) const
                {
                    return (p.cwiseMax(lower).cwiseMin(upper) - p).norm();
                }
            };

            const char *geometryTypeName(model::GeometrySpec::Type type)
            {
                switch (type)
                {
                    case model::GeometrySpec::Type::Box:
                        return "box";
                    case model::GeometrySpec::Type::Cylinder:
                        return "cylinder";
                    case model::GeometrySpec::Type::Sphere:
                        return "sphere";
                    case model::GeometrySpec::Type::Mesh:
                        return "mesh";
                }
                return "geometry";
            }

            /* The bounds of a link's collision elements in the link frame: primitives exactly, a
               mesh from its vertices (its origin if it cannot be read: the collision scene
               reports that file). */
            std::vector<Bounds> collisionBounds(const model::Link &link)
            {
                std::vector<Bounds> out;
                for (std::size_t k = 0; k < link.collisions.size(); ++k)
                {
                    const model::GeometrySpec &g = link.collisions[k];
                    const Eigen::Matrix3d &R = g.origin.R;
                    const Eigen::Vector3d &p = g.origin.p;
                    Eigen::Vector3d extent = Eigen::Vector3d::Zero();
                    Bounds b;
                    b.what = "collision element " + std::to_string(k + 1) + " (" + geometryTypeName(g.type) + ")";
                    switch (g.type)
                    {
                        case model::GeometrySpec::Type::Box:
                            extent = R.cwiseAbs() * (0.5 * g.size);
                            break;
                        case model::GeometrySpec::Type::Sphere:
                            extent.setConstant(g.size.x());
                            break;
                        case model::GeometrySpec::Type::Cylinder:
                            // Axis: the element's Z; radius size.x, length size.y.
                            for (int i = 0; i < 3; ++i)
                            {
                                const double c = std::abs(R(i, 2));
                                extent[i] = c * 0.5 * g.size.y() + g.size.x() * std::sqrt(std::max(0.0, 1.0 - c * c));
                            }
                            break;
                        case model::GeometrySpec::Type::Mesh:
                        {
                            try
                            {
                                const collision::TriangleMesh mesh = collision::loadTriangleMesh(g.meshFile, g.scale);
                                b.lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
                                b.upper = -b.lower;
                                for (const auto &v : mesh.vertices)
                                {
                                    const Eigen::Vector3d w = R * v + p;
                                    b.lower = b.lower.cwiseMin(w);
                                    b.upper = b.upper.cwiseMax(w);
                                }
                                if (b.lower.allFinite() && b.upper.allFinite())
                                {
                                    out.push_back(b);
                                    continue;
                                }
                            }
                            catch (const std::exception &)
                            {
                            }
                            break;  // the origin alone
                        }
                    }
                    b.lower = p - extent;
                    b.upper = p + extent;
                    out.push_back(b);
                }
                return out;
            }

            /* The checks shared by adding and looking up the frames of a documentation. */
            class FrameChecker
            {
            public:
                FrameChecker(const model::Device &device, const std::string &modelName, const Documentation &doc)
                  : device_(device)
                  , model_(modelName)
                  , file_(doc.file.empty() ? "<documentation of '" + modelName + "'>" : doc.file)
                {
                    const auto &models = device.models();
                    if (std::find(models.begin(), models.end(), modelName) == models.end())
                        throw DocumentationError(file_ + ": model '" + modelName + "' is not in the device");
                }

                [[noreturn]] void fail(const std::string &element, const std::string &name,
                                       const std::string &what) const
                {
                    throw DocumentationError(file_ + ": <" + element + " name=\"" + name + "\">: " + what);
                }

                /* A known link, a usable name used once in the documentation; returns the frame
                   name. */
                std::string element(const std::string &element, const std::string &name, const std::string &link)
                {
                    const std::string problem = invalidNameReason(name);
                    if (!problem.empty())
                        fail(element, name, "the name \"" + name + "\" " + problem);
                    if (device_.findLink(model_ + "/" + link) < 0)
                        fail(element, name, "link \"" + link + "\" is not a link of model '" + model_ + "'");
                    if (!names_.insert(name).second)
                        fail(element, name, "name used twice");
                    return model_ + "/" + name;
                }

                /* A gripper or handle: also a rigid pose and a positive clearance. */
                std::string frameElement(const std::string &element, const std::string &name, const std::string &link,
                                         const model::Transform &pose, double clearance)
                {
                    const std::string frame = this->element(element, name, link);
                    if (!pose.R.allFinite() || !pose.p.allFinite() ||
                        (pose.R * pose.R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6)
                        fail(element, name, "the pose is not a rigid transform");
                    if (!(clearance > 0.0) || clearance > DocumentationLimits::maxClearance)
                        fail(element, name,
                             "clearance " + number(clearance) + " is not in (0, " +
                                 number(DocumentationLimits::maxClearance) + "] m");
                    return frame;
                }

                /* A contact: also a convex planar polygon, a clearance in [0, max], near its link
                   and facing away from it (see Documentation.h). */
                std::string contact(const ContactSurface &c)
                {
                    const std::string frame = element("contact", c.name, c.link);
                    checkContactPolygon(c, file_ + ": <contact name=\"" + c.name + "\">");
                    if (!(c.clearance >= 0.0) || c.clearance > DocumentationLimits::maxClearance)
                        fail("contact", c.name,
                             "clearance " + number(c.clearance) + " is not in [0, " +
                                 number(DocumentationLimits::maxClearance) + "] m");
                    const model::Link &link =
                        device_.links()[static_cast<std::size_t>(device_.findLink(model_ + "/" + c.link))];
                    auto cached = bounds_.find(link.name);
                    if (cached == bounds_.end())
                        cached = bounds_.emplace(link.name, collisionBounds(link)).first;
                    const std::vector<Bounds> &bounds = cached->second;

                    // Every vertex near the link's geometry (its origin if it has none).
                    for (std::size_t i = 0; i < c.vertices.size(); ++i)
                    {
                        double distance = bounds.empty() ? c.vertices[i].norm()
                                                         : std::numeric_limits<double>::infinity();
                        for (const Bounds &b : bounds)
                            distance = std::min(distance, b.distance(c.vertices[i]));
                        if (distance > DocumentationLimits::maxContactDistance)
                            fail("contact", c.name,
                                 "vertex " + std::to_string(i) + " " + formatVector(c.vertices[i]) + " is " +
                                     number(distance) + " m from " +
                                     (bounds.empty() ? "the origin of link '" + c.link +
                                                           "' (it has no collision geometry)"
                                                     : "the collision geometry of link '" + c.link + "'") +
                                     ", more than the maximum " + number(DocumentationLimits::maxContactDistance) +
                                     " m");
                    }
                    if (bounds.empty())
                        return frame;

                    // The outward normal points away from the centre of the nearest element.
                    const Eigen::Vector3d centroid = c.centroid(), normal = c.normal();
                    const Bounds *nearest = nullptr;
                    double best = 0.0, bestCentre = 0.0;
                    for (const Bounds &b : bounds)
                    {
                        const double d = b.distance(centroid), dc = (b.centre() - centroid).norm();
                        if (!nearest || d < best - 1e-12 || (std::abs(d - best) <= 1e-12 && dc < bestCentre))
                        {
                            nearest = &b;
                            best = d;
                            bestCentre = dc;
                        }
                    }
                    if (!(normal.dot(centroid - nearest->centre()) > 0.0))
                        fail("contact", c.name,
                             "its outward normal " + formatVector(normal) +
                                 " (right-hand rule on the vertex order) does not point away from link '" + c.link +
                                 "': the centroid " + formatVector(centroid) + " is not on the outer side of the " +
                                 nearest->what + " nearest to it, centred at " + formatVector(nearest->centre()) +
                                 " (list the vertices in the other order?)");
                    return frame;
                }

                /* The documented frame of a gripper or handle on the device. */
                int existingFrame(const std::string &element, const std::string &name, const std::string &frame,
                                  const std::string &link, const model::Transform &pose) const
                {
                    const int f = device_.findFrame(frame);
                    if (f < 0)
                        fail(element, name,
                             "the device has no frame \"" + frame +
                                 "\" (add the documentation's frames while building the device: "
                                 "affordance::addDocumentationFrames)");
                    const model::Frame &fr = device_.frames()[static_cast<std::size_t>(f)];
                    if (fr.link != device_.findLink(model_ + "/" + link) || !fr.placement.isApprox(pose, 1e-9))
                        fail(element, name,
                             "the device's frame \"" + frame + "\" (on link '" +
                                 device_.links()[static_cast<std::size_t>(fr.link)].name +
                                 "') is not the documented one");
                    return f;
                }

                /* A contact polygon on the device (lookUp: its frame must be there). */
                ContactPolygon polygon(const ContactSurface &c, bool lookUp) const
                {
                    try
                    {
                        if (lookUp)
                            return contactPolygon(device_, model_, c);
                        // Only a clash of names is left to check before adding.
                        if (device_.findFrame(model_ + "/" + c.name) >= 0)
                            return contactPolygon(device_, model_, c);
                        return ContactPolygon();
                    }
                    catch (const std::invalid_argument &e)
                    {
                        fail("contact", c.name, e.what());
                    }
                }

                void requireFree(const std::string &element, const std::string &name, const std::string &frame) const
                {
                    if (device_.findFrame(frame) >= 0)
                        fail(element, name, "frame name \"" + frame + "\" is already used in the device");
                }

            private:
                static std::string number(double v)
                {
                    std::ostringstream s;
                    s.precision(6);
                    s << v;
                    return s.str();
                }

                const model::Device &device_;
                std::string model_, file_;
                std::set<std::string> names_;
                std::map<std::string, std::vector<Bounds>> bounds_;  ///< by link name
            };
        }  // namespace

        void addDocumentationFrames(model::DeviceBuilder &builder, const std::string &modelName,
                                    const Documentation &doc)
        {
            // Check everything before adding anything, so that a bad file leaves the builder unchanged.
            FrameChecker check(builder.device(), modelName, doc);
            for (const auto &g : doc.grippers)
            {
                const std::string frame = check.frameElement("gripper", g.name, g.link, g.pose, g.clearance);
                check.requireFree("gripper", g.name, frame);
            }
            for (const auto &h : doc.handles)
            {
                const std::string frame = check.frameElement("handle", h.name, h.link, h.pose, h.clearance);
                check.requireFree("handle", h.name, frame);
            }
            for (const auto &c : doc.contacts)
            {
                check.contact(c);
                check.polygon(c, false);
            }
            for (const auto &g : doc.grippers)
                builder.addFrame(modelName + "/" + g.name, modelName + "/" + g.link, g.pose);
            for (const auto &h : doc.handles)
                builder.addFrame(modelName + "/" + h.name, modelName + "/" + h.link, h.pose);
            for (const auto &c : doc.contacts)
                addContactPolygon(builder, modelName, c);
        }

        DocumentationFrames documentationFrames(const model::Device &device, const std::string &modelName,
                                                const Documentation &doc)
        {
            FrameChecker check(device, modelName, doc);
            DocumentationFrames out;
            for (const auto &g : doc.grippers)
            {
                const std::string frame = check.frameElement("gripper", g.name, g.link, g.pose, g.clearance);
                out.grippers.push_back(check.existingFrame("gripper", g.name, frame, g.link, g.pose));
            }
            for (const auto &h : doc.handles)
            {
                const std::string frame = check.frameElement("handle", h.name, h.link, h.pose, h.clearance);
                out.handles.push_back(check.existingFrame("handle", h.name, frame, h.link, h.pose));
            }
            for (const auto &c : doc.contacts)
            {
                check.contact(c);
                out.contacts.push_back(check.polygon(c, true));
            }
            return out;
        }
    }  // namespace affordance
}  // namespace ompl_manip
