/* demo_mrrt — Manipulation-RRT on the hand-built problems of demos/scenes/ManipulationProblems.h.
 *
 *   demo_mrrt [planar|bottle|trivial] [--time SECONDS] [--seed N] [--no-cf] [--path FILE.json] [--dot FILE.dot]
 *
 * Prints the start/goal graph states, the per-transition statistics, the manipulation path
 * (one line per segment) and writes it as JSON if asked.
 */
#include "ManipulationProblems.h"

#include <ompl_manip/collision/CollisionChecker.h>
#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/spaces/ConfigurationStateSpace.h>

#include <map>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <fstream>
#include <iostream>
#include <string>

using namespace ompl_manip;

int main(int argc, char **argv)
{
    std::string name = "planar", pathFile, dotFile;
    double time = 10.0;
    bool cf = true, diagnose = false;
    long seed = 1;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "--time" && i + 1 < argc)
            time = std::stod(argv[++i]);
        else if (a == "--seed" && i + 1 < argc)
            seed = std::stol(argv[++i]);
        else if (a == "--diagnose")
            diagnose = true;
        else if (a == "--no-cf")
            cf = false;
        else if (a == "--path" && i + 1 < argc)
            pathFile = argv[++i];
        else if (a == "--dot" && i + 1 < argc)
            dotFile = argv[++i];
        else if (a == "--help" || a == "-h")
        {
            std::cout << "usage: demo_mrrt [planar|bottle|trivial] [--time S] [--seed N] [--no-cf] [--path F.json] "
                         "[--dot F.dot]\n";
            return 0;
        }
        else if (a[0] != '-')
            name = a;
        else
        {
            std::cerr << "demo_mrrt: unknown option '" << a << "' (see --help)\n";
            return 2;
        }
    }
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    demos::ManipulationProblem problem;
    if (name == "planar")
        problem = demos::makePlanarDiscProblem(cf);
    else if (name == "bottle")
        problem = demos::makeUr5BottleProblem(cf);
    else if (name == "trivial")
        problem = demos::makeUr5TrivialProblem();
    else
    {
        std::cerr << "demo_mrrt: unknown problem '" << name << "' (planar, bottle or trivial)\n";
        return 2;
    }
    if (!dotFile.empty())
    {
        std::ofstream out(dotFile);
        problem.graph->writeDot(out);
    }
    auto ss = demos::makeGraphSetup(problem);
    auto planner = std::make_shared<planners::MRRT>(ss->getSpaceInformation());
    ss->setPlanner(planner);
    ss->setup();
    auto space = std::dynamic_pointer_cast<graph::GraphStateSpace>(ss->getStateSpace());
    const auto *start = ss->getProblemDefinition()->getStartState(0);
    std::cout << "problem " << problem.name << ": start in '"
              << (space->graphStateOf(start) >= 0 ? space->graph().state(space->graphStateOf(start)).name : "none")
              << "', start valid " << ss->getSpaceInformation()->isValid(start) << "\n";
    if (diagnose)
    {
        // Project random configurations onto each transition's target (leaf of the start) and
        // report how many land collision-free, and the most frequent colliding pairs.
        collision::CollisionChecker checker(problem.collision);
        spaces::ConfigurationStateSampler sampler(space.get());
        ompl::base::State *s = space->allocState();
        const auto &g = space->graph();
        for (std::size_t t = 0; t < g.transitionCount(); ++t)
        {
            graph::TransitionProjector tp(g, static_cast<int>(t));
            tp.setLeafFrom(problem.start);
            std::map<std::string, int> pairs;
            int projected = 0, valid = 0;
            for (int i = 0; i < 300; ++i)
            {
                sampler.sampleUniform(s);
                auto q = space->configuration(s);
                if (tp.projectTarget(q) != constraints::SolverStatus::Success)
                    continue;
                ++projected;
                collision::CollisionReport report;
                if (checker.isValid(q, &report))
                    ++valid;
                else
                    ++pairs[report.firstLink + " - " + report.secondLink + (report.outOfBounds ? " (bounds)" : "")];
            }
            std::cout << g.transition(static_cast<int>(t)).name << ": " << projected << "/300 projected, " << valid
                      << " valid\n";
            for (const auto &kv : pairs)
                if (kv.second >= 10)
                    std::cout << "    " << kv.second << "  " << kv.first << "\n";
        }
        space->freeState(s);
    }
    const auto status = ss->solve(time);
    std::cout << "status " << status.asString() << " after " << ss->getLastPlanComputationTime() << " s, "
              << planner->nodeCount() << " nodes, " << planner->componentCount() << " components\n";
    planner->printTransitionStatistics(std::cout);
    if (planner->manipulationPath())
    {
        planner->manipulationPath()->printSummary(std::cout);
        if (!pathFile.empty())
        {
            std::ofstream out(pathFile);
            planner->manipulationPath()->writeJson(out, 0.02);
            std::cout << "path written to " << pathFile << "\n";
        }
    }
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
