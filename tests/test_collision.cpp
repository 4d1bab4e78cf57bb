/* collision layer: true/false on hand-built cases for every geometry type, meshes
 * (STL, OBJ with scale, COLLADA), pair rules, SRDF, reports and path checks. */
#include <ompl_manip/collision/CollisionChecker.h>
#include <ompl_manip/collision/MeshLoader.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

using namespace ompl_manip;
using testing::HasSubstr;

namespace
{
    const std::string models = std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models";

    std::string objectUrdf(const std::string &name, const std::string &geometry)
    {
        return "<robot name='" + name + "'><link name='base_link'><inertial><mass value='1'/>"
               "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial>"
               "<collision><geometry>" + geometry + "</geometry></collision></link></robot>";
    }

    /* Two free-floating objects A and B; B is moved along a direction. */
    struct TwoObjects
    {
        model::DeviceConstPtr device;
        collision::CollisionScenePtr scene;
        TwoObjects(const std::string &geomA, const std::string &geomB, const std::string &dir = ".")
        {
            model::DeviceBuilder builder;
            builder.addUrdfModelFromString("a", objectUrdf("a", geomA),
                                           model::RootJoint::floating(Eigen::Vector3d::Constant(-5), Eigen::Vector3d::Constant(5)), dir);
            builder.addUrdfModelFromString("b", objectUrdf("b", geomB),
                                           model::RootJoint::floating(Eigen::Vector3d::Constant(-5), Eigen::Vector3d::Constant(5)), dir);
            device = builder.build();
            scene = std::make_shared<collision::CollisionScene>(device);
        }
        /* q with A at the origin and B at position p, rotation of B given. */
        Eigen::VectorXd at(const Eigen::Vector3d &p, const Eigen::Quaterniond &r = Eigen::Quaterniond::Identity()) const
        {
            Eigen::VectorXd q = device->configurationSpace().neutral();
            const auto &jb = device->joints()[device->jointIndex("b/root_joint")];
            q.segment<3>(jb.iq) = p;
            q.segment<4>(jb.iq + 3) = r.coeffs();
            return q;
        }
        bool collide(const Eigen::Vector3d &p, const Eigen::Quaterniond &r = Eigen::Quaterniond::Identity()) const
        {
            collision::CollisionChecker checker(scene);
            return !checker.isValid(at(p, r));
        }
    };
}  // namespace

TEST(Collision, SphereSphere)
{
    TwoObjects s("<sphere radius='0.1'/>", "<sphere radius='0.1'/>");
    EXPECT_TRUE(s.collide({0.19, 0, 0}));
    EXPECT_FALSE(s.collide({0.21, 0, 0}));
    EXPECT_TRUE(s.collide({0.1, 0.1, 0.1}));    // distance 0.173 < 0.2
    EXPECT_FALSE(s.collide({0.12, 0.12, 0.12}));  // distance 0.208 > 0.2
}

