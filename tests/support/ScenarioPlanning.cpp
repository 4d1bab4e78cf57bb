#include "ScenarioPlanning.h"

#include "PollBudget.h"

#include <ompl_manip/graph/GraphStateSpace.h>
#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/tools/ScenarioPlanners.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <sstream>

#include <unistd.h>

namespace ompl_manip_tests
{
    using namespace ompl_manip;

    std::string scenarioFile(const std::string &name)
    {
        return std::string(OMPL_MANIP_SOURCE_DIR) + "/benchmarks/scenarios/" + name;
    }

    std::string scenarioWithGoal(const std::string &name, const std::string &goalBody)
    {
        std::ifstream in(scenarioFile(name));
        std::stringstream s;
        s << in.rdbuf();
        std::string text = s.str();
        const std::size_t g = text.find("\ngoal:\n"), p = text.find("\nplanners:");
        if (g == std::string::npos || p == std::string::npos || p < g)
        {
            ADD_FAILURE() << scenarioFile(name) << ": no \"goal:\" block followed by \"planners:\"";
            return text;
        }
        text = text.substr(0, g) + "\ngoal:\n" + goalBody + text.substr(p);
        const std::string rel = "../../demos/models/", abs = std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/";
        for (std::size_t k = text.find(rel); k != std::string::npos; k = text.find(rel, k + abs.size()))
            text.replace(k, rel.size(), abs);
        return text;
    }

    std::string writeTemporaryScenario(const std::string &stem, const std::string &text)
    {
        const std::string file =
            (std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".yaml")).string();
        std::ofstream(file) << text;
        return file;
    }

    Planned plan(const std::string &scenarioPath, affordance::Guidance guidance, unsigned int seed,
                 const PlanOptions &options)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(seed);
        tools::ScenarioWorld world(tools::loadScenario(scenarioPath));
        const tools::ManipulationProblem problem = world.problem(guidance);
        ompl::geometric::SimpleSetupPtr ss = tools::makeGraphSetup(problem);
        tools::PlannerSpec spec;
        spec.name = std::string("MRRT_") + affordance::guidanceName(guidance);
        spec.type = "MRRT";
        spec.graph = guidance;
        spec.parameters = options.parameters;
        ompl::base::PlannerPtr planner = tools::makePlanner(spec, ss->getSpaceInformation(), world.scenario().file);
        ss->setPlanner(planner);
        ss->setup();
        Planned p;
        auto mrrt = std::dynamic_pointer_cast<planners::MRRT>(planner);
        // The planner's own seed (MRRT::setLocalSeed), so that a run does not depend on what ran before
        // it in the process; a run that misses the budget (a planner-speed limit, not a path defect) is
        // retried with the next seeds.
        const auto t0 = std::chrono::steady_clock::now();
        for (unsigned int attempt = 0; attempt < options.attempts && !p.solved; ++attempt)
        {
            ss->clear();
            if (mrrt)
                mrrt->setLocalSeed(seed + 1000u * attempt);
            const ompl::base::PlannerStatus status = ss->solve(pollBudget(options.pollBudget));
            p.solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION && ss->haveExactSolutionPath();
            p.attempts = attempt + 1;
        }
        p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (mrrt)
        {
            std::ostringstream statistics;
            mrrt->printTransitionStatistics(statistics);
            p.statistics = statistics.str();
        }
        if (!p.solved || !mrrt || !mrrt->manipulationPath())
            return p;
        p.setup = ss;
        p.path = mrrt->manipulationPath();
        std::ostringstream json, summary;
        mrrt->manipulationPath()->writeJson(json, kPathStep);
        mrrt->manipulationPath()->printSummary(summary);
        p.json = json.str();
        p.summary = summary.str();

        // The OMPL route: the solution as a PathGeometric, interpolated to about kPathStep per state.
        auto solution =
            std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(ss->getProblemDefinition()->getSolutionPath());
        if (!solution)
            return p;
        ompl::geometric::PathGeometric path(*solution);
        p.omplStatesBefore = path.getStateCount();
        const auto space = std::dynamic_pointer_cast<graph::GraphStateSpace>(ss->getStateSpace());
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            p.omplBefore.push_back(space->configuration(path.getState(i)));
        p.device = world.device();
        path.interpolate(static_cast<unsigned int>(std::ceil(path.length() / kPathStep)) + path.getStateCount());
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const ompl::base::State *s = path.getState(i);
            path_checker::PathState ps;
            ps.q = space->configuration(s);
            const int g = s->as<graph::GraphStateSpace::StateType>()->graphState;
            ps.state = g >= 0 ? space->graph().state(g).name : "free";
            ps.transition = g >= 0 ? "" : "(no graph state)";
            p.ompl.push_back(std::move(ps));
        }
        return p;
    }

    testing::AssertionResult passesChecker(const path_checker::CheckReport &r, const std::string &context)
    {
        std::ostringstream why;
        for (const auto &kv : r.residuals)
            if (kv.second.max > 1e-3)
                why << kv.first << " residual " << kv.second.max << " > 1e-3\n";
        if (r.leaf.max > 1e-3)
            why << "leaf deviation " << r.leaf.max << " > 1e-3\n";
        if (r.collisionStates != 0)
            why << r.collisionStates << " configuration(s) in collision\n";
        if (r.maxJump > 0.01)
            why << "largest step " << r.maxJump << " m > 0.01\n";
        if (!r.startOk)
            why << "the start is not the scenario's\n";
        if (!r.goalOk)
            why << "the end is not a goal of the scenario\n";
        if (!r.ok)
            why << "the checker refuses the path\n";
        if (why.str().empty())
            return testing::AssertionSuccess();
        return testing::AssertionFailure() << why.str() << r.message << "\n" << context;
    }
}  // namespace ompl_manip_tests
