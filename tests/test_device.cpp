/* Tests of model/Device.h and the URDF loader:
 *  (a) frame, point and centre-of-mass Jacobians against central finite differences taken
 *      through ConfigurationSpace::integrate, for a mixed tree attached by every root type
 *      and for every joint type alone; forward kinematics against hand-built poses;
 *  (b) forward kinematics of demos/models/ur5.urdf against the UR5 standard DH product;
 *  (c) bad input: every error names the file and the element, and leaves the device unchanged. */
#include "ompl_manip/model/Device.h"

#include <ompl/util/RandomNumbers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <boost/math/constants/constants.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

using namespace ompl_manip::model;
using testing::HasSubstr;

namespace
{
    constexpr double pi = boost::math::constants::pi<double>();
    constexpr double kStep = 1e-6;    // finite-difference step
    constexpr double kRelTol = 1e-6;  // ‖J - J_fd‖ ≤ kRelTol · max(1, ‖J‖)

    using Vec = Eigen::VectorXd;
    using Mat = Eigen::MatrixXd;

    Eigen::Matrix3d Rx(double a)
    {
        return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
    }
    Eigen::Matrix3d Ry(double a)
    {
        return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
    }
    Eigen::Matrix3d Rz(double a)
    {
        return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
    Eigen::Matrix3d Raxis(const Eigen::Vector3d &axis, double a)
    {
        return Eigen::AngleAxisd(a, axis.normalized()).toRotationMatrix();
    }
    Transform xyzRpy(double x, double y, double z, double r, double p, double yaw)
    {
        return Transform(Rz(yaw) * Ry(p) * Rx(r), Eigen::Vector3d(x, y, z));
    }

    ::testing::AssertionResult samePose(const Transform &a, const Transform &b, double tol)
    {
        const double e = std::max((a.R - b.R).cwiseAbs().maxCoeff(), (a.p - b.p).cwiseAbs().maxCoeff());
        if (e <= tol)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "poses differ by " << e << "\nR =\n"
                                             << a.R << "\np = " << a.p.transpose() << "\nexpected R =\n"
                                             << b.R << "\np = " << b.p.transpose();
    }

    double relErr(const Mat &J, const Mat &Jfd)
    {
        return (J - Jfd).norm() / std::max(1.0, J.norm());
    }

    /* ---------------------------------------------------------------- the mixed tree
       base ─ j_rev (revolute, axis 0 1 1) ─ l_rev ─ j_cont (continuous, axis x) ─ l_cont
            ─ j_fix (fixed) ─ l_fix ─ j_pris (prismatic, oblique axis) ─ l_pris
       base ─ j_branch (continuous, axis -z) ─ l_branch ─ j_tip (fixed) ─ l_tip (massless)
       Inertial origins have rotations (which must not move the COM). */
    const char *const kMixedUrdf = R"(<?xml version="1.0"?>
<robot name="mixed">
  <link name="base">
    <inertial><origin xyz="0.01 0.02 0.03" rpy="0.5 0 0"/><mass value="2.0"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="j_rev" type="revolute">
    <parent link="base"/><child link="l_rev"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.5"/>
    <axis xyz="0 1 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <link name="l_rev">
    <inertial><origin xyz="0.05 -0.1 0.2" rpy="0.4 0.1 0"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
    <collision><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
  </link>
  <joint name="j_cont" type="continuous">
    <parent link="l_rev"/><child link="l_cont"/>
    <origin xyz="0.3 0 -0.1" rpy="0 0.7 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l_cont">
    <inertial><origin xyz="0.1 0.1 0"/><mass value="0.8"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j_fix" type="fixed">
    <parent link="l_cont"/><child link="l_fix"/>
    <origin xyz="0 0.2 0.1" rpy="1.0 0 0.3"/>
  </joint>
  <link name="l_fix">
    <inertial><origin xyz="0 0 0.05"/><mass value="0.3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j_pris" type="prismatic">
    <parent link="l_fix"/><child link="l_pris"/>
    <origin xyz="0.1 0 0" rpy="0 0 -0.4"/>
    <axis xyz="0.3 -0.5 0.8"/>
    <limit lower="-0.5" upper="0.7" effort="1" velocity="1"/>
  </joint>
  <link name="l_pris">
    <inertial><origin xyz="0.02 0 -0.03"/><mass value="0.6"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j_branch" type="continuous">
    <parent link="base"/><child link="l_branch"/>
    <origin xyz="-0.2 0.1 0" rpy="0 0 1.2"/>
    <axis xyz="0 0 -1"/>
  </joint>
  <link name="l_branch">
    <inertial><origin xyz="0.3 0 0"/><mass value="0.4"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j_tip" type="fixed">
    <parent link="l_branch"/><child link="l_tip"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_tip"/>
</robot>
)";

    struct MassSpec
    {
        double mass;
        Eigen::Vector3d com;
    };
    /* The inertials of kMixedUrdf, written out again (an independent copy for the COM check). */
    const std::map<std::string, MassSpec> &mixedMasses()
    {
        static const std::map<std::string, MassSpec> m = {
            {"base", {2.0, Eigen::Vector3d(0.01, 0.02, 0.03)}},  {"l_rev", {1.5, Eigen::Vector3d(0.05, -0.1, 0.2)}},
            {"l_cont", {0.8, Eigen::Vector3d(0.1, 0.1, 0.0)}},   {"l_fix", {0.3, Eigen::Vector3d(0.0, 0.0, 0.05)}},
            {"l_pris", {0.6, Eigen::Vector3d(0.02, 0.0, -0.03)}}, {"l_branch", {0.4, Eigen::Vector3d(0.3, 0.0, 0.0)}},
            {"l_tip", {0.0, Eigen::Vector3d::Zero()}}};
        return m;
    }
    const char *const kMixedModels[] = {"fixedArm", "planarArm", "floatArm"};

