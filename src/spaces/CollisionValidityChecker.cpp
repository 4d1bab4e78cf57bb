#include "ompl_manip/spaces/CollisionValidityChecker.h"

#include "ompl_manip/spaces/ConfigurationStateSpace.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

namespace ompl_manip
{
    namespace spaces
    {
        CollisionValidityChecker::CollisionValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                           collision::CollisionSceneConstPtr scene)
          : ompl::base::StateValidityChecker(si)
          , scene_(std::move(scene))
          , checkers_([s = scene_]() { return std::make_unique<collision::CollisionChecker>(s); })
          , nq_(scene_->device()->nq())
        {
        }

        bool CollisionValidityChecker::isValid(const ompl::base::State *state) const
        {
            auto checker = checkers_.acquire();
            return checker->isValid(
                Eigen::Map<const Eigen::VectorXd>(state->as<ConfigurationStateSpace::StateType>()->values, nq_));
        }

        bool CollisionValidityChecker::isValid(const ompl::base::State *state, collision::CollisionReport &report) const
        {
            auto checker = checkers_.acquire();
            return checker->isValid(
                Eigen::Map<const Eigen::VectorXd>(state->as<ConfigurationStateSpace::StateType>()->values, nq_),
                &report);
        }
    }  // namespace spaces
}  // namespace ompl_manip
