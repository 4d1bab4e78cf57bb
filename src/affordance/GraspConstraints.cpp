#include "ompl_manip/affordance/ManipulationConstraints.h"

#include <stdexcept>

namespace ompl_manip
{
    namespace affordance
    {
        std::vector<bool> graspMask(HandleType type)
        {
            // Rows of RelativeTransformation: v_x, v_y, v_z, ω_x, ω_y, ω_z (in the gripper frame).
            switch (type)
            {
                case HandleType::Fixed:
                    return {true, true, true, true, true, true};
                case HandleType::Axial:
                    return {true, true, true, true, true, false};
                case HandleType::Long:
                    return {true, true, false, true, true, true};
                case HandleType::LongAxial:
                    return {true, true, false, true, true, false};
            }
            throw std::invalid_argument("graspMask: unknown handle type");
        }

        GraspConstraints makeGraspConstraints(const model::DeviceConstPtr &device, const std::string &name,
                                              int gripperFrame, int handleFrame, HandleType type,
                                              double pregraspDistance, double lipschitz)
        {
            if (!device)
                throw std::invalid_argument("makeGraspConstraints('" + name + "'): null device");
            const int frames = static_cast<int>(device->frames().size());
            if (gripperFrame < 0 || gripperFrame >= frames || handleFrame < 0 || handleFrame >= frames)
                throw std::invalid_argument("makeGraspConstraints('" + name + "'): frame index out of range (gripper " +
                                            std::to_string(gripperFrame) + ", handle " + std::to_string(handleFrame) +
                                            ", " + std::to_string(frames) + " frames)");
            if (!(pregraspDistance >= 0.0))
                throw std::invalid_argument("makeGraspConstraints('" + name + "'): pre-grasp distance " +
                                            std::to_string(pregraspDistance) + " is not >= 0");
            auto f = std::make_shared<constraints::RelativeTransformation>(name, device, gripperFrame, handleFrame);
            const std::vector<bool> mask = graspMask(type);
            GraspConstraints g;
            g.grasp = std::make_shared<constraints::Constraint>(f, mask);
            // Pre-grasp: the handle δ ahead of the gripper along its approach axis X.
            auto pf = std::make_shared<constraints::RelativeTransformation>(name + " | pregrasp", device, gripperFrame,
                                                                            handleFrame);
            g.pregrasp = std::make_shared<constraints::Constraint>(pf, mask);
            Eigen::VectorXd rhs(7);
            rhs << pregraspDistance, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0;
            g.pregrasp->setDefaultRightHandSide(rhs);
            std::vector<bool> complement(6);
            bool any = false;
            for (std::size_t i = 0; i < 6; ++i)
            {
                complement[i] = !mask[i];
                any = any || complement[i];
            }
            if (any)
            {
                auto cf = std::make_shared<constraints::RelativeTransformation>(name + " | param", device, gripperFrame,
                                                                                handleFrame);
                g.parametrization = std::make_shared<constraints::Constraint>(cf, complement);
            }
            if (lipschitz >= 0.0)
                for (const auto &c : {g.grasp, g.pregrasp, g.parametrization})
                    if (c)
                        std::const_pointer_cast<constraints::DifferentiableFunction>(c->function())->setLipschitzConstant(lipschitz, false);
            return g;
        }
    }  // namespace affordance
}  // namespace ompl_manip