    /* Three copies of the mixed tree, one per root type, and extra frames. */
    DeviceConstPtr makeMixedDevice()
    {
        DeviceBuilder d;
        d.addUrdfModelFromString("fixedArm", kMixedUrdf, RootJoint::fixed(xyzRpy(0.5, -0.3, 0.2, 0.1, 0.2, 0.3)),
                                 ".", "mixed.urdf");
        d.addUrdfModelFromString(
            "planarArm", kMixedUrdf,
            RootJoint::planar(Eigen::Vector2d(-1.0, -2.0), Eigen::Vector2d(1.5, 0.5), xyzRpy(0, 1, 0.4, 0.6, -0.3, 1.0)),
            ".", "mixed.urdf");
        d.addUrdfModelFromString("floatArm", kMixedUrdf,
                                 RootJoint::floating(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 2, 3),
                                                     xyzRpy(-0.4, 0.0, 1.0, -0.2, 0.9, 2.0)),
                                 ".", "mixed.urdf");
        d.addFrame("fixedArm/tool", "fixedArm/l_pris", xyzRpy(0.1, 0.2, -0.3, 0.4, -0.5, 0.6));
        d.addFrame("floatArm/grip", "floatArm/l_tip", xyzRpy(0.0, 0.05, 0.1, pi / 2, 0, 0));
        d.addFrame("planarArm/handle", "planarArm/base", xyzRpy(0.3, 0, 0, 0, 0, -1.0));
        d.addFrame("marker", "world", xyzRpy(1, 2, 3, 0, 0, 0.5));
        return d.build();
    }

    Vec randomConfiguration(const Device &d, ompl::RNG &rng)
    {
        Vec q(d.nq());
        d.configurationSpace().sampleUniform(rng, q);
        return q;
    }

    /* Central finite differences through integrate of every frame pose, every link point and the
       COM: column k from q ⊕ h e_k and q ⊕ -h e_k. */
    struct FiniteDifferences
    {
        std::vector<Mat> frames;  // 6 × nv each
        std::vector<Mat> points;  // 3 × nv each (one point per link)
        Mat com;                  // 3 × nv
    };

    FiniteDifferences finiteDifferences(const Device &d, const Vec &q, const std::vector<Eigen::Vector3d> &points,
                                        bool withCom)
    {
        const int nv = d.nv();
        const ConfigurationSpace &s = d.configurationSpace();
        FiniteDifferences fd;
        fd.frames.assign(d.frames().size(), Mat::Zero(6, nv));
        fd.points.assign(d.links().size(), Mat::Zero(3, nv));
        fd.com = Mat::Zero(3, nv);
        DeviceData plus(d), minus(d);
        Vec qp(d.nq()), qm(d.nq());
        for (int k = 0; k < nv; ++k)
        {
            Vec e = Vec::Zero(nv);
            e[k] = kStep;
            s.integrate(q, e, qp);
            s.integrate(q, -e, qm);
            d.forwardKinematics(qp, plus);
            d.forwardKinematics(qm, minus);
            for (std::size_t f = 0; f < d.frames().size(); ++f)
            {
                const Transform &a = plus.framePoses[f], &b = minus.framePoses[f];
                fd.frames[f].block<3, 1>(0, k) = (a.p - b.p) / (2.0 * kStep);
                fd.frames[f].block<3, 1>(3, k) = so3Log(a.R * b.R.transpose()) / (2.0 * kStep);
            }
            for (std::size_t l = 0; l < d.links().size(); ++l)
                fd.points[l].col(k) =
                    (plus.linkPoses[l].act(points[l]) - minus.linkPoses[l].act(points[l])) / (2.0 * kStep);
            if (withCom)
            {
                d.centerOfMass(plus, false);
                d.centerOfMass(minus, false);
                fd.com.col(k) = (plus.com - minus.com) / (2.0 * kStep);
            }
        }
        return fd;
    }

    /* Every Jacobian of the device against finite differences at `count` random configurations.
       Returns the number of Jacobian columns that were not identically zero (so that a test can
       make sure it exercised something). */
    int checkAllJacobians(const Device &d, int count, std::uint_fast32_t seed)
    {
        ompl::RNG rng(seed);
        const int nv = d.nv();
        const bool withCom = d.totalMass() > 0.0;
        std::vector<Eigen::Vector3d> points;
        for (std::size_t l = 0; l < d.links().size(); ++l)
            points.emplace_back(rng.uniformReal(-0.5, 0.5), rng.uniformReal(-0.5, 0.5), rng.uniformReal(-0.5, 0.5));
        DeviceData data(d);
        Mat J(6, nv), Jp(3, nv);
        int nonZero = 0;
        for (int i = 0; i < count; ++i)
        {
            const Vec q = randomConfiguration(d, rng);
            d.forwardKinematics(q, data);
            const FiniteDifferences fd = finiteDifferences(d, q, points, withCom);
            for (std::size_t f = 0; f < d.frames().size(); ++f)
            {
                d.frameJacobian(data, static_cast<int>(f), J);
                EXPECT_LE(relErr(J, fd.frames[f]), kRelTol)
                    << "frame '" << d.frames()[f].name << "', configuration " << q.transpose() << "\nJ =\n"
                    << J << "\nJ_fd =\n"
                    << fd.frames[f];
                for (int k = 0; k < nv; ++k)
                    nonZero += J.col(k).norm() > 0.0;
            }
            for (std::size_t l = 0; l < d.links().size(); ++l)
            {
                d.pointJacobian(data, static_cast<int>(l), points[l], Jp);
                EXPECT_LE(relErr(Jp, fd.points[l]), kRelTol) << "point of link '" << d.links()[l].name << "'";
            }
            if (withCom)
            {
                d.centerOfMass(data, true);
                EXPECT_LE(relErr(data.comJacobian, fd.com), kRelTol)
                    << "COM Jacobian\nJ =\n"
                    << data.comJacobian << "\nJ_fd =\n"
                    << fd.com;
                // The COM Jacobian is the mass-weighted sum of the links' COM point Jacobians.
                Mat sum = Mat::Zero(3, nv);
                for (std::size_t l = 0; l < d.links().size(); ++l)
                {
                    d.pointJacobian(data, static_cast<int>(l), d.links()[l].com, Jp);
                    sum += d.links()[l].mass * Jp;
                }
                EXPECT_LE(relErr(data.comJacobian, sum / d.totalMass()), 1e-12);
            }
        }
        return nonZero;
    }

    std::string modelPath(const std::string &file)
    {
        return std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/" + file;
    }

    /* A URDF with one joint of the given type between "base" and "child". */
    std::string singleJointUrdf(const std::string &type, const std::string &jointBody)
    {
        return R"(<robot name="one">
  <link name="base"><inertial><origin xyz="0.1 0 0"/><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="child"><inertial><origin xyz="0.2 -0.3 0.4" rpy="0.3 0.2 0.1"/><mass value="2"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j" type=")" +
               type + R"(">
    <parent link="base"/><child link="child"/>
    )" + jointBody +
               R"(
  </joint>
</robot>)";
    }

    std::string writeTempFile(const std::string &name, const std::string &content)
    {
        // The pid keeps concurrent runs (ctest -j, other build trees) apart.
        const std::string path = ::testing::TempDir() + std::to_string(getpid()) + "_" + name;
        std::ofstream out(path);
        out << content;
        return path;
    }

    /* Runs f, expects a std::exception, returns its message ("" and a failure if none). */
    template <typename F>
    std::string errorMessage(F &&f)
    {
        try
        {
            f();
        }
        catch (const std::exception &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "no exception thrown";
        return "";
    }

    struct DeviceShape
    {
        int nq, nv;
        std::size_t links, joints, frames, models;
        double mass;
        explicit DeviceShape(const Device &d)
          : nq(d.nq())
          , nv(d.nv())
          , links(d.links().size())
          , joints(d.joints().size())
          , frames(d.frames().size())
          , models(d.models().size())
          , mass(d.totalMass())
        {
        }
        bool operator==(const DeviceShape &o) const
        {
            return nq == o.nq && nv == o.nv && links == o.links && joints == o.joints && frames == o.frames &&
                   models == o.models && mass == o.mass;
        }
    };
    std::ostream &operator<<(std::ostream &os, const DeviceShape &s)
    {
        return os << "{nq " << s.nq << ", nv " << s.nv << ", links " << s.links << ", joints " << s.joints
                  << ", frames " << s.frames << ", models " << s.models << ", mass " << s.mass << "}";
    }
}  // namespace

/* ======================================================================== (a) mixed tree */

