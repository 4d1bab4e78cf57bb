/* Tests of the documentation checks (include/ompl_manip/affordance/Documentation.h, "Validated"):
 * the robot name against the URDF's, disabled collisions of a link with itself, names that would
 * break the graph's state names, clearance ranges, contact polygons out of range, far from their
 * link or facing into it, and the linear-time polygon check on 60,000 vertices. Every error must
 * name the file, the element and the value. */
#include "ompl_manip/affordance/Documentation.h"
#include "ompl_manip/affordance/DocumentationFrames.h"
#include "ompl_manip/model/Device.h"
#include "ompl_manip/model/UrdfLoader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace ompl_manip;
using namespace ompl_manip::affordance;
using testing::AllOf;
using testing::HasSubstr;

namespace
{
    constexpr double pi = boost::math::constants::pi<double>();
    const std::string SOURCE = "thing.srdf";
    const std::string MODELS = std::string(OMPL_MANIP_SOURCE_DIR) + "/demos/models/";

    std::string robot(const std::string &children, const std::string &name = "thing")
    {
        return "<?xml version=\"1.0\"?>\n<robot name=\"" + name + "\">\n" + children + "</robot>\n";
    }

    template <typename F>
    std::string documentationError(F &&f)
    {
        try
        {
            f();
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
        ADD_FAILURE() << "no DocumentationError";
        return "";
    }

    std::string errorOf(const std::string &xml, const std::string &urdfRobot = "")
    {
        return documentationError([&] { parseDocumentationString(xml, SOURCE, {}, urdfRobot); });
    }

    /* A regular n-gon of radius r in the plane z, counter-clockwise seen from +Z. */
    std::vector<Eigen::Vector3d> regularPolygon(std::size_t n, double r, double z = 0.0)
    {
        std::vector<Eigen::Vector3d> v;
        v.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const double a = 2.0 * pi * static_cast<double>(i) / static_cast<double>(n);
            v.emplace_back(r * std::cos(a), r * std::sin(a), z);
        }
        return v;
    }

    std::string pointText(const std::vector<Eigen::Vector3d> &vertices)
    {
        std::ostringstream s;
        s.precision(17);
        for (const auto &v : vertices)
            s << v.x() << " " << v.y() << " " << v.z() << "  ";
        return s.str();
    }

    ContactSurface square(const std::string &name, const std::string &link, double half, const Eigen::Vector3d &c,
                          bool up)
    {
        ContactSurface s;
        s.name = name;
        s.link = link;
        s.vertices = {c + Eigen::Vector3d(-half, -half, 0), c + Eigen::Vector3d(half, -half, 0),
                      c + Eigen::Vector3d(half, half, 0), c + Eigen::Vector3d(-half, half, 0)};
        if (!up)
            std::reverse(s.vertices.begin(), s.vertices.end());
        return s;
    }

    /* The demo ball, table and open box, and the UR5, without documentation frames. */
    model::DeviceBuilder demoModels()
    {
        model::DeviceBuilder b;
        b.addUrdfModel("table", MODELS + "table.urdf");
        b.addUrdfModel("box", MODELS + "open_box.urdf");
        b.addUrdfModel("ball", MODELS + "ball.urdf", model::RootJoint::floating({-1, -1, 0}, {1, 1, 2}));
        b.addUrdfModel("ur5", MODELS + "ur5.urdf");
        return b;
    }

    std::string framesError(const std::string &model, const Documentation &doc)
    {
        model::DeviceBuilder b = demoModels();
        const std::size_t frames = b.device().frames().size();
        const std::string m = documentationError([&] { addDocumentationFrames(b, model, doc); });
        EXPECT_EQ(b.device().frames().size(), frames) << "a refused documentation adds no frame";
        return m;
    }

    Documentation withContact(const std::string &file, const ContactSurface &c)
    {
        Documentation d;
        d.file = file;
        d.contacts.push_back(c);
        return d;
    }
}  // namespace

/* --------------------------------------------------------------------------- robot name */

TEST(DocumentationRobot, NameMustBeTheUrdfs)
{
    EXPECT_NO_THROW(parseDocumentationString(robot(""), SOURCE, {}, "thing"));
    EXPECT_NO_THROW(parseDocumentationString(robot(""), SOURCE, {}, ""));  // not checked
    EXPECT_THAT(errorOf(robot(""), "ur5"),
                AllOf(HasSubstr(SOURCE), HasSubstr("<robot name=\"thing\">"), HasSubstr("\"ur5\""),
                      HasSubstr("another model"), HasSubstr("(line 2)")));
    // The demo files with their URDFs, and a documentation put on the wrong model.
    EXPECT_NO_THROW(parseDocumentationFile(MODELS + "ball.srdf", {"base_link"},
                                           model::urdfRobotName(MODELS + "ball.urdf")));
    const std::string m = documentationError([&] {
        parseDocumentationFile(MODELS + "ur5.srdf", {}, model::urdfRobotName(MODELS + "ball.urdf"));
    });
    EXPECT_THAT(m, AllOf(HasSubstr("ur5.srdf"), HasSubstr("\"ur5\""), HasSubstr("\"ball\"")));
}

