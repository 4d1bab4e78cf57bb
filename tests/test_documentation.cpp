/* Tests of affordance/Documentation.h: the SRDF-compatible documentation reader (grippers,
 * handles, contact surfaces, disabled collisions; thesis Sec. 4.1). A well-formed document is
 * checked value by value (poses against rotation matrices written out by hand), then every
 * malformed element or value must throw a DocumentationError naming the file, the element and
 * the value at fault. */
#include "ompl_manip/affordance/Documentation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

using namespace ompl_manip::affordance;
using testing::AllOf;
using testing::HasSubstr;
using testing::Not;

namespace
{
    constexpr double pi = boost::math::constants::pi<double>();
    const std::string SOURCE = "test.srdf";

    /* A document <robot name="thing"> with the given children. */
    std::string robot(const std::string &children)
    {
        return "<?xml version=\"1.0\"?>\n<robot name=\"thing\">\n" + children + "</robot>\n";
    }

    /* The message of the DocumentationError that parsing `xml` throws; a test failure if none. */
    std::string errorOf(const std::string &xml, const std::set<std::string> &links = {},
                        const std::string &source = SOURCE)
    {
        try
        {
            parseDocumentationString(xml, source, links);
        }
        catch (const DocumentationError &e)
        {
            return e.what();
        }
        catch (const std::exception &e)
        {
            ADD_FAILURE() << "not a DocumentationError: " << e.what();
            return "";
        }
        ADD_FAILURE() << "no DocumentationError for:\n" << xml;
        return "";
    }

    std::string polygonErrorOf(const std::vector<Eigen::Vector3d> &vertices)
    {
        ContactSurface c;
        c.name = "c";
        c.link = "l";
        c.vertices = vertices;
        try
        {
            checkContactPolygon(c, "here.srdf: <contact name=\"c\">");
        }
        catch (const DocumentationError &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "checkContactPolygon accepted the polygon";
        return "";
    }

    /* R = Rz(yaw) Ry(pitch) Rx(roll), written out element by element. */
    Eigen::Matrix3d rpyMatrix(double r, double p, double y)
    {
        const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p), cy = std::cos(y),
                     sy = std::sin(y);
        Eigen::Matrix3d R;
        R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
            sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
            -sp, cp * sr, cp * cr;
        return R;
    }

    const std::string SQUARE_CCW = "0 0 0  1 0 0  1 1 0  0 1 0";

    std::string contactWith(const std::string &points, const std::string &extra = "")
    {
        return robot("  <contact name=\"bottom\">\n    <link name=\"base_link\"/>\n    <point>" + points +
                     "</point>\n" + extra + "  </contact>\n");
    }

    std::string gripperWith(const std::string &attributes, const std::string &children)
    {
        return robot("  <gripper" + attributes + ">\n" + children + "  </gripper>\n");
    }

    const std::string LINK = "    <link name=\"gripper_link\"/>\n";

    const std::string FULL = R"(<?xml version="1.0"?>
<robot name="thing">
  <virtual_joint name="root" type="floating" parent_frame="world" child_link="base_link"/>
  <group name="arm">
    <chain base_link="base_link" tip_link="gripper_link"/>
  </group>
  <group name="hand"><link name="gripper_link"/></group>
  <group_state name="home" group="arm">
    <joint name="shoulder" value="0.5"/>
  </group_state>
  <end_effector name="ee" parent_link="gripper_link" group="hand"/>
  <passive_joint name="wheel"/>
  <link_sphere_approximation link="base_link">
    <sphere center="0 0 0" radius="0.1"/>
  </link_sphere_approximation>
  <gripper name="gripper" clearance="0.04" colour="red">
    <link name="gripper_link"/>
    <position xyz="0.07 -0.5 2e-2" rpy="0 1.5707963267948966 0"/>
  </gripper>
  <handle name="handle" clearance="0.05" type="long-axial">
    <link name="base_link"/>
    <position xyz="1 2 3" rpy="0.1 0.2 0.3"/>
  </handle>
  <contact name="bottom" clearance="0.02">
    <link name="base_link"/>
    <point>0.01 0.01 -0.04  0.01 -0.01 -0.04  -0.01 -0.01 -0.04  -0.01 0.01 -0.04</point>
  </contact>
  <disable_collisions link1="base_link" link2="gripper_link" reason="Adjacent"/>
  <disable_collisions link1="gripper_link" link2="finger"/>
</robot>
)";
}  // namespace

