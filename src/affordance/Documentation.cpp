/* Object documentation (thesis Sec. 4.1): the SRDF-compatible reader of grippers, handles, contact
 * surfaces and disabled collision pairs. Every error names the file, the element and the value. */
#include "ompl_manip/affordance/Documentation.h"
#include "ompl_manip/util/Text.h"

#include <tinyxml2.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

namespace ompl_manip
{
    namespace affordance
    {
        namespace
        {
            using util::parseStrictDouble;
            using util::splitWhitespace;

            /* Two vertices closer than this are the same vertex (m). */
            constexpr double VERTEX_EQUALITY_TOLERANCE = 1e-9;
            /* Largest distance of a vertex to the plane of its polygon (m). */
            constexpr double PLANARITY_TOLERANCE = 1e-6;
            /* Smallest sine of the turn angle at a vertex of a strictly convex polygon: below it,
               the vertex and its two neighbours are collinear. */
            constexpr double COLLINEARITY_SINE_TOLERANCE = 1e-9;
            /* Tolerance on the total turning angle (2π for a convex polygon that winds once). */
            constexpr double WINDING_TOLERANCE = 1e-6;

            std::string formatVector(const Eigen::Vector3d &v)
            {
                std::ostringstream s;
                s.precision(std::numeric_limits<double>::max_digits10 - 2);
                s << "(" << v.x() << " " << v.y() << " " << v.z() << ")";
                return s.str();
            }

            std::string formatNumber(double v)
            {
                std::ostringstream s;
                s.precision(std::numeric_limits<double>::max_digits10 - 2);
                s << v;
                return s.str();
            }

            bool parseStrictIndex(const std::string &token, std::size_t &value)
            {
                if (token.empty() || token.size() > 9)
                    return false;
                std::size_t v = 0;
                for (char c : token)
                {
                    if (!std::isdigit(static_cast<unsigned char>(c)))
                        return false;
                    v = 10 * v + static_cast<std::size_t>(c - '0');
                }
                value = v;
                return true;
            }

            class DocumentationParser
            {
            public:
                DocumentationParser(const std::string &source, const std::set<std::string> &links,
                                    const std::string &urdfRobot)
                  : source_(source), links_(links), urdfRobot_(urdfRobot)
                {
                }

                Documentation parse(const tinyxml2::XMLDocument &xml)
                {
                    Documentation doc;
                    doc.file = source_;
                    const tinyxml2::XMLElement *root = xml.RootElement();
                    if (!root)
                        throw DocumentationError(source_ + ": no root element, expected <robot name=\"...\">");
                    if (std::string(root->Name()) != "robot")
                        fail(root, "<" + std::string(root->Name()) + ">",
                             "the root element is <" + std::string(root->Name()) + ">, expected <robot>");
                    doc.robot = requiredName(root, "<robot>");
                    if (!urdfRobot_.empty() && doc.robot != urdfRobot_)
                        fail(root, "<robot name=\"" + doc.robot + "\">",
                             "the robot name \"" + doc.robot + "\" is not the URDF's robot name \"" + urdfRobot_ +
                                 "\": this documentation is for another model");

                    std::map<std::string, int> grippers, handles, contacts;
                    for (const tinyxml2::XMLElement *e = root->FirstChildElement(); e; e = e->NextSiblingElement())
                    {
                        const std::string tag = e->Name();
                        if (tag == "gripper")
                        {
                            Gripper g;
                            const std::string element = describe(e);
                            g.name = uniqueName(e, element, "gripper", grippers);
                            g.clearance = clearance(e, element, true);
                            g.link = link(e, element);
                            g.pose = position(e, element);
                            doc.grippers.push_back(g);
                        }
                        else if (tag == "handle")
                        {
                            Handle h;
                            const std::string element = describe(e);
                            h.name = uniqueName(e, element, "handle", handles);
                            h.clearance = clearance(e, element, true);
                            h.type = handleType(e, element);
                            h.link = link(e, element);
                            h.pose = position(e, element);
                            doc.handles.push_back(h);
                        }
                        else if (tag == "contact")
                        {
                            doc.contacts.push_back(contact(e, contacts));
                        }
                        else if (tag == "disable_collisions")
                        {
                            const std::string element = "<disable_collisions>";
                            const std::string link1 = requiredNonEmpty(e, element, "link1");
                            const std::string link2 = requiredNonEmpty(e, element, "link2");
                            const std::string pair = "<disable_collisions link1=\"" + link1 + "\" link2=\"" + link2 +
                                                     "\">";
                            checkLink(e, pair, "link1", link1);
                            checkLink(e, pair, "link2", link2);
                            if (link1 == link2)
                                fail(e, pair, "link1 and link2 are the same link \"" + link1 +
                                                  "\": a link cannot be disabled against itself");
                            doc.disabledCollisions.emplace_back(link1, link2);
                        }
                        // Any other SRDF element (group, end_effector, virtual_joint, group_state,
                        // passive_joint, link_sphere_approximation, ...) is not ours: ignored.
                    }
                    return doc;
                }

