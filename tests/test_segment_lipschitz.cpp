/* Tests of the segment Lipschitz constants the continuous projectors certify with (Lemma 2.1):
 *
 *  (a) the SO(3) factors: ‖J_l⁻¹(ω)‖₂ ≤ g(θ) and ‖J_l⁻¹(ω₁) − J_l⁻¹(ω₂)‖₂ ≤ K_D(θ) ‖ω₁ − ω₂‖ on the
 *      ball ‖ω‖ ≤ θ, measured with model::so3LeftJacobianInverse (the solver's own matrix);
 *  (b) Constraint::errorLipschitzOnSegment on real chains (UR5, a 7-DoF arm, a tree with prismatic,
 *      continuous and revolute joints, a planar base, a free-floating object, frames on two
 *      chains), vector-, SO(3)- and SE(3)-valued errors with right-hand sides at every angle: the
 *      change of the error's Jacobian (Constraint::error, checked against finite differences in
 *      test_functions) measured along q ⊕ s v never exceeds K_e · s · ‖v‖, for segments from
 *      1 mrad to more than a radian;
 *  (c) the local constant is certain and tighter: never above the box-wide Appendix-A bound, and
 *      several times below it on short segments;
 *  (d) ConstraintSet::jacobianChangeBound bounds the stacked Jacobian's change and is +∞ where a
 *      segment may reach the logarithm's cut locus (θ = π).
 */
#include "DemoScenes.h"

#include <ompl_manip/constraints/Constraint.h>
#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/model/LieGroup.h>

#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

using namespace ompl_manip;
using namespace ompl_manip::constraints;
using model::ConfigurationSpace;
using model::DeviceBuilder;
using model::DeviceConstPtr;
using model::RootJoint;
using model::Transform;

namespace
{
    using Vec = Eigen::VectorXd;
    using Mat = Eigen::MatrixXd;

    std::string modelDir()
    {
        return std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models";
    }

    Vec randomVector(ompl::RNG &rng, int n)
    {
        Vec v(n);
        for (int i = 0; i < n; ++i)
            v[i] = rng.gaussian01();
        return v;
    }

    Vec dependencyOf(const DifferentiableFunction &f)
    {
        std::vector<bool> mask;
        f.velocityDependency(mask);
        Vec m = Vec::Ones(f.inputDerivativeSize());
        for (std::size_t i = 0; i < mask.size(); ++i)
            m[static_cast<Eigen::Index>(i)] = mask[i] ? 1.0 : 0.0;
        return m;
    }

    Mat errorJacobian(const Constraint &c, const Vec &rhs, FunctionWorkspace &ws, const Vec &q)
    {
        Vec e(c.size());
        Mat J(c.size(), c.function()->inputDerivativeSize());
        Eigen::Ref<Mat> Jref(J);
        c.error(q, rhs, ws, e, &Jref);
        return J;
    }

    struct SegmentStats
    {
        int segments{0};     // segments with a finite constant, measured
        int unbounded{0};    // segments refused (+∞: the cut locus may be reached)
        double worst{0.0};   // max over segments of measured / K (must stay ≤ 1)
        double tightest{0.0};  // max measured / K, the same (for the report)
        std::vector<double> boxOverLocal;  // box-wide K / segment K on the shortest segments
    };

