#include "ompl_manip/tools/ManipulationProblem.h"

#include "ompl_manip/spaces/CollisionValidityChecker.h"

#include <ompl/base/goals/GoalStates.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace ompl_manip
{
    namespace tools
    {
        double validityResolution(const ManipulationProblem &problem, const ompl::base::StateSpace &space)
        {
            // OMPL's longest valid segment fraction must lie in (0, 1): a step at or beyond the extent
            // is an error here, not a fraction clamped to 1 that OMPL then refuses without a name.
            const double extent = space.getMaximumExtent();
            const double fraction = problem.collisionStep / extent;
            if (!std::isfinite(extent) || !(extent > 0.0) || !(problem.collisionStep > 0.0) || !(fraction < 1.0) ||
                !(fraction > 0.0))
            {
                std::ostringstream msg;
                msg << std::setprecision(10) << "validityResolution: problem '" << problem.name << "' has collision step "
                    << problem.collisionStep << " and a space of extent " << extent
                    << " (the step must be > 0 and below the extent)";
                throw std::invalid_argument(msg.str());
            }
            return fraction;
        }

        ompl::geometric::SimpleSetupPtr makeGraphSetup(const ManipulationProblem &problem, projection::ProjectorType projector)
        {
            auto space = std::make_shared<graph::GraphStateSpace>(problem.graph, projector, problem.projectorSettings);
            auto ss = std::make_shared<ompl::geometric::SimpleSetup>(std::make_shared<graph::GraphSpaceInformation>(space));
            auto si = ss->getSpaceInformation();
            ss->setStateValidityChecker(std::make_shared<spaces::CollisionValidityChecker>(si, problem.collision));
            si->setStateValidityCheckingResolution(validityResolution(problem, *space));
            graph::GraphStateSpace::installMotionValidator(si);
            ompl::base::ScopedState<> start(space);
            space->configuration(start.get()) = problem.start;
            space->labelState(start.get());
            ss->setStartState(start);
            if (!problem.goalRegions.empty())
            {
                ss->setGoal(std::make_shared<graph::GraphGoalRegion>(si, problem.goalRegions, problem.goals,
                                                                     problem.goalRegionOptions));
                return ss;
            }
            auto goals = std::make_shared<ompl::base::GoalStates>(si);
            for (const auto &q : problem.goals)
            {
                ompl::base::ScopedState<> g(space);
                space->configuration(g.get()) = q;
                space->labelState(g.get());
                goals->addState(g);
            }
            ss->setGoal(goals);
            return ss;
        }
    }  // namespace tools
}  // namespace ompl_manip