            private:
                [[noreturn]] void fail(const tinyxml2::XMLElement *e, const std::string &element,
                                       const std::string &what) const
                {
                    std::string message = source_ + ": " + element + ": " + what;
                    if (e && e->GetLineNum() > 0)
                        message += " (line " + std::to_string(e->GetLineNum()) + ")";
                    throw DocumentationError(message);
                }

                /* <tag name="..."> if the element has a name attribute, else <tag>. */
                static std::string describe(const tinyxml2::XMLElement *e)
                {
                    const char *name = e->Attribute("name");
                    if (name)
                        return "<" + std::string(e->Name()) + " name=\"" + name + "\">";
                    return "<" + std::string(e->Name()) + ">";
                }

                std::string requiredNonEmpty(const tinyxml2::XMLElement *e, const std::string &element,
                                             const char *attribute) const
                {
                    const char *value = e->Attribute(attribute);
                    if (!value)
                        fail(e, element, "missing required attribute \"" + std::string(attribute) + "\"");
                    if (std::string(value).empty())
                        fail(e, element, "attribute \"" + std::string(attribute) + "\" is empty");
                    return value;
                }

                std::string requiredName(const tinyxml2::XMLElement *e, const std::string &element) const
                {
                    return requiredNonEmpty(e, element, "name");
                }

                std::string uniqueName(const tinyxml2::XMLElement *e, const std::string &element, const char *kind,
                                       std::map<std::string, int> &seen) const
                {
                    const std::string name = requiredName(e, element);
                    const std::string problem = invalidNameReason(name);
                    if (!problem.empty())
                        fail(e, element, std::string(kind) + " name \"" + name + "\" " + problem);
                    auto it = seen.find(name);
                    if (it != seen.end())
                        fail(e, element, std::string("duplicate ") + kind + " name \"" + name +
                                             "\" (first defined at line " + std::to_string(it->second) + ")");
                    seen.emplace(name, e->GetLineNum());
                    return name;
                }

                double number(const tinyxml2::XMLElement *e, const std::string &element, const char *attribute,
                              const std::string &text) const
                {
                    const std::vector<std::string> tokens = splitWhitespace(text);
                    double value = 0.0;
                    if (tokens.size() != 1 || !parseStrictDouble(tokens[0], value))
                        fail(e, element, std::string(attribute) + " \"" + text + "\" is not a finite number");
                    return value;
                }

                double clearance(const tinyxml2::XMLElement *e, const std::string &element, bool required) const
                {
                    const char *text = e->Attribute("clearance");
                    if (!text)
                    {
                        if (required)
                            fail(e, element, "missing required attribute \"clearance\"");
                        return 0.0;
                    }
                    const double value = number(e, element, "clearance", text);
                    if (required && !(value > 0.0))
                        fail(e, element, "clearance \"" + std::string(text) + "\" must be > 0");
                    if (!required && value < 0.0)
                        fail(e, element, "clearance \"" + std::string(text) + "\" must be >= 0");
                    if (value > DocumentationLimits::maxClearance)
                        fail(e, element, "clearance \"" + std::string(text) + "\" is more than the maximum " +
                                             formatNumber(DocumentationLimits::maxClearance) + " m");
                    return value;
                }

                HandleType handleType(const tinyxml2::XMLElement *e, const std::string &element) const
                {
                    const char *text = e->Attribute("type");
                    if (!text)
                        return HandleType::Fixed;
                    const std::string type = text;
                    if (type == "fixed")
                        return HandleType::Fixed;
                    if (type == "axial")
                        return HandleType::Axial;
                    if (type == "long")
                        return HandleType::Long;
                    if (type == "long-axial" || type == "long_axial")
                        return HandleType::LongAxial;
                    fail(e, element, "type \"" + type + "\" is not one of fixed, axial, long, long-axial");
                }