    /* For random q and directions v of several lengths: the largest ‖J_e(q ⊕ s v) − J_e(q)‖_F /
       (s ‖v‖) over s ∈ {1/24, …, 1} against errorLipschitzOnSegment(q, v). The right-hand side is
       f at another random configuration (rotation errors at every angle) or f(q) itself. */
    SegmentStats checkSegments(const Constraint &c, const ConfigurationSpace &space, unsigned long seed,
                               int configurations = 25)
    {
        ompl::RNG rng(seed);
        FunctionWorkspace ws, measureWs;
        const auto &f = *c.function();
        const Vec dependency = dependencyOf(f);
        SegmentStats stats;
        Vec q(space.nq()), other(space.nq()), qs(space.nq()), rhs(f.outputSize());
        for (int i = 0; i < configurations; ++i)
        {
            space.sampleUniform(rng, q);
            if (i % 3 == 0)
                f.compute(q, measureWs, rhs, nullptr);  // the error is 0 at q
            else
            {
                space.sampleUniform(rng, other);
                f.compute(other, measureWs, rhs, nullptr);
            }
            const Mat J0 = errorJacobian(c, rhs, measureWs, q);
            for (double length : {1e-3, 1e-2, 0.05, 0.2, 0.6, 1.5})
            {
                Vec v = randomVector(rng, space.nv());
                v *= length / v.cwiseProduct(dependency).norm();
                const double speed = v.cwiseProduct(dependency).norm();
                const double K = c.errorLipschitzOnSegment(q, v, speed, rhs, ws);
                EXPECT_FALSE(std::isnan(K)) << f.name();
                EXPECT_GE(K, 0.0) << f.name();
                if (std::isnan(K) || K < 0.0)
                    continue;
                if (std::isinf(K))
                {
                    ++stats.unbounded;
                    continue;
                }
                double measured = 0.0;
                for (int k = 1; k <= 24; ++k)
                {
                    const double s = k / 24.0;
                    space.integrate(q, s * v, qs);
                    measured = std::max(measured, (errorJacobian(c, rhs, measureWs, qs) - J0).norm() / (s * speed));
                }
                ++stats.segments;
                stats.worst = std::max(stats.worst, measured / K);
                EXPECT_LE(measured, K * (1.0 + 1e-9) + 1e-9)
                    << f.name() << ": segment of length " << length << " from configuration " << i;
                if (length == 1e-3 && f.hasFlatError() && f.lipschitzConstant() > 0.0)
                    stats.boxOverLocal.push_back(f.lipschitzConstant() / K);
            }
        }
        stats.tightest = stats.worst;
        return stats;
    }

    void report(const std::string &what, const SegmentStats &s)
    {
        double median = 0.0;
        if (!s.boxOverLocal.empty())
        {
            std::vector<double> r = s.boxOverLocal;
            std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
            median = r[r.size() / 2];
        }
        std::printf("[ segment K ] %s: %d segments, %d refused (cut locus), max measured/K = %.3f, "
                    "median box/segment K on 1 mrad = %.2f\n",
                    what.c_str(), s.segments, s.unbounded, s.worst, median);
    }

    /* UR5 + a free-floating box + the planar arm on a planar base, with a gripper and a handle. */
    struct Scene
    {
        DeviceConstPtr device;
        int gripper, handle, forearm, planarTip, box;
    };

    const Scene &scene()
    {
        static const Scene s = [] {
            Scene s;
            DeviceBuilder b;
            b.addUrdfModel("ur5", modelDir() + "/ur5.urdf",
                           RootJoint::fixed(Transform::fromXyzRpy({0.1, -0.2, 0.7}, {0.1, -0.2, 0.3})));
            b.addUrdfModel("box", modelDir() + "/box.urdf",
                           RootJoint::floating(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1.5, 1, 2)));
            b.addUrdfModel("planar3", modelDir() + "/planar3.urdf",
                           RootJoint::planar(Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2)));
            s.gripper = b.addFrame("ur5/gripper", "ur5/gripper_link", demos::ur5GripperPlacement());
            s.handle = b.addFrame("box/handle", "box/base_link", Transform::fromXyzRpy({0.3, 0.0, 0.1}, {0.5, -0.3, 1.0}));
            s.device = b.build();
            const auto &d = *s.device;
            s.forearm = d.frameIndex("ur5/forearm_link");
            s.box = d.frameIndex("box/base_link");
            const auto &frames = d.frames();
            s.planarTip = -1;
            for (std::size_t f = 0; f < frames.size(); ++f)
                if (frames[f].name.rfind("planar3/", 0) == 0)
                    s.planarTip = static_cast<int>(f);  // the last link of the planar arm
            return s;
        }();
        return s;
    }
}  // namespace

