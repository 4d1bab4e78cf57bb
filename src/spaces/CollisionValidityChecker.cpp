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

        const double *CollisionValidityChecker::values(const ompl::base::State *state) const
        {
            // Through the space: ConfigurationStateSpace states and the states of OMPL's constrained
            // spaces over a contiguous ambient space (ProjectedStateSpace, our drop-in) alike.
            const double *v = si_->getStateSpace()->getValueAddressAtIndex(const_cast<ompl::base::State *>(state), 0);
            if (!v)
                throw ompl::Exception("CollisionValidityChecker: the state space '" + si_->getStateSpace()->getName() +
                                      "' does not expose its values");
            return v;
        }

        bool CollisionValidityChecker::isValid(const ompl::base::State *state) const
        {
            auto checker = checkers_.acquire();
            return checker->isValid(Eigen::Map<const Eigen::VectorXd>(values(state), nq_));
        }

        bool CollisionValidityChecker::isValid(const ompl::base::State *state, collision::CollisionReport &report) const
        {
            auto checker = checkers_.acquire();
            return checker->isValid(Eigen::Map<const Eigen::VectorXd>(values(state), nq_), &report);
        }
    }  // namespace spaces
}  // namespace ompl_manip