TEST(DeviceMixedTree, Structure)
{
    const DeviceConstPtr device = makeMixedDevice();
    const Device &d = *device;
    // Per copy: nq = 1 (rev) + 2 (cont) + 1 (pris) + 2 (branch), nv = 4; roots add 0, (4, 3), (7, 6).
    EXPECT_EQ(d.nq(), 3 * 6 + 4 + 7);
    EXPECT_EQ(d.nv(), 3 * 4 + 3 + 6);
    EXPECT_EQ(d.links().size(), 1u + 3 * 7);
    EXPECT_EQ(d.joints().size(), 3u * 7);  // 6 URDF joints + the root joint, per copy
    EXPECT_EQ(d.frames().size(), 1u + 3 * 7 + 4);
    EXPECT_EQ(d.models(), (std::vector<std::string>{"fixedArm", "planarArm", "floatArm"}));
    EXPECT_NEAR(d.totalMass(), 3 * 5.6, 1e-12);

    const Joint &rev = d.joints()[d.jointIndex("planarArm/j_rev")];
    EXPECT_EQ(rev.type, JointType::Revolute);
    EXPECT_LE((rev.axis - Eigen::Vector3d(0, 1, 1).normalized()).norm(), 1e-15);
    const Component &c = d.configurationSpace().component(rev.component);
    EXPECT_EQ(c.type, ComponentType::RealVector);
    EXPECT_EQ(c.lower[0], -2.0);
    EXPECT_EQ(c.upper[0], 2.0);
    EXPECT_EQ(d.joints()[d.jointIndex("fixedArm/j_cont")].type, JointType::Continuous);
    EXPECT_EQ(d.configurationSpace().component(d.joints()[d.jointIndex("fixedArm/j_cont")].component).type,
              ComponentType::SO2);
    EXPECT_EQ(d.joints()[d.jointIndex("fixedArm/j_pris")].type, JointType::Prismatic);
    EXPECT_EQ(d.joints()[d.jointIndex("fixedArm/j_fix")].type, JointType::Fixed);
    EXPECT_EQ(d.joints()[d.jointIndex("fixedArm/j_fix")].nv, 0);
    EXPECT_EQ(d.joints()[d.jointIndex("fixedArm/root_joint")].type, JointType::Fixed);
    EXPECT_EQ(d.joints()[d.jointIndex("planarArm/root_joint")].type, JointType::Planar);
    EXPECT_EQ(d.joints()[d.jointIndex("floatArm/root_joint")].type, JointType::Floating);
    const Component &root = d.configurationSpace().component(d.joints()[d.jointIndex("floatArm/root_joint")].component);
    EXPECT_EQ(root.type, ComponentType::SE3);
    EXPECT_EQ(root.lower, Eigen::Vector3d(-1, -1, 0));
    EXPECT_EQ(root.upper, Eigen::Vector3d(1, 2, 3));
    const Component &proot =
        d.configurationSpace().component(d.joints()[d.jointIndex("planarArm/root_joint")].component);
    EXPECT_EQ(proot.type, ComponentType::Planar);
    EXPECT_EQ(proot.lower, Eigen::Vector2d(-1.0, -2.0));
    EXPECT_EQ(proot.upper, Eigen::Vector2d(1.5, 0.5));

    // Support joints and rigid attachment.
    EXPECT_TRUE(d.isStatic(d.linkIndex("fixedArm/base")));
    EXPECT_FALSE(d.isStatic(d.linkIndex("planarArm/base")));
    EXPECT_TRUE(d.rigidlyAttached(d.linkIndex("fixedArm/l_cont"), d.linkIndex("fixedArm/l_fix")));
    EXPECT_FALSE(d.rigidlyAttached(d.linkIndex("fixedArm/l_rev"), d.linkIndex("fixedArm/l_cont")));
    EXPECT_TRUE(d.rigidlyAttached(d.linkIndex("world"), d.linkIndex("fixedArm/base")));
    EXPECT_EQ(d.links()[d.linkIndex("floatArm/l_pris")].supportJoints.size(), 4u);  // root, rev, cont, pris
    EXPECT_EQ(d.links()[d.linkIndex("floatArm/l_tip")].supportJoints.size(), 2u);   // root, branch
    EXPECT_EQ(d.findLink("fixedArm/nope"), -1);
    EXPECT_THROW(d.frameIndex("nope"), std::invalid_argument);
    EXPECT_EQ(d.frames()[d.frameIndex("fixedArm/tool")].link, d.linkIndex("fixedArm/l_pris"));
    // The inertial origin's rotation does not move the COM; it rotates the inertia.
    const Link &base = d.links()[d.linkIndex("fixedArm/base")];
    EXPECT_LE((base.com - Eigen::Vector3d(0.01, 0.02, 0.03)).norm(), 1e-15);
    EXPECT_EQ(d.links()[d.linkIndex("fixedArm/l_rev")].collisions.size(), 1u);
}

TEST(DeviceMixedTree, ForwardKinematicsByHand)
{
    // Compose the URDF transforms by hand for fixedArm and check a few link poses.
    const DeviceConstPtr device = makeMixedDevice();
    const Device &d = *device;
    const double qr = 0.7, qc = -2.2, qp = 0.35, qb = 1.3;
    const Vec q = d.configuration({{"fixedArm/j_rev", qr},
                                   {"fixedArm/j_cont", qc},
                                   {"fixedArm/j_pris", qp},
                                   {"fixedArm/j_branch", qb}});
    DeviceData data(d);
    d.forwardKinematics(q, data);
    const Transform root = xyzRpy(0.5, -0.3, 0.2, 0.1, 0.2, 0.3);
    const Transform lRev = root * xyzRpy(0.1, 0.2, 0.3, 0.3, -0.2, 0.5) *
                           Transform(Raxis(Eigen::Vector3d(0, 1, 1), qr), Eigen::Vector3d::Zero());
    const Transform lCont = lRev * xyzRpy(0.3, 0, -0.1, 0, 0.7, 0) * Transform(Rx(qc), Eigen::Vector3d::Zero());
    const Transform lFix = lCont * xyzRpy(0, 0.2, 0.1, 1.0, 0, 0.3);
    const Transform lPris = lFix * xyzRpy(0.1, 0, 0, 0, 0, -0.4) *
                            Transform(Eigen::Matrix3d::Identity(), qp * Eigen::Vector3d(0.3, -0.5, 0.8).normalized());
    const Transform lTip = root * xyzRpy(-0.2, 0.1, 0, 0, 0, 1.2) * Transform(Rz(-qb), Eigen::Vector3d::Zero()) *
                           xyzRpy(0.4, 0, 0, 0, 0, 0);
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("fixedArm/base")], root, 1e-15));
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("fixedArm/l_rev")], lRev, 1e-14));
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("fixedArm/l_cont")], lCont, 1e-14));
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("fixedArm/l_fix")], lFix, 1e-14));
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("fixedArm/l_pris")], lPris, 1e-14));
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("fixedArm/l_tip")], lTip, 1e-14));
    EXPECT_TRUE(samePose(data.framePoses[d.frameIndex("fixedArm/tool")],
                         lPris * xyzRpy(0.1, 0.2, -0.3, 0.4, -0.5, 0.6), 1e-14));
    EXPECT_TRUE(samePose(data.framePoses[d.frameIndex("marker")], xyzRpy(1, 2, 3, 0, 0, 0.5), 1e-15));
    // Link frames are frames too, with the identity placement.
    EXPECT_TRUE(samePose(data.framePoses[d.frameIndex("fixedArm/l_cont")],
                         data.linkPoses[d.linkIndex("fixedArm/l_cont")], 1e-15));
    EXPECT_TRUE(samePose(data.linkPoses[0], Transform(), 0.0));
}