// ==================================================================== (a) SO(3) factors

TEST(SegmentLipschitz, LeftJacobianInverseNormAndLipschitzBounds)
{
    ompl::RNG rng(3);
    for (double theta : {1e-6, 1e-3, 0.05, 0.5, 1.0, 2.0, 2.8, 3.1, M_PI - 1e-6})
    {
        const double g = model::so3LeftJacobianInverseNormBound(theta);
        const double kd = model::so3LeftJacobianInverseLipschitz(theta);
        double worstNorm = 0.0, worstLipschitz = 0.0;
        for (int i = 0; i < 400; ++i)
        {
            Eigen::Vector3d a = Eigen::Vector3d(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
            Eigen::Vector3d b = Eigen::Vector3d(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
            a *= rng.uniformReal(0.0, theta) / a.norm();
            b *= rng.uniformReal(0.0, theta) / b.norm();
            if (i % 4 == 0)  // close pairs: the derivative itself
                b = a + 1e-5 * theta * Eigen::Vector3d(rng.gaussian01(), rng.gaussian01(), rng.gaussian01()),
                b *= std::min(1.0, theta / b.norm());
            const Eigen::Matrix3d Ja = model::so3LeftJacobianInverse(a), Jb = model::so3LeftJacobianInverse(b);
            const Eigen::JacobiSVD<Eigen::Matrix3d> svd(Ja);
            worstNorm = std::max(worstNorm, svd.singularValues()[0] / g);
            if ((a - b).norm() > 1e-9)  // below, rounding dominates the difference
            {
                const double change = Eigen::JacobiSVD<Eigen::Matrix3d>(Jb - Ja).singularValues()[0];
                worstLipschitz = std::max(worstLipschitz, change / ((a - b).norm() * kd));
            }
        }
        EXPECT_LE(worstNorm, 1.0 + 1e-9) << "theta " << theta;
        EXPECT_LE(worstLipschitz, 1.0 + 1e-6) << "theta " << theta;
        EXPECT_GT(worstNorm, 0.9) << "theta " << theta;  // the norm bound is exact along the ball's border
    }
    // By hand at θ = π (h = π/2, cot h = 0): g = π/2; b = u/t² with u = 1 − h cot h = 1, and
    // b' = du/t² − 2u/t³ with du = ½(h csc² h − cot h) = π/4; K_D = ½ + b' π² + 2 b π.
    const double t = M_PI;
    const double bPi = 1.0 / (t * t), dbPi = (M_PI / 4.0) / (t * t) - 2.0 / (t * t * t);
    EXPECT_NEAR(model::so3LeftJacobianInverseNormBound(t - 1e-12), M_PI / 2.0, 1e-9);
    EXPECT_NEAR(model::so3LeftJacobianInverseLipschitz(t - 1e-12), 0.5 + dbPi * t * t + 2.0 * bPi * t, 1e-9);
    EXPECT_TRUE(std::isinf(model::so3LeftJacobianInverseNormBound(2.0 * M_PI)));
}

// ==================================================================== (b), (c) frame functions

TEST(SegmentLipschitz, Ur5GripperInTheWorld)
{
    const Scene &s = scene();
    const auto &space = s.device->configurationSpace();
    const auto position = std::make_shared<RelativePosition>("gripper position", s.device, -1, s.gripper);
    const auto pose = std::make_shared<RelativeTransformation>("gripper pose", s.device, -1, s.gripper);
    const auto orientation = std::make_shared<RelativeOrientation>("gripper orientation", s.device, -1, s.gripper);
    const SegmentStats p = checkSegments(Constraint(position), space, 11);
    const SegmentStats t = checkSegments(Constraint(pose), space, 12);
    const SegmentStats o = checkSegments(Constraint(orientation), space, 13);
    report("UR5 gripper position (R^3)", p);
    report("UR5 gripper pose (SE(3))", t);
    report("UR5 gripper orientation (SO(3))", o);
    EXPECT_GT(p.segments + t.segments + o.segments, 300);
    EXPECT_GT(p.worst, 0.02);  // the measure measures something
    ASSERT_FALSE(p.boxOverLocal.empty());
    // Certain and tighter: the local constant never exceeds the box-wide one (checked per segment
    // below), and on short segments it is well below it.
    double smallest = std::numeric_limits<double>::infinity();
    for (double r : p.boxOverLocal)
        smallest = std::min(smallest, r);
    EXPECT_GE(smallest, 1.0 - 1e-12);
    std::vector<double> r = p.boxOverLocal;
    std::sort(r.begin(), r.end());
    EXPECT_GT(r[r.size() / 2], 1.2);
}

TEST(SegmentLipschitz, TwoChainsFloatingObjectAndPlanarBase)
{
    const Scene &s = scene();
    const auto &space = s.device->configurationSpace();
    // Grasp-like: the handle of the free-floating box in the gripper (two chains, SE(3)).
    checkSegments(Constraint(std::make_shared<RelativeTransformation>("handle in gripper", s.device, s.gripper, s.handle)),
                  space, 21);
    // The gripper in the forearm (the inverted part of a chain), and the forearm in the box.
    checkSegments(Constraint(std::make_shared<RelativeTransformation>("gripper in forearm", s.device, s.forearm, s.gripper)),
                  space, 22);
    checkSegments(Constraint(std::make_shared<RelativePosition>("forearm in box", s.device, s.box, s.forearm)), space, 23);
    // The planar arm on its planar base; its tip relative to the box handle.
    ASSERT_GE(s.planarTip, 0);
    checkSegments(Constraint(std::make_shared<RelativePosition>("planar tip", s.device, -1, s.planarTip)), space, 24);
    const SegmentStats t = checkSegments(
        Constraint(std::make_shared<RelativeTransformation>("planar tip in handle", s.device, s.handle, s.planarTip)),
        space, 25);
    report("planar tip in the box handle (SE(3), two chains, planar + free joints)", t);
    EXPECT_GT(t.segments, 50);
    // A locked free joint: the Jacobian of f is constant (K_f = 0), the error's is not (its log).
    int boxJoint = -1;
    for (std::size_t j = 0; j < s.device->joints().size(); ++j)
        if (s.device->joints()[j].type == model::JointType::Floating)
            boxJoint = static_cast<int>(j);
    ASSERT_GE(boxJoint, 0);
    const auto locked = std::make_shared<LockedJoint>("box locked", s.device, boxJoint);
    EXPECT_EQ(locked->lipschitzConstant(), 0.0);
    const SegmentStats l = checkSegments(Constraint(locked), space, 26);
    report("locked free joint (R^3 x SO(3))", l);
    EXPECT_GT(l.worst, 0.01);  // the log term is real: a zero constant would fail above
}

TEST(SegmentLipschitz, TreeWithPrismaticContinuousAndRevoluteJoints)
{
    DeviceBuilder b;
    b.addUrdfModel("tree", std::string(OMPL_MANIP_SOURCE_DIR) + "/tests/data/checker_tree.urdf",
                   RootJoint::floating(Eigen::Vector3d::Constant(-1.0), Eigen::Vector3d::Constant(1.0)));
    const DeviceConstPtr d = b.build();
    const auto &space = d->configurationSpace();
    const auto &frames = d->frames();
    int checked = 0;
    for (std::size_t f = 0; f < frames.size(); ++f)
    {
        const auto &name = frames[f].name;
        if (name.rfind("tree/", 0) != 0)
            continue;
        checkSegments(Constraint(std::make_shared<RelativeTransformation>(name, d, -1, static_cast<int>(f))), space,
                      100 + f, 10);
        ++checked;
    }
    EXPECT_GE(checked, 3);
}

TEST(SegmentLipschitz, Arm7Tool)
{
    DeviceBuilder b;
    b.addUrdfModel("arm7", modelDir() + "/arm7.urdf");
    const DeviceConstPtr d = b.build();
    const SegmentStats s = checkSegments(
        Constraint(std::make_shared<RelativeTransformation>("arm7 tool0", d, -1, d->frameIndex("arm7/tool0"))),
        d->configurationSpace(), 31);
    report("arm7 tool0 pose (SE(3))", s);
}

TEST(SegmentLipschitz, UnfoldingArmNeedsTheGrowthOfTheDistances)
{
    // Two unit-axis revolute joints 0.5 m apart, the tip 0.5 m beyond the second. Folded (q₂ = π −
    // 0.01) the joint centres are 0.5 m and 0.005 m from the tip: L(q) = 0.5. Unfolding (v = −q₂)
    // moves the first centre 1 m from the tip, and the Hessian grows with it: a constant computed
    // with the distances at q alone (Appendix A with L = 0.5) is exceeded along the segment; the
    // segment constant (Grönwall growth of L) is not.
    const std::string urdf = R"(<?xml version="1.0"?>
<robot name="fold">
  <link name="base"/><link name="l1"/><link name="l2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3.14159" upper="3.14159" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3.14159" upper="3.14159" effort="1" velocity="1"/></joint>
</robot>)";
    DeviceBuilder b;
    b.addUrdfModelFromString("fold", urdf);
    const int tip = b.addFrame("fold/tip", "fold/l2", Transform(Eigen::Matrix3d::Identity(), {0.5, 0.0, 0.0}));
    const DeviceConstPtr d = b.build();
    const auto &space = d->configurationSpace();
    const Constraint c(std::make_shared<RelativePosition>("tip", d, -1, tip));
    Vec q(2), v(2), qs(2);
    q << 0.0, M_PI - 0.01;
    v << 0.0, -(M_PI - 0.01);
    FunctionWorkspace ws;
    const Vec rhs = c.function()->value(q);
    const double K = c.errorLipschitzOnSegment(q, v, v.norm(), rhs, ws);
    const Mat J0 = errorJacobian(c, rhs, ws, q);
    double measured = 0.0;
    for (int k = 1; k <= 64; ++k)
    {
        space.integrate(q, (k / 64.0) * v, qs);
        measured = std::max(measured, (errorJacobian(c, rhs, ws, qs) - J0).norm() / ((k / 64.0) * v.norm()));
    }
    std::printf("[ segment K ] unfolding arm: measured %.4f, segment K %.4f\n", measured, K);
    EXPECT_LE(measured, K);

    // The distance bound itself: the first centre ends 1 m from the tip (0.5 m at q).
    const auto &f = static_cast<const RelativePosition &>(*c.function());
    const double L = f.segmentDistanceBound(f.framePairChain(-1, tip), q, v, ws);
    model::DeviceData data(*d);
    double farthest = 0.0;
    for (int k = 0; k <= 64; ++k)
    {
        space.integrate(q, (k / 64.0) * v, qs);
        d->forwardKinematics(qs, data);
        for (const auto &link : {"fold/l1", "fold/l2"})
            farthest = std::max(farthest, (data.framePoses[d->frameIndex(link)].p - data.framePoses[tip].p).norm());
    }
    EXPECT_NEAR(farthest, 1.0, 1e-3);
    EXPECT_GE(L, farthest);
}

TEST(SegmentLipschitz, DistanceBoundHoldsAlongSegments)
{
    // Measured by forward kinematics along q ⊕ s v: the largest distance from the origin of a
    // child link of a rotating joint that moves B relative to A (it supports one frame, not both)
    // to B's origin never exceeds segmentDistanceBound, for frame pairs on one and on two chains.
    const Scene &s = scene();
    const auto &d = *s.device;
    const auto &space = d.configurationSpace();
    const std::vector<std::pair<int, int>> pairs = {
        {-1, s.gripper}, {s.forearm, s.gripper}, {s.gripper, s.handle}, {s.handle, s.planarTip}, {s.box, s.forearm}};
    ompl::RNG rng(61);
    FunctionWorkspace ws;
    model::DeviceData data(d);
    Vec q(space.nq()), qs(space.nq());
    double tightest = 0.0;
    for (const auto &pair : pairs)
    {
        const RelativePosition f("pair", s.device, pair.first, pair.second);
        const auto chain = f.framePairChain(pair.first, pair.second);
        const auto supports = [&](int frame, int joint) {
            if (frame < 0)
                return false;
            const auto &sj = d.links()[d.frames()[frame].link].supportJoints;
            return std::find(sj.begin(), sj.end(), joint) != sj.end();
        };
        for (int n = 0; n < 20; ++n)
        {
            space.sampleUniform(rng, q);
            Vec v = randomVector(rng, space.nv()) * std::pow(10.0, rng.uniformReal(-2.5, 0.0));
            if (n % 4 == 0)
            {
                // Translations only (the free box moves, nothing turns): the distances still change.
                Vec t = Vec::Zero(space.nv());
                for (const auto &joint : d.joints())
                    if (joint.type == model::JointType::Floating)
                        t.segment<3>(joint.iv) = v.segment<3>(joint.iv) * 3.0;
                v = t;
            }
            const double L = f.segmentDistanceBound(chain, q, v, ws);
            double farthest = 0.0;
            for (int k = 0; k <= 32; ++k)
            {
                space.integrate(q, (k / 32.0) * v, qs);
                d.forwardKinematics(qs, data);
                for (std::size_t j = 0; j < d.joints().size(); ++j)
                {
                    const auto &joint = d.joints()[j];
                    if (joint.type == model::JointType::Fixed || joint.type == model::JointType::Prismatic ||
                        supports(pair.first, static_cast<int>(j)) == supports(pair.second, static_cast<int>(j)))
                        continue;
                    farthest = std::max(farthest, (data.linkPoses[joint.childLink].p - data.framePoses[pair.second].p).norm());
                }
            }
            EXPECT_GE(L, farthest * (1 - 1e-12)) << "pair " << pair.first << " -> " << pair.second << ", sample " << n;
            tightest = std::max(tightest, farthest / L);
        }
    }
    EXPECT_GT(tightest, 0.5);  // the bound is not vacuous
}

TEST(SegmentLipschitz, DirectionalBoundPerCoordinate)
{
    // One coordinate at a time (v = ε e_k): the function's own segment constant bounds
    // ‖∂J/∂q_k‖_F, for every joint type and for frames on one and on two chains. The directional
    // bound is nearly exact here for the planar arm (parallel axes): a missing term shows.
    DeviceBuilder b;
    b.addUrdfModel("planar3", modelDir() + "/planar3.urdf", RootJoint::planar(Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2)));
    b.addUrdfModel("tree", std::string(OMPL_MANIP_SOURCE_DIR) + "/tests/data/checker_tree.urdf",
                   RootJoint::floating(Eigen::Vector3d::Constant(-1.0), Eigen::Vector3d::Constant(1.0)));
    b.addUrdfModel("ur5", modelDir() + "/ur5.urdf");
    const int g = b.addFrame("ur5/gripper", "ur5/gripper_link", demos::ur5GripperPlacement());
    const DeviceConstPtr d = b.build();
    const auto &space = d->configurationSpace();
    std::vector<std::shared_ptr<DifferentiableFunction>> functions;
    for (std::size_t f = 0; f < d->frames().size(); ++f)
    {
        const std::string &name = d->frames()[f].name;
        if (name.rfind("planar3/", 0) == 0 || name.rfind("tree/", 0) == 0)
        {
            functions.push_back(std::make_shared<RelativeTransformation>(name, d, -1, static_cast<int>(f)));
            functions.push_back(std::make_shared<RelativePosition>(name + " position", d, -1, static_cast<int>(f)));
            functions.push_back(std::make_shared<RelativeTransformation>(name + " in gripper", d, g, static_cast<int>(f)));
        }
    }
    ompl::RNG rng(71);
    FunctionWorkspace ws, measureWs;
    Vec q(space.nq()), qs(space.nq());
    double tightest = 0.0;
    const double eps = 1e-5;
    for (const auto &f : functions)
        for (int n = 0; n < 4; ++n)
        {
            space.sampleUniform(rng, q);
            Mat J0(f->outputDerivativeSize(), space.nv()), J1 = J0;
            Eigen::Ref<Mat> J0ref(J0), J1ref(J1);
            Vec value(f->outputSize());
            f->compute(q, measureWs, value, &J0ref);
            for (int k = 0; k < space.nv(); ++k)
            {
                const Vec v = eps * Vec::Unit(space.nv(), k);
                const double K = f->segmentLipschitzConstant(q, v, ws);
                space.integrate(q, v, qs);
                f->compute(qs, measureWs, value, &J1ref);
                const double measured = (J1 - J0).norm() / eps;
                EXPECT_LE(measured, K * (1 + 1e-4) + 1e-6) << f->name() << ", coordinate " << k << ", sample " << n;
                if (K > 0.0)
                    tightest = std::max(tightest, measured / K);
            }
        }
    std::printf("[ segment K ] per coordinate: max measured/K = %.3f\n", tightest);
    EXPECT_GT(tightest, 0.9);  // nearly exact somewhere
}