/* ---------------------------------------------------------------------------------------------
 * Well-formed documents
 * ------------------------------------------------------------------------------------------- */

TEST(Documentation, ParsesEveryElement)
{
    const Documentation doc = parseDocumentationString(FULL, SOURCE);
    EXPECT_EQ(doc.file, SOURCE);
    EXPECT_EQ(doc.robot, "thing");

    ASSERT_EQ(doc.grippers.size(), 1u);
    const Gripper &g = doc.grippers[0];
    EXPECT_EQ(g.name, "gripper");
    EXPECT_EQ(g.link, "gripper_link");
    EXPECT_DOUBLE_EQ(g.clearance, 0.04);
    EXPECT_TRUE(g.pose.p.isApprox(Eigen::Vector3d(0.07, -0.5, 0.02), 1e-15)) << g.pose.p.transpose();
    // rpy = (0, π/2, 0): a rotation of π/2 about Y maps X to -Z and Z to X.
    Eigen::Matrix3d Rg;
    Rg << 0, 0, 1,  //
        0, 1, 0,    //
        -1, 0, 0;
    EXPECT_LT((g.pose.R - Rg).cwiseAbs().maxCoeff(), 1e-15) << g.pose.R;
    EXPECT_LT((g.pose.R * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);

    ASSERT_EQ(doc.handles.size(), 1u);
    const Handle &h = doc.handles[0];
    EXPECT_EQ(h.name, "handle");
    EXPECT_EQ(h.link, "base_link");
    EXPECT_DOUBLE_EQ(h.clearance, 0.05);
    EXPECT_EQ(h.type, HandleType::LongAxial);
    EXPECT_EQ(h.pose.p, Eigen::Vector3d(1, 2, 3));
    EXPECT_LT((h.pose.R - rpyMatrix(0.1, 0.2, 0.3)).cwiseAbs().maxCoeff(), 1e-14) << h.pose.R;

    ASSERT_EQ(doc.contacts.size(), 1u);
    const ContactSurface &c = doc.contacts[0];
    EXPECT_EQ(c.name, "bottom");
    EXPECT_EQ(c.link, "base_link");
    EXPECT_DOUBLE_EQ(c.clearance, 0.02);
    ASSERT_EQ(c.vertices.size(), 4u);
    EXPECT_EQ(c.vertices[0], Eigen::Vector3d(0.01, 0.01, -0.04));
    EXPECT_EQ(c.vertices[1], Eigen::Vector3d(0.01, -0.01, -0.04));
    EXPECT_EQ(c.vertices[2], Eigen::Vector3d(-0.01, -0.01, -0.04));
    EXPECT_EQ(c.vertices[3], Eigen::Vector3d(-0.01, 0.01, -0.04));
    // Clockwise seen from above: the outward normal points down.
    EXPECT_LT((c.normal() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12) << c.normal().transpose();
    EXPECT_LT((c.centroid() - Eigen::Vector3d(0, 0, -0.04)).norm(), 1e-15);

    ASSERT_EQ(doc.disabledCollisions.size(), 2u);
    EXPECT_EQ(doc.disabledCollisions[0], std::make_pair(std::string("base_link"), std::string("gripper_link")));
    EXPECT_EQ(doc.disabledCollisions[1], std::make_pair(std::string("gripper_link"), std::string("finger")));
}

TEST(Documentation, KnownLinksAreAccepted)
{
    const Documentation doc =
        parseDocumentationString(FULL, SOURCE, {"base_link", "gripper_link", "finger", "unused_link"});
    EXPECT_EQ(doc.grippers.size(), 1u);
    EXPECT_EQ(doc.handles.size(), 1u);
    EXPECT_EQ(doc.contacts.size(), 1u);
    EXPECT_EQ(doc.disabledCollisions.size(), 2u);
}

TEST(Documentation, OnlyIgnoredSrdfElements)
{
    // An HPP/MoveIt SRDF without any of our elements is an empty documentation, not an error.
    const Documentation doc = parseDocumentationString(R"(<?xml version="1.0"?>
<!-- a MoveIt-like SRDF -->
<robot name="ur5">
  <group name="manipulator"><chain base_link="base_link" tip_link="tool0"/></group>
  <group_state name="up" group="manipulator"><joint name="shoulder_pan_joint" value="0"/></group_state>
  <end_effector name="tool" parent_link="tool0" group="manipulator"/>
  <virtual_joint name="fixed_base" type="fixed" parent_frame="world" child_link="base_link"/>
  <passive_joint name="caster"/>
  <link_sphere_approximation link="base_link"><sphere center="0 0 0" radius="0"/></link_sphere_approximation>
</robot>
)",
                                                       "ur5.srdf", {"base_link"});
    EXPECT_EQ(doc.robot, "ur5");
    EXPECT_TRUE(doc.grippers.empty());
    EXPECT_TRUE(doc.handles.empty());
    EXPECT_TRUE(doc.contacts.empty());
    EXPECT_TRUE(doc.disabledCollisions.empty());
}

TEST(Documentation, DefaultsWithoutPositionAndType)
{
    const Documentation doc = parseDocumentationString(robot(R"(
  <gripper name="g" clearance="1">
    <link name="l"/>
  </gripper>
  <handle name="h" clearance=" 0.5 ">
    <link name="l"/>
    <position xyz="0.1 0.2 0.3"/>
  </handle>
  <handle name="r" clearance="2.5E-1">
    <link name="l"/>
    <position rpy="0 0 1.5707963267948966"/>
  </handle>
  <contact name="c">
    <link name="l"/>
    <point>0 0 0 1 0 0 0 1 0</point>
  </contact>
)"),
                                                       SOURCE);
    ASSERT_EQ(doc.grippers.size(), 1u);
    EXPECT_TRUE(doc.grippers[0].pose.isApprox(ompl_manip::model::Transform::Identity(), 0.0));
    ASSERT_EQ(doc.handles.size(), 2u);
    EXPECT_EQ(doc.handles[0].type, HandleType::Fixed);
    EXPECT_DOUBLE_EQ(doc.handles[0].clearance, 0.5);
    EXPECT_EQ(doc.handles[0].pose.R, Eigen::Matrix3d::Identity());
    EXPECT_EQ(doc.handles[0].pose.p, Eigen::Vector3d(0.1, 0.2, 0.3));
    EXPECT_DOUBLE_EQ(doc.handles[1].clearance, 0.25);
    EXPECT_EQ(doc.handles[1].pose.p, Eigen::Vector3d::Zero());
    // yaw = π/2 maps X to Y.
    EXPECT_LT((doc.handles[1].pose.R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
    ASSERT_EQ(doc.contacts.size(), 1u);
    EXPECT_EQ(doc.contacts[0].clearance, 0.0);
    EXPECT_EQ(doc.contacts[0].vertices.size(), 3u);
}

TEST(Documentation, HandleTypes)
{
    const std::vector<std::pair<std::string, HandleType>> cases = {{"fixed", HandleType::Fixed},
                                                                   {"axial", HandleType::Axial},
                                                                   {"long", HandleType::Long},
                                                                   {"long-axial", HandleType::LongAxial},
                                                                   {"long_axial", HandleType::LongAxial}};
    for (const auto &c : cases)
    {
        const Documentation doc = parseDocumentationString(
            robot("<handle name=\"h\" clearance=\"0.1\" type=\"" + c.first + "\"><link name=\"l\"/></handle>"), SOURCE);
        ASSERT_EQ(doc.handles.size(), 1u);
        EXPECT_EQ(doc.handles[0].type, c.second) << c.first;
    }
    EXPECT_STREQ(handleTypeName(HandleType::Fixed), "fixed");
    EXPECT_STREQ(handleTypeName(HandleType::Axial), "axial");
    EXPECT_STREQ(handleTypeName(HandleType::Long), "long");
    EXPECT_STREQ(handleTypeName(HandleType::LongAxial), "long-axial");
}

TEST(Documentation, SameNameInDifferentKindsIsAllowed)
{
    const Documentation doc = parseDocumentationString(robot(R"(
  <gripper name="x" clearance="0.1"><link name="l"/></gripper>
  <handle name="x" clearance="0.1"><link name="l"/></handle>
  <contact name="x"><link name="l"/><point>0 0 0 1 0 0 0 1 0</point></contact>
  <gripper name="y" clearance="0.1"><link name="l"/></gripper>
)"),
                                                       SOURCE);
    ASSERT_EQ(doc.grippers.size(), 2u);
    EXPECT_EQ(doc.grippers[0].name, "x");
    EXPECT_EQ(doc.grippers[1].name, "y");
    EXPECT_EQ(doc.handles.size(), 1u);
    EXPECT_EQ(doc.contacts.size(), 1u);
}

TEST(Documentation, ShapeGivesTheVertexOrder)
{
    // Points listed out of order; <shape> gives the counter-clockwise order of the unit square.
    const Documentation doc =
        parseDocumentationString(contactWith("1 1 0  0 0 0  0 1 0  1 0 0", "    <shape>1 3 0 2</shape>\n"), SOURCE);
    ASSERT_EQ(doc.contacts.size(), 1u);
    const auto &v = doc.contacts[0].vertices;
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0], Eigen::Vector3d(0, 0, 0));
    EXPECT_EQ(v[1], Eigen::Vector3d(1, 0, 0));
    EXPECT_EQ(v[2], Eigen::Vector3d(1, 1, 0));
    EXPECT_EQ(v[3], Eigen::Vector3d(0, 1, 0));
    EXPECT_LT((doc.contacts[0].normal() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);

    // The reverse order flips the normal. Without <shape>, the scrambled order crosses itself.
    const Documentation reversed =
        parseDocumentationString(contactWith("1 1 0  0 0 0  0 1 0  1 0 0", "<shape> 2\n0 3 1 </shape>"), SOURCE);
    EXPECT_LT((reversed.contacts[0].normal() + Eigen::Vector3d::UnitZ()).norm(), 1e-15);
    EXPECT_EQ(reversed.contacts[0].vertices[0], Eigen::Vector3d(0, 1, 0));
    EXPECT_THAT(errorOf(contactWith("1 1 0  0 0 0  0 1 0  1 0 0")),
                AllOf(HasSubstr("<contact name=\"bottom\">"), HasSubstr("zero area")));
}

TEST(Documentation, ShapeMayUseASubsetOfThePoints)
{
    // The centre point (index 4) is not a vertex of the polygon.
    const Documentation doc = parseDocumentationString(
        contactWith("0 0 0  2 0 0  2 2 0  0 2 0  1 1 0", "    <shape>0 1 2</shape>\n"), SOURCE);
    const auto &v = doc.contacts[0].vertices;
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[2], Eigen::Vector3d(2, 2, 0));
    EXPECT_LT((doc.contacts[0].centroid() - Eigen::Vector3d(4.0 / 3.0, 2.0 / 3.0, 0)).norm(), 1e-15);
}

TEST(ContactSurface, NormalAndCentroidOfSquares)
{
    ContactSurface ccw;
    ccw.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    EXPECT_LT((ccw.normal() - Eigen::Vector3d(0, 0, 1)).norm(), 1e-15) << ccw.normal().transpose();
    EXPECT_LT((ccw.centroid() - Eigen::Vector3d(0.5, 0.5, 0)).norm(), 1e-15);
    EXPECT_NO_THROW(checkContactPolygon(ccw, "ccw"));

    ContactSurface cw;
    cw.vertices = {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
    EXPECT_LT((cw.normal() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15) << cw.normal().transpose();
    EXPECT_NO_THROW(checkContactPolygon(cw, "cw"));

    // A square in the plane x = 2, counter-clockwise seen from +X: normal +X, centroid (2, 0, 0).
    ContactSurface side;
    side.vertices = {{2, -1, -1}, {2, 1, -1}, {2, 1, 1}, {2, -1, 1}};
    EXPECT_LT((side.normal() - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15) << side.normal().transpose();
    EXPECT_LT((side.centroid() - Eigen::Vector3d(2, 0, 0)).norm(), 1e-15);
    EXPECT_NO_THROW(checkContactPolygon(side, "side"));

    // A tilted triangle: the normal is the normalized cross product of two edges.
    ContactSurface tri;
    tri.vertices = {{0, 0, 0}, {1, 0, 1}, {0, 1, 1}};
    const Eigen::Vector3d expected = Eigen::Vector3d(1, 0, 1).cross(Eigen::Vector3d(0, 1, 1)).normalized();
    EXPECT_LT((tri.normal() - expected).norm(), 1e-15);
    EXPECT_LT((tri.normal() - Eigen::Vector3d(-1, -1, 1) / std::sqrt(3.0)).norm(), 1e-15);
    EXPECT_NO_THROW(checkContactPolygon(tri, "tri"));
}

TEST(Documentation, DemoModels)
{
    const std::string dir = std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/";
    const Documentation ball = parseDocumentationFile(dir + "ball.srdf", {"base_link"});
    EXPECT_EQ(ball.robot, "ball");
    ASSERT_EQ(ball.handles.size(), 1u);
    EXPECT_EQ(ball.handles[0].type, HandleType::Axial);
    ASSERT_EQ(ball.contacts.size(), 1u);
    EXPECT_LT((ball.contacts[0].normal() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);

    const Documentation table = parseDocumentationFile(dir + "table.srdf");
    ASSERT_EQ(table.contacts.size(), 1u);
    EXPECT_LT((table.contacts[0].normal() - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);

    const Documentation ur5 = parseDocumentationFile(dir + "ur5.srdf");
    ASSERT_EQ(ur5.grippers.size(), 1u);
    EXPECT_EQ(ur5.grippers[0].link, "gripper_link");
    EXPECT_DOUBLE_EQ(ur5.grippers[0].clearance, 0.04);
    EXPECT_EQ(ur5.disabledCollisions.size(), 2u);
}

/* ---------------------------------------------------------------------------------------------
 * Malformed documents: one test per element or value
 * ------------------------------------------------------------------------------------------- */

TEST(DocumentationError, MissingRoot)
{
    const std::string m = errorOf("<?xml version=\"1.0\"?>\n<!-- no element at all -->\n");
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("root"), HasSubstr("<robot")));
}

TEST(DocumentationError, EmptyString)
{
    EXPECT_THAT(errorOf(""), AllOf(HasSubstr(SOURCE + ": malformed XML: "), HasSubstr("XML_ERROR_EMPTY_DOCUMENT")));
}

TEST(DocumentationError, RootIsNotRobot)
{
    const std::string m = errorOf("<?xml version=\"1.0\"?>\n<model name=\"thing\"/>\n");
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<model>"), HasSubstr("<robot>"), HasSubstr("line 2")));
}

TEST(DocumentationError, RobotWithoutName)
{
    const std::string m = errorOf("<robot>\n</robot>\n");
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<robot>"), HasSubstr("\"name\"")));
}

TEST(DocumentationError, MissingGripperName)
{
    const std::string m = errorOf(gripperWith(" clearance=\"0.1\"", LINK));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE + ": <gripper>: "), HasSubstr("missing"), HasSubstr("\"name\""),
                         HasSubstr("(line 3)")));
}

