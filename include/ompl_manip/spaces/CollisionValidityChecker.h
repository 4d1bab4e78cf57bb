/* ompl_manip — OMPL state validity through the collision layer. */
#ifndef OMPL_MANIP_SPACES_COLLISION_VALIDITY_CHECKER_
#define OMPL_MANIP_SPACES_COLLISION_VALIDITY_CHECKER_

#include "ompl_manip/collision/CollisionChecker.h"
#include "ompl_manip/util/WorkspacePool.h"

#include <ompl/base/StateValidityChecker.h>

namespace ompl_manip
{
    namespace spaces
    {
        OMPL_CLASS_FORWARD(CollisionValidityChecker);

        /** \brief A state is valid when its configuration is within bounds and collision-free.
            Works on any state space whose values are the device configuration, contiguous
            (ConfigurationStateSpace, FoliatedStateSpace, and OMPL's constrained spaces over a
            RealVectorStateSpace). Safe to call from several threads. */
        class CollisionValidityChecker : public ompl::base::StateValidityChecker
        {
        public:
            CollisionValidityChecker(const ompl::base::SpaceInformationPtr &si, collision::CollisionSceneConstPtr scene);

            bool isValid(const ompl::base::State *state) const override;
            /** \brief Same, with the reason (first colliding pair, or the bound violated). */
            bool isValid(const ompl::base::State *state, collision::CollisionReport &report) const;

            const collision::CollisionSceneConstPtr &scene() const
            {
                return scene_;
            }

        private:
            /** \brief The configuration of a state: its first nq values, contiguous. */
            const double *values(const ompl::base::State *state) const;
            collision::CollisionSceneConstPtr scene_;
            util::WorkspacePool<collision::CollisionChecker> checkers_;
            int nq_;
        };
    }  // namespace spaces
}  // namespace ompl_manip

#endif