TEST(Collision, BoxBoxAndRotation)
{
    TwoObjects s("<box size='0.2 0.2 0.2'/>", "<box size='0.2 0.2 0.2'/>");
    EXPECT_TRUE(s.collide({0.19, 0, 0}));
    EXPECT_FALSE(s.collide({0.21, 0, 0}));
    // B turned by 45° about z reaches 0.1·√2 = 0.1414 along x: touches at 0.2414.
    const Eigen::Quaterniond yaw45(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
    EXPECT_TRUE(s.collide({0.235, 0, 0}, yaw45));
    EXPECT_FALSE(s.collide({0.25, 0, 0}, yaw45));
}

TEST(Collision, CylinderSphere)
{
    // Cylinder radius 0.1, length 0.4 along z (URDF convention); sphere radius 0.1.
    TwoObjects s("<cylinder radius='0.1' length='0.4'/>", "<sphere radius='0.1'/>");
    EXPECT_TRUE(s.collide({0.19, 0, 0}));
    EXPECT_FALSE(s.collide({0.21, 0, 0}));
    EXPECT_TRUE(s.collide({0, 0, 0.29}));
    EXPECT_FALSE(s.collide({0, 0, 0.31}));
    EXPECT_FALSE(s.collide({0.15, 0.15, 0}));  // radial distance 0.212 > 0.2
}

TEST(Collision, StlMeshFromUrdf)
{
    // The table top mesh: a 1.2 × 0.8 × 0.04 box, top face at z = 0 of the table frame.
    model::DeviceBuilder builder;
    builder.addUrdfModel("table", models + "/table.urdf", model::RootJoint::fixed());
    builder.addUrdfModelFromString("ball", objectUrdf("ball", "<sphere radius='0.05'/>"),
                                   model::RootJoint::floating(Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2)));
    const auto device = builder.build();
    auto scene = std::make_shared<collision::CollisionScene>(device);
    collision::CollisionChecker checker(scene);
    Eigen::VectorXd q = device->configurationSpace().neutral();
    const int iq = device->joints()[device->jointIndex("ball/root_joint")].iq;
    q.segment<3>(iq) << 0.3, 0.1, 0.045;
    collision::CollisionReport report;
    EXPECT_FALSE(checker.isValid(q, &report));
    EXPECT_TRUE(report.inCollision);
    EXPECT_THAT(report.message, HasSubstr("ball/base_link"));
    EXPECT_THAT(report.message, HasSubstr("table/"));
    q.segment<3>(iq) << 0.3, 0.1, 0.055;
    EXPECT_TRUE(checker.isValid(q, &report)) << report.message;
    // Beside the top (x > 0.6 + 0.05), at the height of the top.
    q.segment<3>(iq) << 0.66, 0.0, -0.02;
    EXPECT_TRUE(checker.isValid(q, &report)) << report.message;
    q.segment<3>(iq) << 0.64, 0.0, -0.02;
    EXPECT_FALSE(checker.isValid(q));
}

TEST(Collision, ScaledObjMeshMatchesPrimitive)
{
    // bottle_mesh.urdf: unit cylinder OBJ scaled by (0.03, 0.03, 0.2) → radius 0.03, length 0.2.
    model::DeviceBuilder builder;
    builder.addUrdfModel("bottle", models + "/bottle_mesh.urdf", model::RootJoint::fixed());
    builder.addUrdfModelFromString("ball", objectUrdf("ball", "<sphere radius='0.02'/>"),
                                   model::RootJoint::floating(Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2)));
    const auto device = builder.build();
    auto scene = std::make_shared<collision::CollisionScene>(device);
    collision::CollisionChecker checker(scene);
    Eigen::VectorXd q = device->configurationSpace().neutral();
    const int iq = device->joints()[device->jointIndex("ball/root_joint")].iq;
    q.segment<3>(iq) << 0.045, 0.0, 0.0;  // 0.03 + 0.02 = 0.05 > 0.045
    EXPECT_FALSE(checker.isValid(q));
    q.segment<3>(iq) << 0.055, 0.0, 0.0;
    EXPECT_TRUE(checker.isValid(q));
    q.segment<3>(iq) << 0.0, 0.0, 0.115;  // top at 0.1, +0.02 = 0.12
    EXPECT_FALSE(checker.isValid(q));
    q.segment<3>(iq) << 0.0, 0.0, 0.125;
    EXPECT_TRUE(checker.isValid(q));
}

