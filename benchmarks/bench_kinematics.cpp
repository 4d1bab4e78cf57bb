/* bench_kinematics — cost of the foundation's hot paths on the UR5-like arm.
 *
 *   bench_kinematics [--samples N] [--seed S]
 *
 * 1. Forward kinematics of every frame plus the 6×nv Jacobian of the gripper
 *    frame, at N random arm configurations.
 * 2. isValid (bounds, FK, every collision pair through FCL) for the arm on the
 *    table, a pillar, and a box held in the gripper, at N random arm
 *    configurations (the box follows the gripper).
 * Each call is timed alone (steady_clock); the medians are reported.
 * Last line: {"fk_jacobian_ns": …, "collision_check_ns": …, …}
 */
#include "DemoScenes.h"
#include "common/BenchmarkTools.h"

#include <ompl_manip/collision/CollisionChecker.h>

#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <vector>

using namespace ompl_manip;
using Clock = std::chrono::steady_clock;

int main(int argc, char **argv)
{
    std::size_t samples = 100000;
    unsigned long seed = 42;
    if (!benchmarks::parseSamplesAndSeed(argc, argv, samples, seed))
        return 2;
    ompl::RNG::setSeed(seed);
    ompl::RNG rng;

    // 1. FK + Jacobian on the arm alone (the table and pillar are fixed: no degrees of freedom).
    auto scene = demos::makeUr5TableScene(true);
    const auto &device = *scene.device;
    const auto &cs = device.configurationSpace();
    const int armComponents = 6;
    auto sampleArm = [&](Eigen::VectorXd &q) {
        // Joints within ±π (the arm's working range, the URDF allows ±2π).
        for (int c = 0; c < armComponents; ++c)
            q[cs.component(c).iq] = rng.uniformReal(-3.14159, 3.14159);
    };

    std::vector<Eigen::VectorXd> configurations(samples, scene.start);
    for (auto &q : configurations)
    {
        sampleArm(q);
        demos::placeBoxInGripper(scene, q);
    }

    model::DeviceData data(device);
    Eigen::MatrixXd J(6, device.nv());
    std::vector<double> fkTimes(samples);
    double checksum = 0.0;
    for (std::size_t i = 0; i < samples; ++i)
    {
        const auto t0 = Clock::now();
        device.forwardKinematics(configurations[i], data);
        device.frameJacobian(data, scene.gripperFrame, J);
        const auto t1 = Clock::now();
        fkTimes[i] = std::chrono::duration<double, std::nano>(t1 - t0).count();
        checksum += J(0, 0) + data.framePoses[scene.gripperFrame].p.x();
    }

    // 2. Collision checks.
    collision::CollisionChecker checker(scene.collision);
    std::vector<double> checkTimes(samples), validTimes;
    std::size_t valid = 0;
    for (std::size_t i = 0; i < samples; ++i)
    {
        const auto t0 = Clock::now();
        const bool ok = checker.isValid(configurations[i]);
        const auto t1 = Clock::now();
        checkTimes[i] = std::chrono::duration<double, std::nano>(t1 - t0).count();
        valid += ok;
        if (ok)
            validTimes.push_back(checkTimes[i]);  // collision-free: every pair was examined
    }

    const double fk = benchmarks::median(fkTimes), cc = benchmarks::median(checkTimes);
    const double ccValid = validTimes.empty() ? 0.0 : benchmarks::median(validTimes);
    std::cout << "UR5-like arm, " << samples << " random configurations (seed " << seed << ")\n";
    std::cout << "  FK (" << device.frames().size() << " frames) + gripper Jacobian: median " << fk << " ns, p90 "
              << benchmarks::percentile(fkTimes, 0.9) << " ns\n";
    std::cout << "  isValid (" << scene.collision->geometries().size() << " geometries, "
              << scene.collision->pairs().size() << " pairs): median " << cc << " ns, p90 "
              << benchmarks::percentile(checkTimes, 0.9) << " ns; " << valid << " valid ("
              << 100.0 * valid / samples << " %), " << double(checker.narrowPhaseTests()) / samples
              << " narrow-phase tests per check\n";
    std::cout << "  isValid on the collision-free configurations only: median " << ccValid << " ns\n";
    std::cout << "  (checksum " << checksum << ")\n";
    std::cout << "{\"fk_jacobian_ns\": " << fk << ", \"collision_check_ns\": " << cc
              << ", \"collision_check_free_ns\": " << ccValid << ", \"valid_fraction\": " << double(valid) / samples << ", \"samples\": " << samples << "}"
              << std::endl;
    return 0;
}
