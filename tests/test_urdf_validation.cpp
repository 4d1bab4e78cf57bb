/* Tests of the URDF checks of DeviceBuilder::addUrdfModel (include/ompl_manip/model/UrdfLoader.h):
 * every value urdfdom would log and then drop (or silently make 0), every structure that would
 * leave links unreachable, non-physical inertias, limits, axes and origins must be an error naming
 * the file, the model, the element and the value; a device is left as it was. A chain of 10,000
 * links loads (the tree is walked without recursion). */
#include "ompl_manip/model/Device.h"
#include "ompl_manip/model/UrdfLoader.h"

#include <console_bridge/console.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace ompl_manip::model;
using testing::AllOf;
using testing::HasSubstr;

namespace
{
    const std::string SOURCE = "bad_model.urdf";
    const std::string INERTIA1 = R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>)";
    const std::string GOOD_COLLISION = R"(<collision><geometry><sphere radius="0.1"/></geometry></collision>)";

    /* The message of the error that adding `urdf` as model "m" to a device with one model throws
       (a test failure if none); checks that the device did not change. */
    std::string errorOf(const std::string &urdf, const RootJoint &root = RootJoint())
    {
        DeviceBuilder builder;
        builder.addUrdfModelFromString("base", R"(<robot name="base"><link name="a"/></robot>)");
        const std::size_t links = builder.device().links().size(), joints = builder.device().joints().size();
        const int nq = builder.device().nq();
        std::string message;
        try
        {
            builder.addUrdfModelFromString("m", urdf, root, ".", SOURCE);
            ADD_FAILURE() << "accepted:\n" << urdf;
        }
        catch (const std::runtime_error &e)
        {
            message = e.what();
        }
        EXPECT_EQ(builder.device().links().size(), links);
        EXPECT_EQ(builder.device().joints().size(), joints);
        EXPECT_EQ(builder.device().nq(), nq);
        EXPECT_EQ(builder.device().findLink("m/a"), -1);
        EXPECT_THAT(message, HasSubstr("URDF '" + SOURCE + "' (model 'm')"));
        return message;
    }

    void expectLoads(const std::string &urdf)
    {
        DeviceBuilder builder;
        EXPECT_NO_THROW(builder.addUrdfModelFromString("m", urdf, RootJoint(), ".", SOURCE)) << urdf;
    }

    std::string robot(const std::string &body)
    {
        return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + body + "\n</robot>\n";
    }

    /* Link "a" with a good collision element, then `element`. */
    std::string linkWith(const std::string &element)
    {
        return robot("<link name=\"a\">" + GOOD_COLLISION + "\n" + element + "</link>");
    }

    std::string collisionWith(const std::string &shape)
    {
        return linkWith("<collision><geometry>" + shape + "</geometry></collision>");
    }

    std::string inertialWith(const std::string &mass, const std::string &inertia = INERTIA1,
                             const std::string &origin = "")
    {
        return robot("<link name=\"a\"><inertial>" + origin + "<mass value=\"" + mass + "\"/>" + inertia +
                     "</inertial></link>");
    }

    std::string inertia(const std::string &ixx, const std::string &ixy, const std::string &ixz, const std::string &iyy,
                        const std::string &iyz, const std::string &izz)
    {
        return "<inertia ixx=\"" + ixx + "\" ixy=\"" + ixy + "\" ixz=\"" + ixz + "\" iyy=\"" + iyy + "\" iyz=\"" +
               iyz + "\" izz=\"" + izz + "\"/>";
    }

    /* Links a and b joined by joint "j" of `type` with the given children. */
    std::string jointWith(const std::string &type, const std::string &children)
    {
        return robot("<link name=\"a\"/><link name=\"b\"/>\n<joint name=\"j\" type=\"" + type +
                     "\"><parent link=\"a\"/><child link=\"b\"/>" + children + "</joint>");
    }

    const std::string LIMIT = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)";
}  // namespace

/* --------------------------------------------------------------------------- geometry */