TEST(Collision, ColladaMeshWrittenHere)
{
    // A unit cube (±0.5) as COLLADA, scaled by 0.2 in the URDF → a 0.2 cube.
    const std::string dir = testing::TempDir();
    const std::string file = dir + "/cube.dae";
    {
        std::ofstream out(file);
        out << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
 <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
 <library_geometries><geometry id="cube" name="cube"><mesh>
  <source id="pos"><float_array id="pos-array" count="24">-0.5 -0.5 -0.5 0.5 -0.5 -0.5 0.5 0.5 -0.5 -0.5 0.5 -0.5 -0.5 -0.5 0.5 0.5 -0.5 0.5 0.5 0.5 0.5 -0.5 0.5 0.5</float_array>
   <technique_common><accessor source="#pos-array" count="8" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
  <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
  <triangles count="12"><input semantic="VERTEX" source="#verts" offset="0"/>
   <p>0 2 1 0 3 2 4 5 6 4 6 7 0 1 5 0 5 4 1 2 6 1 6 5 2 3 7 2 7 6 3 0 4 3 4 7</p></triangles>
 </mesh></geometry></library_geometries>
 <library_visual_scenes><visual_scene id="scene"><node id="n"><instance_geometry url="#cube"/></node></visual_scene></library_visual_scenes>
 <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>)";
    }
    const auto mesh = collision::loadTriangleMesh(file, Eigen::Vector3d::Constant(0.2));
    ASSERT_EQ(mesh.triangles.size(), 12u);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto &v : mesh.vertices)
    {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    EXPECT_NEAR(lo.x(), -0.1, 1e-6);
    EXPECT_NEAR(hi.z(), 0.1, 1e-6);

    TwoObjects s("<mesh filename='cube.dae' scale='0.2 0.2 0.2'/>", "<sphere radius='0.05'/>", dir);
    EXPECT_TRUE(s.collide({0.14, 0, 0}));
    EXPECT_FALSE(s.collide({0.16, 0, 0}));
}

TEST(Collision, UnreadableMeshNamesFile)
{
    const std::string dir = testing::TempDir();
    {
        std::ofstream out(dir + "/garbage.stl");
        out << "this is not a mesh\n";
    }
    try
    {
        TwoObjects s("<mesh filename='garbage.stl'/>", "<sphere radius='0.05'/>", dir);
        FAIL() << "no exception";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("garbage.stl"));
        EXPECT_THAT(e.what(), HasSubstr("a/base_link"));
    }
}

TEST(Collision, PairRules)
{
    model::DeviceBuilder builder;
    builder.addUrdfModel("table", models + "/table.urdf", model::RootJoint::fixed());
    builder.addUrdfModel("ur5", models + "/ur5.urdf",
                         model::RootJoint::fixed(model::Transform::fromXyzRpy({0, 0, 0.0}, {0, 0, 0})));
    const auto device = builder.build();
    collision::CollisionScene scene(device);
    const auto L = [&](const std::string &n) { return device->linkIndex(n); };
    // Adjacent links (one joint apart) are not tested, links two joints apart are.
    EXPECT_FALSE(scene.defaultTested(L("ur5/shoulder_link"), L("ur5/upper_arm_link")));
    EXPECT_TRUE(scene.defaultTested(L("ur5/shoulder_link"), L("ur5/forearm_link")));
    // Static against static (the base is fixed on the table): never tested.
    EXPECT_FALSE(scene.defaultTested(L("ur5/base_link"), L("table/base_link")));
    // Rigidly attached (fixed joints): never tested.
    EXPECT_FALSE(scene.defaultTested(L("ur5/wrist_3_link"), L("ur5/gripper_link")));
    // Moving against static: tested.
    EXPECT_TRUE(scene.defaultTested(L("ur5/forearm_link"), L("table/base_link")));
    // Every tested pair obeys the rules.
    for (const auto &p : scene.pairs())
        EXPECT_TRUE(scene.defaultTested(scene.geometries()[p.first].link, scene.geometries()[p.second].link));
}