TEST(DeviceMixedTree, RootJointsByHand)
{
    const DeviceConstPtr device = makeMixedDevice();
    const Device &d = *device;
    Vec q = d.configurationSpace().neutral();
    // planarArm root: (x, y, cos θ, sin θ); floatArm root: (x, y, z, qx, qy, qz, qw).
    const Joint &pj = d.joints()[d.jointIndex("planarArm/root_joint")];
    const Joint &fj = d.joints()[d.jointIndex("floatArm/root_joint")];
    const double th = 2.5;
    q.segment<4>(pj.iq) << 0.7, -1.1, std::cos(th), std::sin(th);
    const Eigen::Quaterniond rot(Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, -2, 0.5).normalized()));
    q.segment<7>(fj.iq) << 0.3, 1.4, 2.2, rot.x(), rot.y(), rot.z(), rot.w();
    DeviceData data(d);
    d.forwardKinematics(q, data);
    const Transform planarPose = xyzRpy(0, 1, 0.4, 0.6, -0.3, 1.0) * Transform(Rz(th), Eigen::Vector3d(0.7, -1.1, 0));
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("planarArm/base")], planarPose, 1e-14));
    const Transform floatPose =
        xyzRpy(-0.4, 0.0, 1.0, -0.2, 0.9, 2.0) * Transform(rot.toRotationMatrix(), Eigen::Vector3d(0.3, 1.4, 2.2));
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("floatArm/base")], floatPose, 1e-14));
    // The neutral of a root is its pose (zero translation clamped into [-1, 1] x [-1, 2] x [0, 3]).
    d.forwardKinematics(d.configurationSpace().neutral(), data);
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("floatArm/base")], xyzRpy(-0.4, 0.0, 1.0, -0.2, 0.9, 2.0), 1e-15));
}

TEST(DeviceMixedTree, JacobiansMatchFiniteDifferences)
{
    const DeviceConstPtr device = makeMixedDevice();
    const Device &d = *device;
    const int nonZero = checkAllJacobians(d, 100, 31);
    EXPECT_GT(nonZero, 100 * 50);  // most frames move with several degrees of freedom
}

TEST(DeviceMixedTree, CenterOfMassIsTheMassWeightedMean)
{
    const DeviceConstPtr device = makeMixedDevice();
    const Device &d = *device;
    ompl::RNG rng(32);
    DeviceData data(d);
    double M = 0.0;
    for (const auto &kv : mixedMasses())
        M += 3.0 * kv.second.mass;  // three copies
    EXPECT_NEAR(M, 16.8, 1e-12);
    EXPECT_NEAR(d.totalMass(), M, 1e-12);
    for (int i = 0; i < 100; ++i)
    {
        const Vec q = randomConfiguration(d, rng);
        d.forwardKinematics(q, data);
        d.centerOfMass(data, i % 2 == 0);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (const char *model : kMixedModels)
            for (const auto &kv : mixedMasses())
                sum += kv.second.mass *
                       data.linkPoses[d.linkIndex(std::string(model) + "/" + kv.first)].act(kv.second.com);
        EXPECT_LE((data.com - sum / M).norm(), 1e-14);
    }
}

TEST(DeviceMixedTree, ConfigurationByJointName)
{
    const DeviceConstPtr device = makeMixedDevice();
    const Device &d = *device;
    const Vec q = d.configuration({{"planarArm/j_rev", 0.25}, {"floatArm/j_branch", -1.0}});
    const Vec n = d.configurationSpace().neutral();
    const Joint &rev = d.joints()[d.jointIndex("planarArm/j_rev")];
    const Joint &br = d.joints()[d.jointIndex("floatArm/j_branch")];
    EXPECT_EQ(q[rev.iq], 0.25);
    EXPECT_NEAR(q[br.iq], std::cos(-1.0), 1e-16);
    EXPECT_NEAR(q[br.iq + 1], std::sin(-1.0), 1e-16);
    Vec masked = q;
    masked[rev.iq] = n[rev.iq];
    masked.segment<2>(br.iq) = n.segment<2>(br.iq);
    EXPECT_EQ(masked, n);
    EXPECT_THAT(errorMessage([&] { d.configuration({{"planarArm/nope", 1.0}}); }), HasSubstr("planarArm/nope"));
    EXPECT_THAT(errorMessage([&] { d.configuration({{"planarArm/root_joint", 1.0}}); }),
                HasSubstr("planarArm/root_joint"));
}

TEST(DeviceMixedTree, DataFitsTheDevice)
{
    // The device cannot change once built: its data always fits; only a configuration can be wrong.
    const DeviceConstPtr device = makeMixedDevice();
    const Device &d = *device;
    DeviceData data(d);
    EXPECT_EQ(data.linkPoses.size(), d.links().size());
    EXPECT_EQ(data.jointFrames.size(), d.joints().size());
    EXPECT_EQ(data.framePoses.size(), d.frames().size());
    EXPECT_THROW(d.forwardKinematics(Vec::Zero(d.nq() - 1), data), std::invalid_argument);
    EXPECT_NO_THROW(d.forwardKinematics(d.configurationSpace().neutral(), data));
}

/* ======================================================================== (a) each joint type alone */

namespace
{
    /* Jacobians of the device (every frame, link point and COM) at 100 configurations, and
       the pose of link "m/child" at q against `expected`. */
    void checkSingle(const Device &d, const Vec &q, const Transform &expected)
    {
        DeviceData data(d);
        d.forwardKinematics(q, data);
        EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("m/child")], expected, 1e-14));
        // COM by hand: base (1 kg at (0.1, 0, 0)), child (2 kg at (0.2, -0.3, 0.4)).
        d.centerOfMass(data);
        const Eigen::Vector3d com = (1.0 * data.linkPoses[d.linkIndex("m/base")].act(Eigen::Vector3d(0.1, 0, 0)) +
                                     2.0 * expected.act(Eigen::Vector3d(0.2, -0.3, 0.4))) /
                                    3.0;
        EXPECT_LE((data.com - com).norm(), 1e-14);
        checkAllJacobians(d, 100, 41);
    }
}  // namespace