/* --------------------------------------------------------------------------- elements */

TEST(DocumentationElements, DisableCollisionsOfALinkWithItself)
{
    const std::string m = errorOf(robot("  <disable_collisions link1=\"palm\" link2=\"palm\" reason=\"x\"/>\n"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<disable_collisions link1=\"palm\" link2=\"palm\">"),
                         HasSubstr("same link \"palm\""), HasSubstr("(line 3)")));
}

TEST(DocumentationElements, NamesThatBreakGraphNames)
{
    // As XML attribute text: a newline and a tab as character references.
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"a&gt;b", "'>'"},      {"a&lt;b", "'<'"},   {"a/b", "'/'"},
        {"a|b", "'|'"},         {"a,b", "','"},      {"a:b", "':'"},
        {"a&#10;b", "control"}, {"a&#9;b", "control"}, {" a", "whitespace"},
        {"a ", "whitespace"}};
    for (const auto &c : bad)
    {
        SCOPED_TRACE(c.first);
        const std::string gripper = robot("  <gripper name=\"" + c.first +
                                          "\" clearance=\"0.1\"><link name=\"l\"/></gripper>\n");
        EXPECT_THAT(errorOf(gripper), AllOf(HasSubstr(SOURCE), HasSubstr("<gripper name="), HasSubstr("gripper name"),
                                            HasSubstr(c.second), HasSubstr("(line 3)")));
        const std::string handle = robot("  <handle name=\"" + c.first +
                                         "\" clearance=\"0.1\"><link name=\"l\"/></handle>\n");
        EXPECT_THAT(errorOf(handle), AllOf(HasSubstr("handle name"), HasSubstr(c.second)));
        const std::string contact = robot("  <contact name=\"" + c.first +
                                          "\"><link name=\"l\"/><point>0 0 0 1 0 0 0 1 0</point></contact>\n");
        EXPECT_THAT(errorOf(contact), AllOf(HasSubstr("contact name"), HasSubstr(c.second)));
    }
    // Spaces inside a name, dots, dashes and non-ASCII letters are fine.
    EXPECT_NO_THROW(parseDocumentationString(
        robot("  <handle name=\"left handle.v2-ä\" clearance=\"0.1\"><link name=\"l\"/></handle>\n"), SOURCE));
    EXPECT_EQ(invalidNameReason("gripper"), "");
    EXPECT_NE(invalidNameReason(""), "");
}

TEST(DocumentationElements, ClearanceRange)
{
    auto gripper = [](const std::string &clearance) {
        return robot("  <gripper name=\"g\" clearance=\"" + clearance + "\"><link name=\"l\"/></gripper>\n");
    };
    EXPECT_NO_THROW(parseDocumentationString(gripper("1"), SOURCE));
    for (const std::string c : {"1.5", "1e308"})
        EXPECT_THAT(errorOf(gripper(c)), AllOf(HasSubstr("<gripper name=\"g\">"), HasSubstr("clearance \"" + c + "\""),
                                               HasSubstr("maximum 1 m")));
    EXPECT_THAT(errorOf(robot("  <contact name=\"c\" clearance=\"2\"><link name=\"l\"/>"
                              "<point>0 0 0 1 0 0 0 1 0</point></contact>\n")),
                AllOf(HasSubstr("<contact name=\"c\">"), HasSubstr("clearance \"2\"")));
}

/* --------------------------------------------------------------------------- polygons */

TEST(DocumentationPolygon, CoordinatesOutOfRange)
{
    const std::string m = errorOf(robot("  <contact name=\"c\"><link name=\"l\"/>"
                                        "<point>0 0 0  1e308 0 0  0 1 0</point></contact>\n"));
    EXPECT_THAT(m, AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"c\">"), HasSubstr("vertex 1"),
                         HasSubstr("out of range")));
}

