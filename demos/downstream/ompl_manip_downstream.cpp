/* A program of a downstream project, written against an installed ompl_manip as an OMPL user
 * writes code (see CMakeLists.txt next to it):
 *
 *   (a) a constrained problem of its own: a point on a torus in R^3 (the user's
 *       ompl::base::Constraint, with its function and Jacobian), a wall that leaves only the top of
 *       the tube open, planned by RRT-Connect through SimpleSetup on a ConstrainedSpaceInformation,
 *       with ompl_manip::spaces::ContinuousProjectedStateSpace where OMPL's demos use
 *       ompl::base::ProjectedStateSpace; the path is checked state by state;
 *   (b) an ompl::tools::Benchmark of ompl_manip's Manipulation-RRT next to RRT-Connect on the
 *       manipulation problem of a scenario file (default: the installed ur5_ball_in_box.yaml), on
 *       its unguided graph; writes the benchmark's .log and prints the success counts.
 *
 *   ompl_manip_downstream [SCENARIO.yaml] [--runs N] [--time SECONDS] [--log FILE]
 *
 * Exit status: 0 when (a) found a path that passes every check and (b) ran; 1 otherwise; 2 on
 * bad arguments or input.
 */
#include <ompl_manip/planners/Interruptible.h>
#include <ompl_manip/planners/MRRT.h>
#include <ompl_manip/spaces/ContinuousProjectedStateSpace.h>
#include <ompl_manip/tools/ManipulationProblem.h>
#include <ompl_manip/tools/Scenario.h>
#include <ompl_manip/tools/ScenarioWorld.h>

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/Constraint.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef DEFAULT_SCENARIO
#error "DEFAULT_SCENARIO (the installed ur5_ball_in_box.yaml, from ompl_manip_DATA_DIR) is not defined"
#endif

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** The torus of radii R (from the z axis to the tube's centre) and r (the tube), as the zero set
        of the signed distance to it: f(x) = sqrt((rho - R)^2 + z^2) - r, rho = |(x, y)|. */
    class TorusConstraint : public ob::Constraint
    {
    public:
        TorusConstraint(double R, double r) : ob::Constraint(3, 1), R_(R), r_(r)
        {
        }

        void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override
        {
            out[0] = std::hypot(std::hypot(x[0], x[1]) - R_, x[2]) - r_;
        }

        void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override
        {
            const double rho = std::hypot(x[0], x[1]);
            const double d = std::hypot(rho - R_, x[2]);
            // Undefined on the z axis (rho = 0) and on the tube's core circle (d = 0), far from the torus.
            const double rhoSafe = std::max(rho, 1e-12), dSafe = std::max(d, 1e-12);
            out(0, 0) = (rho - R_) / dSafe * x[0] / rhoSafe;
            out(0, 1) = (rho - R_) / dSafe * x[1] / rhoSafe;
            out(0, 2) = x[2] / dSafe;
        }

    private:
        double R_, r_;
    };

    struct Arguments
    {
        std::string scenario = DEFAULT_SCENARIO;
        unsigned int runs = 3;
        double timeLimit = 2.0;
        std::string log;  // default: <scenario name>_downstream.log in the working directory
    };

    [[noreturn]] void usageError(const std::string &what)
    {
        std::cerr << "ompl_manip_downstream: " << what << "\n"
                  << "usage: ompl_manip_downstream [SCENARIO.yaml] [--runs N] [--time SECONDS] [--log FILE]\n";
        std::exit(2);
    }

    Arguments parseArguments(int argc, char **argv)
    {
        Arguments a;
        bool scenarioGiven = false;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc)
                    usageError(arg + " needs a value");
                return argv[++i];
            };
            if (arg == "--runs")
            {
                const std::string v = value();
                char *end = nullptr;
                const long n = std::strtol(v.c_str(), &end, 10);
                if (v.empty() || *end != '\0' || n < 1 || n > 1000)
                    usageError("--runs: expected a whole number from 1 to 1000, not \"" + v + "\"");
                a.runs = static_cast<unsigned int>(n);
            }
            else if (arg == "--time")
            {
                const std::string v = value();
                char *end = nullptr;
                const double t = std::strtod(v.c_str(), &end);
                if (v.empty() || *end != '\0' || !std::isfinite(t) || t <= 0.0 || t > 3600.0)
                    usageError("--time: expected seconds, more than 0 and at most 3600, not \"" + v + "\"");
                a.timeLimit = t;
            }
            else if (arg == "--log")
                a.log = value();
            else if (!arg.empty() && arg[0] == '-')
                usageError("unknown option \"" + arg + "\"");
            else if (scenarioGiven)
                usageError("more than one scenario file given (\"" + a.scenario + "\", \"" + arg + "\")");
            else
            {
                a.scenario = arg;
                scenarioGiven = true;
            }
        }
        return a;
    }

    /** (a) RRT-Connect on the torus, around a wall through the axis plane x = 0. */
    bool planOnTheTorus()
    {
        const double R = 1.0, r = 0.4;
        auto ambient = std::make_shared<ob::RealVectorStateSpace>(3);
        ob::RealVectorBounds bounds(3);
        bounds.setLow(-2.0);
        bounds.setHigh(2.0);
        ambient->setBounds(bounds);
        auto constraint = std::make_shared<TorusConstraint>(R, r);

        auto space = std::make_shared<ompl_manip::spaces::ContinuousProjectedStateSpace>(ambient, constraint);
        auto si = std::make_shared<ob::ConstrainedSpaceInformation>(space);
        og::SimpleSetup ss(si);
        // The wall |x| < 0.1 leaves only the top of the tube (z >= 0.25) open.
        auto isValid = [](const ob::State *state) {
            const auto &x = *state->as<ob::ConstrainedStateSpace::StateType>();
            return !(std::abs(x[0]) < 0.1 && x[2] < 0.25);
        };
        ss.setStateValidityChecker(isValid);

        Eigen::VectorXd s(3), g(3);
        s << R + r, 0.0, 0.0;
        g << -(R + r), 0.0, 0.0;
        ob::ScopedState<> start(space), goal(space);
        start->as<ob::ConstrainedStateSpace::StateType>()->copy(s);
        goal->as<ob::ConstrainedStateSpace::StateType>()->copy(g);
        ss.setStartAndGoalStates(start, goal);
        // A stock planner on an ompl_manip space: Interruptible stops the space's projections when
        // the planner's time is up (ompl_manip/planners/Interruptible.h).
        ss.setPlanner(std::make_shared<ompl_manip::planners::Interruptible<og::RRTConnect>>(si));

        const ob::PlannerStatus status = ss.solve(10.0);
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
        {
            std::cout << "torus: no exact solution (" << status.asString() << ")" << std::endl;
            return false;
        }
        og::PathGeometric path = ss.getSolutionPath();
        path.interpolate();

        // Every state on the torus and clear of the wall, every motion valid, the ends where asked.
        double worst = 0.0;
        bool clear = true, over = false;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const auto &x = *path.getState(i)->as<ob::ConstrainedStateSpace::StateType>();
            const Eigen::Vector3d p(x[0], x[1], x[2]);
            worst = std::max(worst, std::abs(std::hypot(std::hypot(p[0], p[1]) - R, p[2]) - r));
            clear = clear && isValid(path.getState(i));
            over = over || (std::abs(p[0]) < 0.1 && p[2] >= 0.25);
        }
        const bool ends = space->distance(path.getState(0), start.get()) < 1e-9 &&
                          space->distance(path.getState(path.getStateCount() - 1), goal.get()) < 1e-9;
        const bool motions = path.check();
        const bool ok = worst <= constraint->getTolerance() && clear && over && ends && motions;
        std::cout << "torus: solved, " << path.getStateCount() << " states, length " << path.length()
                  << ", max |distance to the torus| " << worst << " (tolerance " << constraint->getTolerance()
                  << "), " << (clear ? "clear of the wall" : "INTO THE WALL") << ", "
                  << (over ? "over the wall" : "NOT OVER THE WALL") << ", "
                  << (motions ? "motions valid" : "INVALID MOTION") << ", " << (ends ? "ends at start and goal" : "WRONG ENDS")
                  << ": " << (ok ? "path OK" : "PATH FAILED") << std::endl;
        return ok;
    }

    /** (b) MRRT and RRT-Connect on the scenario's unguided graph, through ompl::tools::Benchmark. */
    bool benchmarkScenario(const Arguments &a, ompl_manip::tools::Scenario scenario)
    {
        using ompl_manip::affordance::Guidance;
        const std::string name = scenario.name;
        // MRRT takes the parameters of the scenario's MRRT planner on that graph, if it has one.
        std::map<std::string, std::string> mrrtParameters;
        for (const ompl_manip::tools::PlannerSpec &spec : scenario.planners)
            if (spec.type == "MRRT" && spec.graph == Guidance::None)
            {
                mrrtParameters = spec.parameters;
                break;
            }
        ompl_manip::tools::ScenarioWorld world(std::move(scenario));
        const ompl_manip::tools::ManipulationProblem problem = world.problem(Guidance::None);
        ompl::geometric::SimpleSetupPtr ss = ompl_manip::tools::makeGraphSetup(problem);
        const ob::SpaceInformationPtr &si = ss->getSpaceInformation();

        auto mrrt = std::make_shared<ompl_manip::planners::MRRT>(si);
        if (!mrrt->params().setParams(mrrtParameters))
            throw std::runtime_error(a.scenario + ": MRRT does not take the scenario's parameters");
        // RRT-Connect's connect loop polls no termination condition: the wrapper makes the projections
        // and motion walks of the graph space stop when its time is up.
        auto rrtConnect = std::make_shared<ompl_manip::planners::Interruptible<og::RRTConnect>>(si);
        ss->setPlanner(mrrt);
        ss->setup();

        ompl::tools::Benchmark benchmark(*ss, name + "_downstream");
        benchmark.addPlanner(mrrt);
        benchmark.addPlanner(rrtConnect);
        benchmark.setPreRunEvent([](const ob::PlannerPtr &planner) { planner->clear(); });
        // Time limit, 4096 MB, runs, progress polled every 0.05 s, no progress bar, no console
        // output saved, no simplification.
        benchmark.benchmark(ompl::tools::Benchmark::Request(a.timeLimit, 4096.0, a.runs, 0.05, false, false, false));

        const std::string log = a.log.empty() ? name + "_downstream.log" : a.log;
        if (!benchmark.saveResultsToFile(log.c_str()))
            throw std::runtime_error("cannot write the benchmark log '" + log + "'");

        std::cout << "benchmark " << name << " (graph none, " << a.runs << " run(s) of at most " << a.timeLimit
                  << " s, seed " << ompl::RNG::getSeed() << "):" << std::endl;
        for (const auto &planner : benchmark.getRecordedExperimentData().planners)
        {
            unsigned int solved = 0;
            std::vector<double> times;
            for (const auto &run : planner.runs)
            {
                const auto s = run.find("solved BOOLEAN"), ap = run.find("approximate solution BOOLEAN"),
                           t = run.find("time REAL");
                solved += s != run.end() && std::atoi(s->second.c_str()) != 0 &&
                          (ap == run.end() || std::atoi(ap->second.c_str()) == 0);
                if (t != run.end())
                    times.push_back(std::atof(t->second.c_str()));
            }
            std::sort(times.begin(), times.end());
            const double median = times.empty() ? 0.0 : times[times.size() / 2];
            std::cout << "  " << planner.name << ": solved " << solved << "/" << planner.runs.size()
                      << " runs, median time " << median << " s" << std::endl;
        }
        std::cout << "log: " << log << std::endl;
        return true;
    }
}  // namespace

int main(int argc, char **argv)
{
    const Arguments a = parseArguments(argc, argv);
    try
    {
        // Read the scenario (that builds nothing random), then seed OMPL from it before anything
        // random exists (ompl::RNG::setSeed has no effect afterwards).
        ompl_manip::tools::Scenario scenario = ompl_manip::tools::loadScenario(a.scenario);
        ompl::RNG::setSeed(scenario.seed);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

        const bool torus = planOnTheTorus();
        const bool benchmark = benchmarkScenario(a, std::move(scenario));
        return torus && benchmark ? 0 : 1;
    }
    catch (const ompl_manip::tools::ScenarioError &e)
    {
        std::cerr << "ompl_manip_downstream: " << e.what() << std::endl;
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "ompl_manip_downstream: " << e.what() << std::endl;
        return 2;
    }
}
