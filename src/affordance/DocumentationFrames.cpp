#include "ompl_manip/affordance/DocumentationFrames.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace ompl_manip
{
    namespace affordance
    {
        namespace
        {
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

                /* A known link, a name used once in the documentation; returns the frame name. */
                std::string element(const std::string &element, const std::string &name, const std::string &link)
                {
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
                    if (!(clearance > 0.0))
                        fail(element, name, "clearance " + std::to_string(clearance) + " is not > 0");
                    return frame;
                }

                /* A contact: also a convex planar polygon. */
                std::string contact(const ContactSurface &c)
                {
                    const std::string frame = element("contact", c.name, c.link);
                    checkContactPolygon(c, file_ + ": <contact name=\"" + c.name + "\">");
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
                const model::Device &device_;
                std::string model_, file_;
                std::set<std::string> names_;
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
