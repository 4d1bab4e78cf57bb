#include "ompl_manip/tools/ManipulationProblem.h"

#include "ompl_manip/spaces/CollisionValidityChecker.h"

#include <ompl/base/goals/GoalStates.h>

#include <algorithm>
#include <stdexcept>

namespace ompl_manip
{
    namespace tools
    {
        double validityResolution(const ManipulationProblem &problem, const ompl::base::StateSpace &space)
        {
            const double extent = space.getMaximumExtent();
            if (!(extent > 0.0) || !(problem.collisionStep > 0.0))
                throw std::invalid_argument("validityResolution: problem '" + problem.name + "' has collision step " +
                                            std::to_string(problem.collisionStep) + " and a space of extent " +
                                            std::to_string(extent));
            return std::min(1.0, problem.collisionStep / extent);
        }

        ompl::geometric::SimpleSetupPtr makeGraphSetup(const ManipulationProblem &problem, projection::ProjectorType projector)
        {
            auto space = std::make_shared<graph::GraphStateSpace>(problem.graph, projector, problem.projectorSettings);
            auto ss = std::make_shared<ompl::geometric::SimpleSetup>(space);
            auto si = ss->getSpaceInformation();
            ss->setStateValidityChecker(std::make_shared<spaces::CollisionValidityChecker>(si, problem.collision));
            si->setStateValidityCheckingResolution(validityResolution(problem, *space));
            graph::GraphStateSpace::installMotionValidator(si);
            ompl::base::ScopedState<> start(space);
            space->configuration(start.get()) = problem.start;
            space->labelState(start.get());
            ss->setStartState(start);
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
