/* bench_projection — our Newton-Raphson solver against OMPL's default
 * ompl::base::Constraint::project on the same samples, same tolerance, same
 * iteration limit, same function and Jacobian (OMPL's side goes through
 * OmplConstraint, our wrapper, so only the solver differs).
 *
 *   bench_projection [--samples N] [--seed S]
 *
 * (a) the unit sphere in R³ (f(x) = ‖x‖ − 1), samples uniform in [-2, 2]³;
 * (b) the UR5-like arm, gripper on a horizontal line with fixed orientation
 *     (5 rows: y, z and the orientation of the gripper frame in the world),
 *     samples uniform in the joint bounds.
 * Every projection is timed alone; a projection counts as a success when the
 * solver says so and the result satisfies the constraint (checked again).
 * Last line: {"sphere_ours_us", "sphere_ompl_us", "sphere_ours_success", …}
 */
#include "DemoScenes.h"
#include "common/BenchmarkTools.h"

#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/constraints/OmplConstraint.h>

#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iomanip>
#include <iostream>

using namespace ompl_manip;
using Clock = std::chrono::steady_clock;

namespace
{

    struct Result
    {
        double ours_us, ompl_us, ours_success, ompl_success, ours_iterations;
    };

    Result run(const std::string &label, const std::shared_ptr<const model::ConfigurationSpace> &space,
               const constraints::ConstraintSet &set, const std::vector<Eigen::VectorXd> &samples, double tolerance,
               unsigned int iterations)
    {
        constraints::SolverSettings settings;
        settings.tolerance = tolerance;
        settings.maxIterations = iterations;
        constraints::NewtonRaphsonSolver ours(space, set, settings);
        constraints::OmplConstraint adapter(space, set, settings);  // function + Jacobian for OMPL's solver
        constraints::FunctionWorkspace ws;

        std::vector<double> tOurs, tOmpl;
        std::size_t okOurs = 0, okOmpl = 0;
        double iterationsOurs = 0.0;
        Eigen::VectorXd x;
        for (const auto &s : samples)
        {
            x = s;
            auto t0 = Clock::now();
            const bool a = ours.solve(x) == constraints::SolverStatus::Success;
            auto t1 = Clock::now();
            tOurs.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
            iterationsOurs += ours.iterations();
            okOurs += a && set.isSatisfied(x, ws, tolerance) && space->satisfiesBounds(x);

            x = s;
            t0 = Clock::now();
            const bool b = adapter.ompl::base::Constraint::project(x);  // OMPL's default Newton iteration
            t1 = Clock::now();
            tOmpl.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
            okOmpl += b && set.isSatisfied(x, ws, tolerance);
        }
        const double n = static_cast<double>(samples.size());
        Result r{benchmarks::median(tOurs), benchmarks::median(tOmpl), okOurs / n, okOmpl / n, iterationsOurs / n};
        std::cout << std::left << std::setw(10) << label << " ours: median " << std::setw(8) << r.ours_us
                  << " us, success " << std::setw(7) << r.ours_success << " (" << r.ours_iterations
                  << " iterations on average)   OMPL: median " << std::setw(8) << r.ompl_us << " us, success "
                  << r.ompl_success << "   ratio ours/OMPL " << r.ours_us / r.ompl_us << "\n";
        return r;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::size_t n = 10000;
    unsigned long seed = 3;
    if (!benchmarks::parseSamplesAndSeed(argc, argv, n, seed))
        return 2;
    ompl::RNG rng(seed);
    const double tolerance = 1e-4;       // OMPL's magic::CONSTRAINT_PROJECTION_TOLERANCE
    const unsigned int iterations = 50;  // OMPL's magic::CONSTRAINT_PROJECTION_MAX_ITERATIONS

    // (a) sphere
    auto r3 = std::make_shared<model::ConfigurationSpace>();
    r3->addRealVector("x", Eigen::Vector3d::Constant(-2.0), Eigen::Vector3d::Constant(2.0));
    auto sphereFunction = std::make_shared<constraints::VectorFunction>(
        "sphere", 3, 1, [](const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) { out[0] = x.norm() - 1.0; },
        [](const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) { out = x.transpose().normalized(); });
    constraints::ConstraintSet sphere;
    sphere.add(std::make_shared<constraints::Constraint>(sphereFunction));
    std::vector<Eigen::VectorXd> sphereSamples(n, Eigen::VectorXd(3));
    for (auto &s : sphereSamples)
        r3->sampleUniform(rng, s);
    const Result a = run("sphere", r3, sphere, sphereSamples, tolerance, iterations);

    // (b) UR5 gripper on a horizontal line (x free), fixed orientation
    model::DeviceBuilder builder;
    builder.addUrdfModel("ur5", demos::modelDirectory() + "/ur5.urdf");
    const int gripper = builder.addFrame("ur5/gripper", "ur5/gripper_link", demos::ur5GripperPlacement());
    const model::DeviceConstPtr device = builder.build();
    auto cs = std::shared_ptr<const model::ConfigurationSpace>(device, &device->configurationSpace());
    auto line = std::make_shared<constraints::RelativeTransformation>("gripper on line", device, -1, gripper);
    constraints::ConstraintSet welding;
    welding.add(std::make_shared<constraints::Constraint>(line, std::vector<bool>{false, true, true, true, true, true}));
    // The line through the gripper at the "ready" pose, tool pointing down.
    const Eigen::VectorXd qRef = device->configuration({{"ur5/shoulder_lift_joint", -1.3},
                                                         {"ur5/elbow_joint", 2.0},
                                                         {"ur5/wrist_1_joint", -2.2708},
                                                         {"ur5/wrist_2_joint", -1.5708}});
    welding.rightHandSideFromConfiguration(qRef);
    std::vector<Eigen::VectorXd> armSamples(n, Eigen::VectorXd(cs->nq()));
    for (auto &s : armSamples)
        cs->sampleUniform(rng, s);
    const Result b = run("ur5 line", cs, welding, armSamples, tolerance, iterations);

    std::cout << "{\"sphere_ours_us\": " << a.ours_us << ", \"sphere_ompl_us\": " << a.ompl_us
              << ", \"sphere_ours_success\": " << a.ours_success << ", \"sphere_ompl_success\": " << a.ompl_success
              << ", \"ur5line_ours_us\": " << b.ours_us << ", \"ur5line_ompl_us\": " << b.ompl_us
              << ", \"ur5line_ours_success\": " << b.ours_success << ", \"ur5line_ompl_success\": " << b.ompl_success
              << ", \"samples\": " << n << "}" << std::endl;
    return 0;
}