TEST(DocumentationError, EmptyGripperName)
{
    const std::string m = errorOf(gripperWith(" name=\"\" clearance=\"0.1\"", LINK));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"\">"), HasSubstr("\"name\" is empty")));
}

TEST(DocumentationError, DuplicateGripperName)
{
    const std::string m = errorOf(robot(R"(  <gripper name="g" clearance="0.1"><link name="a"/></gripper>
  <gripper name="g" clearance="0.2"><link name="b"/></gripper>
)"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\">"),
                         HasSubstr("duplicate gripper name \"g\""),
                         HasSubstr("line 3"), HasSubstr("(line 4)")));
}

TEST(DocumentationError, DuplicateHandleName)
{
    const std::string m = errorOf(robot(R"(  <handle name="h" clearance="0.1"><link name="a"/></handle>
  <handle name="h" clearance="0.1"><link name="a"/></handle>
)"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<handle name=\"h\">"),
                         HasSubstr("duplicate handle name \"h\"")));
}

TEST(DocumentationError, DuplicateContactName)
{
    const std::string contact = "  <contact name=\"c\"><link name=\"a\"/><point>0 0 0 1 0 0 0 1 0</point></contact>\n";
    const std::string m = errorOf(robot(contact + contact));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"c\">"),
                         HasSubstr("duplicate contact name \"c\"")));
}

