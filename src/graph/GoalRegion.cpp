#include "ompl_manip/graph/GoalRegion.h"

#include "ompl_manip/graph/GraphStateSpace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_manip
{
    namespace graph
    {
        namespace
        {
            constraints::ConstraintSet regionConstraints(const ConstraintGraph &graph, int state,
                                                         const GoalRegionDefinition &d)
            {
                constraints::ConstraintSet set;
                const auto &validation = graph.state(state).constraints;
                for (std::size_t i = 0; i < validation.size(); ++i)
                {
                    const std::size_t k = set.add(validation.constraint(i), validation.level(i));
                    set.setRightHandSide(k, validation.rightHandSide(i));
                }
                for (std::size_t i = 0; i < d.locks.size(); ++i)
                {
                    const std::size_t k = set.add(d.locks.constraint(i), 0);
                    set.setRightHandSide(k, d.locks.rightHandSide(i));
                }
                return set;
            }

            int stateIndex(const ConstraintGraphConstPtr &graph, const GoalRegionDefinition &d)
            {
                if (!graph)
                    throw std::invalid_argument("GoalRegionSampler: region '" + d.name + "': null constraint graph");
                const int s = graph->findState(d.state);
                if (s < 0 || graph->state(s).waypoint)
                    throw std::invalid_argument("GoalRegionSampler: region '" + d.name + "': the graph has no state \"" +
                                                d.state + "\"");
                const int nq = graph->space()->nq();
                if (!d.locks.empty() && d.locks.nq() != nq)
                    throw std::invalid_argument("GoalRegionSampler: region '" + d.name + "': locks of input size " +
                                                std::to_string(d.locks.nq()) + " on a configuration space of size " +
                                                std::to_string(nq));
                if (d.reference.size() != nq)
                    throw std::invalid_argument("GoalRegionSampler: region '" + d.name + "': reference of size " +
                                                std::to_string(d.reference.size()) + " on a configuration space of size " +
                                                std::to_string(nq));
                for (int i : d.fixed)
                    if (i < 0 || i >= nq)
                        throw std::invalid_argument("GoalRegionSampler: region '" + d.name + "': fixed coordinate " +
                                                    std::to_string(i) + " out of range [0, " + std::to_string(nq) + ")");
                return s;
            }
        }  // namespace

        GoalRegionSampler::GoalRegionSampler(ConstraintGraphConstPtr graph, GoalRegionDefinition definition,
                                             constraints::SolverSettings settings)
          : graph_(std::move(graph))
          , definition_(std::move(definition))
          , state_(stateIndex(graph_, definition_))
          , constraints_(regionConstraints(*graph_, state_, definition_))
          , tolerance_(settings.tolerance)
          , solver_(graph_->space(), constraints_, settings)
        {
        }

        bool GoalRegionSampler::attempt(ompl::RNG &rng, Eigen::Ref<Eigen::VectorXd> q)
        {
            const auto &space = *graph_->space();
            if (first_)
                q = definition_.reference;
            else
            {
                space.sampleUniform(rng, q);
                for (int i : definition_.fixed)
                    q[i] = definition_.reference[i];
            }
            first_ = false;
            if (solver_.solve(q) != constraints::SolverStatus::Success)
                return false;
            if (!space.satisfiesBounds(q))
                return false;
            return contains(q, solver_.workspace());
        }

        bool GoalRegionSampler::contains(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws) const
        {
            if (!q.allFinite() || !graph_->contains(state_, q, ws, tolerance_))
                return false;
            if (!definition_.locks.empty() && !definition_.locks.isSatisfied(q, ws, tolerance_))
                return false;
            // No state of higher priority holds q (ConstraintGraph::stateOf's rule).
            for (int s = 0; s < state_; ++s)
                if (!graph_->state(s).waypoint && graph_->contains(s, q, ws, tolerance_))
                    return false;
            return true;
        }

        double GoalRegionSampler::error(const Eigen::Ref<const Eigen::VectorXd> &q, constraints::FunctionWorkspace &ws) const
        {
            if (constraints_.rows() == 0)
                return 0.0;
            Eigen::VectorXd e(constraints_.rows());
            constraints_.error(q, ws, e, nullptr);
            return e.norm();
        }

        // ------------------------------------------------------------------------------------------

        namespace
        {
            const GraphStateSpace &graphSpace(const ompl::base::SpaceInformationPtr &si)
            {
                const auto *space = si ? dynamic_cast<const GraphStateSpace *>(si->getStateSpace().get()) : nullptr;
                if (!space)
                    throw std::invalid_argument("GraphGoalRegion: the state space is not a GraphStateSpace");
                return *space;
            }
        }  // namespace

        GraphGoalRegion::GraphGoalRegion(const ompl::base::SpaceInformationPtr &si,
                                         std::vector<GoalRegionDefinition> regions,
                                         std::vector<Eigen::VectorXd> configurations, GoalRegionOptions options,
                                         std::uint_fast32_t seed)
          : ompl::base::GoalLazySamples(
                si, [this](const ompl::base::GoalLazySamples *, ompl::base::State *st) { return sampleOne(st); },
                false, options.minDistance)
          , definitions_(std::move(regions))
          , configurations_(std::move(configurations))
          , options_(options)
          , workspaces_([]() { return std::make_unique<constraints::FunctionWorkspace>(); })
        {
            const GraphStateSpace &space = graphSpace(si);
            if (definitions_.empty() && configurations_.empty())
                throw std::invalid_argument("GraphGoalRegion: no region and no configuration");
            for (const auto &q : configurations_)
                if (q.size() != space.configurationSpace().nq())
                    throw std::invalid_argument("GraphGoalRegion: a goal configuration of size " + std::to_string(q.size()) +
                                                " on a configuration space of size " +
                                                std::to_string(space.configurationSpace().nq()));
            for (const auto &d : definitions_)
                samplers_.push_back(std::make_unique<GoalRegionSampler>(space.graphPtr(), d, space.solverSettings()));
            setThreshold(space.solverSettings().tolerance);
            if (seed != 0)
                rng_.setLocalSeed(seed);
            addConfigurations();
            if (!samplers_.empty())
                startSampling();
        }

        GraphGoalRegion::~GraphGoalRegion()
        {
            // The thread calls sampleOne(), which uses this class's members: stop it before they go.
            stopSampling();
        }

        void GraphGoalRegion::addConfigurations()
        {
            const auto &space = graphSpace(si_);
            for (const auto &q : configurations_)
            {
                ompl::base::ScopedState<> s(si_->getStateSpace());
                space.configuration(s.get()) = q;
                space.labelState(s.get());
                addState(s.get());  // GoalLazySamples::addState: under its lock
            }
        }

        void GraphGoalRegion::restart(std::uint_fast32_t seed)
        {
            stopSampling();
            clear();
            rng_.setLocalSeed(seed != 0 ? seed : static_cast<std::uint_fast32_t>(ompl::RNG().uniformInt(1, 1 << 30)));
            attempts_ = 0;
            next_ = 0;
            for (auto &sampler : samplers_)
                sampler->rewind();
            addConfigurations();
            if (!samplers_.empty())
                startSampling();
        }

        bool GraphGoalRegion::sampleOne(ompl::base::State *st)
        {
            // Called by the sampling thread only. Returns false (the thread stops) when enough samples
            // are kept or the attempts are spent; true with a configuration in a region (GoalLazySamples
            // then keeps it if it is within bounds, collision-free and new).
            const auto &space = graphSpace(si_);
            Eigen::VectorXd q(space.configurationSpace().nq());
            while (isSampling())
            {
                if (getStateCount() >= configurations_.size() + options_.maxSamples || attempts_ >= options_.maxAttempts)
                    return false;
                ++attempts_;
                GoalRegionSampler &sampler = *samplers_[next_];
                next_ = (next_ + 1) % samplers_.size();
                if (sampler.attempt(rng_, q))
                {
                    space.configuration(st) = q;
                    space.labelState(st);
                    return true;
                }
            }
            return false;
        }

        bool GraphGoalRegion::isSatisfied(const ompl::base::State *st) const
        {
            return distanceGoal(st) <= 0.0;
        }

        double GraphGoalRegion::distanceGoal(const ompl::base::State *st) const
        {
            const auto &space = graphSpace(si_);
            const auto q = space.configuration(st);
            auto ws = workspaces_.acquire();
            double d = std::numeric_limits<double>::infinity();
            for (const auto &sampler : samplers_)
            {
                if (sampler->contains(q, *ws))
                    return 0.0;
                // Outside: a positive distance even where the constraint error is within tolerance
                // (another state of higher priority holds q).
                d = std::min(d, std::max(sampler->error(q, *ws), std::numeric_limits<double>::min()));
            }
            const double tolerance = space.solverSettings().tolerance;
            for (const auto &g : configurations_)
            {
                const double e = space.configurationSpace().distance(q, g);
                if (e <= tolerance)
                    return 0.0;
                d = std::min(d, e);
            }
            return d;
        }
    }  // namespace graph
}  // namespace ompl_manip