                void checkLink(const tinyxml2::XMLElement *e, const std::string &element, const char *attribute,
                               const std::string &name) const
                {
                    if (!links_.empty() && links_.count(name) == 0)
                        fail(e, element,
                             std::string(attribute) + " \"" + name + "\" is not a link of the model's URDF");
                }

                /* Exactly one child <name>; null if absent and optional. */
                const tinyxml2::XMLElement *uniqueChild(const tinyxml2::XMLElement *e, const std::string &element,
                                                        const char *name, bool required) const
                {
                    const tinyxml2::XMLElement *child = e->FirstChildElement(name);
                    if (!child)
                    {
                        if (required)
                            fail(e, element, "missing child element <" + std::string(name) + ">");
                        return nullptr;
                    }
                    if (const tinyxml2::XMLElement *second = child->NextSiblingElement(name))
                        fail(second, element, "more than one <" + std::string(name) + "> (first at line " +
                                                  std::to_string(child->GetLineNum()) + ")");
                    return child;
                }

                std::string link(const tinyxml2::XMLElement *e, const std::string &element) const
                {
                    const tinyxml2::XMLElement *child = uniqueChild(e, element, "link", true);
                    const std::string where = element + " <link>";
                    const std::string name = requiredName(child, where);
                    checkLink(child, where, "link", name);
                    return name;
                }

                Eigen::Vector3d triple(const tinyxml2::XMLElement *e, const std::string &element,
                                       const char *attribute) const
                {
                    const char *text = e->Attribute(attribute);
                    if (!text)
                        return Eigen::Vector3d::Zero();
                    const std::vector<std::string> tokens = splitWhitespace(text);
                    if (tokens.size() != 3)
                        fail(e, element, std::string(attribute) + " \"" + text + "\" must be 3 numbers, got " +
                                             std::to_string(tokens.size()));
                    Eigen::Vector3d v;
                    for (int i = 0; i < 3; ++i)
                        if (!parseStrictDouble(tokens[i], v[i]))
                            fail(e, element, std::string(attribute) + " \"" + text + "\": \"" + tokens[i] +
                                                 "\" is not a finite number");
                    return v;
                }

                model::Transform position(const tinyxml2::XMLElement *e, const std::string &element) const
                {
                    const tinyxml2::XMLElement *child = uniqueChild(e, element, "position", false);
                    if (!child)
                        return model::Transform::Identity();
                    const std::string where = element + " <position>";
                    const Eigen::Vector3d xyz = triple(child, where, "xyz");
                    const Eigen::Vector3d rpy = triple(child, where, "rpy");
                    return model::Transform::fromXyzRpy(xyz, rpy);
                }