TEST(DocumentationError, MissingClearance)
{
    const std::string m = errorOf(gripperWith(" name=\"g\"", LINK));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\">"), HasSubstr("missing"),
                         HasSubstr("\"clearance\"")));
}

TEST(DocumentationError, MissingHandleClearance)
{
    const std::string m = errorOf(robot("<handle name=\"h\"><link name=\"l\"/></handle>"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<handle name=\"h\">"), HasSubstr("\"clearance\"")));
}

TEST(DocumentationError, NegativeClearance)
{
    const std::string m = errorOf(gripperWith(" name=\"g\" clearance=\"-0.1\"", LINK));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\">"), HasSubstr("clearance \"-0.1\""),
                         HasSubstr("> 0")));
}

TEST(DocumentationError, ZeroGripperClearance)
{
    const std::string m = errorOf(gripperWith(" name=\"g\" clearance=\"0\"", LINK));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\">"), HasSubstr("clearance \"0\"")));
}

TEST(DocumentationError, NegativeContactClearance)
{
    const std::string m = errorOf(robot(
        "<contact name=\"c\" clearance=\"-1e-3\"><link name=\"l\"/><point>0 0 0 1 0 0 0 1 0</point></contact>"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"c\">"), HasSubstr("clearance \"-1e-3\""),
                         HasSubstr(">= 0")));
}