TEST(DeviceSingleJoint, Revolute)
{
    DeviceBuilder b;
    b.addUrdfModelFromString("m", singleJointUrdf("revolute", R"(<origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/><limit lower="-1" upper="1.5" effort="1" velocity="1"/>)"));
    const DeviceConstPtr device = b.build();
    const Device &d = *device;
    ASSERT_EQ(d.nq(), 1);
    ASSERT_EQ(d.nv(), 1);
    EXPECT_EQ(d.configurationSpace().component(0).lower[0], -1.0);
    EXPECT_EQ(d.configurationSpace().component(0).upper[0], 1.5);
    Vec q(1);
    q << 0.5;
    checkSingle(d, q, Transform(Rz(pi / 2) * Rx(0.5), Eigen::Vector3d(1, 0, 0)));
    // Child point (0, 1, 0) at θ = π/2: Rz(π/2) Rx(π/2) (0, 1, 0) = Rz(π/2) (0, 0, 1) → (1, 0, 1).
    DeviceData data(d);
    q << pi / 2;
    d.forwardKinematics(q, data);
    EXPECT_LE((data.linkPoses[d.linkIndex("m/child")].act(Eigen::Vector3d(0, 1, 0)) - Eigen::Vector3d(1, 0, 1)).norm(),
              1e-15);
    // The Jacobian of that point: ω = world x-axis rotated by Rz(π/2) = +y, v = ω × (x - p) = y × (0, 0, 1).
    Mat J(3, 1);
    d.pointJacobian(data, d.linkIndex("m/child"), Eigen::Vector3d(0, 1, 0), J);
    EXPECT_LE((J.col(0) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);
}

TEST(DeviceSingleJoint, Continuous)
{
    DeviceBuilder b;
    b.addUrdfModelFromString("m", singleJointUrdf("continuous", R"(<origin xyz="0 0.5 0" rpy="0.4 0 0"/>
    <axis xyz="0 3 4"/>)"));
    const DeviceConstPtr device = b.build();
    const Device &d = *device;
    ASSERT_EQ(d.nq(), 2);
    ASSERT_EQ(d.nv(), 1);
    EXPECT_EQ(d.configurationSpace().component(0).type, ComponentType::SO2);
    const Vec q = d.configuration({{"m/j", 2.9}});
    checkSingle(d, q, Transform(Rx(0.4) * Raxis(Eigen::Vector3d(0, 3, 4), 2.9), Eigen::Vector3d(0, 0.5, 0)));
}

TEST(DeviceSingleJoint, Prismatic)
{
    DeviceBuilder b;
    b.addUrdfModelFromString("m", singleJointUrdf("prismatic", R"(<origin xyz="0 0 1" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 2 0"/><limit lower="-0.2" upper="0.4" effort="1" velocity="1"/>)"));
    const DeviceConstPtr device = b.build();
    const Device &d = *device;
    ASSERT_EQ(d.nq(), 1);
    ASSERT_EQ(d.nv(), 1);
    Vec q(1);
    q << 0.3;
    // Along the joint frame's y (the axis is normalised), which is the world -x after Rz(π/2).
    checkSingle(d, q, Transform(Rz(pi / 2), Eigen::Vector3d(-0.3, 0, 1)));
}

TEST(DeviceSingleJoint, Fixed)
{
    DeviceBuilder b;
    b.addUrdfModelFromString("m", singleJointUrdf("fixed", R"(<origin xyz="0.1 0.2 0.3" rpy="0.3 0.2 0.1"/>)"));
    const DeviceConstPtr device = b.build();
    const Device &d = *device;
    EXPECT_EQ(d.nq(), 0);
    EXPECT_EQ(d.nv(), 0);
    EXPECT_TRUE(d.isStatic(d.linkIndex("m/child")));
    EXPECT_TRUE(d.rigidlyAttached(d.linkIndex("m/child"), d.linkIndex("m/base")));
    DeviceData data(d);
    d.forwardKinematics(Vec(0), data);
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("m/child")], xyzRpy(0.1, 0.2, 0.3, 0.3, 0.2, 0.1), 1e-15));
    d.centerOfMass(data);
    EXPECT_EQ(data.comJacobian.cols(), 0);
}

TEST(DeviceSingleJoint, UrdfPlanar)
{
    DeviceBuilder b;
    b.addUrdfModelFromString("m", singleJointUrdf("planar", R"(<origin xyz="0 0 0.5" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>)"));
    const DeviceConstPtr device = b.build();
    const Device &d = *device;
    ASSERT_EQ(d.nq(), 4);
    ASSERT_EQ(d.nv(), 3);
    EXPECT_EQ(d.configurationSpace().component(0).type, ComponentType::Planar);
    Vec q(4);
    q << 0.2, -0.4, std::cos(-2.0), std::sin(-2.0);
    // In the joint frame's x-y plane, which is the world x-z plane after Rx(π/2): y → z.
    checkSingle(d, q, Transform(Rx(pi / 2) * Rz(-2.0), Eigen::Vector3d(0.2, 0, 0.5 - 0.4)));
}

TEST(DeviceSingleJoint, UrdfFloating)
{
    DeviceBuilder b;
    b.addUrdfModelFromString("m", singleJointUrdf("floating", R"(<origin xyz="1 2 3" rpy="0 0 -0.5"/>)"));
    const DeviceConstPtr device = b.build();
    const Device &d = *device;
    ASSERT_EQ(d.nq(), 7);
    ASSERT_EQ(d.nv(), 6);
    EXPECT_EQ(d.configurationSpace().component(0).type, ComponentType::SE3);
    const Eigen::Quaterniond r(Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.2, 0.3, -1).normalized()));
    Vec q(7);
    q << 0.5, -0.25, 1.0, r.x(), r.y(), r.z(), r.w();
    checkSingle(d, q,
                Transform(Rz(-0.5) * r.toRotationMatrix(),
                          Eigen::Vector3d(1, 2, 3) + Rz(-0.5) * Eigen::Vector3d(0.5, -0.25, 1.0)));
}

TEST(DeviceSingleJoint, RootPlanar)
{
    DeviceBuilder b;
    b.addUrdfModelFromString("m", singleJointUrdf("fixed", R"(<origin xyz="0.3 0 0"/>)"),
                             RootJoint::planar(Eigen::Vector2d(-3, -3), Eigen::Vector2d(3, 3),
                                               xyzRpy(0, 0, 1, 0, pi / 2, 0)));
    const DeviceConstPtr device = b.build();
    const Device &d = *device;
    ASSERT_EQ(d.nq(), 4);
    ASSERT_EQ(d.nv(), 3);
    Vec q(4);
    q << 1.0, 2.0, std::cos(0.3), std::sin(0.3);
    // Root pose Ry(π/2) at z = 1: the plane's x is world -z, its y is world y.
    const Transform base(Ry(pi / 2) * Rz(0.3), Eigen::Vector3d(0, 2, 0));
    checkSingle(d, q, base * xyzRpy(0.3, 0, 0, 0, 0, 0));
}

TEST(DeviceSingleJoint, RootFloating)
{
    DeviceBuilder b;
    b.addUrdfModelFromString("m", singleJointUrdf("fixed", R"(<origin xyz="0 0.3 0"/>)"),
                             RootJoint::floating(Eigen::Vector3d(-3, -3, -3), Eigen::Vector3d(3, 3, 3),
                                                 xyzRpy(0.5, 0, 0, 0, 0, pi / 2)));
    const DeviceConstPtr device = b.build();
    const Device &d = *device;
    ASSERT_EQ(d.nq(), 7);
    ASSERT_EQ(d.nv(), 6);
    const Eigen::Quaterniond r(Eigen::AngleAxisd(3.0, Eigen::Vector3d(1, 1, 0).normalized()));
    Vec q(7);
    q << -1.0, 0.5, 2.0, r.x(), r.y(), r.z(), r.w();
    // Translation in the root frame's axes (Rz(π/2): x → y, y → -x), rotation about the base origin.
    const Transform base(Rz(pi / 2) * r.toRotationMatrix(), Eigen::Vector3d(0.5 - 0.5, -1.0, 2.0));
    checkSingle(d, q, base * xyzRpy(0, 0.3, 0, 0, 0, 0));
}

