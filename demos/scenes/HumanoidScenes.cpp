#include "HumanoidScenes.h"

#include "DemoScenes.h"

#include <ompl_manip/affordance/DocumentationFrames.h>
#include <ompl_manip/model/UrdfLoader.h>

#include <Eigen/Geometry>

#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace ompl_manip
{
    namespace demos
    {
        namespace
        {
            const affordance::ContactSurface &surface(const affordance::Documentation &doc, const std::string &name)
            {
                for (const auto &c : doc.contacts)
                    if (c.name == name)
                        return c;
                throw std::invalid_argument(doc.file + ": no contact '" + name + "'");
            }

            /* The links of a model already in the builder, without the model prefix. */
            std::set<std::string> linksOf(const model::DeviceBuilder &b, const std::string &modelName)
            {
                std::set<std::string> links;
                const std::string prefix = modelName + "/";
                for (const auto &link : b.device().links())
                    if (link.model == modelName && link.name.compare(0, prefix.size(), prefix) == 0)
                        links.insert(link.name.substr(prefix.size()));
                return links;
            }
        }  // namespace

        HumanoidStairsScene makeHumanoidStairsScene()
        {
            const std::string dir = modelDirectory() + "/";
            HumanoidStairsScene s;
            model::DeviceBuilder b;
            b.addUrdfModel("humanoid", dir + "humanoid.urdf",
                           model::RootJoint::floating(Eigen::Vector3d(-0.6, -0.6, 0.3), Eigen::Vector3d(1.2, 0.6, 1.3)));
            b.addUrdfModel("floor", dir + "floor.urdf", model::RootJoint::fixed());
            b.addUrdfModel("stairs", dir + "stairs.urdf",
                           model::RootJoint::fixed(model::Transform::fromXyzRpy(s.stairsOrigin, Eigen::Vector3d::Zero())));
            s.humanoid = affordance::parseDocumentationFile(dir + "humanoid.srdf", linksOf(b, "humanoid"),
                                                            model::urdfRobotName(dir + "humanoid.urdf"));
            s.floor = affordance::parseDocumentationFile(dir + "floor.srdf", linksOf(b, "floor"),
                                                         model::urdfRobotName(dir + "floor.urdf"));
            s.stairs = affordance::parseDocumentationFile(dir + "stairs.srdf", linksOf(b, "stairs"),
                                                          model::urdfRobotName(dir + "stairs.urdf"));
            affordance::addDocumentationFrames(b, "humanoid", s.humanoid);
            affordance::addDocumentationFrames(b, "floor", s.floor);
            affordance::addDocumentationFrames(b, "stairs", s.stairs);
            s.device = b.build();
            const model::Device &d = *s.device;
            s.pelvis = d.linkIndex("humanoid/pelvis");

            const affordance::ContactSurface &left = surface(s.humanoid, "left_foot"),
                                             &right = surface(s.humanoid, "right_foot");
            s.leftSole = affordance::contactPolygon(d, "humanoid", left);
            s.rightSole = affordance::contactPolygon(d, "humanoid", right);
            s.leftPoints = affordance::contactPoints(d, "humanoid", left);
            s.rightPoints = affordance::contactPoints(d, "humanoid", right);
            s.floorTop = affordance::contactPolygon(d, "floor", surface(s.floor, "surface"));
            s.step1 = affordance::contactPolygon(d, "stairs", surface(s.stairs, "step1"));
            s.step2 = affordance::contactPolygon(d, "stairs", surface(s.stairs, "step2"));

            // The stand pose: knees bent, the pelvis lowered until the soles are at the placement
            // margin (2 mm) above the floor, 0.5 m in front of the stairs.
            std::map<std::string, double> joints;
            for (const char *side : {"left", "right"})
            {
                const std::string p = std::string("humanoid/") + side + "_";
                joints[p + "hip_pitch"] = -0.35;
                joints[p + "knee"] = 0.7;
                joints[p + "ankle_pitch"] = -0.35;
            }
            Eigen::VectorXd q = d.configuration(joints);
            const model::Joint &root = d.joints()[static_cast<std::size_t>(d.jointIndex("humanoid/root_joint"))];
            q.segment<3>(root.iq) = Eigen::Vector3d(s.stairsOrigin.x() - 0.5, 0.0, 0.0);
            q.segment<4>(root.iq + 3) << 0, 0, 0, 1;
            model::DeviceData data(d);
            d.forwardKinematics(q, data);
            double lowest = std::numeric_limits<double>::infinity();
            for (const auto &c : {left, right})
                for (const auto &v : c.vertices)
                    lowest = std::min(lowest, data.linkPoses[static_cast<std::size_t>(d.linkIndex("humanoid/" + c.link))]
                                                  .act(v)
                                                  .z());
            q[root.iq + 2] = 0.002 - lowest;
            s.stand = q;
            return s;
        }

        affordance::PlacementConstraints solePlacement(const HumanoidStairsScene &scene,
                                                       const affordance::ContactPolygon &sole,
                                                       const std::vector<affordance::ContactPolygon> &supports)
        {
            return affordance::makePlacementConstraints(scene.device, sole.name, {sole}, supports, 0.002);
        }
    }  // namespace demos
}  // namespace ompl_manip