TEST(DocumentationError, NonNumericClearance)
{
    const std::string m = errorOf(gripperWith(" name=\"g\" clearance=\"0.1abc\"", LINK));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\">"), HasSubstr("clearance \"0.1abc\""),
                         HasSubstr("not a finite number")));
}

TEST(DocumentationError, NanClearance)
{
    const std::string m = errorOf(gripperWith(" name=\"g\" clearance=\"nan\"", LINK));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\">"), HasSubstr("clearance \"nan\"")));
}

TEST(DocumentationError, InfiniteClearance)
{
    for (const std::string value : {"inf", "Infinity", "1e999", "0x1p-3", "1 2", ""})
    {
        const std::string m = errorOf(gripperWith(" name=\"g\" clearance=\"" + value + "\"", LINK));
        EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\">"),
                             HasSubstr("clearance \"" + value + "\"")))
            << value;
    }
}

TEST(DocumentationError, MissingLink)
{
    const std::string m = errorOf(gripperWith(" name=\"g\" clearance=\"0.1\"", "    <position xyz=\"0 0 0\"/>\n"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\">"), HasSubstr("missing"),
                         HasSubstr("<link>")));
}

TEST(DocumentationError, TwoLinks)
{
    const std::string m =
        errorOf(gripperWith(" name=\"g\" clearance=\"0.1\"", LINK + "    <link name=\"other_link\"/>\n"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\">"), HasSubstr("more than one <link>"),
                         HasSubstr("(line 5)")));
}