TEST(DeviceSingleJoint, UrdfWorldRootLink)
{
    // A URDF whose root link is "world" is attached to the device's world, through the root pose.
    const std::string urdf = R"(<robot name="w">
  <link name="world"/>
  <link name="arm"><inertial><mass value="1.5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j" type="revolute"><parent link="world"/><child link="arm"/>
    <origin xyz="0 0 1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
    DeviceBuilder b;
    b.addUrdfModelFromString("m", urdf, RootJoint::fixed(xyzRpy(5, 0, 0, 0, 0, 0)));
    const DeviceConstPtr device = b.build();
    const Device &d = *device;
    EXPECT_EQ(d.links().size(), 2u);  // world and m/arm
    EXPECT_EQ(d.nq(), 1);
    DeviceData data(d);
    Vec q(1);
    q << 0.5;
    d.forwardKinematics(q, data);
    EXPECT_TRUE(samePose(data.linkPoses[d.linkIndex("m/arm")], Transform(Rz(0.5), Eigen::Vector3d(5, 0, 1)), 1e-15));
    checkAllJacobians(d, 20, 42);
    DeviceBuilder e;
    EXPECT_THAT(errorMessage([&] {
                    e.addUrdfModelFromString("m", urdf, RootJoint::floating(Eigen::Vector3d::Zero(),
                                                                            Eigen::Vector3d::Ones()),
                                             ".", "world_root.urdf");
                }),
                HasSubstr("world_root.urdf"));
    EXPECT_EQ(e.device().links().size(), 1u);
    EXPECT_TRUE(e.device().models().empty());
}

/* ======================================================================== (b) UR5 against DH */

namespace
{
    /* UR5 standard DH: A_i = Rz(θi) Tz(d_i) Tx(a_i) Rx(α_i). */
    Transform dhProduct(const std::array<double, 6> &theta)
    {
        const double d[6] = {0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
        const double a[6] = {0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
        const double alpha[6] = {pi / 2, 0.0, 0.0, pi / 2, -pi / 2, 0.0};
        Transform T;
        for (int i = 0; i < 6; ++i)
        {
            const Transform rz(Rz(theta[i]), Eigen::Vector3d::Zero());
            const Transform tz(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, d[i]));
            const Transform tx(Eigen::Matrix3d::Identity(), Eigen::Vector3d(a[i], 0, 0));
            const Transform rx(Rx(alpha[i]), Eigen::Vector3d::Zero());
            T = T * rz * tz * tx * rx;
        }
        return T;
    }

    const char *const kUr5Joints[6] = {"ur5/shoulder_pan_joint", "ur5/shoulder_lift_joint", "ur5/elbow_joint",
                                       "ur5/wrist_1_joint",      "ur5/wrist_2_joint",       "ur5/wrist_3_joint"};

    Vec ur5Configuration(const Device &d, const std::array<double, 6> &theta)
    {
        std::map<std::string, double> values;
        for (int i = 0; i < 6; ++i)
            values[kUr5Joints[i]] = theta[i];
        return d.configuration(values);
    }

    /* tool0 relative to base_link. */
    Transform ur5Tool(const Device &d, DeviceData &data, const std::array<double, 6> &theta)
    {
        d.forwardKinematics(ur5Configuration(d, theta), data);
        return data.framePoses[d.frameIndex("ur5/base_link")].inverse() * data.framePoses[d.frameIndex("ur5/tool0")];
    }

    DeviceConstPtr makeUr5()
    {
        DeviceBuilder d;
        // Mounted away from the world origin, so that "relative to base_link" matters.
        d.addUrdfModel("ur5", modelPath("ur5.urdf"), RootJoint::fixed(xyzRpy(0.4, -0.2, 0.75, 0.0, 0.1, 0.8)));
        return d.build();
    }
}  // namespace

TEST(DeviceUr5, LoadsAsSixRevoluteJoints)
{
    const DeviceConstPtr device = makeUr5();
    const Device &d = *device;
    EXPECT_EQ(d.nq(), 6);
    EXPECT_EQ(d.nv(), 6);
    for (const char *name : kUr5Joints)
        EXPECT_EQ(d.joints()[d.jointIndex(name)].type, JointType::Revolute) << name;
    // Masses from the table at the top of ur5.urdf: base 4.0, six links, gripper 0.5.
    EXPECT_NEAR(d.totalMass(), 4.0 + 3.7 + 8.393 + 2.275 + 1.219 + 1.219 + 0.1879 + 0.5, 1e-12);
    EXPECT_TRUE(d.rigidlyAttached(d.linkIndex("ur5/tool0"), d.linkIndex("ur5/wrist_3_link")));
}

TEST(DeviceUr5, ForwardKinematicsMatchesDH)
{
    const DeviceConstPtr device = makeUr5();
    const Device &d = *device;
    DeviceData data(d);
    const std::vector<std::array<double, 6>> configs = {{0, 0, 0, 0, 0, 0},
                                                        {0.3, -1.2, 1.8, -0.4, 2.1, -2.9},
                                                        {-2.5, 0.7, -2.8, 3.0, -1.1, 0.6},
                                                        {1.0, 2.0, -1.5, 5.5, -4.0, 6.0}};
    for (const auto &theta : configs)
        EXPECT_TRUE(samePose(ur5Tool(d, data, theta), dhProduct(theta), 1e-12))
            << "theta = " << Eigen::Map<const Eigen::Matrix<double, 6, 1>>(theta.data()).transpose();
    // And at random configurations within the limits.
    ompl::RNG rng(51);
    for (int i = 0; i < 50; ++i)
    {
        Vec q(6);
        d.configurationSpace().sampleUniform(rng, q);
        std::array<double, 6> theta;
        for (int k = 0; k < 6; ++k)
            theta[k] = q[d.joints()[d.jointIndex(kUr5Joints[k])].iq];
        EXPECT_TRUE(samePose(ur5Tool(d, data, theta), dhProduct(theta), 1e-12));
    }
}

TEST(DeviceUr5, ToolPoseByHand)
{
    const DeviceConstPtr device = makeUr5();
    const Device &d = *device;
    DeviceData data(d);
    // θ = 0: A1..A6 reduce to Tz(d1) Rx(π/2) Tx(a2) Tx(a3) Tz(d4) Rx(π/2) Tz(d5) Rx(-π/2) Tz(d6):
    // x = a2 + a3, y = -(d4 + d6) (z of frames 1-3 is base -y, of frame 5 again -y),
    // z = d1 - d5 (z of frame 4 is base -z); orientation Rx(π/2): tool0 +z along base -y.
    const Transform zero = ur5Tool(d, data, {0, 0, 0, 0, 0, 0});
    EXPECT_NEAR(zero.p.x(), -0.81725, 1e-12);
    EXPECT_NEAR(zero.p.y(), -0.19145, 1e-12);
    EXPECT_NEAR(zero.p.z(), -0.005491, 1e-12);
    Eigen::Matrix3d R;
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    EXPECT_LE((zero.R - R).cwiseAbs().maxCoeff(), 1e-12);

    // "Ready" pose θ = (0, -π/2, π/2, -π/2, -π/2, 0): upper arm up (z = d1 - a2), forearm back
    // along x (a3), wrist 2 offset d4 along -y, wrist 3 offset d5 along -x, flange d6 down:
    // p = (a3 - d5, -d4, d1 - a2 - d6) = (-0.4869, -0.10915, 0.431859); x_tool = +y, y_tool = +x, z_tool = -z.
    const Transform ready = ur5Tool(d, data, {0, -pi / 2, pi / 2, -pi / 2, -pi / 2, 0});
    EXPECT_NEAR(ready.p.x(), -0.4869, 1e-12);
    EXPECT_NEAR(ready.p.y(), -0.10915, 1e-12);
    EXPECT_NEAR(ready.p.z(), 0.431859, 1e-12);
    R << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    EXPECT_LE((ready.R - R).cwiseAbs().maxCoeff(), 1e-12);

    // Shoulder pan by π/2 from zero: the stretched arm turns from -x to -y, its -y offset to +x.
    const Transform pan = ur5Tool(d, data, {pi / 2, 0, 0, 0, 0, 0});
    EXPECT_NEAR(pan.p.x(), 0.19145, 1e-12);
    EXPECT_NEAR(pan.p.y(), -0.81725, 1e-12);
    EXPECT_NEAR(pan.p.z(), -0.005491, 1e-12);
}

TEST(DeviceUr5, JacobiansMatchFiniteDifferences)
{
    const DeviceConstPtr device = makeUr5();
    const Device &d = *device;
    EXPECT_GT(checkAllJacobians(d, 30, 52), 0);
}

/* ======================================================================== (c) bad input */

namespace
{
    const char *const kGoodSmall = R"(<robot name="ok">
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"/>
  <joint name="ja" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