TEST(Collision, SrdfDisabledPairs)
{
    model::DeviceBuilder builder;
    builder.addUrdfModel("ur5", models + "/ur5.urdf");
    const auto device = builder.build();
    auto scene = std::make_shared<collision::CollisionScene>(device);
    const int a = device->linkIndex("ur5/shoulder_link"), b = device->linkIndex("ur5/forearm_link");
    auto tested = [&]() {
        for (const auto &p : scene->pairs())
        {
            const int la = scene->geometries()[p.first].link, lb = scene->geometries()[p.second].link;
            if ((la == a && lb == b) || (la == b && lb == a))
                return true;
        }
        return false;
    };
    ASSERT_TRUE(tested());
    const std::string srdf = testing::TempDir() + "/ur5.srdf";
    {
        std::ofstream out(srdf);
        out << "<robot name='ur5'>\n<disable_collisions link1='shoulder_link' link2='forearm_link' reason='Never'/>\n"
               "</robot>\n";
    }
    EXPECT_EQ(scene->loadDisabledCollisions(srdf, "ur5"), 1u);
    EXPECT_TRUE(scene->isDisabled(a, b));
    EXPECT_FALSE(tested());

    // The pair is really skipped: put the model in a pose where only that pair would touch is hard to
    // build; instead check an unknown link is an error that names the file, line and link.
    {
        std::ofstream out(srdf);
        out << "<robot name='ur5'>\n<disable_collisions link1='shoulder_link' link2='no_such_link'/>\n</robot>\n";
    }
    try
    {
        scene->loadDisabledCollisions(srdf, "ur5");
        FAIL() << "no exception";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("ur5.srdf"));
        EXPECT_THAT(e.what(), HasSubstr("line 2"));
        EXPECT_THAT(e.what(), HasSubstr("ur5/no_such_link"));
    }
}

TEST(Collision, DisabledPairIsNotReported)
{
    TwoObjects s("<sphere radius='0.1'/>", "<sphere radius='0.1'/>");
    ASSERT_TRUE(s.collide({0.1, 0, 0}));
    s.scene->disableCollision("a/base_link", "b/base_link");
    EXPECT_FALSE(s.collide({0.1, 0, 0}));
    s.scene->enableCollision(s.device->linkIndex("a/base_link"), s.device->linkIndex("b/base_link"));
    EXPECT_TRUE(s.collide({0.1, 0, 0}));
}

TEST(Collision, OutOfBoundsIsInvalid)
{
    TwoObjects s("<sphere radius='0.1'/>", "<sphere radius='0.1'/>");
    collision::CollisionChecker checker(s.scene);
    collision::CollisionReport report;
    EXPECT_FALSE(checker.isValid(s.at({6.0, 0, 0}), &report));  // bounds are ±5
    EXPECT_TRUE(report.outOfBounds);
    EXPECT_THAT(report.message, HasSubstr("b/root_joint"));
    Eigen::VectorXd q = s.at({1, 0, 0});
    q[0] = std::nan("");
    EXPECT_FALSE(checker.isValid(q, &report));
}

TEST(Collision, PathCheckStopsBeforeTheObstacle)
{
    // B travels from x = -1 to x = 1 through A (both spheres of radius 0.1): first contact at x = -0.2.
    TwoObjects s("<sphere radius='0.1'/>", "<sphere radius='0.1'/>");
    collision::CollisionChecker checker(s.scene);
    double fraction = -1.0;
    collision::CollisionReport report;
    EXPECT_FALSE(checker.isPathValid(s.at({-1, 0.0, 0}), s.at({1, 0.0, 0}), 0.01, &fraction, &report));
    EXPECT_TRUE(report.inCollision);
    // Contact starts at x = -0.2, i.e. t = 0.4; the last valid point is within one step (0.005 in t) of it.
    EXPECT_LE(fraction, 0.4);
    EXPECT_GE(fraction, 0.4 - 0.0051);
    // Passing above (y = 0.25) is free.
    EXPECT_TRUE(checker.isPathValid(s.at({-1, 0.25, 0}), s.at({1, 0.25, 0}), 0.01, &fraction));
    EXPECT_DOUBLE_EQ(fraction, 1.0);
}