TEST(DocumentationError, LinkWithoutName)
{
    const std::string m = errorOf(robot("<handle name=\"h\" clearance=\"0.1\"><link/></handle>"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<handle name=\"h\"> <link>"), HasSubstr("\"name\"")));
}

TEST(DocumentationError, TwoPositions)
{
    const std::string m = errorOf(gripperWith(" name=\"g\" clearance=\"0.1\"",
                                              LINK + "    <position xyz=\"0 0 0\"/>\n    <position xyz=\"1 0 0\"/>\n"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\">"), HasSubstr("more than one <position>")));
}

TEST(DocumentationError, XyzWithTwoNumbers)
{
    const std::string m =
        errorOf(gripperWith(" name=\"g\" clearance=\"0.1\"", LINK + "    <position xyz=\"0.1 0.2\" rpy=\"0 0 0\"/>\n"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\"> <position>"), HasSubstr("xyz \"0.1 0.2\""),
                         HasSubstr("3 numbers, got 2")));
}

TEST(DocumentationError, XyzWithFourNumbers)
{
    const std::string m = errorOf(
        robot("<handle name=\"h\" clearance=\"1\"><link name=\"l\"/><position xyz=\"1 2 3 4\"/></handle>"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<handle name=\"h\"> <position>"), HasSubstr("xyz \"1 2 3 4\"")));
}

TEST(DocumentationError, NonNumericRpy)
{
    const std::string m =
        errorOf(gripperWith(" name=\"g\" clearance=\"0.1\"", LINK + "    <position xyz=\"0 0 0\" rpy=\"0 pi 0\"/>\n"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"g\"> <position>"), HasSubstr("rpy \"0 pi 0\""),
                         HasSubstr("\"pi\" is not a finite number")));
}

