/* bench_stability — thesis Table 2.3: quasi-static stability criteria on the humanoid in front of
 * the stairs (demos/scenes/HumanoidScenes.h), the left sole on the floor and the right sole on the
 * first step (each free to slide on its surface: the placement constraints of Eq. 4.8).
 *
 *   bench_stability [--samples N] [--seed S]        (default 10000 configurations, seed 1)
 *
 * Four columns, the same N random configurations (uniform in the humanoid's configuration space,
 * the pelvis in its bounds with a uniform orientation):
 *   com_center     ComAboveCenter of the eight sole points, with the contacts at level 0;
 *   com_line       ComAboveLine between the two soles (=, ≥, ≥), with the contacts at level 0;
 *   qp             StaticEquilibrium (the frictionless criterion, Eq. 2.6) with the contacts at level 0;
 *   qp_priorities  the contacts at level 0, StaticEquilibrium at level 1 (Sec. 2.3.2).
 * T_eval: the criterion's value and Jacobian at a configuration (forward kinematics included: the
 * workspace is invalidated before each call), mean over the N configurations. T_proj: one
 * Newton-Raphson projection of a configuration onto the contacts and the criterion (default solver
 * settings: tolerance 1e-4, 40 iterations, line search), mean over all N. Success: the solver
 * reports success and an independent re-check holds — every constraint's error within the
 * tolerance, the configuration within its bounds and, for the frictionless columns, the robot
 * statically stable: the forces the criterion found balance gravity (φ f = b, f ≥ 0, re-computed
 * here from the contact points and the centre of mass).
 * Last line: {"com_center_eval_us", "com_center_proj_ms", "com_center_success", … the same for
 * com_line, qp, qp_priorities, "samples"}.
 */
#include "HumanoidScenes.h"
#include "common/BenchmarkTools.h"

#include <ompl_manip/constraints/NewtonRaphsonSolver.h>

#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>

using namespace ompl_manip;
using Clock = std::chrono::steady_clock;

namespace
{
    struct Column
    {
        std::string key, title;
        constraints::DifferentiableFunctionConstPtr criterion;
        constraints::ConstraintSet set;
        bool frictionless{false};
    };

    struct Result
    {
        double evalUs{0.0}, projMs{0.0}, success{0.0}, iterations{0.0};
        std::map<std::string, std::size_t> failures;  ///< by solver status ("rejected": solved, refused by the re-check)
    };

    double seconds(Clock::duration d)
    {
        return std::chrono::duration<double>(d).count();
    }