TEST(DocumentationPolygon, SixtyThousandVertices)
{
    // The equal-vertex search was quadratic (more than 20 s here); it is linear now. Not timed:
    // a quadratic check would make the suite visibly slow.
    const std::size_t n = 60000;
    const std::vector<Eigen::Vector3d> circle = regularPolygon(n, 0.5);
    ContactSurface c;
    c.name = "disc";
    c.link = "l";
    c.vertices = circle;
    EXPECT_NO_THROW(checkContactPolygon(c, "here"));
    const Documentation doc = parseDocumentationString(
        robot("  <contact name=\"disc\"><link name=\"l\"/><point>" + pointText(circle) + "</point></contact>\n"),
        SOURCE);
    ASSERT_EQ(doc.contacts.size(), 1u);
    EXPECT_EQ(doc.contacts[0].vertices.size(), n);
    EXPECT_LT((doc.contacts[0].normal() - Eigen::Vector3d::UnitZ()).norm(), 1e-9);

    // A repeated vertex far from its copy in the order, a reflex vertex, the reversed order on
    // the device's side is checked elsewhere.
    ContactSurface repeated = c;
    repeated.vertices[40000] = repeated.vertices[123];
    EXPECT_THAT(documentationError([&] { checkContactPolygon(repeated, "here"); }),
                HasSubstr("vertices 123 and 40000 are equal"));
    ContactSurface dent = c;
    dent.vertices[30000] *= 0.99;
    EXPECT_THAT(documentationError([&] { checkContactPolygon(dent, "here"); }), HasSubstr("not convex"));
}

TEST(DocumentationPolygon, DemoContactsOnTheirLinks)
{
    // The table top (a mesh above four box legs), the open box floor (walls above it: the
    // nearest element, the floor, decides) and the ball bottom.
    model::DeviceBuilder b = demoModels();
    for (const std::string model : {"table", "open_box", "ball"})
    {
        SCOPED_TRACE(model);
        const Documentation doc = parseDocumentationFile(MODELS + model + ".srdf");
        EXPECT_NO_THROW(addDocumentationFrames(b, model == "open_box" ? "box" : model, doc));
    }
    const model::DeviceConstPtr device = b.build();
    EXPECT_NO_THROW(documentationFrames(*device, "table", parseDocumentationFile(MODELS + "table.srdf")));
}

TEST(DocumentationPolygon, FacingIntoTheLink)
{
    // The ball's bottom square listed the other way: its normal points up, into the ball.
    ContactSurface c = square("bottom", "base_link", 0.01, Eigen::Vector3d(0, 0, -0.04), true);
    EXPECT_THAT(framesError("ball", withContact("ball.srdf", c)),
                AllOf(HasSubstr("ball.srdf"), HasSubstr("<contact name=\"bottom\">"), HasSubstr("(0 0 1)"),
                      HasSubstr("does not point away from link 'base_link'"), HasSubstr("sphere")));
    // The table top listed clockwise from above; the table's top is a mesh.
    c = square("top", "base_link", 0.5, Eigen::Vector3d::Zero(), false);
    EXPECT_THAT(framesError("table", withContact("table.srdf", c)),
                AllOf(HasSubstr("table.srdf"), HasSubstr("(0 0 -1)"), HasSubstr("mesh")));
    // The open box's floor facing down.
    c = square("floor", "base_link", 0.09, Eigen::Vector3d::Zero(), false);
    EXPECT_THAT(framesError("box", withContact("open_box.srdf", c)), HasSubstr("does not point away"));
    // Under the table top facing down is fine (a surface can hang below).
    c = square("under", "base_link", 0.5, Eigen::Vector3d(0, 0, -0.04), false);
    model::DeviceBuilder b = demoModels();
    EXPECT_NO_THROW(addDocumentationFrames(b, "table", withContact("table.srdf", c)));
}

TEST(DocumentationPolygon, FarFromTheLink)
{
    // 10 m above the ball.
    ContactSurface c = square("top", "base_link", 0.01, Eigen::Vector3d(0, 0, 10), true);
    EXPECT_THAT(framesError("ball", withContact("ball.srdf", c)),
                AllOf(HasSubstr("ball.srdf"), HasSubstr("<contact name=\"top\">"), HasSubstr("vertex 0"),
                      HasSubstr("collision geometry of link 'base_link'"), HasSubstr("maximum 2 m")));
    // A link without collision geometry: measured from the link origin.
    c = square("pad", "tool0", 0.01, Eigen::Vector3d(0, 0, 3), true);
    EXPECT_THAT(framesError("ur5", withContact("ur5.srdf", c)),
                AllOf(HasSubstr("origin of link 'tool0'"), HasSubstr("no collision geometry")));
    c = square("pad", "tool0", 0.01, Eigen::Vector3d(0, 0, 0.05), true);
    model::DeviceBuilder b = demoModels();
    EXPECT_NO_THROW(addDocumentationFrames(b, "ur5", withContact("ur5.srdf", c)));
}

