#include "ompl_manip/planners/ContinuousRRT.h"

#include "ompl_manip/util/Interrupt.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

namespace ompl_manip
{
    namespace planners
    {
        ContinuousRRT::ContinuousRRT(const ompl::base::SpaceInformationPtr &si) : ompl::base::Planner(si, "ContinuousRRT")
        {
            specs_.recognizedGoal = ompl::base::GOAL_SAMPLEABLE_REGION;
            specs_.directed = true;
            Planner::declareParam<double>("range", this, &ContinuousRRT::setRange, &ContinuousRRT::getRange,
                                          "0.:1.:10000.");
            Planner::declareParam<bool>("keep_prefix", this, &ContinuousRRT::setKeepPrefix,
                                        &ContinuousRRT::getKeepPrefix, "0,1");
        }

        ContinuousRRT::~ContinuousRRT()
        {
            freeMemory();
        }

        void ContinuousRRT::setup()
        {
            Planner::setup();
            if (!dynamic_cast<const spaces::FoliatedStateSpace *>(si_->getStateSpace().get()))
                throw ompl::Exception(getName() + ": the state space must be an ompl_manip FoliatedStateSpace");
            ompl::tools::SelfConfig sc(si_, getName());
            sc.configurePlannerRange(range_);
            if (!startTree_)
                startTree_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(this));
            if (!goalTree_)
                goalTree_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(this));
            auto distance = [this](const Motion *a, const Motion *b) { return si_->distance(a->state, b->state); };
            startTree_->setDistanceFunction(distance);
            goalTree_->setDistanceFunction(distance);
        }

        void ContinuousRRT::freeMemory()
        {
            for (auto *tree : {&startTree_, &goalTree_})
                if (*tree)
                {
                    std::vector<Motion *> motions;
                    (*tree)->list(motions);
                    for (auto *m : motions)
                    {
                        si_->freeState(m->state);
                        delete m;
                    }
                    (*tree)->clear();
                }
        }

        void ContinuousRRT::clear()
        {
            Planner::clear();
            sampler_.reset();
            freeMemory();
            connection_ = {nullptr, nullptr};
        }

        ContinuousRRT::Motion *ContinuousRRT::extend(Tree &tree, bool startTree, const ompl::base::State *target)
        {
            Motion query;
            query.state = const_cast<ompl::base::State *>(target);
            Motion *near = tree->nearest(&query);
            const double d = si_->distance(near->state, target);
            if (d < 1e-9)
                return nullptr;
            ompl::base::State *goalState = si_->allocState();
            if (d > range_)
                si_->getStateSpace()->interpolate(near->state, target, range_ / d, goalState);  // on the leaf
            else
                si_->copyState(goalState, target);
            std::pair<ompl::base::State *, double> lastValid(si_->allocState(), 0.0);
            Motion *added = nullptr;
            const bool ok = si_->checkMotion(near->state, goalState, lastValid);
            bool accept = ok || (keepPrefix_ && lastValid.second > 0.0 && si_->distance(near->state, lastValid.first) > 1e-6);
            // Goal-tree edges are followed from the new node to its parent in the solution: the
            // projection is not symmetric, so the motion must also be valid in that direction.
            if (accept && !startTree)
                accept = si_->checkMotion(ok ? goalState : lastValid.first, near->state);
            if (accept)
            {
                added = new Motion;
                added->state = si_->allocState();
                si_->copyState(added->state, ok ? goalState : lastValid.first);
                added->parent = near;
                added->startTree = startTree;
                tree->add(added);
            }
            si_->freeState(lastValid.first);
            si_->freeState(goalState);
            return added;
        }

        ompl::base::PlannerStatus ContinuousRRT::solve(const ompl::base::PlannerTerminationCondition &ptc)
        {
            // The space's projections and motion walks stop when the time is up (util/Interrupt.h): one
            // extension or connection is then refused instead of finished.
            util::InterruptScope interrupt([&ptc]() { return ptc(); });
            checkValidity();
            auto *goal = dynamic_cast<ompl::base::GoalSampleableRegion *>(pdef_->getGoal().get());
            if (!goal)
                return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            const auto *space = si_->getStateSpace()->as<spaces::FoliatedStateSpace>();

            while (const ompl::base::State *st = pis_.nextStart())
            {
                if (!space->isSatisfied(st))
                {
                    OMPL_WARN("%s: a start state does not satisfy the constraints", getName().c_str());
                    continue;
                }
                auto *m = new Motion;
                m->state = si_->cloneState(st);
                m->startTree = true;
                startTree_->add(m);
            }
            if (startTree_->size() == 0)
            {
                OMPL_ERROR("%s: no valid start state (collision-free and on the leaf)", getName().c_str());
                return ompl::base::PlannerStatus::INVALID_START;
            }
            if (!goal->couldSample())
                return ompl::base::PlannerStatus::INVALID_GOAL;
            if (!sampler_)
                sampler_ = si_->allocStateSampler();

            ompl::base::State *sample = si_->allocState();
            bool startSide = true;
            bool solved = false;
            unsigned int invalidGoals = 0;
            while (!ptc && !solved)
            {
                // Pull goal states into the goal tree as they come.
                if (goalTree_->size() == 0 || pis_.getSampledGoalsCount() < goal->maxSampleCount())
                {
                    const ompl::base::State *g = pis_.nextGoal(goalTree_->size() == 0 ? ptc : ompl::base::plannerAlwaysTerminatingCondition());
                    if (g)
                    {
                        if (space->isSatisfied(g))
                        {
                            auto *m = new Motion;
                            m->state = si_->cloneState(g);
                            m->startTree = false;
                            goalTree_->add(m);
                        }
                        else
                            ++invalidGoals;
                    }
                }
                if (goalTree_->size() == 0)
                {
                    if (invalidGoals > 0 || ptc)
                        break;
                    continue;
                }
                sampler_->sampleUniform(sample);
                Tree &tree = startSide ? startTree_ : goalTree_;
                Tree &other = startSide ? goalTree_ : startTree_;
                Motion *added = extend(tree, startSide, sample);
                if (added)
                {
                    // Connect: a full continuous motion from the nearest node of the other tree.
                    Motion *near = other->nearest(added);
                    if (si_->checkMotion(added->state, near->state))
                    {
                        connection_ = startSide ? std::make_pair(added->state, near->state)
                                                : std::make_pair(near->state, added->state);
                        Motion *a = startSide ? added : near;
                        Motion *b = startSide ? near : added;
                        std::vector<Motion *> first, second;
                        for (Motion *m = a; m; m = m->parent)
                            first.push_back(m);
                        for (Motion *m = b; m; m = m->parent)
                            second.push_back(m);
                        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
                        for (auto it = first.rbegin(); it != first.rend(); ++it)
                            path->append((*it)->state);
                        for (auto *m : second)
                            path->append(m->state);
                        pdef_->addSolutionPath(path, false, 0.0, getName());
                        solved = true;
                    }
                }
                startSide = !startSide;
            }
            si_->freeState(sample);
            OMPL_INFORM("%s: %u states (%u start + %u goal)", getName().c_str(),
                        static_cast<unsigned>(startTree_->size() + goalTree_->size()),
                        static_cast<unsigned>(startTree_->size()), static_cast<unsigned>(goalTree_->size()));
            if (solved)
                return ompl::base::PlannerStatus::EXACT_SOLUTION;
            if (goalTree_->size() == 0)
                return ompl::base::PlannerStatus::INVALID_GOAL;
            return ompl::base::PlannerStatus::TIMEOUT;
        }

        void ContinuousRRT::getPlannerData(ompl::base::PlannerData &data) const
        {
            Planner::getPlannerData(data);
            for (const auto *tree : {&startTree_, &goalTree_})
            {
                if (!*tree)
                    continue;
                std::vector<Motion *> motions;
                (*tree)->list(motions);
                for (auto *m : motions)
                {
                    if (!m->parent)
                    {
                        if (m->startTree)
                            data.addStartVertex(ompl::base::PlannerDataVertex(m->state, 1));
                        else
                            data.addGoalVertex(ompl::base::PlannerDataVertex(m->state, 2));
                    }
                    else if (m->startTree)
                        data.addEdge(ompl::base::PlannerDataVertex(m->parent->state, 1),
                                     ompl::base::PlannerDataVertex(m->state, 1));
                    else
                        data.addEdge(ompl::base::PlannerDataVertex(m->state, 2),
                                     ompl::base::PlannerDataVertex(m->parent->state, 2));
                }
            }
            if (connection_.first)
                data.addEdge(data.vertexIndex(connection_.first), data.vertexIndex(connection_.second));
        }
    }  // namespace planners
}  // namespace ompl_manip