TEST(UrdfGeometry, MalformedCollisionAfterAGoodOne)
{
    // urdfdom logs each of these and drops the element (the link keeps only the first one).
    struct Case
    {
        std::string shape;
        std::vector<std::string> needles;
    };
    const std::vector<Case> cases = {
        {R"(<sphere radius="nan"/>)", {"radius=\"nan\"", "not a finite number"}},
        {R"(<sphere radius=""/>)", {"radius=\"\"", "not a finite number"}},
        {R"(<sphere/>)", {"<sphere>", "no radius"}},
        {R"(<sphere radius="0x10"/>)", {"radius=\"0x10\""}},
        {R"(<sphere radius="0.1abc"/>)", {"radius=\"0.1abc\""}},
        {R"(<box size="0.1 0.1"/>)", {"size=\"0.1 0.1\"", "3 numbers"}},
        {R"(<box size="0.1 0.1 0.1 0.1"/>)", {"size=\"0.1 0.1 0.1 0.1\"", "3 numbers"}},
        {R"(<box/>)", {"<box>", "no size"}},
        {R"(<capsule radius="0.1" length="0.2"/>)", {"<capsule>", "not a known geometry"}},
        {R"(<mesh/>)", {"<mesh>", "no filename"}},
        {R"(<mesh filename=""/>)", {"<mesh>", "no filename"}},
        {R"(<mesh filename="x.stl" scale="nan 1 1"/>)", {"scale=\"nan 1 1\"", "\"nan\""}},
        {R"(<mesh filename="x.stl" scale="0 1 1"/>)", {"scale=\"0 1 1\"", "out of range"}},
        {R"(<mesh filename="x.stl" scale="1e-7 1 1"/>)", {"scale=\"1e-7 1 1\"", "out of range"}},
        {R"(<mesh filename="x.stl" scale="1 -2000 1"/>)", {"scale=\"1 -2000 1\"", "out of range"}},
        {R"(<mesh filename="x.stl" scale="1e308 1 1"/>)", {"scale=\"1e308 1 1\"", "out of range"}},
        {R"(<sphere radius="0"/>)", {"radius=\"0\"", "out of range", "> 0"}},
        {R"(<sphere radius="-0.1"/>)", {"radius=\"-0.1\"", "out of range"}},
        {R"(<sphere radius="1e308"/>)", {"radius=\"1e308\"", "out of range", "1000 m"}},
        {R"(<cylinder radius="0.1" length="0"/>)", {"length=\"0\"", "out of range"}},
        {R"(<cylinder radius="0.1" length="1e308"/>)", {"length=\"1e308\"", "out of range"}},
        {R"(<cylinder radius="0.1"/>)", {"<cylinder>", "no length"}},
        {R"(<box size="0.1 0 0.1"/>)", {"size=\"0.1 0 0.1\"", "out of range"}},
        {R"(<box size="0.1 -0.1 0.1"/>)", {"size=\"0.1 -0.1 0.1\"", "out of range"}},
        {R"(<box size="0.1 1e308 0.1"/>)", {"size=\"0.1 1e308 0.1\"", "out of range"}},
        {R"(<box size="0.1 inf 0.1"/>)", {"size=\"0.1 inf 0.1\"", "\"inf\""}},
        {R"(<sphere radius="0.1"/><box size="1 1 1"/>)", {"two shapes", "<box>"}},
    };
    for (const Case &c : cases)
    {
        SCOPED_TRACE(c.shape);
        const std::string m = errorOf(collisionWith(c.shape));
        EXPECT_THAT(m, HasSubstr("link 'a' <collision> 2"));
        EXPECT_THAT(m, HasSubstr("(line 4)"));
        for (const std::string &n : c.needles)
            EXPECT_THAT(m, HasSubstr(n));
    }
}

TEST(UrdfGeometry, EmptyOrMissingGeometry)
{
    EXPECT_THAT(errorOf(linkWith("<collision><geometry/></collision>")),
                AllOf(HasSubstr("link 'a' <collision> 2 <geometry> is empty"), HasSubstr("line 4")));
    EXPECT_THAT(errorOf(linkWith("<collision><origin xyz=\"0 0 0\"/></collision>")),
                HasSubstr("link 'a' <collision> 2 has no <geometry>"));
    EXPECT_THAT(errorOf(linkWith("<collision><geometry><sphere radius=\"1\"/></geometry>"
                                 "<geometry><sphere radius=\"2\"/></geometry></collision>")),
                HasSubstr("more than one <geometry>"));
}