    /* A device with one good model, to check that failures leave it unchanged. */
    DeviceBuilder makeBaseDevice()
    {
        DeviceBuilder d;
        d.addUrdfModelFromString("good", kGoodSmall, RootJoint::floating(-Eigen::Vector3d::Ones(),
                                                                         Eigen::Vector3d::Ones()));
        return d;
    }

    /* Tries to add `urdf` as model "bad" from a file of that name; expects an error naming the
       file and every one of `needles`; checks that the device did not change and still works. */
    void expectRejectedFile(const std::string &fileName, const std::string &urdf,
                            const std::vector<std::string> &needles, const RootJoint &root = RootJoint())
    {
        SCOPED_TRACE(fileName);
        DeviceBuilder b = makeBaseDevice();
        const Device &d = b.device();
        const DeviceShape before(d);
        DeviceData data(d);
        const std::string path = writeTempFile(fileName, urdf);
        const std::string msg = errorMessage([&] { b.addUrdfModel("bad", path, root); });
        std::remove(path.c_str());
        EXPECT_THAT(msg, HasSubstr(path));
        EXPECT_THAT(msg, HasSubstr("'bad'"));
        for (const auto &n : needles)
            EXPECT_THAT(msg, HasSubstr(n));
        EXPECT_EQ(DeviceShape(d), before);
        EXPECT_EQ(d.findLink("bad/a"), -1);
        EXPECT_EQ(d.findJoint("bad/root_joint"), -1);
        // The old workspace still fits and the name "bad" is free again.
        EXPECT_NO_THROW(d.forwardKinematics(d.configurationSpace().neutral(), data));
        EXPECT_NO_THROW(b.addUrdfModelFromString("bad", kGoodSmall));
        EXPECT_EQ(d.nq(), before.nq + 1);
    }
}  // namespace

TEST(DeviceBadInput, MissingFile)
{
    DeviceBuilder b = makeBaseDevice();
    const Device &d = b.device();
    const DeviceShape before(d);
    const std::string path = ::testing::TempDir() + "no_such_dir/missing.urdf";
    const std::string msg = errorMessage([&] { b.addUrdfModel("m", path); });
    EXPECT_THAT(msg, HasSubstr(path));
    EXPECT_THAT(msg, HasSubstr("cannot open"));
    EXPECT_EQ(DeviceShape(d), before);
}

TEST(DeviceBadInput, MalformedXmlNamesTheLine)
{
    // An attribute without a value on line 4.
    expectRejectedFile("malformed.urdf",
                       "<?xml version=\"1.0\"?>\n<robot name=\"x\">\n  <link name=\"a\"/>\n  <link name=\"b\" mass/>\n"
                       "</robot>\n",
                       {"malformed XML", "line 4"});
    // A closing tag that does not match: tinyxml2 reports the line of the element left open (3).
    expectRejectedFile("mismatched.urdf",
                       "<?xml version=\"1.0\"?>\n<robot name=\"x\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n",
                       {"malformed XML", "line 3"});
    DeviceBuilder d;
    EXPECT_THAT(errorMessage([&] { d.addUrdfModelFromString("m", "<robot><link name=\"a\"/>", RootJoint(), ".",
                                                            "unclosed.urdf"); }),
                HasSubstr("unclosed.urdf"));
    EXPECT_THAT(errorMessage([&] { d.addUrdfModelFromString("m", "<model/>", RootJoint(), ".", "notrobot.urdf"); }),
                HasSubstr("<model>"));
}

TEST(DeviceBadInput, MimicJoint)
{
    expectRejectedFile("mimic.urdf", R"(<robot name="g">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="finger_left" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
  <joint name="finger_right" type="revolute"><parent link="a"/><child link="c"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="finger_left" multiplier="-1"/></joint>
</robot>)",
                       {"'finger_right'", "mimic", "line 5"});
}

TEST(DeviceBadInput, UnknownMesh)
{
    // The mesh is on a deep link, so the loader has already added links when it fails.
    expectRejectedFile("mesh.urdf", R"(<robot name="m">
  <link name="a"><inertial><mass value="3"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"><inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="c"><collision><geometry><mesh filename="meshes/does_not_exist.stl"/></geometry></collision></link>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
  <joint name="j2" type="continuous"><parent link="b"/><child link="c"/></joint>
</robot>)",
                       {"does_not_exist.stl", "link 'c'"},
                       RootJoint::planar(-Eigen::Vector2d::Ones(), Eigen::Vector2d::Ones()));
}

TEST(DeviceBadInput, RevoluteWithoutLimits)
{
    expectRejectedFile("nolimit.urdf", R"(<robot name="m">
  <link name="a"/><link name="b"/>
  <joint name="elbow_unlimited" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
</robot>)",
                       {"elbow_unlimited"});
}

TEST(DeviceBadInput, EmptyLimitRange)
{
    for (const char *limits : {R"(lower="1" upper="1")", R"(lower="2" upper="-1")"})
    {
        SCOPED_TRACE(limits);
        expectRejectedFile("badlimit.urdf", std::string(R"(<robot name="m">
  <link name="a"><inertial><mass value="3"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"/><link name="c"/>
  <joint name="ok_joint" type="continuous"><parent link="a"/><child link="b"/></joint>
  <joint name="wrist_bad" type="revolute"><parent link="b"/><child link="c"/>
    <limit )") + limits + R"( effort="1" velocity="1"/></joint>
</robot>)",
                           {"'wrist_bad'", "lower"}, RootJoint::floating(-Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones()));
    }
    // Prismatic joints need a range too.
    expectRejectedFile("badpris.urdf", R"(<robot name="m">
  <link name="a"/><link name="b"/>
  <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/>
    <limit lower="0.5" upper="0.1" effort="1" velocity="1"/></joint>
</robot>)",
                       {"'slide'"});
}

TEST(DeviceBadInput, UnsupportedPlanarAxis)
{
    expectRejectedFile("planar.urdf", R"(<robot name="m">
  <link name="a"/><link name="b"/>
  <joint name="table_slide" type="planar"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/></joint>
</robot>)",
                       {"'table_slide'", "planar", "axis"});
}