TEST(DocumentationError, UnknownHandleType)
{
    const std::string xml = R"(<robot name="ball">
  <handle name="handle" clearance="0.05" type="sideways">
    <link name="base_link"/>
  </handle>
</robot>)";
    const std::string m = errorOf(xml, {}, "ball.srdf");
    EXPECT_EQ(m, "ball.srdf: <handle name=\"handle\">: type \"sideways\" is not one of fixed, axial, long, long-axial "
                 "(line 2)");
}

TEST(DocumentationError, ContactWithTwoPoints)
{
    const std::string m = errorOf(contactWith("0 0 0  1 0 0"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\"> <point>"), HasSubstr("2 vertices"),
                         HasSubstr("\"0 0 0  1 0 0\""), HasSubstr("at least 3")));
}

TEST(DocumentationError, MissingPoint)
{
    const std::string m = errorOf(robot("<contact name=\"c\"><link name=\"l\"/></contact>"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"c\">"), HasSubstr("<point>")));
}

TEST(DocumentationError, PointCountNotMultipleOfThree)
{
    const std::string m = errorOf(contactWith("0 0 0  1 0 0  1 1 0  0 1"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\"> <point>"), HasSubstr("11 numbers"),
                         HasSubstr("\"0 0 0  1 0 0  1 1 0  0 1\""), HasSubstr("multiple of 3")));
}

TEST(DocumentationError, NonNumericPoint)
{
    const std::string m = errorOf(contactWith("0 0 0  1 0 0  1 1 0  0 one 0"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\"> <point>"), HasSubstr("\"one\""),
                         HasSubstr("vertex 3")));
}

TEST(DocumentationError, NonPlanarPolygon)
{
    // A regular hexagon with vertex 2 lifted by 1 cm.
    const std::string m =
        errorOf(contactWith("1 0 0  0.5 0.8660254 0  -0.5 0.8660254 0.01  "
                            "-1 0 0  -0.5 -0.8660254 0  0.5 -0.8660254 0"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\">"), HasSubstr("not planar"),
                         HasSubstr("vertex 2 (-0.5 0.8660254 0.01)"), HasSubstr("(line 5)")));
}

TEST(DocumentationError, AlmostPlanarPolygonIsAccepted)
{
    // 1e-7 m out of the plane is within the 1e-6 m tolerance.
    EXPECT_NO_THROW(parseDocumentationString(contactWith("0 0 0  1 0 0  1 1 1e-7  0 1 0"), SOURCE));
}

TEST(DocumentationError, NonConvexDart)
{
    // An arrowhead: vertex 3 is a reflex vertex.
    const std::string m = errorOf(contactWith("0 0 0  2 1 0  0 2 0  0.5 1 0"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\">"), HasSubstr("not convex"),
                         HasSubstr("vertex 3 (0.5 1 0)")));
}

TEST(DocumentationError, SelfCrossingStar)
{
    // A pentagram turns the same way at every vertex but winds twice around its normal.
    std::vector<Eigen::Vector3d> star;
    for (int k : {0, 2, 4, 1, 3})
        star.emplace_back(std::cos(2 * pi * k / 5), std::sin(2 * pi * k / 5), 0.0);
    const std::string m = polygonErrorOf(star);
    EXPECT_THAT(m, AllOf(HasSubstr("here.srdf: <contact name=\"c\">"), HasSubstr("not convex"), HasSubstr("winds 2")));
}

TEST(DocumentationError, CollinearVertices)
{
    const std::string m = errorOf(contactWith("0 0 0  1 0 0  2 0 0  2 1 0  0 1 0"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\">"), HasSubstr("vertex 1 (1 0 0)"),
                         HasSubstr("collinear")));
}

TEST(DocumentationError, AllVerticesCollinear)
{
    const std::string m = polygonErrorOf({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
    EXPECT_THAT(m, AllOf(HasSubstr("here.srdf: <contact name=\"c\">"), HasSubstr("zero area")));
}

TEST(DocumentationError, RepeatedVertex)
{
    const std::string m = errorOf(contactWith("0 0 0  1 0 0  1 1 0  1 0 0  0 1 0"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\">"), HasSubstr("vertices 1 and 3"),
                         HasSubstr("(1 0 0)")));
}

TEST(DocumentationError, RepeatedShapeIndex)
{
    const std::string m = errorOf(contactWith(SQUARE_CCW, "<shape>0 1 2 1</shape>"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\"> <shape>"),
                         HasSubstr("index 1 is repeated")));
}