// ==================================================================== (d) the set

TEST(SegmentLipschitz, SetBoundsTheStackedChangeAndRefusesTheCutLocus)
{
    const Scene &s = scene();
    const auto &space = s.device->configurationSpace();
    ConstraintSet set;
    const auto pose = std::make_shared<RelativeTransformation>("handle in gripper", s.device, s.gripper, s.handle);
    const auto tip = std::make_shared<RelativePosition>("planar tip", s.device, -1, s.planarTip);
    const std::size_t i = set.add(std::make_shared<Constraint>(pose), 0);
    set.add(std::make_shared<Constraint>(tip), 1);
    EXPECT_TRUE(set.lipschitzIsBound());
    EXPECT_TRUE(set.lipschitzIsKnown());
    ompl::RNG rng(41);
    FunctionWorkspace ws, measureWs;
    Vec q(space.nq()), other(space.nq()), qs(space.nq());
    Vec e(set.rows());
    Mat J0(set.rows(), space.nv()), J(set.rows(), space.nv());
    int measured = 0;
    for (int n = 0; n < 30; ++n)
    {
        space.sampleUniform(rng, q);
        space.sampleUniform(rng, other);
        set.setRightHandSide(i, pose->value(other));
        Eigen::Ref<Mat> J0ref(J0);
        set.error(q, measureWs, e, &J0ref);
        Vec v = randomVector(rng, space.nv()) * rng.uniformReal(0.001, 0.1);
        const double bound = set.jacobianChangeBound(q, v, ws);
        ASSERT_GE(bound, 0.0);
        if (std::isinf(bound))
            continue;
        for (int k = 1; k <= 12; ++k)
        {
            space.integrate(q, (k / 12.0) * v, qs);
            Eigen::Ref<Mat> Jref(J);
            set.error(qs, measureWs, e, &Jref);
            EXPECT_LE((J - J0).norm(), bound * (1 + 1e-9) + 1e-12) << "sample " << n << " s = " << k / 12.0;
        }
        ++measured;
    }
    EXPECT_GT(measured, 15);

    // A right-hand side at π − 0.01 from the value at q: the segment may cross the cut locus.
    space.sampleUniform(rng, q);
    const Vec value = pose->value(q);
    Vec rhs = value;
    const Eigen::Quaterniond qv(value[6], value[3], value[4], value[5]);
    const Eigen::Quaterniond turned = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI - 0.01, Eigen::Vector3d::UnitX())) * qv;
    rhs.tail<4>() = turned.coeffs();
    set.setRightHandSide(i, rhs);
    const Vec v = randomVector(rng, space.nv()) * 0.1;
    EXPECT_TRUE(std::isinf(set.jacobianChangeBound(q, v, ws)));
    // The same step with the error near 0 is certified.
    set.setRightHandSide(i, value);
    EXPECT_TRUE(std::isfinite(set.jacobianChangeBound(q, v, ws)));
}
