/* ompl_manip — the device frames of a model's documentation (thesis Sec. 4.1).
 *
 * A gripper or handle <name> of model <model> is the device frame "model/name" (on "model/link",
 * at the documented pose); a contact surface <name> is the frame "model/name" of its polygon
 * (see addContactPolygon). A Device never changes once built, so these frames are added while
 * building it — addDocumentationFrames on the DeviceBuilder, once per documented model — and
 * everything that uses the documentation afterwards (GraphFactory) only looks them up:
 *
 *   model::DeviceBuilder builder;
 *   builder.addUrdfModel("ur5", "ur5.urdf");
 *   builder.addUrdfModel("ball", "ball.urdf", model::RootJoint::floating(lower, upper));
 *   const auto ur5 = affordance::parseDocumentationFile("ur5.srdf");
 *   const auto ball = affordance::parseDocumentationFile("ball.srdf");
 *   affordance::addDocumentationFrames(builder, "ur5", ur5);
 *   affordance::addDocumentationFrames(builder, "ball", ball);
 *   const model::DeviceConstPtr device = builder.build();
 *   affordance::GraphFactory factory(device);
 *   factory.addDocumentation("ur5", ur5);   // looks up "ur5/gripper", ...
 *   factory.addDocumentation("ball", ball);
 */
#ifndef OMPL_MANIP_AFFORDANCE_DOCUMENTATION_FRAMES_
#define OMPL_MANIP_AFFORDANCE_DOCUMENTATION_FRAMES_

#include "ompl_manip/affordance/ManipulationConstraints.h"

#include <string>
#include <vector>

namespace ompl_manip
{
    namespace affordance
    {
        /** \brief Add the frames of one model's documentation to the device being built: one per
            gripper, handle and contact surface, named "model/name" (a contact frame already there
            with the same link and placement is reused). Everything is checked before anything is
            added, so that a bad documentation leaves the builder unchanged: throws
            DocumentationError naming the file, the element and the value if the model is not in the
            device, a link is unknown, a name is used twice or is already a frame of the device, a
            clearance is not > 0 or a contact polygon is not a convex planar polygon. */
        void addDocumentationFrames(model::DeviceBuilder &builder, const std::string &model,
                                    const Documentation &documentation);

        /** \brief The frames of one model's documentation on a built device, in the documentation's
            order. */
        struct DocumentationFrames
        {
            std::vector<int> grippers;             ///< frame of documentation.grippers[i]
            std::vector<int> handles;              ///< frame of documentation.handles[i]
            std::vector<ContactPolygon> contacts;  ///< polygon of documentation.contacts[i]
        };

        /** \brief Look up the frames addDocumentationFrames added while building the device. Makes the
            same checks, and throws DocumentationError naming the file, the element and the frame if a
            frame is missing or is not the documented one (another link or placement). */
        DocumentationFrames documentationFrames(const model::Device &device, const std::string &model,
                                                const Documentation &documentation);
    }  // namespace affordance
}  // namespace ompl_manip

#endif