TEST(DeviceBadInput, BadRootJointType)
{
    RootJoint root;
    root.type = JointType::Revolute;
    expectRejectedFile("root.urdf", kGoodSmall, {"revolute"}, root);
}

TEST(DeviceBadInput, FrameOnUnknownLink)
{
    DeviceBuilder d = makeBaseDevice();
    const std::size_t frames = d.device().frames().size();
    std::string msg = errorMessage([&] { d.addFrame("gripper", "good/no_such_link", Transform()); });
    EXPECT_THAT(msg, HasSubstr("'gripper'"));
    EXPECT_THAT(msg, HasSubstr("'good/no_such_link'"));
    EXPECT_THROW(d.addFrame("gripper", "good/no_such_link", Transform()), std::invalid_argument);
    // A taken name, and a placement that is not a rotation.
    msg = errorMessage([&] { d.addFrame("good/b", "good/a", Transform()); });
    EXPECT_THAT(msg, HasSubstr("'good/b'"));
    msg = errorMessage(
        [&] { d.addFrame("squashed", "good/a", Transform(2.0 * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero())); });
    EXPECT_THAT(msg, HasSubstr("'squashed'"));
    EXPECT_EQ(d.device().frames().size(), frames);
    EXPECT_EQ(d.device().findFrame("gripper"), -1);
    EXPECT_GE(d.addFrame("gripper", "good/b", Transform()), 0);
}

TEST(DeviceBadInput, DuplicateModelName)
{
    DeviceBuilder b = makeBaseDevice();
    const Device &d = b.device();
    const DeviceShape before(d);
    const std::string msg = errorMessage([&] { b.addUrdfModelFromString("good", kGoodSmall, RootJoint(), ".", "again.urdf"); });
    EXPECT_THAT(msg, HasSubstr("'good'"));
    EXPECT_THAT(msg, HasSubstr("again.urdf"));
    EXPECT_THAT(msg, HasSubstr("already"));
    EXPECT_EQ(DeviceShape(d), before);
    EXPECT_THAT(errorMessage([&] { b.addUrdfModelFromString("a/b", kGoodSmall); }), HasSubstr("'a/b'"));
    EXPECT_EQ(DeviceShape(d), before);
}

/* ======================================================================== (d) built once, then frozen */

namespace
{
    // Whether a T (a non-const lvalue) can be changed through the named call: false for Device, whose
    // mutators are private (SFINAE respects access), true for DeviceBuilder.
    template <typename T, typename = void>
    struct CanAddFrame : std::false_type
    {
    };
    template <typename T>
    struct CanAddFrame<T, std::void_t<decltype(std::declval<T &>().addFrame(std::string(), std::string(),
                                                                             Transform()))>> : std::true_type
    {
    };
    template <typename T, typename = void>
    struct CanAddUrdf : std::false_type
    {
    };
    template <typename T>
    struct CanAddUrdf<T, std::void_t<decltype(std::declval<T &>().addUrdfModel(std::string(), std::string())),
                                     decltype(std::declval<T &>().addUrdfModelFromString(std::string(),
                                                                                         std::string()))>>
      : std::true_type
    {
    };
    template <typename T, typename = void>
    struct CanSetWeights : std::false_type
    {
    };
    template <typename T>
    struct CanSetWeights<T, std::void_t<decltype(std::declval<T &>().setDistanceWeights(Vec()))>> : std::true_type
    {
    };

    static_assert(std::is_same<decltype(std::declval<DeviceBuilder &>().build()), std::shared_ptr<const Device>>::value,
                  "build() hands the device out read-only");
    static_assert(std::is_same<DeviceConstPtr, std::shared_ptr<const Device>>::value, "");
    static_assert(!CanAddFrame<Device>::value && !CanAddUrdf<Device>::value && !CanSetWeights<Device>::value,
                  "a Device has no public mutator, even through a non-const reference");
    static_assert(CanAddFrame<DeviceBuilder>::value && CanAddUrdf<DeviceBuilder>::value &&
                      CanSetWeights<DeviceBuilder>::value,
                  "the builder has them");
    static_assert(!std::is_default_constructible<Device>::value, "devices come from a DeviceBuilder");
    static_assert(!std::is_copy_constructible<DeviceBuilder>::value && std::is_move_constructible<DeviceBuilder>::value,
                  "two builders never share a device");
}  // namespace

TEST(DeviceBuilder, BuildFreezesTheDevice)
{
    DeviceBuilder b;
    b.addUrdfModelFromString("m", kGoodSmall, RootJoint::floating(-Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones()));
    const int tool = b.addFrame("m/tool", "m/b", xyzRpy(0.1, 0, 0, 0, 0, 0));
    const Device *building = &b.device();
    const DeviceConstPtr device = b.build();
    ASSERT_TRUE(device);
    EXPECT_EQ(device.get(), building) << "build() hands out the device built, no copy";
    EXPECT_EQ(device->frameIndex("m/tool"), tool) << "indices returned while building are the device's";
    EXPECT_EQ(device->models(), std::vector<std::string>{"m"});
    // The builder is spent: nothing can reach the device any more.
    const std::size_t frames = device->frames().size();
    EXPECT_THROW(b.addFrame("late", "m/b", Transform()), std::logic_error);
    EXPECT_THROW(b.addUrdfModelFromString("n", kGoodSmall), std::logic_error);
    EXPECT_THROW(b.setDistanceWeights(Vec::Ones(device->nv())), std::logic_error);
    EXPECT_THROW(b.device(), std::logic_error);
    EXPECT_THROW(b.build(), std::logic_error);
    EXPECT_THAT(errorMessage([&] { b.addFrame("late", "m/b", Transform()); }), HasSubstr("build()"));
    EXPECT_EQ(device->frames().size(), frames);
    EXPECT_EQ(device->findFrame("late"), -1);
    // A moved-from builder is spent too; the one moved to carries on.
    DeviceBuilder c;
    c.addUrdfModelFromString("m", kGoodSmall);
    DeviceBuilder d = std::move(c);
    EXPECT_THROW(c.addFrame("x", "m/a", Transform()), std::logic_error);
    EXPECT_NO_THROW(d.addFrame("x", "m/a", Transform()));
    EXPECT_EQ(d.build()->findFrame("x") >= 0, true);
}

TEST(DeviceBuilder, DistanceWeightsAreSetWhileBuilding)
{
    DeviceBuilder b;
    b.addUrdfModelFromString("m", kGoodSmall, RootJoint::planar(-Eigen::Vector2d::Ones(), Eigen::Vector2d::Ones()));
    const Device &building = b.device();
    const Vec w = Vec::LinSpaced(building.nv(), 1.0, 2.0);
    b.setDistanceWeights(w);
    const DeviceConstPtr device = b.build();
    EXPECT_EQ(device->configurationSpace().distanceWeights(), w);
    const Vec a = device->configurationSpace().neutral();
    Vec q = a;
    q[0] += 0.5;  // the planar root's x: its weight is w[0] = 1
    q[building.joints()[building.jointIndex("m/ja")].iq] += 0.5;  // weight 2
    EXPECT_NEAR(device->configurationSpace().distance(a, q), std::sqrt(0.25 + 2.0 * 0.25), 1e-12);
}