TEST(UrdfGeometry, BadVisualIsAnErrorToo)
{
    // urdfdom drops a bad visual and everything after it in the link: the good collision too.
    const std::string m = errorOf(robot("<link name=\"a\"><visual><geometry><sphere radius=\"abc\"/></geometry>"
                                        "</visual>" +
                                        GOOD_COLLISION + "</link>"));
    EXPECT_THAT(m, AllOf(HasSubstr("link 'a' <visual> 1 <sphere> radius=\"abc\""), HasSubstr("not a finite number")));
}

TEST(UrdfGeometry, BadOrigins)
{
    EXPECT_THAT(errorOf(linkWith("<collision><origin xyz=\"0 nan 0\"/><geometry><sphere radius=\"1\"/></geometry>"
                                 "</collision>")),
                AllOf(HasSubstr("link 'a' <collision> 2 <origin> xyz=\"0 nan 0\""), HasSubstr("\"nan\"")));
    EXPECT_THAT(errorOf(linkWith("<collision><origin rpy=\"0 0 1e308\"/><geometry><sphere radius=\"1\"/></geometry>"
                                 "</collision>")),
                AllOf(HasSubstr("rpy=\"0 0 1e308\""), HasSubstr("out of range")));
    EXPECT_THAT(errorOf(linkWith("<collision><origin xyz=\"1e308 0 0\"/><geometry><sphere radius=\"1\"/></geometry>"
                                 "</collision>")),
                AllOf(HasSubstr("xyz=\"1e308 0 0\""), HasSubstr("out of range")));
}