                ContactSurface contact(const tinyxml2::XMLElement *e, std::map<std::string, int> &seen) const
                {
                    ContactSurface c;
                    const std::string element = describe(e);
                    c.name = uniqueName(e, element, "contact", seen);
                    c.clearance = clearance(e, element, false);
                    c.link = link(e, element);

                    const tinyxml2::XMLElement *point = uniqueChild(e, element, "point", true);
                    const std::string pointWhere = element + " <point>";
                    const std::string pointText = point->GetText() ? point->GetText() : "";
                    const std::vector<std::string> tokens = splitWhitespace(pointText);
                    if (tokens.size() % 3 != 0)
                        fail(point, pointWhere,
                             "\"" + pointText + "\" has " + std::to_string(tokens.size()) +
                                 " numbers, not a multiple of 3 (x y z per vertex)");
                    if (tokens.size() < 9)
                        fail(point, pointWhere,
                             "\"" + pointText + "\" gives " + std::to_string(tokens.size() / 3) +
                                 " vertices, at least 3 needed");
                    std::vector<Eigen::Vector3d> points(tokens.size() / 3);
                    for (std::size_t i = 0; i < tokens.size(); ++i)
                        if (!parseStrictDouble(tokens[i], points[i / 3][static_cast<int>(i % 3)]))
                            fail(point, pointWhere,
                                 "\"" + tokens[i] + "\" (coordinate " + std::to_string(i % 3) + " of vertex " +
                                     std::to_string(i / 3) + ") is not a finite number");

                    int line = e->GetLineNum();
                    if (const tinyxml2::XMLElement *shape = uniqueChild(e, element, "shape", false))
                    {
                        const std::string shapeWhere = element + " <shape>";
                        const std::string shapeText = shape->GetText() ? shape->GetText() : "";
                        const std::vector<std::string> indices = splitWhitespace(shapeText);
                        if (indices.size() < 3)
                            fail(shape, shapeWhere,
                                 "\"" + shapeText + "\" gives " + std::to_string(indices.size()) +
                                     " indices, at least 3 needed");
                        std::vector<bool> used(points.size(), false);
                        for (const std::string &token : indices)
                        {
                            std::size_t index = 0;
                            if (!parseStrictIndex(token, index))
                                fail(shape, shapeWhere, "index \"" + token + "\" is not a non-negative integer");
                            if (index >= points.size())
                                fail(shape, shapeWhere,
                                     "index " + token + " is out of range (the <point> list has " +
                                         std::to_string(points.size()) + " vertices, 0 to " +
                                         std::to_string(points.size() - 1) + ")");
                            if (used[index])
                                fail(shape, shapeWhere, "index " + token + " is repeated");
                            used[index] = true;
                            c.vertices.push_back(points[index]);
                        }
                        line = shape->GetLineNum();
                    }
                    else
                    {
                        c.vertices = points;
                        line = point->GetLineNum();
                    }

                    try
                    {
                        checkContactPolygon(c, source_ + ": " + element);
                    }
                    catch (const DocumentationError &error)
                    {
                        throw DocumentationError(std::string(error.what()) + " (line " + std::to_string(line) + ")");
                    }
                    // An optional <normal xyz="..."/> states the outward normal: it must agree with the
                    // vertex order (a wrong order would turn a foot's sole, or a support, inside out).
                    if (const tinyxml2::XMLElement *normal = uniqueChild(e, element, "normal", false))
                    {
                        const std::string where = element + " <normal>";
                        if (!normal->Attribute("xyz"))
                            fail(normal, where, "missing required attribute \"xyz\"");
                        const Eigen::Vector3d n = triple(normal, where, "xyz");
                        const std::string text = normal->Attribute("xyz");
                        if (!(n.norm() > 1e-9))
                            fail(normal, where, "xyz \"" + text + "\" is not a direction (zero vector)");
                        const Eigen::Vector3d winding = c.normal();
                        const double cosine = n.normalized().dot(winding);
                        if (cosine < 1.0 - 1e-6)
                        {
                            std::ostringstream w;
                            w << formatNumber(winding.x()) << " " << formatNumber(winding.y()) << " "
                              << formatNumber(winding.z());
                            fail(normal, where,
                                 "xyz \"" + text + "\" is not the outward normal of the vertices, which wind about (" +
                                     w.str() + ")" +
                                     (cosine < -1.0 + 1e-6 ? ": reverse the vertex order" : ""));
                        }
                    }
                    return c;
                }

                const std::string &source_;
                const std::set<std::string> &links_;
                const std::string &urdfRobot_;
            };

            std::string malformed(const std::string &source, const tinyxml2::XMLDocument &doc)
            {
                std::string message = source + ": malformed XML";
                if (doc.ErrorLineNum() > 0)
                    message += " at line " + std::to_string(doc.ErrorLineNum());
                return message + ": " + doc.ErrorStr();
            }

            /* Newell's normal about the centroid: twice the vector area of the polygon. */
            Eigen::Vector3d vectorArea(const std::vector<Eigen::Vector3d> &vertices)
            {
                Eigen::Vector3d n = Eigen::Vector3d::Zero();
                if (vertices.size() < 3)
                    return n;
                Eigen::Vector3d c = Eigen::Vector3d::Zero();
                for (const auto &v : vertices)
                    c += v;
                c /= static_cast<double>(vertices.size());
                for (std::size_t i = 0; i < vertices.size(); ++i)
                    n += (vertices[i] - c).cross(vertices[(i + 1) % vertices.size()] - c);
                return n;
            }
        }  // namespace

        const char *handleTypeName(HandleType type)
        {
            switch (type)
            {
                case HandleType::Fixed:
                    return "fixed";
                case HandleType::Axial:
                    return "axial";
                case HandleType::Long:
                    return "long";
                case HandleType::LongAxial:
                    return "long-axial";
            }
            return "unknown";
        }