TEST(DocumentationFrames, ProgrammaticDocumentationsAreCheckedToo)
{
    Documentation doc;
    doc.file = "ur5.srdf";
    Gripper g;
    g.name = "grip > per";
    g.link = "gripper_link";
    g.clearance = 0.05;
    doc.grippers.push_back(g);
    EXPECT_THAT(framesError("ur5", doc),
                AllOf(HasSubstr("ur5.srdf"), HasSubstr("<gripper name=\"grip > per\">"), HasSubstr("'>'")));
    doc.grippers[0].name = "gripper";
    doc.grippers[0].clearance = 5.0;
    EXPECT_THAT(framesError("ur5", doc), AllOf(HasSubstr("clearance 5"), HasSubstr("(0, 1]")));
    doc.grippers[0].clearance = 0.05;
    ContactSurface c = square("bottom", "base_link", 0.01, Eigen::Vector3d(0, 0, -0.04), false);
    c.clearance = -0.1;
    EXPECT_THAT(framesError("ball", withContact("ball.srdf", c)), HasSubstr("clearance -0.1"));
}

/* --------------------------------------------------------------------------- robot contacts */

TEST(DocumentationContact, RobotContactErrorsNameFileElementAndValue)
{
    // A sole: four points under a foot, outward normal -z (clockwise seen from above).
    const std::string sole = "<point>0.1 0.05 0  0.1 -0.05 0  -0.1 -0.05 0  -0.1 0.05 0</point>";
    auto foot = [&](const std::string &link, const std::string &body) {
        return robot("  <contact name=\"left_foot\" clearance=\"0.03\"><link name=\"" + link + "\"/>" + body +
                     "</contact>\n");
    };
    // Accepted: the sole with its normal stated (any length).
    EXPECT_NO_THROW(parseDocumentationString(foot("foot", sole + "<normal xyz=\"0 0 -2\"/>"), SOURCE));
    const Documentation ok = parseDocumentationString(foot("foot", sole), SOURCE);
    ASSERT_EQ(ok.contacts.size(), 1u);
    EXPECT_LE((ok.contacts[0].normal() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
    // Unknown link (the parser is given the URDF's links).
    EXPECT_THAT(documentationError([&] { parseDocumentationString(foot("toe", sole), SOURCE, {"foot", "shin"}); }),
                AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"left_foot\">"), HasSubstr("\"toe\""),
                      HasSubstr("not a link")));
    // No point, or fewer than three.
    EXPECT_THAT(errorOf(foot("foot", "")), AllOf(HasSubstr("<contact name=\"left_foot\">"), HasSubstr("<point>")));
    EXPECT_THAT(errorOf(foot("foot", "<point></point>")),
                AllOf(HasSubstr("<contact name=\"left_foot\"> <point>"), HasSubstr("0 vertices")));
    EXPECT_THAT(errorOf(foot("foot", "<point>0 0 0  1 0 0</point>")),
                AllOf(HasSubstr("2 vertices"), HasSubstr("at least 3")));
    // Bad normals: reversed (the vertex order says -z), oblique, zero, malformed, missing xyz.
    EXPECT_THAT(errorOf(foot("foot", sole + "<normal xyz=\"0 0 1\"/>")),
                AllOf(HasSubstr(SOURCE), HasSubstr("<contact name=\"left_foot\"> <normal>"), HasSubstr("\"0 0 1\""),
                      HasSubstr("(0 0 -1)"), HasSubstr("reverse the vertex order")));
    EXPECT_THAT(errorOf(foot("foot", sole + "<normal xyz=\"0 0.1 -1\"/>")),
                AllOf(HasSubstr("\"0 0.1 -1\""), HasSubstr("not the outward normal"),
                      testing::Not(HasSubstr("reverse"))));
    EXPECT_THAT(errorOf(foot("foot", sole + "<normal xyz=\"0 0 0\"/>")),
                AllOf(HasSubstr("<normal>"), HasSubstr("\"0 0 0\""), HasSubstr("zero vector")));
    EXPECT_THAT(errorOf(foot("foot", sole + "<normal xyz=\"0 0\"/>")), AllOf(HasSubstr("<normal>"), HasSubstr("3 numbers")));
    EXPECT_THAT(errorOf(foot("foot", sole + "<normal/>")), AllOf(HasSubstr("<normal>"), HasSubstr("\"xyz\"")));
    EXPECT_THAT(errorOf(foot("foot", sole + "<normal xyz=\"0 0 -1\"/><normal xyz=\"0 0 -1\"/>")),
                HasSubstr("more than one <normal>"));
}