    /** Independent check of static stability at q: φ computed here, f from the criterion. */
    bool balanced(const demos::HumanoidStairsScene &scene, const std::vector<stability::ContactPoint> &points,
                  const stability::StaticEquilibrium &criterion, const Eigen::VectorXd &q, double tolerance)
    {
        const model::Device &d = *scene.device;
        model::DeviceData data(d);
        d.forwardKinematics(q, data);
        const Eigen::Vector3d G = d.subtreeCenterOfMass(data, scene.pelvis, nullptr);
        constraints::FunctionWorkspace ws;
        const stability::StaticEquilibrium::Forces F = criterion.forces(q, ws);
        if (F.f.size() != static_cast<Eigen::Index>(points.size()) || F.f.minCoeff() < 0.0)
            return false;
        Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            const model::Transform &T = data.linkPoses[static_cast<std::size_t>(points[i].link)];
            const Eigen::Vector3d n = T.R * points[i].normal, P = T.act(points[i].point);
            w.head<3>() += F.f[static_cast<Eigen::Index>(i)] * n;
            w.tail<3>() += F.f[static_cast<Eigen::Index>(i)] * (G - P).cross(n);
        }
        w[2] -= 1.0;
        return w.norm() <= tolerance;
    }

    Result run(const demos::HumanoidStairsScene &scene, const Column &column, const std::vector<Eigen::VectorXd> &samples,
               const std::vector<stability::ContactPoint> &points)
    {
        const model::Device &d = *scene.device;
        auto space = std::shared_ptr<const model::ConfigurationSpace>(scene.device, &d.configurationSpace());
        Result r;
        // T_eval.
        constraints::FunctionWorkspace ws;
        const int m = column.criterion->outputSize();
        Eigen::VectorXd value(m);
        Eigen::MatrixXd J(column.criterion->outputDerivativeSize(), d.nv());
        Clock::duration evalTotal{};
        for (const auto &q : samples)
        {
            ws.invalidate();
            Eigen::Ref<Eigen::MatrixXd> Jr(J);
            const auto t0 = Clock::now();
            column.criterion->compute(q, ws, value, &Jr);
            evalTotal += Clock::now() - t0;
        }
        r.evalUs = 1e6 * seconds(evalTotal) / static_cast<double>(samples.size());
        // T_proj and success.
        constraints::SolverSettings settings;
        constraints::NewtonRaphsonSolver solver(space, column.set, settings);
        const auto *equilibrium = dynamic_cast<const stability::StaticEquilibrium *>(column.criterion.get());
        Clock::duration projTotal{};
        std::size_t ok = 0;
        double iterations = 0.0;
        Eigen::VectorXd q;
        constraints::FunctionWorkspace check;
        for (const auto &s : samples)
        {
            q = s;
            const auto t0 = Clock::now();
            const bool solved = solver.solve(q) == constraints::SolverStatus::Success;
            projTotal += Clock::now() - t0;
            iterations += solver.iterations();
            if (!solved)
            {
                ++r.failures[constraints::solverStatusName(solver.solve(q = s))];
                continue;
            }
            check.invalidate();
            bool good = column.set.isSatisfied(q, check, settings.tolerance) && d.configurationSpace().satisfiesBounds(q);
            if (good && equilibrium != nullptr)
                good = balanced(scene, points, *equilibrium, q, std::max(settings.tolerance, 1e-9));
            ok += good;
            if (!good)
                ++r.failures["rejected"];
        }
        r.projMs = 1e3 * seconds(projTotal) / static_cast<double>(samples.size());
        r.success = static_cast<double>(ok) / static_cast<double>(samples.size());
        r.iterations = iterations / static_cast<double>(samples.size());
        return r;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::size_t samples = 10000;
    unsigned long seed = 1;
    if (!benchmarks::parseSamplesAndSeed(argc, argv, samples, seed))
        return 2;
    const demos::HumanoidStairsScene scene = demos::makeHumanoidStairsScene();
    const model::Device &d = *scene.device;

    // The contacts: the left sole on the floor, the right sole on the first step.
    const affordance::PlacementConstraints left = demos::solePlacement(scene, scene.leftSole, {scene.floorTop});
    const affordance::PlacementConstraints right = demos::solePlacement(scene, scene.rightSole, {scene.step1});
    std::vector<stability::ContactPoint> points = scene.leftPoints;
    points.insert(points.end(), scene.rightPoints.begin(), scene.rightPoints.end());

    auto withContacts = [&](const constraints::ConstraintConstPtr &criterion, unsigned int level) {
        constraints::ConstraintSet set;
        set.add(left.placement, 0);
        set.add(right.placement, 0);
        set.add(criterion, level);
        return set;
    };
    std::vector<Column> columns;
    {
        auto f = std::make_shared<stability::ComAboveCenter>("com above centre", scene.device, scene.pelvis, points);
        columns.push_back({"com_center", "CoM above center", f,
                           withContacts(std::make_shared<constraints::Constraint>(f), 0), false});
    }
    {
        auto f = std::make_shared<stability::ComAboveLine>("com above line", scene.device, scene.pelvis, scene.leftPoints,
                                                           scene.rightPoints);
        auto c = std::make_shared<constraints::Constraint>(f, std::vector<bool>{}, stability::comAboveLineComparisons());
        columns.push_back({"com_line", "CoM above line", f, withContacts(c, 0), false});
    }
    auto qp = std::make_shared<stability::StaticEquilibrium>("static equilibrium", scene.device, scene.pelvis, points);
    columns.push_back({"qp", "QP", qp, withContacts(std::make_shared<constraints::Constraint>(qp), 0), true});
    columns.push_back({"qp_priorities", "QP with priorities", qp,
                       withContacts(std::make_shared<constraints::Constraint>(qp), 1), true});

    ompl::RNG rng;
    rng.setLocalSeed(seed);
    std::vector<Eigen::VectorXd> configurations(samples, Eigen::VectorXd(d.nq()));
    for (auto &q : configurations)
        d.configurationSpace().sampleUniform(rng, q);

    std::cout << "bench_stability: humanoid (nq " << d.nq() << ", nv " << d.nv() << ", " << points.size()
              << " contact points), " << samples << " random configurations, seed " << seed << "\n";
    std::cout << std::left << std::setw(20) << "criterion" << std::right << std::setw(12) << "T_eval (us)"
              << std::setw(14) << "T_proj (ms)" << std::setw(10) << "success" << std::setw(12) << "iterations"
              << "\n";
    std::ostringstream json;
    json << std::setprecision(6) << "{";
    for (const Column &c : columns)
    {
        const Result r = run(scene, c, configurations, points);
        std::cout << std::left << std::setw(20) << c.title << std::right << std::fixed << std::setprecision(2)
                  << std::setw(12) << r.evalUs << std::setw(14) << std::setprecision(3) << r.projMs << std::setw(10)
                  << std::setprecision(3) << r.success << std::setw(12) << std::setprecision(1) << r.iterations;
        for (const auto &f : r.failures)
            std::cout << "  " << f.first << " " << f.second;
        std::cout << "\n";
        json << "\"" << c.key << "_eval_us\": " << r.evalUs << ", \"" << c.key << "_proj_ms\": " << r.projMs << ", \""
             << c.key << "_success\": " << r.success << ", ";
    }
    std::cout << "thesis (HRP-2, Table 2.3): T_eval 345 / 362 / 545 / 545 us, T_proj 3.90 / 2.93 / 9.46 / 10.3 ms, "
                 "success 99 / 99 / 78 / 75 %\n";
    json << "\"samples\": " << samples << "}";
    std::cout << json.str() << std::endl;
    return 0;
}