TEST(DocumentationError, ShapeIndexOutOfRange)
{
    const std::string m = errorOf(contactWith(SQUARE_CCW, "<shape>0 1 2 4</shape>"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\"> <shape>"),
                         HasSubstr("index 4 is out of range"), HasSubstr("4 vertices")));
}

TEST(DocumentationError, NegativeShapeIndex)
{
    const std::string m = errorOf(contactWith(SQUARE_CCW, "<shape>0 1 -2</shape>"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\"> <shape>"), HasSubstr("\"-2\"")));
}

TEST(DocumentationError, ShapeWithTwoIndices)
{
    const std::string m = errorOf(contactWith(SQUARE_CCW, "<shape>0 1</shape>"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"bottom\"> <shape>"), HasSubstr("\"0 1\""),
                         HasSubstr("at least 3")));
}

TEST(DocumentationError, DisableCollisionsWithoutLink2)
{
    const std::string m = errorOf(robot("  <disable_collisions link1=\"a\" reason=\"Never\"/>\n"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<disable_collisions>"), HasSubstr("missing"),
                         HasSubstr("\"link2\""), HasSubstr("(line 3)")));
}

TEST(DocumentationError, DisableCollisionsWithEmptyLink1)
{
    const std::string m = errorOf(robot("  <disable_collisions link1=\"\" link2=\"b\"/>\n"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<disable_collisions>"), HasSubstr("\"link1\" is empty")));
}

TEST(DocumentationError, UnknownLink)
{
    const std::set<std::string> links = {"base_link", "gripper_link", "finger"};
    std::string m = errorOf(FULL, {"base_link", "finger"});
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name=\"gripper\"> <link>"),
                         HasSubstr("\"gripper_link\" is not a link")));

    m = errorOf(robot("<handle name=\"h\" clearance=\"1\"><link name=\"lid\"/></handle>"), links);
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<handle name=\"h\"> <link>"), HasSubstr("\"lid\"")));

    m = errorOf(robot("<contact name=\"c\"><link name=\"lid\"/><point>0 0 0 1 0 0 0 1 0</point></contact>"), links);
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"c\"> <link>"), HasSubstr("\"lid\"")));

    m = errorOf(robot("<disable_collisions link1=\"base_link\" link2=\"wheel\"/>"), links);
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<disable_collisions link1=\"base_link\" link2=\"wheel\">"),
                         HasSubstr("link2 \"wheel\" is not a link")));
}

TEST(DocumentationError, MissingFile)
{
    const std::string file = "/nonexistent/dir/missing.srdf";
    try
    {
        parseDocumentationFile(file);
        FAIL() << "no DocumentationError for a missing file";
    }
    catch (const DocumentationError &e)
    {
        EXPECT_THAT(e.what(), AllOf(HasSubstr(file), HasSubstr("XML_ERROR_FILE_NOT_FOUND")));
    }
}

TEST(DocumentationError, MalformedXml)
{
    const std::string m = errorOf("<robot name=\"thing\">\n  <gripper name=\"g\" clearance=\"0.1\">\n</robot>\n");
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("malformed XML"), HasSubstr("XML_ERROR_MISMATCHED_ELEMENT")));
    EXPECT_THAT(m, Not(HasSubstr("line 0")));
}

TEST(DocumentationError, MalformedXmlFile)
{
    const std::string file = testing::TempDir() + "ompl_manip_test_documentation_malformed.srdf";
    {
        FILE *f = std::fopen(file.c_str(), "w");
        ASSERT_NE(f, nullptr);
        std::fputs("<robot name=\"x\">\n<gripper name=\"g\" clearance=\"0.1\"\n</robot>\n", f);
        std::fclose(f);
    }
    try
    {
        parseDocumentationFile(file);
        ADD_FAILURE() << "no DocumentationError for a malformed file";
    }
    catch (const DocumentationError &e)
    {
        EXPECT_THAT(e.what(), AllOf(HasSubstr(file), HasSubstr("malformed XML"), HasSubstr("XML_ERROR")));
    }
    std::remove(file.c_str());
}