        Eigen::Vector3d ContactSurface::normal() const
        {
            // Zero for a degenerate polygon (fewer than 3 vertices or no area), which
            // checkContactPolygon refuses.
            const Eigen::Vector3d n = vectorArea(vertices);
            const double norm = n.norm();
            if (!(norm > 0.0))
                return Eigen::Vector3d::Zero();
            return n / norm;
        }

        Eigen::Vector3d ContactSurface::centroid() const
        {
            Eigen::Vector3d c = Eigen::Vector3d::Zero();
            if (vertices.empty())
                return c;
            for (const auto &v : vertices)
                c += v;
            return c / static_cast<double>(vertices.size());
        }

        std::string invalidNameReason(const std::string &name)
        {
            if (name.empty())
                return "is empty";
            for (std::size_t i = 0; i < name.size(); ++i)
            {
                const unsigned char c = static_cast<unsigned char>(name[i]);
                if (c < 0x20 || c == 0x7f)
                {
                    std::ostringstream s;
                    s << "contains the control character 0x" << std::hex << static_cast<int>(c) << " at position "
                      << std::dec << i;
                    return s.str();
                }
                if (std::strchr("></|,:", static_cast<char>(c)))
                    return std::string("contains '") + static_cast<char>(c) +
                           "', which separates the names in the graph's state and transition names "
                           "(\"model/gripper > model/handle, ... | pregrasp : context\")";
            }
            if (std::isspace(static_cast<unsigned char>(name.front())) ||
                std::isspace(static_cast<unsigned char>(name.back())))
                return "starts or ends with whitespace";
            return "";
        }