TEST(UrdfGeometry, ValidShapesLoad)
{
    expectLoads(robot(R"(<link name="a">
  <collision><origin xyz="0 0 .5" rpy="0 1.5707963 0"/><geometry><box size="1e-3 2 1E2"/></geometry></collision>
  <collision><geometry><cylinder radius="+0.1" length="1."/></geometry></collision>
  <collision><geometry><sphere radius="1000"/></geometry></collision>
  <visual><geometry><mesh filename="not_opened.dae" scale="0.001 0.001 0.001"/></geometry></visual>
</link>)"));
}

TEST(UrdfLog, UrdfdomComplaintsAreErrorsWhateverTheLogLevel)
{
    // A visual material without a name: urdfdom logs an error and drops the visual (our own
    // pass does not check materials). The log level is raised for the parse and restored.
    const std::string urdf =
        robot("<link name=\"a\"><visual><geometry><sphere radius=\"1\"/></geometry><material/></visual></link>");
    const console_bridge::LogLevel before = console_bridge::getLogLevel();
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    const std::string m = errorOf(urdf);
    EXPECT_EQ(console_bridge::getLogLevel(), console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    console_bridge::setLogLevel(before);
    EXPECT_THAT(m, AllOf(HasSubstr("urdfdom reported"), HasSubstr("material")));
    // And with the default level.
    EXPECT_THAT(errorOf(urdf), HasSubstr("urdfdom reported"));
}

/* --------------------------------------------------------------------------- structure */

TEST(UrdfStructure, SelfJoint)
{
    const std::string m =
        errorOf(robot("<link name=\"a\"/><link name=\"b\"/>\n"
                      "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                      "<joint name=\"loop\" type=\"fixed\"><parent link=\"b\"/><child link=\"b\"/></joint>"));
    EXPECT_THAT(m, AllOf(HasSubstr("joint 'loop'"), HasSubstr("same parent and child link 'b'"), HasSubstr("line 5")));
}

TEST(UrdfStructure, UnreachableCycle)
{
    // a -> b is the tree; c and d are each other's parent: urdfdom keeps a, b as the tree and
    // drops c and d silently.
    const std::string m =
        errorOf(robot("<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/><link name=\"d\"/>\n"
                      "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                      "<joint name=\"k1\" type=\"fixed\"><parent link=\"c\"/><child link=\"d\"/></joint>\n"
                      "<joint name=\"k2\" type=\"fixed\"><parent link=\"d\"/><child link=\"c\"/></joint>"));
    EXPECT_THAT(m, AllOf(HasSubstr("link 'c'"), HasSubstr("not reachable from the root link 'a'"), HasSubstr("cycle"),
                         HasSubstr("'k1' (c -> d)"), HasSubstr("'k2' (d -> c)"), HasSubstr("2 of the 4 links")));
}

TEST(UrdfStructure, EveryLinkInACycle)
{
    const std::string m =
        errorOf(robot("<link name=\"a\"/><link name=\"b\"/>\n"
                      "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                      "<joint name=\"k\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>"));
    EXPECT_THAT(m, AllOf(HasSubstr("link 'a'"), HasSubstr("there is none"), HasSubstr("cycle")));
}

TEST(UrdfStructure, OtherBadTrees)
{
    EXPECT_THAT(errorOf(robot("<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
                              "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>\n"
                              "<joint name=\"k\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>")),
                AllOf(HasSubstr("link 'c' is the child of two joints, 'j' and 'k'")));
    EXPECT_THAT(errorOf(robot("<link name=\"a\"/><link name=\"b\"/>")),
                AllOf(HasSubstr("two root links, 'a'"), HasSubstr("'b'")));
    EXPECT_THAT(errorOf(robot("<link name=\"a\"/>\n"
                              "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"x\"/></joint>")),
                AllOf(HasSubstr("joint 'j'"), HasSubstr("'x', which is not a <link>")));
    EXPECT_THAT(errorOf(robot("<link name=\"a\"/><link name=\"a\"/>")),
                HasSubstr("link 'a' (line 3) is defined twice"));
    EXPECT_THAT(errorOf(robot("<link name=\"a\"/><link/>")), HasSubstr("a <link> (line 3) has no name"));
    EXPECT_THAT(errorOf(robot("<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
                              "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                              "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>")),
                HasSubstr("joint 'j' (line 5) is defined twice"));
    EXPECT_THAT(errorOf(jointWith("fixed", "<parent link=\"b\"/>")), HasSubstr("more than one <parent>"));
    EXPECT_THAT(errorOf(jointWith("hinge", "")), AllOf(HasSubstr("joint 'j' type=\"hinge\""), HasSubstr("not one of")));
    EXPECT_THAT(errorOf("<robot><link name=\"a\"/></robot>"), HasSubstr("<robot> (line 1) has no name"));
    EXPECT_THAT(errorOf("<robot name=\"r\"/>"), HasSubstr("no <link>"));
}

TEST(UrdfStructure, LongChainLoadsWithoutRecursion)
{
    // 10,000 links in a chain of fixed joints (the recursive walk overflowed the stack).
    const int n = 10000;
    std::string body;
    body.reserve(static_cast<std::size_t>(n) * 160);
    for (int i = 0; i < n; ++i)
        body += "<link name=\"l" + std::to_string(i) + "\"/>\n";
    for (int i = 1; i < n; ++i)
        body += "<joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"l" + std::to_string(i - 1) +
                "\"/><child link=\"l" + std::to_string(i) + "\"/><origin xyz=\"0 0 0.001\"/></joint>\n";
    DeviceBuilder builder;
    ASSERT_NO_THROW(builder.addUrdfModelFromString("chain", robot(body), RootJoint(), ".", "chain.urdf"));
    const Device &d = builder.device();
    EXPECT_EQ(d.links().size(), static_cast<std::size_t>(n) + 1);  // and the world
    ASSERT_GE(d.findLink("chain/l9999"), 0);
    DeviceData data(d);
    d.forwardKinematics(d.configurationSpace().neutral(), data);
    EXPECT_NEAR(data.linkPoses[static_cast<std::size_t>(d.findLink("chain/l9999"))].p.z(), 9.999, 1e-9);
}

/* --------------------------------------------------------------------------- inertial */

TEST(UrdfInertial, UnreadableValues)
{
    // urdfdom logs these and makes the mass 0.
    for (const std::string mass : {"abc", "nan", "inf", "-inf", ""})
    {
        SCOPED_TRACE(mass);
        EXPECT_THAT(errorOf(inertialWith(mass)),
                    AllOf(HasSubstr("link 'a' <inertial> <mass> value=\"" + mass + "\""),
                          HasSubstr("not a finite number"), HasSubstr("(line 3)")));
    }
    EXPECT_THAT(errorOf(inertialWith("1", INERTIA1, "<origin xyz=\"a b c\"/>")),
                AllOf(HasSubstr("link 'a' <inertial> <origin> xyz=\"a b c\""), HasSubstr("\"a\" is not a finite")));
    EXPECT_THAT(errorOf(inertialWith("1", inertia("1", "0", "0", "abc", "0", "1"))),
                AllOf(HasSubstr("<inertia> iyy=\"abc\""), HasSubstr("not a finite number")));
    EXPECT_THAT(errorOf(robot("<link name=\"a\"><inertial>" + INERTIA1 + "</inertial></link>")),
                HasSubstr("link 'a' <inertial> has no <mass>"));
    EXPECT_THAT(errorOf(robot("<link name=\"a\"><inertial><mass value=\"1\"/></inertial></link>")),
                HasSubstr("link 'a' <inertial> has no <inertia>"));
    EXPECT_THAT(errorOf(robot("<link name=\"a\"><inertial><mass/>" + INERTIA1 + "</inertial></link>")),
                HasSubstr("<mass> has no value attribute"));
}

TEST(UrdfInertial, NonPhysicalValues)
{
    EXPECT_THAT(errorOf(inertialWith("-1")), AllOf(HasSubstr("value=\"-1\""), HasSubstr(">= 0")));
    EXPECT_THAT(errorOf(inertialWith("1e308")), AllOf(HasSubstr("value=\"1e308\""), HasSubstr("out of range")));
    EXPECT_THAT(errorOf(inertialWith("1", inertia("1e308", "0", "0", "1", "0", "1"))),
                AllOf(HasSubstr("ixx=\"1e308\""), HasSubstr("out of range")));
    // Not positive semi-definite: a negative moment, or off-diagonal terms too large.
    EXPECT_THAT(errorOf(inertialWith("1", inertia("-1", "0", "0", "1", "0", "1"))),
                AllOf(HasSubstr("link 'a' <inertial> <inertia>"), HasSubstr("ixx=-1"),
                      HasSubstr("not positive semi-definite")));
    EXPECT_THAT(errorOf(inertialWith("1", inertia("1", "2", "0", "1", "0", "1"))),
                HasSubstr("not positive semi-definite"));
    // Positive definite but no rigid body: Izz > Ixx + Iyy.
    EXPECT_THAT(errorOf(inertialWith("1", inertia("1", "0", "0", "1", "0", "3"))),
                AllOf(HasSubstr("triangle inequality"), HasSubstr("izz=3")));
    // A massless link with an inertia.
    EXPECT_THAT(errorOf(inertialWith("0", INERTIA1)), HasSubstr("mass 0 and a non-zero inertia"));
}

TEST(UrdfInertial, AcceptedValues)
{
    // A massless link with zero inertia (on purpose), a point mass, a thin disc whose rounded
    // moments miss the triangle equality by 0.08 %, a rotated inertia.
    expectLoads(inertialWith("0", inertia("0", "0", "0", "0", "0", "0")));
    expectLoads(inertialWith("2", inertia("0", "0", "0", "0", "0", "0")));
    expectLoads(inertialWith("1", inertia("0.0025", "0", "0", "0.0025", "0", "0.005004")));
    expectLoads(inertialWith("1", inertia("2", "0.5", "0", "2", "0", "3")));
}

/* --------------------------------------------------------------------------- joints */

TEST(UrdfJoint, Limits)
{
    struct Case
    {
        std::string type, limit;
        std::vector<std::string> needles;
    };
    const std::vector<Case> cases = {
        {"revolute", R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)", {"lower is greater than upper"}},
        {"continuous", R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)", {"lower is greater than upper"}},
        {"revolute", R"(<limit lower="0.5" upper="0.5" effort="1" velocity="1"/>)", {"empty range"}},
        {"revolute", R"(<limit upper="0" effort="1" velocity="1"/>)", {"(absent: 0)", "empty range"}},
        {"revolute", R"(<limit lower="nan" upper="1" effort="1" velocity="1"/>)", {"lower=\"nan\""}},
        {"revolute", R"(<limit lower="-1" upper="inf" effort="1" velocity="1"/>)", {"upper=\"inf\""}},
        {"revolute", R"(<limit lower="-1e308" upper="1" effort="1" velocity="1"/>)", {"lower=\"-1e308\"", "rad"}},
        {"prismatic", R"(<limit lower="0" upper="1e4" effort="1" velocity="1"/>)", {"upper=\"1e4\"", "1000 m"}},
        {"revolute", R"(<limit lower="-1" upper="1" effort="1" velocity="0"/>)", {"velocity=\"0\"", "> 0"}},
        {"revolute", R"(<limit lower="-1" upper="1" effort="1" velocity="-2"/>)", {"velocity=\"-2\"", "> 0"}},
        {"revolute", R"(<limit lower="-1" upper="1" effort="nan" velocity="1"/>)", {"effort=\"nan\""}},
        {"continuous", R"(<limit effort="-1" velocity="1"/>)", {"effort=\"-1\"", "> 0"}},
        {"revolute", R"(<limit lower="-1" upper="1" velocity="1"/>)", {"no effort"}},
        {"prismatic", R"(<limit lower="-1" upper="1" effort="1"/>)", {"no velocity"}},
        {"prismatic", "", {"has no <limit>"}},
        {"revolute", std::string(LIMIT) + LIMIT, {"more than one <limit>"}},
    };
    for (const Case &c : cases)
    {
        SCOPED_TRACE(c.type + " " + c.limit);
        const std::string m = errorOf(jointWith(c.type, c.limit));
        EXPECT_THAT(m, HasSubstr("joint 'j'"));
        for (const std::string &n : c.needles)
            EXPECT_THAT(m, HasSubstr(n));
    }
}

TEST(UrdfJoint, AxesAndOrigins)
{
    EXPECT_THAT(errorOf(jointWith("revolute", "<axis xyz=\"0 0 0\"/>" + LIMIT)),
                AllOf(HasSubstr("joint 'j' <axis> xyz=\"0 0 0\""), HasSubstr("zero length")));
    EXPECT_THAT(errorOf(jointWith("prismatic", "<axis xyz=\"0 0 1e-300\"/>" + LIMIT)), HasSubstr("zero length"));
    EXPECT_THAT(errorOf(jointWith("continuous", "<axis xyz=\"nan 0 1\"/>")),
                AllOf(HasSubstr("joint 'j' <axis> xyz=\"nan 0 1\""), HasSubstr("\"nan\"")));
    EXPECT_THAT(errorOf(jointWith("continuous", "<axis/>")), HasSubstr("<axis> has no xyz"));
    EXPECT_THAT(errorOf(jointWith("fixed", "<origin xyz=\"0 0 nan\"/>")),
                AllOf(HasSubstr("joint 'j' <origin> xyz=\"0 0 nan\""), HasSubstr("\"nan\"")));
    EXPECT_THAT(errorOf(jointWith("fixed", "<origin rpy=\"inf 0 0\"/>")),
                AllOf(HasSubstr("joint 'j' <origin> rpy=\"inf 0 0\"")));
    EXPECT_THAT(errorOf(jointWith("fixed", "<origin xyz=\"0 0\"/>")), HasSubstr("must be 3 numbers, it has 2"));
    EXPECT_THAT(errorOf(jointWith("fixed", "<origin xyz=\"0 0 0\"/><origin xyz=\"1 0 0\"/>")),
                HasSubstr("more than one <origin>"));
    EXPECT_THAT(errorOf(jointWith("fixed", "<mimic joint=\"x\"/>")), HasSubstr("mimic"));
    // A fixed joint's axis is not used: a zero axis is accepted.
    expectLoads(jointWith("fixed", "<axis xyz=\"0 0 0\"/>"));
    expectLoads(jointWith("revolute", "<origin xyz=\"1 2 3\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"0 0 2\"/>" + LIMIT));
}

TEST(UrdfRobotName, ReadsTheRobotName)
{
    const std::string path = ::testing::TempDir() + std::to_string(getpid()) + "_named.urdf";
    {
        std::ofstream out(path);
        out << robot("<link name=\"a\"/>");
    }
    EXPECT_EQ(urdfRobotName(path), "r");
    {
        std::ofstream out(path);
        out << "<robot><link name=\"a\"/></robot>";
    }
    try
    {
        urdfRobotName(path);
        ADD_FAILURE() << "no name accepted";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_THAT(e.what(), AllOf(HasSubstr(path), HasSubstr("no name")));
    }
    std::remove(path.c_str());
    EXPECT_THROW(urdfRobotName(path), std::runtime_error);
    EXPECT_EQ(urdfRobotName(std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/ur5.urdf"), "ur5");
}

/* --------------------------------------------------------------------------- locked joints */

namespace
{
    /* a -(j1 revolute z, at x 0.5)- b -(j2 prismatic x)- c -(j3 continuous y, at z 0.2)- d. */
    std::string lockableChain()
    {
        return robot(R"(<link name="a"/><link name="b"/><link name="c"/><link name="d"/>
<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>)" + LIMIT +
                     R"(</joint>
<joint name="j2" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/>)" + LIMIT + R"(</joint>
<joint name="j3" type="continuous"><parent link="c"/><child link="d"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/></joint>
<joint name="j4" type="fixed"><parent link="a"/><child link="e"/></joint><link name="e"/>)");
    }

    std::string lockError(const LockedJoints &locked)
    {
        DeviceBuilder builder;
        try
        {
            builder.addUrdfModelFromString("m", lockableChain(), RootJoint(), ".", SOURCE, locked);
            ADD_FAILURE() << "accepted";
        }
        catch (const std::runtime_error &e)
        {
            EXPECT_EQ(builder.device().findLink("m/a"), -1);  // left as it was
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(UrdfLockedJoints, ALockedJointIsFixedAtItsValue)
{
    DeviceBuilder locked, free;
    ASSERT_NO_THROW(locked.addUrdfModelFromString("m", lockableChain(), RootJoint(), ".", SOURCE, {{"j1", 0.4}, {"j2", 0.3}}));
    ASSERT_NO_THROW(free.addUrdfModelFromString("m", lockableChain(), RootJoint(), ".", SOURCE));
    const Device &dl = locked.device(), &df = free.device();
    EXPECT_EQ(df.nv(), 3);
    EXPECT_EQ(dl.nv(), 1);  // j3 only
    EXPECT_EQ(dl.findJoint("m/j3") >= 0 && dl.joints()[static_cast<std::size_t>(dl.findJoint("m/j3"))].nq > 0, true);
    EXPECT_EQ(dl.joints()[static_cast<std::size_t>(dl.findJoint("m/j1"))].nq, 0);
    DeviceData a(dl), b(df);
    for (double q3 : {-2.0, 0.0, 0.7})
    {
        Eigen::VectorXd ql = dl.configurationSpace().neutral(), qf = df.configurationSpace().neutral();
        ql[dl.joints()[static_cast<std::size_t>(dl.findJoint("m/j3"))].iq] = std::cos(q3);  // continuous: (cos, sin)
        ql[dl.joints()[static_cast<std::size_t>(dl.findJoint("m/j3"))].iq + 1] = std::sin(q3);
        const Joint &j1 = df.joints()[static_cast<std::size_t>(df.findJoint("m/j1"))];
        const Joint &j2 = df.joints()[static_cast<std::size_t>(df.findJoint("m/j2"))];
        const Joint &j3 = df.joints()[static_cast<std::size_t>(df.findJoint("m/j3"))];
        qf[j1.iq] = 0.4;
        qf[j2.iq] = 0.3;
        qf[j3.iq] = std::cos(q3);
        qf[j3.iq + 1] = std::sin(q3);
        dl.forwardKinematics(ql, a);
        df.forwardKinematics(qf, b);
        const auto &pl = a.linkPoses[static_cast<std::size_t>(dl.findLink("m/d"))];
        const auto &pf = b.linkPoses[static_cast<std::size_t>(df.findLink("m/d"))];
        EXPECT_LT((pl.p - pf.p).norm(), 1e-12);
        EXPECT_LT((pl.R - pf.R).norm(), 1e-12);
        // By hand: d's origin at (0.5, 0, 0) + Rz(0.4) (0.3, 0, 0.2).
        EXPECT_LT((pl.p - Eigen::Vector3d(0.5 + 0.3 * std::cos(0.4), 0.3 * std::sin(0.4), 0.2)).norm(), 1e-12);
    }
}

TEST(UrdfLockedJoints, BadLocksNameTheJointAndTheValue)
{
    EXPECT_THAT(lockError({{"j9", 0.1}}), AllOf(HasSubstr("locked joint 'j9'"), HasSubstr("0.1"), HasSubstr("is not a joint")));
    EXPECT_THAT(lockError({{"j1", 1.5}}),
                AllOf(HasSubstr("locked joint 'j1' value 1.5"), HasSubstr("outside its <limit> [-1, 1]")));
    EXPECT_THAT(lockError({{"j4", 0.0}}), AllOf(HasSubstr("locked joint 'j4'"), HasSubstr("only revolute, continuous and prismatic")));
    EXPECT_THAT(lockError({{"j3", std::nan("")}}), HasSubstr("locked joint 'j3' value"));
}