        void checkContactPolygon(const ContactSurface &contact, const std::string &where)
        {
            const std::vector<Eigen::Vector3d> &v = contact.vertices;
            const std::size_t n = v.size();
            auto fail = [&where](const std::string &what) { throw DocumentationError(where + ": " + what); };

            if (n < 3)
                fail("the polygon has " + std::to_string(n) + " vertices, at least 3 needed");
            for (std::size_t i = 0; i < n; ++i)
            {
                if (!v[i].allFinite())
                    fail("vertex " + std::to_string(i) + " " + formatVector(v[i]) + " is not finite");
                if (v[i].cwiseAbs().maxCoeff() > DocumentationLimits::maxCoordinate)
                    fail("vertex " + std::to_string(i) + " " + formatVector(v[i]) +
                         " is out of range: every coordinate must be at most " +
                         formatNumber(DocumentationLimits::maxCoordinate) + " m in magnitude");
            }

            // Equal vertices, in O(n) expected time: a hash grid of cells of the tolerance's size,
            // where two vertices closer than the tolerance are in the same or adjacent cells.
            // The coordinates are bounded, so the cell indices fit in 64 bits.
            {
                struct CellHash
                {
                    std::size_t operator()(const std::array<std::int64_t, 3> &c) const
                    {
                        std::size_t h = 1469598103934665603ull;
                        for (std::int64_t x : c)
                            h = (h ^ static_cast<std::size_t>(x)) * 1099511628211ull;
                        return h;
                    }
                };
                std::unordered_map<std::array<std::int64_t, 3>, std::vector<std::size_t>, CellHash> grid;
                grid.reserve(n);
                auto cellOf = [](const Eigen::Vector3d &p) {
                    return std::array<std::int64_t, 3>{
                        static_cast<std::int64_t>(std::floor(p.x() / VERTEX_EQUALITY_TOLERANCE)),
                        static_cast<std::int64_t>(std::floor(p.y() / VERTEX_EQUALITY_TOLERANCE)),
                        static_cast<std::int64_t>(std::floor(p.z() / VERTEX_EQUALITY_TOLERANCE))};
                };
                for (std::size_t i = 0; i < n; ++i)
                {
                    const std::array<std::int64_t, 3> c = cellOf(v[i]);
                    std::size_t first = n;  // the lowest index equal to vertex i
                    for (std::int64_t dx = -1; dx <= 1; ++dx)
                        for (std::int64_t dy = -1; dy <= 1; ++dy)
                            for (std::int64_t dz = -1; dz <= 1; ++dz)
                            {
                                auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
                                if (it == grid.end())
                                    continue;
                                for (std::size_t j : it->second)
                                    if (j < first && (v[i] - v[j]).norm() <= VERTEX_EQUALITY_TOLERANCE)
                                        first = j;
                            }
                    if (first < n)
                        fail("vertices " + std::to_string(first) + " and " + std::to_string(i) + " are equal " +
                             formatVector(v[i]));
                    grid[c].push_back(i);
                }
            }

            const Eigen::Vector3d area = vectorArea(v);
            double scale = 0.0;  // the largest distance between two consecutive vertices
            for (std::size_t i = 0; i < n; ++i)
                scale = std::max(scale, (v[(i + 1) % n] - v[i]).norm());
            if (!(area.norm() > COLLINEARITY_SINE_TOLERANCE * scale * scale))
                fail("the polygon has zero area: its vertices are collinear or their order crosses itself");
            const Eigen::Vector3d normal = area.normalized();
            // The plane through the centroid, orthogonal to the normal; the vertex farthest from it
            // is reported.
            const Eigen::Vector3d centroid = contact.centroid();
            std::size_t worst = 0;
            double worstDistance = 0.0;
            for (std::size_t i = 0; i < n; ++i)
            {
                const double distance = std::abs(normal.dot(v[i] - centroid));
                if (distance > worstDistance)
                {
                    worst = i;
                    worstDistance = distance;
                }
            }
            if (worstDistance > PLANARITY_TOLERANCE)
            {
                std::ostringstream s;
                s << "the polygon is not planar: vertex " << worst << " " << formatVector(v[worst]) << " is "
                  << worstDistance << " m from the mean plane of the vertices (tolerance " << PLANARITY_TOLERANCE
                  << " m)";
                fail(s.str());
            }

            // Strict convexity in O(n): every turn is to the same side as the normal (the
            // right-hand rule on the vertex order), none is straight, and the polygon winds
            // exactly once. A closed polygon that turns the same way at every vertex and winds
            // once is simple and convex, so no pair of edges needs to be compared.
            double turning = 0.0;
            for (std::size_t i = 0; i < n; ++i)
            {
                const Eigen::Vector3d &prev = v[(i + n - 1) % n], &next = v[(i + 1) % n];
                const Eigen::Vector3d a = v[i] - prev, b = next - v[i];
                const double sine = normal.dot(a.cross(b)) / (a.norm() * b.norm());
                const double cosine = a.dot(b) / (a.norm() * b.norm());
                if (std::abs(sine) <= COLLINEARITY_SINE_TOLERANCE)
                    fail("vertex " + std::to_string(i) + " " + formatVector(v[i]) +
                         " is collinear with its neighbours: the polygon is not strictly convex");
                if (sine < 0.0)
                    fail("the polygon is not convex: it turns the other way at vertex " + std::to_string(i) + " " +
                         formatVector(v[i]));
                turning += std::atan2(sine, cosine);
            }
            if (std::abs(turning - boost::math::constants::two_pi<double>()) > WINDING_TOLERANCE)
            {
                std::ostringstream s;
                s << "the polygon is not convex: it winds " << turning / (boost::math::constants::two_pi<double>())
                  << " times around its normal (it crosses itself)";
                fail(s.str());
            }
        }

        Documentation parseDocumentationString(const std::string &xml, const std::string &sourceName,
                                               const std::set<std::string> &links, const std::string &urdfRobot)
        {
            tinyxml2::XMLDocument doc;
            if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
                throw DocumentationError(malformed(sourceName, doc));
            return DocumentationParser(sourceName, links, urdfRobot).parse(doc);
        }

        Documentation parseDocumentationFile(const std::string &file, const std::set<std::string> &links,
                                             const std::string &urdfRobot)
        {
            tinyxml2::XMLDocument doc;
            const tinyxml2::XMLError status = doc.LoadFile(file.c_str());
            if (status == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
                status == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
                status == tinyxml2::XML_ERROR_FILE_READ_ERROR)
                throw DocumentationError(file + ": cannot read the documentation file: " + doc.ErrorStr());
            if (status != tinyxml2::XML_SUCCESS)
                throw DocumentationError(malformed(file, doc));
            return DocumentationParser(file, links, urdfRobot).parse(doc);
        }
    }  // namespace affordance
}  // namespace ompl_manip
