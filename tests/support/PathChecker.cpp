/* The independent path checker (see PathChecker.h). Nothing here includes an ompl_manip header. */
#include "PathChecker.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace path_checker
{
    namespace fs = std::filesystem;

    namespace
    {
        [[noreturn]] void fail(const std::string &what)
        {
            throw std::runtime_error("path_checker: " + what);
        }

        Eigen::Matrix3d rpyMatrix(double r, double p, double y)
        {
            return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                .toRotationMatrix();
        }

        Pose makePose(const Eigen::Vector3d &xyz, const Eigen::Matrix3d &R)
        {
            Pose T = Pose::Identity();
            T.linear() = R;
            T.translation() = xyz;
            return T;
        }

        Pose fromUrdf(const urdf::Pose &p)
        {
            const Eigen::Quaterniond quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
            return makePose(Eigen::Vector3d(p.position.x, p.position.y, p.position.z),
                            quat.normalized().toRotationMatrix());
        }

        /** Rotation angle of R in [0, π], accurate for small angles. */
        double rotationAngle(const Eigen::Matrix3d &R)
        {
            const Eigen::Quaterniond quat(R);
            return 2.0 * std::atan2(quat.vec().norm(), std::abs(quat.w()));
        }

        double angleBetween(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
        {
            return std::atan2(a.cross(b).norm(), a.dot(b));
        }

        /** max(translation, rotation angle) of A⁻¹ B. */
        double poseDistance(const Pose &A, const Pose &B)
        {
            const Pose D = A.inverse() * B;
            return std::max(D.translation().norm(), rotationAngle(D.linear()));
        }

        std::vector<std::string> splitOn(const std::string &s, const std::string &sep)
        {
            std::vector<std::string> out;
            std::size_t start = 0;
            while (true)
            {
                const std::size_t k = s.find(sep, start);
                if (k == std::string::npos)
                {
                    out.push_back(s.substr(start));
                    return out;
                }
                out.push_back(s.substr(start, k - start));
                start = k + sep.size();
            }
        }

        std::string number(double v)
        {
            std::ostringstream o;
            o << std::setprecision(3) << v;
            return o.str();
        }

        // ------------------------------------------------------------------ a small JSON reader
        struct Json
        {
            enum class Type
            {
                Null,
                Bool,
                Number,
                String,
                Array,
                Object
            } type{Type::Null};
            double number{0.0};
            bool boolean{false};
            std::string string;
            std::vector<Json> array;
            std::vector<std::pair<std::string, Json>> object;

            const Json *find(const std::string &key) const
            {
                for (const auto &kv : object)
                    if (kv.first == key)
                        return &kv.second;
                return nullptr;
            }
        };

        class JsonParser
        {
        public:
            explicit JsonParser(const std::string &text) : s_(text)
            {
            }
            Json parse()
            {
                Json v = value();
                skip();
                if (i_ != s_.size())
                    error("trailing characters");
                return v;
            }

        private:
            [[noreturn]] void error(const std::string &what) const
            {
                fail("JSON: " + what + " at offset " + std::to_string(i_));
            }
            void skip()
            {
                while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_])))
                    ++i_;
            }
            char peek()
            {
                skip();
                if (i_ >= s_.size())
                    error("unexpected end");
                return s_[i_];
            }
            void expect(char c)
            {
                if (peek() != c)
                    error(std::string("expected '") + c + "'");
                ++i_;
            }
            bool literal(const char *word)
            {
                const std::size_t n = std::char_traits<char>::length(word);
                if (s_.compare(i_, n, word) == 0)
                {
                    i_ += n;
                    return true;
                }
                return false;
            }
            std::string str()
            {
                expect('"');
                std::string out;
                while (true)
                {
                    if (i_ >= s_.size())
                        error("unterminated string");
                    const char c = s_[i_++];
                    if (c == '"')
                        return out;
                    if (c != '\\')
                    {
                        out += c;
                        continue;
                    }
                    if (i_ >= s_.size())
                        error("unterminated escape");
                    const char e = s_[i_++];
                    switch (e)
                    {
                        case '"':
                        case '\\':
                        case '/':
                            out += e;
                            break;
                        case 'n':
                            out += '\n';
                            break;
                        case 't':
                            out += '\t';
                            break;
                        case 'r':
                            out += '\r';
                            break;
                        case 'b':
                            out += '\b';
                            break;
                        case 'f':
                            out += '\f';
                            break;
                        case 'u':
                        {
                            if (i_ + 4 > s_.size())
                                error("short \\u escape");
                            const unsigned long cp = std::stoul(s_.substr(i_, 4), nullptr, 16);
                            i_ += 4;
                            if (cp < 0x80)
                                out += static_cast<char>(cp);
                            else if (cp < 0x800)
                            {
                                out += static_cast<char>(0xC0 | (cp >> 6));
                                out += static_cast<char>(0x80 | (cp & 0x3F));
                            }
                            else
                            {
                                out += static_cast<char>(0xE0 | (cp >> 12));
                                out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
                                out += static_cast<char>(0x80 | (cp & 0x3F));
                            }
                            break;
                        }
                        default:
                            error(std::string("bad escape \\") + e);
                    }
                }
            }
            Json value()
            {
                Json v;
                const char c = peek();
                if (c == '{')
                {
                    v.type = Json::Type::Object;
                    ++i_;
                    if (peek() == '}')
                    {
                        ++i_;
                        return v;
                    }
                    while (true)
                    {
                        std::string key = str();
                        expect(':');
                        v.object.emplace_back(std::move(key), value());
                        if (peek() == ',')
                        {
                            ++i_;
                            continue;
                        }
                        expect('}');
                        return v;
                    }
                }
                if (c == '[')
                {
                    v.type = Json::Type::Array;
                    ++i_;
                    if (peek() == ']')
                    {
                        ++i_;
                        return v;
                    }
                    while (true)
                    {
                        v.array.push_back(value());
                        if (peek() == ',')
                        {
                            ++i_;
                            continue;
                        }
                        expect(']');
                        return v;
                    }
                }
                if (c == '"')
                {
                    v.type = Json::Type::String;
                    v.string = str();
                    return v;
                }
                if (literal("true"))
                {
                    v.type = Json::Type::Bool;
                    v.boolean = true;
                    return v;
                }
                if (literal("false"))
                {
                    v.type = Json::Type::Bool;
                    return v;
                }
                if (literal("null"))
                    return v;
                const char *begin = s_.c_str() + i_;
                char *end = nullptr;
                v.number = std::strtod(begin, &end);
                if (end == begin)
                    error("unexpected character");
                v.type = Json::Type::Number;
                i_ += static_cast<std::size_t>(end - begin);
                return v;
            }

            const std::string &s_;
            std::size_t i_{0};
        };

        std::map<std::string, std::string> parsePairList(const std::string &text, const std::string &whole)
        {
            std::map<std::string, std::string> out;
            if (text == "free")
                return out;
            for (const std::string &pair : splitOn(text, ", "))
            {
                const auto gh = splitOn(pair, " > ");
                if (gh.size() != 2 || gh[0].empty() || gh[1].empty() || !out.emplace(gh[0], gh[1]).second)
                    throw std::invalid_argument("path_checker: malformed graph state name \"" + whole + "\"");
            }
            return out;
        }

        std::string pairListName(const std::map<std::string, std::string> &grasps)
        {
            if (grasps.empty())
                return "free";
            std::string s;
            for (const auto &kv : grasps)
                s += (s.empty() ? "" : ", ") + kv.first + " > " + kv.second;
            return s;
        }
    }  // namespace

    namespace
    {
        /* "grasps @ c1, c2" into the grasps part and the stance contacts. */
        std::string splitStance(const std::string &text, std::set<std::string> &stance, bool &has, const std::string &whole)
        {
            const std::size_t at = text.rfind(" @ ");
            if (at == std::string::npos)
                return text;
            has = true;
            for (const std::string &c : splitOn(text.substr(at + 3), ", "))
                if (c.empty() || !stance.insert(c).second)
                    throw std::invalid_argument("path_checker: malformed stance in \"" + whole + "\"");
            return text.substr(0, at);
        }

        std::string stanceName(const std::set<std::string> &stance, bool has)
        {
            if (!has)
                return "";
            std::string s;
            for (const auto &c : stance)
                s += (s.empty() ? "" : ", ") + c;
            return " @ " + s;
        }
    }  // namespace

    // ---------------------------------------------------------------------- state names
    std::string StateSpec::name() const
    {
        const std::string at = stanceName(stance, hasStance);
        if (waypoint == Waypoint::None)
            return pairListName(grasps) + at;
        if (waypoint == Waypoint::StanceIntersec || waypoint == Waypoint::Presupport)
            return contact + " | " + (waypoint == Waypoint::Presupport ? "presupport" : "intersec") + " : " +
                   pairListName(grasps) + at;
        auto context = grasps;
        if (waypoint != Waypoint::Pregrasp)
            context.erase(gripper);
        const char *suffix = waypoint == Waypoint::Pregrasp ? "pregrasp" : waypoint == Waypoint::Intersec ? "intersec" : "preplace";
        return gripper + " > " + handle + " | " + suffix +
               (context.empty() && !hasStance ? "" : " : " + pairListName(context) + at);
    }

    StateSpec parseStateName(const std::string &name)
    {
        StateSpec s;
        const std::size_t bar = name.find(" | ");
        if (bar == std::string::npos)
        {
            s.grasps = parsePairList(splitStance(name, s.stance, s.hasStance, name), name);
            return s;
        }
        if (name.substr(0, bar).find(" > ") == std::string::npos)
        {
            // A stance way-point: "c | intersec|presupport : context".
            std::string rest = name.substr(bar + 3);
            const std::size_t colon = rest.find(" : ");
            if (colon == std::string::npos)
                throw std::invalid_argument("path_checker: malformed stance way-point \"" + name + "\"");
            StateSpec c = parseStateName(rest.substr(colon + 3));
            rest = rest.substr(0, colon);
            c.contact = name.substr(0, bar);
            if (rest == "intersec")
                c.waypoint = StateSpec::Waypoint::StanceIntersec;
            else if (rest == "presupport")
                c.waypoint = StateSpec::Waypoint::Presupport;
            else
                throw std::invalid_argument("path_checker: unknown stance way-point \"" + rest + "\" in \"" + name + "\"");
            if (!c.hasStance || c.stance.count(c.contact))
                throw std::invalid_argument("path_checker: stance way-point of a touching contact in \"" + name + "\"");
            return c;
        }
        const auto pair = parsePairList(name.substr(0, bar), name);
        if (pair.size() != 1)
            throw std::invalid_argument("path_checker: malformed way-point state name \"" + name + "\"");
        std::string rest = name.substr(bar + 3), context = "free";
        const std::size_t colon = rest.find(" : ");
        if (colon != std::string::npos)
        {
            context = rest.substr(colon + 3);
            rest = rest.substr(0, colon);
        }
        s.grasps = parsePairList(splitStance(context, s.stance, s.hasStance, name), name);
        s.gripper = pair.begin()->first;
        s.handle = pair.begin()->second;
        if (rest == "pregrasp")
            s.waypoint = StateSpec::Waypoint::Pregrasp;
        else if (rest == "intersec")
            s.waypoint = StateSpec::Waypoint::Intersec;
        else if (rest == "preplace")
            s.waypoint = StateSpec::Waypoint::Preplace;
        else
            throw std::invalid_argument("path_checker: unknown way-point \"" + rest + "\" in \"" + name + "\"");
        if (s.waypoint != StateSpec::Waypoint::Pregrasp && !s.grasps.emplace(s.gripper, s.handle).second)
            throw std::invalid_argument("path_checker: gripper grasps twice in \"" + name + "\"");
        return s;
    }

    StateSpec stateOfTransition(const std::string &transitionName)
    {
        std::string name = transitionName;
        const std::string cf = " (cf)";
        if (name.size() > cf.size() && name.compare(name.size() - cf.size(), cf.size(), cf) == 0)
            name.erase(name.size() - cf.size());
        const std::string loop = "loop | ";
        if (name.compare(0, loop.size(), loop) == 0)
            return parseStateName(name.substr(loop.size()));
        auto bad = [&]() { return std::invalid_argument("path_checker: unknown transition name \"" + transitionName + "\""); };
        std::string pairPart = name, step, context = "free";
        const std::size_t bar = name.find(" | ");
        std::string tail;
        if (bar != std::string::npos)
        {
            pairPart = name.substr(0, bar);
            tail = name.substr(bar + 3);
            const std::size_t colon = tail.find(" : ");
            step = tail.substr(0, colon);
            if (colon != std::string::npos)
                context = tail.substr(colon + 3);
        }
        else
        {
            const std::size_t colon = name.find(" : ");
            if (colon != std::string::npos)
            {
                pairPart = name.substr(0, colon);
                context = name.substr(colon + 3);
            }
        }
        for (const char *verb : {" lift", " land"})
        {
            // "c lift|land[ | NN] : S0": S1 is S0 with c touching.
            const std::string v = verb;
            if (pairPart.size() <= v.size() || pairPart.compare(pairPart.size() - v.size(), v.size(), v) != 0)
                continue;
            const std::string contact = pairPart.substr(0, pairPart.size() - v.size());
            StateSpec s0 = parseStateName(context), s1 = s0;
            if (!s0.hasStance || s0.stance.count(contact))
                throw bad();
            s1.stance.insert(contact);
            const bool lift = v == " lift";
            bool inOrigin;  // the motion lies in S1 (c touching)
            if (step.empty())
                inOrigin = lift;
            else if (step == "01" || step == "10")
                inOrigin = true;
            else if (step == "12" || step == "23" || step == "32" || step == "21")
                inOrigin = false;
            else
                throw bad();
            return inOrigin ? s1 : s0;
        }
        bool grasping = true;
        std::size_t k = pairPart.find(" > ");
        if (k == std::string::npos)
        {
            k = pairPart.find(" < ");
            grasping = false;
        }
        if (k == std::string::npos)
            throw bad();
        const std::string gripper = pairPart.substr(0, k), handle = pairPart.substr(k + 3);
        StateSpec s0;
        s0.grasps = parsePairList(splitStance(context, s0.stance, s0.hasStance, transitionName), transitionName);
        StateSpec s1 = s0;
        s1.grasps[gripper] = handle;
        bool inOrigin;  // the motion lies in s0 (the state without the grasp)
        if (step.empty())
            inOrigin = grasping;
        else if (step == "01" || step == "12" || step == "21" || step == "10")
            inOrigin = true;
        else if (step == "23" || step == "34" || step == "43" || step == "32")
            inOrigin = false;
        else
            throw bad();
        return inOrigin ? s0 : s1;
    }

    // ---------------------------------------------------------------------- JSON paths
    std::vector<PathState> readPathJson(const std::string &jsonText)
    {
        const Json root = JsonParser(jsonText).parse();
        const Json *states = root.type == Json::Type::Object ? root.find("states") : nullptr;
        if (!states || states->type != Json::Type::Array)
            fail("path JSON has no \"states\" array");
        std::vector<PathState> out;
        for (std::size_t i = 0; i < states->array.size(); ++i)
        {
            const Json &s = states->array[i];
            const Json *q = s.find("q");
            if (!q || q->type != Json::Type::Array)
                fail("path JSON: states[" + std::to_string(i) + "] has no \"q\" array");
            PathState p;
            p.q.resize(static_cast<int>(q->array.size()));
            for (std::size_t k = 0; k < q->array.size(); ++k)
            {
                if (q->array[k].type != Json::Type::Number)
                    fail("path JSON: states[" + std::to_string(i) + "].q[" + std::to_string(k) + "] is not a number");
                p.q[static_cast<int>(k)] = q->array[k].number;
            }
            if (const Json *t = s.find("transition"); t && t->type == Json::Type::String)
                p.transition = t->string;
            if (const Json *g = s.find("state"); g && g->type == Json::Type::String)
                p.state = g->string;
            if (const Json *g = s.find("segment"); g && g->type == Json::Type::Number)
                p.segment = static_cast<int>(g->number);
            if (p.state.empty() && p.transition.empty())
                fail("path JSON: states[" + std::to_string(i) + "] has neither \"state\" nor \"transition\"");
            out.push_back(std::move(p));
        }
        return out;
    }

    std::vector<PathState> readPathJsonFile(const std::string &file)
    {
        std::ifstream in(file);
        if (!in)
            fail("cannot read '" + file + "'");
        std::stringstream ss;
        ss << in.rdbuf();
        return readPathJson(ss.str());
    }

    // ---------------------------------------------------------------------- the world
    namespace
    {
        enum class JType
        {
            Fixed,
            Revolute,
            Continuous,
            Prismatic,
            Planar,
            Floating
        };

        struct Shape
        {
            std::shared_ptr<fcl::CollisionGeometryd> geometry;
            Pose origin;                      // in the link frame
            Eigen::Vector3d center, half;     // local bounding box of the geometry (its own frame)
            double radius{0.0};               // bounding sphere about origin * center
            enum class Kind
            {
                Box,
                Cylinder,
                Sphere,
                Mesh
            } kind{Kind::Box};
            Eigen::Vector3d size{Eigen::Vector3d::Zero()};  // box sides; cylinder (radius, length); sphere radius
        };

        /** The primitive eroded by e (every point at least e inside it), null if nothing is left. */
        std::shared_ptr<fcl::CollisionGeometryd> eroded(const Shape &s, double e)
        {
            std::shared_ptr<fcl::CollisionGeometryd> g;
            switch (s.kind)
            {
                case Shape::Kind::Box:
                    if ((s.size.array() > 2.0 * e).all())
                        g = std::make_shared<fcl::Boxd>(s.size.x() - 2 * e, s.size.y() - 2 * e, s.size.z() - 2 * e);
                    break;
                case Shape::Kind::Cylinder:
                    if (s.size.x() > e && s.size.y() > 2.0 * e)
                        g = std::make_shared<fcl::Cylinderd>(s.size.x() - e, s.size.y() - 2 * e);
                    break;
                case Shape::Kind::Sphere:
                    if (s.size.x() > e)
                        g = std::make_shared<fcl::Sphered>(s.size.x() - e);
                    break;
                case Shape::Kind::Mesh:
                    break;
            }
            if (g)
                g->computeLocalAABB();
            return g;
        }

        struct LinkInfo
        {
            std::string name, model;
            int parentJoint{-1};
            double mass{0.0};
            Eigen::Vector3d com{Eigen::Vector3d::Zero()};  // in the link frame (URDF inertial origin)
            std::vector<Shape> shapes;
            std::vector<Eigen::Vector3d> points;  // origin and shape bounding-box corners (link frame)
        };

        struct JointInfo
        {
            std::string name, model;
            JType type{JType::Fixed};
            int parentLink{-1};  // -1: the world
            int childLink{-1};
            Pose origin{Pose::Identity()};
            Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
            int iq{-1}, nq{0};
            Eigen::VectorXd lower, upper;  // revolute/prismatic: 1; planar: 2; floating: 3 (translations)
        };

        struct FrameInfo
        {
            std::string name, model;
            int link{-1};
            Pose placement{Pose::Identity()};
            double clearance{0.0};
            int handleType{0};  // 0 fixed, 1 axial, 2 long, 3 long-axial
        };

        struct ContactInfo
        {
            std::string name, model;
            int link{-1};
            std::vector<Eigen::Vector3d> vertices;
            Eigen::Vector3d centroid{Eigen::Vector3d::Zero()}, normal{Eigen::Vector3d::UnitZ()};
            double clearance{0.0};
        };

        struct ModelInfo
        {
            std::string name;
            JType root{JType::Fixed};
            int rootJoint{-1}, rootLink{-1};
            bool hasHandle{false};
        };

        struct ObjectGoal
        {
            std::optional<Pose> pose;
            std::string gripper, handle;
        };

        struct Endpoint
        {
            std::map<std::string, double> joints;
            std::map<std::string, ObjectGoal> objects;
        };

        Eigen::Vector3d vec3(const YAML::Node &n, const std::string &what)
        {
            if (!n.IsSequence() || n.size() != 3)
                fail(what + ": expected a list of 3 numbers");
            return Eigen::Vector3d(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
        }

        Pose yamlPose(const YAML::Node &n, const std::string &what)
        {
            Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
            if (n["xyz"])
                xyz = vec3(n["xyz"], what + ".xyz");
            if (n["rpy"])
                rpy = vec3(n["rpy"], what + ".rpy");
            return makePose(xyz, rpyMatrix(rpy[0], rpy[1], rpy[2]));
        }

        std::vector<double> numbersOf(const char *text)
        {
            std::vector<double> v;
            std::istringstream in(text ? text : "");
            double x;
            while (in >> x)
                v.push_back(x);
            return v;
        }

        Pose xmlPose(const tinyxml2::XMLElement *position)
        {
            if (!position)
                return Pose::Identity();
            auto three = [&](const char *attribute) {
                const auto v = numbersOf(position->Attribute(attribute));
                if (v.empty())
                    return Eigen::Vector3d(0, 0, 0);
                if (v.size() != 3)
                    fail(std::string("<position ") + attribute + "> needs 3 numbers (line " +
                         std::to_string(position->GetLineNum()) + ")");
                return Eigen::Vector3d(v[0], v[1], v[2]);
            };
            const Eigen::Vector3d xyz = three("xyz"), rpy = three("rpy");
            return makePose(xyz, rpyMatrix(rpy[0], rpy[1], rpy[2]));
        }

        std::shared_ptr<fcl::CollisionGeometryd> loadMesh(const std::string &file, const Eigen::Vector3d &scale)
        {
            Assimp::Importer importer;
            const aiScene *scene = importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
            if (!scene || !scene->mRootNode)
                fail("mesh '" + file + "': " + importer.GetErrorString());
            std::vector<fcl::Vector3d> vertices;
            std::vector<fcl::Triangle> triangles;
            // Depth-first over the node tree, each node's meshes in its accumulated transform.
            std::vector<std::pair<const aiNode *, aiMatrix4x4>> stack{{scene->mRootNode, scene->mRootNode->mTransformation}};
            while (!stack.empty())
            {
                const auto [node, M] = stack.back();
                stack.pop_back();
                for (unsigned int m = 0; m < node->mNumMeshes; ++m)
                {
                    const aiMesh *mesh = scene->mMeshes[node->mMeshes[m]];
                    const std::size_t base = vertices.size();
                    for (unsigned int v = 0; v < mesh->mNumVertices; ++v)
                    {
                        const aiVector3D p = M * mesh->mVertices[v];
                        vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
                    }
                    for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
                        if (mesh->mFaces[f].mNumIndices == 3)
                            triangles.emplace_back(base + mesh->mFaces[f].mIndices[0], base + mesh->mFaces[f].mIndices[1],
                                                   base + mesh->mFaces[f].mIndices[2]);
                }
                for (unsigned int c = 0; c < node->mNumChildren; ++c)
                    stack.emplace_back(node->mChildren[c], M * node->mChildren[c]->mTransformation);
            }
            if (triangles.empty())
                fail("mesh '" + file + "' has no triangle");
            auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
            bvh->addSubModel(vertices, triangles);
            bvh->endModel();
            return bvh;
        }

        std::string resolveMeshPath(const std::string &uri, const fs::path &urdfDir)
        {
            const std::string file = "file://", package = "package://";
            if (uri.compare(0, file.size(), file) == 0)
                return uri.substr(file.size());
            if (uri.compare(0, package.size(), package) == 0)
            {
                // package://NAME/rest: the nearest ancestor folder of the URDF named NAME, or holding NAME.
                const std::string rest = uri.substr(package.size());
                const std::string name = rest.substr(0, rest.find('/'));
                const std::string tail = rest.find('/') == std::string::npos ? "" : rest.substr(rest.find('/') + 1);
                for (fs::path p = fs::absolute(urdfDir); !p.empty(); p = p.parent_path())
                {
                    if (p.filename() == name && fs::exists(p / tail))
                        return (p / tail).string();
                    if (fs::exists(p / name / tail))
                        return (p / name / tail).string();
                    if (p == p.parent_path())
                        break;
                }
                fail("mesh '" + uri + "' not found");
            }
            fs::path p(uri);
            if (p.is_relative())
                p = urdfDir / p;
            return p.lexically_normal().string();
        }
    }  // namespace

    struct World::Impl
    {
        std::vector<ModelInfo> models;
        std::vector<LinkInfo> links;
        std::vector<JointInfo> joints;  // configuration order (pre-order per model)
        std::vector<FrameInfo> grippers, handles;
        std::vector<ContactInfo> contacts;
        std::set<std::pair<int, int>> disabled;
        std::vector<std::pair<int, int>> pairs;  // tested link pairs
        double placementMargin{0.002};
        int nq{0};
        Endpoint start;
        std::vector<Endpoint> goals;
        std::vector<std::string> linkNames;

        int findLink(const std::string &name) const
        {
            for (std::size_t i = 0; i < links.size(); ++i)
                if (links[i].name == name)
                    return static_cast<int>(i);
            return -1;
        }
        const FrameInfo *findFrame(const std::vector<FrameInfo> &v, const std::string &name) const
        {
            for (const auto &f : v)
                if (f.name == name)
                    return &f;
            return nullptr;
        }
        const ModelInfo *findModel(const std::string &name) const
        {
            for (const auto &m : models)
                if (m.name == name)
                    return &m;
            return nullptr;
        }

        // ---- building
        int addLink(const urdf::Link &ulink, const std::string &model, const fs::path &dir)
        {
            LinkInfo l;
            l.name = model + "/" + ulink.name;
            l.model = model;
            l.points.push_back(Eigen::Vector3d::Zero());
            if (ulink.inertial)
            {
                l.mass = ulink.inertial->mass;
                l.com = fromUrdf(ulink.inertial->origin).translation();
            }
            for (const auto &c : ulink.collision_array)
            {
                if (!c || !c->geometry)
                    continue;
                Shape s;
                s.origin = fromUrdf(c->origin);
                switch (c->geometry->type)
                {
                    case urdf::Geometry::BOX:
                    {
                        const auto &b = static_cast<const urdf::Box &>(*c->geometry);
                        s.geometry = std::make_shared<fcl::Boxd>(b.dim.x, b.dim.y, b.dim.z);
                        s.kind = Shape::Kind::Box;
                        s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
                        break;
                    }
                    case urdf::Geometry::CYLINDER:
                    {
                        const auto &cy = static_cast<const urdf::Cylinder &>(*c->geometry);
                        s.geometry = std::make_shared<fcl::Cylinderd>(cy.radius, cy.length);
                        s.kind = Shape::Kind::Cylinder;
                        s.size = Eigen::Vector3d(cy.radius, cy.length, 0.0);
                        break;
                    }
                    case urdf::Geometry::SPHERE:
                        s.size.x() = static_cast<const urdf::Sphere &>(*c->geometry).radius;
                        s.geometry = std::make_shared<fcl::Sphered>(s.size.x());
                        s.kind = Shape::Kind::Sphere;
                        break;
                    case urdf::Geometry::MESH:
                    {
                        const auto &m = static_cast<const urdf::Mesh &>(*c->geometry);
                        s.geometry = loadMesh(resolveMeshPath(m.filename, dir), Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z));
                        s.kind = Shape::Kind::Mesh;
                        break;
                    }
                }
                s.geometry->computeLocalAABB();
                const auto &box = s.geometry->aabb_local;
                s.center = 0.5 * (box.min_ + box.max_);
                s.half = 0.5 * (box.max_ - box.min_);
                s.radius = s.half.norm();
                for (int k = 0; k < 8; ++k)
                {
                    const Eigen::Vector3d corner(k & 1 ? s.half.x() : -s.half.x(), k & 2 ? s.half.y() : -s.half.y(),
                                                 k & 4 ? s.half.z() : -s.half.z());
                    l.points.push_back(s.origin * (s.center + corner));
                }
                l.shapes.push_back(s);
            }
            links.push_back(std::move(l));
            return static_cast<int>(links.size()) - 1;
        }

        void addJoint(JointInfo j)
        {
            switch (j.type)
            {
                case JType::Fixed:
                    j.nq = 0;
                    break;
                case JType::Revolute:
                case JType::Prismatic:
                    j.nq = 1;
                    break;
                case JType::Continuous:
                    j.nq = 2;
                    break;
                case JType::Planar:
                    j.nq = 4;
                    break;
                case JType::Floating:
                    j.nq = 7;
                    break;
            }
            j.iq = j.nq ? nq : -1;
            nq += j.nq;
            links[static_cast<std::size_t>(j.childLink)].parentJoint = static_cast<int>(joints.size());
            joints.push_back(std::move(j));
        }

        void addSubtree(const urdf::ModelInterface &model, const urdf::Joint &uj, int parentLink, const Pose &prefix,
                        const std::string &modelName, const fs::path &dir, const std::string &file,
                        const std::map<std::string, double> &locked)
        {
            JointInfo j;
            j.name = modelName + "/" + uj.name;
            j.model = modelName;
            j.parentLink = parentLink;
            j.origin = prefix * fromUrdf(uj.parent_to_joint_origin_transform);
            j.axis = Eigen::Vector3d(uj.axis.x, uj.axis.y, uj.axis.z);
            auto limits = [&]() {
                if (!uj.limits)
                    fail(file + ": joint '" + uj.name + "' has no <limit>");
                j.lower = Eigen::VectorXd::Constant(1, uj.limits->lower);
                j.upper = Eigen::VectorXd::Constant(1, uj.limits->upper);
            };
            switch (uj.type)
            {
                case urdf::Joint::FIXED:
                    j.type = JType::Fixed;
                    break;
                case urdf::Joint::REVOLUTE:
                    j.type = JType::Revolute;
                    limits();
                    break;
                case urdf::Joint::CONTINUOUS:
                    j.type = JType::Continuous;
                    break;
                case urdf::Joint::PRISMATIC:
                    j.type = JType::Prismatic;
                    limits();
                    break;
                case urdf::Joint::PLANAR:
                    j.type = JType::Planar;
                    j.lower = Eigen::Vector2d::Constant(-2.0);
                    j.upper = Eigen::Vector2d::Constant(2.0);
                    break;
                case urdf::Joint::FLOATING:
                    j.type = JType::Floating;
                    j.lower = Eigen::Vector3d::Constant(-2.0);
                    j.upper = Eigen::Vector3d::Constant(2.0);
                    break;
                default:
                    fail(file + ": joint '" + uj.name + "' has an unsupported type");
            }
            if (j.type == JType::Revolute || j.type == JType::Continuous || j.type == JType::Prismatic)
                j.axis.normalize();
            const auto lock = locked.find(uj.name);
            if (lock != locked.end())
            {
                // The scenario's locked joint: a fixed joint, its motion at the value in the origin.
                if (j.type != JType::Revolute && j.type != JType::Continuous && j.type != JType::Prismatic)
                    fail(file + ": locked joint '" + uj.name + "' is not revolute, continuous or prismatic");
                if (j.type == JType::Prismatic)
                    j.origin = j.origin * Eigen::Translation3d(j.axis * lock->second);
                else
                    j.origin = j.origin * Eigen::AngleAxisd(lock->second, j.axis);
                j.type = JType::Fixed;
                j.lower.resize(0);
                j.upper.resize(0);
            }
            const auto child = model.getLink(uj.child_link_name);
            if (!child)
                fail(file + ": joint '" + uj.name + "' has unknown child '" + uj.child_link_name + "'");
            j.childLink = addLink(*child, modelName, dir);
            addJoint(j);
            for (const auto &cj : child->child_joints)
                addSubtree(model, *cj, j.childLink, Pose::Identity(), modelName, dir, file, locked);
        }

        void loadModel(const YAML::Node &node, const fs::path &scenarioDir, const std::string &scenarioFile)
        {
            ModelInfo m;
            if (!node["name"] || !node["urdf"])
                fail(scenarioFile + ": a model needs name and urdf");
            m.name = node["name"].as<std::string>();
            const fs::path urdfFile = (scenarioDir / node["urdf"].as<std::string>()).lexically_normal();
            const std::string type = node["root_joint"] ? node["root_joint"].as<std::string>() : "fixed";
            m.root = type == "fixed" ? JType::Fixed : type == "planar" ? JType::Planar : type == "floating" ? JType::Floating : JType::Revolute;
            if (m.root == JType::Revolute)
                fail(scenarioFile + ": model '" + m.name + "': unknown root_joint '" + type + "'");
            const Pose pose = node["pose"] ? yamlPose(node["pose"], m.name + ".pose") : Pose::Identity();
            Eigen::Vector3d lower = Eigen::Vector3d::Constant(-2.0), upper = Eigen::Vector3d::Constant(2.0);
            if (const YAML::Node b = node["bounds"])
            {
                const std::size_t n = m.root == JType::Planar ? 2 : 3;
                for (std::size_t k = 0; k < n; ++k)
                {
                    if (b["lower"])
                        lower[static_cast<int>(k)] = b["lower"][k].as<double>();
                    if (b["upper"])
                        upper[static_cast<int>(k)] = b["upper"][k].as<double>();
                }
            }
            std::map<std::string, double> locked;
            if (const YAML::Node l = node["locked_joints"])
                for (auto it = l.begin(); it != l.end(); ++it)
                    locked[it->first.as<std::string>()] = it->second.as<double>();
            const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdfFile.string());
            if (!model || !model->getRoot())
                fail("cannot parse URDF '" + urdfFile.string() + "'");
            const fs::path dir = urdfFile.parent_path();
            const auto root = model->getRoot();
            if (root->name == "world")
            {
                if (m.root != JType::Fixed)
                    fail(urdfFile.string() + ": a 'world' root takes a fixed root joint only");
                for (const auto &cj : root->child_joints)
                    addSubtree(*model, *cj, -1, pose, m.name, dir, urdfFile.string(), locked);
            }
            else
            {
                m.rootLink = addLink(*root, m.name, dir);
                JointInfo j;
                j.name = m.name + "/root_joint";
                j.model = m.name;
                j.type = m.root;
                j.parentLink = -1;
                j.childLink = m.rootLink;
                j.origin = pose;
                if (m.root == JType::Planar)
                {
                    j.lower = lower.head<2>();
                    j.upper = upper.head<2>();
                }
                else if (m.root == JType::Floating)
                {
                    j.lower = lower;
                    j.upper = upper;
                }
                m.rootJoint = static_cast<int>(joints.size());
                addJoint(j);
                for (const auto &cj : root->child_joints)
                    addSubtree(*model, *cj, m.rootLink, Pose::Identity(), m.name, dir, urdfFile.string(), locked);
            }
            models.push_back(m);
        }

        void loadDocumentation(ModelInfo &m, const std::string &file)
        {
            tinyxml2::XMLDocument doc;
            if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement())
                fail("cannot read documentation '" + file + "'");
            auto where = [&](const tinyxml2::XMLElement *e) {
                return file + " line " + std::to_string(e->GetLineNum()) + " <" + e->Name() + ">";
            };
            auto linkOf = [&](const tinyxml2::XMLElement *e) {
                const tinyxml2::XMLElement *l = e->FirstChildElement("link");
                const char *n = l ? l->Attribute("name") : nullptr;
                const int index = n ? findLink(m.name + "/" + n) : -1;
                if (index < 0)
                    fail(where(e) + ": missing or unknown <link>");
                return index;
            };
            auto attribute = [&](const tinyxml2::XMLElement *e, const char *a) {
                const char *v = e->Attribute(a);
                if (!v)
                    fail(where(e) + ": missing attribute " + a);
                return std::string(v);
            };
            for (const auto *e = doc.RootElement()->FirstChildElement(); e; e = e->NextSiblingElement())
            {
                const std::string tag = e->Name();
                if (tag == "gripper" || tag == "handle")
                {
                    FrameInfo f;
                    f.name = m.name + "/" + attribute(e, "name");
                    f.model = m.name;
                    f.link = linkOf(e);
                    f.placement = xmlPose(e->FirstChildElement("position"));
                    f.clearance = e->DoubleAttribute("clearance", 0.0);
                    if (tag == "handle")
                    {
                        const std::string type = e->Attribute("type") ? e->Attribute("type") : "fixed";
                        f.handleType = type == "fixed" ? 0 : type == "axial" ? 1 : type == "long" ? 2 : type == "long-axial" ? 3 : -1;
                        if (f.handleType < 0)
                            fail(where(e) + ": unknown handle type '" + type + "'");
                        handles.push_back(f);
                        m.hasHandle = true;
                    }
                    else
                        grippers.push_back(f);
                }
                else if (tag == "contact")
                {
                    ContactInfo c;
                    c.name = m.name + "/" + attribute(e, "name");
                    c.model = m.name;
                    c.link = linkOf(e);
                    c.clearance = e->DoubleAttribute("clearance", 0.0);
                    const tinyxml2::XMLElement *p = e->FirstChildElement("point");
                    const auto xyz = numbersOf(p ? p->GetText() : nullptr);
                    if (xyz.size() < 9 || xyz.size() % 3 != 0)
                        fail(where(e) + ": <point> needs at least 3 points (x y z each)");
                    std::vector<Eigen::Vector3d> points;
                    for (std::size_t k = 0; k < xyz.size(); k += 3)
                        points.emplace_back(xyz[k], xyz[k + 1], xyz[k + 2]);
                    if (const tinyxml2::XMLElement *shape = e->FirstChildElement("shape"))
                        for (double index : numbersOf(shape->GetText()))
                        {
                            const auto i = static_cast<std::size_t>(index);
                            if (i >= points.size())
                                fail(where(e) + ": <shape> index out of range");
                            c.vertices.push_back(points[i]);
                        }
                    else
                        c.vertices = points;
                    for (const auto &v : c.vertices)
                        c.centroid += v;
                    c.centroid /= static_cast<double>(c.vertices.size());
                    Eigen::Vector3d n = Eigen::Vector3d::Zero();
                    for (std::size_t k = 0; k < c.vertices.size(); ++k)
                        n += (c.vertices[k] - c.centroid).cross(c.vertices[(k + 1) % c.vertices.size()] - c.centroid);
                    if (n.norm() < 1e-12)
                        fail(where(e) + ": degenerate polygon");
                    c.normal = n.normalized();
                    contacts.push_back(c);
                }
                else if (tag == "disable_collisions")
                {
                    const int a = findLink(m.name + "/" + attribute(e, "link1"));
                    const int b = findLink(m.name + "/" + attribute(e, "link2"));
                    if (a < 0 || b < 0)
                        fail(where(e) + ": unknown link");
                    disabled.insert({std::min(a, b), std::max(a, b)});
                }
            }
        }

        Endpoint readEndpoint(const YAML::Node &node, const std::string &what)
        {
            Endpoint e;
            if (const YAML::Node j = node["joints"])
                for (const auto &kv : j)
                {
                    const std::string name = kv.first.as<std::string>();
                    if (std::none_of(joints.begin(), joints.end(), [&](const JointInfo &ji) { return ji.name == name; }))
                        fail(what + ": unknown joint '" + name + "'");
                    e.joints[name] = kv.second.as<double>();
                }
            if (const YAML::Node o = node["objects"])
                for (const auto &kv : o)
                {
                    const std::string name = kv.first.as<std::string>();
                    if (!findModel(name))
                        fail(what + ": unknown object '" + name + "'");
                    ObjectGoal g;
                    if (kv.second["grasp"])
                    {
                        const auto gh = splitOn(kv.second["grasp"].as<std::string>(), " > ");
                        if (gh.size() != 2 || !findFrame(grippers, gh[0]) || !findFrame(handles, gh[1]))
                            fail(what + ": bad grasp '" + kv.second["grasp"].as<std::string>() + "'");
                        g.gripper = gh[0];
                        g.handle = gh[1];
                        if (kv.second["xyz"] || kv.second["rpy"])  // held at a pose (a goal): both
                            g.pose = yamlPose(kv.second, what + "." + name);
                    }
                    else
                        g.pose = yamlPose(kv.second, what + "." + name);
                    e.objects[name] = g;
                }
            return e;
        }

        // ---- pairs: our own statement of the rule
        int bodyOf(int link) const  // the link whose parent joint moves, walking up fixed joints; -1: the world
        {
            while (link >= 0)
            {
                const int j = links[static_cast<std::size_t>(link)].parentJoint;
                if (j < 0)
                    return -1;
                if (joints[static_cast<std::size_t>(j)].type != JType::Fixed)
                    return link;
                link = joints[static_cast<std::size_t>(j)].parentLink;
            }
            return -1;
        }
        int parentBody(int body) const
        {
            if (body < 0)
                return -2;  // the world has no parent
            return bodyOf(joints[static_cast<std::size_t>(links[static_cast<std::size_t>(body)].parentJoint)].parentLink);
        }

        void buildPairs()
        {
            for (int a = 0; a < static_cast<int>(links.size()); ++a)
                for (int b = a + 1; b < static_cast<int>(links.size()); ++b)
                {
                    if (links[a].shapes.empty() || links[b].shapes.empty())
                        continue;
                    const int ba = bodyOf(a), bb = bodyOf(b);
                    if (ba == bb)
                        continue;  // both static (the world's body) or one rigid body
                    if (links[a].model == links[b].model && (parentBody(ba) == bb || parentBody(bb) == ba))
                        continue;  // adjacent
                    if (disabled.count({a, b}))
                        continue;
                    pairs.emplace_back(a, b);
                }
        }

        // ---- kinematics
        std::vector<Pose> fk(const Eigen::VectorXd &q) const
        {
            if (q.size() != nq)
                fail("configuration of size " + std::to_string(q.size()) + ", expected " + std::to_string(nq));
            std::vector<Pose> poses(links.size(), Pose::Identity());
            for (const auto &j : joints)
            {
                const Pose F = (j.parentLink < 0 ? Pose::Identity() : poses[static_cast<std::size_t>(j.parentLink)]) * j.origin;
                Pose M = Pose::Identity();
                switch (j.type)
                {
                    case JType::Fixed:
                        break;
                    case JType::Revolute:
                        M.linear() = Eigen::AngleAxisd(q[j.iq], j.axis).toRotationMatrix();
                        break;
                    case JType::Continuous:
                        M.linear() = Eigen::AngleAxisd(std::atan2(q[j.iq + 1], q[j.iq]), j.axis).toRotationMatrix();
                        break;
                    case JType::Prismatic:
                        M.translation() = q[j.iq] * j.axis;
                        break;
                    case JType::Planar:
                        M.translation() = Eigen::Vector3d(q[j.iq], q[j.iq + 1], 0.0);
                        M.linear() = Eigen::AngleAxisd(std::atan2(q[j.iq + 3], q[j.iq + 2]), Eigen::Vector3d::UnitZ())
                                         .toRotationMatrix();
                        break;
                    case JType::Floating:
                        M.translation() = q.segment<3>(j.iq);
                        M.linear() = Eigen::Quaterniond(q[j.iq + 6], q[j.iq + 3], q[j.iq + 4], q[j.iq + 5])
                                         .normalized()
                                         .toRotationMatrix();
                        break;
                }
                poses[static_cast<std::size_t>(j.childLink)] = F * M;
            }
            return poses;
        }

        Pose frame(const std::vector<Pose> &poses, const FrameInfo &f) const
        {
            return poses[static_cast<std::size_t>(f.link)] * f.placement;
        }

        double graspResidual(const std::vector<Pose> &poses, const FrameInfo &g, const FrameInfo &h, bool pre) const
        {
            const Pose T = frame(poses, g).inverse() * frame(poses, h);
            Eigen::Vector3d e = T.translation();
            if (pre)
                e.x() -= g.clearance + h.clearance;
            const bool freeTranslation = h.handleType == 2 || h.handleType == 3;
            const bool freeRotation = h.handleType == 1 || h.handleType == 3;
            const double translation = freeTranslation ? e.head<2>().norm() : e.norm();
            const double rotation = freeRotation ? angleBetween(T.linear().col(2), Eigen::Vector3d::UnitZ())
                                                 : rotationAngle(T.linear());
            return std::max(translation, rotation);
        }

        /** Distance from p (in S's plane) to the convex polygon S (world vertices), 0 inside. */
        static double outsideDistance(const Eigen::Vector3d &p, const std::vector<Eigen::Vector3d> &v,
                                      const Eigen::Vector3d &n)
        {
            bool inside = true;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k < v.size(); ++k)
            {
                const Eigen::Vector3d &a = v[k], &b = v[(k + 1) % v.size()];
                const Eigen::Vector3d out = (b - a).cross(n);  // outward for a counter-clockwise polygon about n
                if ((p - a).dot(out) > 0.0)
                    inside = false;
                const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
                best = std::min(best, (p - (a + t * (b - a))).norm());
            }
            return inside ? 0.0 : best;
        }

        /* A standing robot: a free root, no handle, documented contacts (its soles). */
        bool standing(const std::string &model) const
        {
            const ModelInfo *m = findModel(model);
            if (!m || m->hasHandle || (m->root != JType::Floating && m->root != JType::Planar))
                return false;
            for (const auto &c : contacts)
                if (c.model == model)
                    return true;
            return false;
        }

        const ContactInfo *findContact(const std::string &name) const
        {
            for (const auto &c : contacts)
                if (c.name == name)
                    return &c;
            return nullptr;
        }

        /* A contact polygon M against the given supports, the closest pair (see placementResidual). */
        double polygonResidual(const std::vector<Pose> &poses, const ContactInfo &M, double target,
                               const std::function<bool(const ContactInfo &)> &isSupport, int *supportLink) const
        {
            double best = std::numeric_limits<double>::infinity();
            const Pose &PM = poses[static_cast<std::size_t>(M.link)];
            const Eigen::Vector3d cM = PM * M.centroid, nM = PM.linear() * M.normal;
            for (const auto &S : contacts)
            {
                if (!isSupport(S))
                    continue;
                const Pose &PS = poses[static_cast<std::size_t>(S.link)];
                const Eigen::Vector3d cS = PS * S.centroid, nS = PS.linear() * S.normal;
                std::vector<Eigen::Vector3d> v;
                for (const auto &x : S.vertices)
                    v.push_back(PS * x);
                const double height = (cM - cS).dot(nS);
                const Eigen::Vector3d projected = cM - height * nS;
                const double r = std::max({angleBetween(nM, -nS), std::abs(height - target), outsideDistance(projected, v, nS)});
                if (r < best)
                {
                    best = r;
                    if (supportLink)
                        *supportLink = S.link;
                }
            }
            return best;
        }

        double stanceResidual(const std::vector<Pose> &poses, const std::string &contact, bool pre) const
        {
            const ContactInfo *M = findContact(contact);
            if (!M || !standing(M->model))
                return -1.0;
            // Supports: the environment's surfaces (models with a fixed root).
            auto ground = [&](const ContactInfo &S) {
                const ModelInfo *m = findModel(S.model);
                return m && m->root == JType::Fixed;
            };
            double supportClearance = 0.0;
            for (const auto &S : contacts)
                if (ground(S))
                    supportClearance = std::max(supportClearance, S.clearance);
            const double target = placementMargin + (pre ? M->clearance + supportClearance : 0.0);
            const double r = polygonResidual(poses, *M, target, ground, nullptr);
            return std::isfinite(r) ? r : -1.0;
        }

        /* min over f >= 0 of ‖φ f − b‖ by enumerating the passive sets of at most 6 columns (the
           optimum's passive columns are linearly independent, so there are at most rank φ ≤ 6 of
           them): least squares (SVD) on each, kept when every force is non-negative. */
        static double coneDistance(const Eigen::MatrixXd &phi, const Eigen::VectorXd &b)
        {
            const int n = static_cast<int>(phi.cols());
            double best = b.norm();
            std::vector<int> pick;
            std::function<void(int)> rec = [&](int from) {
                if (!pick.empty())
                {
                    Eigen::MatrixXd A(6, static_cast<int>(pick.size()));
                    for (std::size_t k = 0; k < pick.size(); ++k)
                        A.col(static_cast<Eigen::Index>(k)) = phi.col(pick[k]);
                    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
                    svd.setThreshold(1e-10);
                    const Eigen::VectorXd x = svd.solve(b);
                    if (x.minCoeff() >= -1e-12)
                        best = std::min(best, (A * x - b).norm());
                }
                if (pick.size() == 6)
                    return;
                for (int i = from; i < n; ++i)
                {
                    pick.push_back(i);
                    rec(i + 1);
                    pick.pop_back();
                }
            };
            rec(0);
            return best;
        }

        double stabilityResidual(const std::vector<Pose> &poses, const std::set<std::string> &stance) const
        {
            if (stance.empty())
                return -1.0;
            std::string robot;
            std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> points;  // P, n (world)
            for (const auto &name : stance)
            {
                const ContactInfo *c = findContact(name);
                if (!c || (!robot.empty() && c->model != robot))
                    return -1.0;
                robot = c->model;
                const Pose &T = poses[static_cast<std::size_t>(c->link)];
                for (const auto &v : c->vertices)
                    points.emplace_back(T * v, -(T.linear() * c->normal));
            }
            double mass = 0.0;
            Eigen::Vector3d moment = Eigen::Vector3d::Zero();
            for (std::size_t l = 0; l < links.size(); ++l)
                if (links[l].model == robot)
                {
                    mass += links[l].mass;
                    moment += links[l].mass * (poses[l] * links[l].com);
                }
            if (!(mass > 0.0))
                return -1.0;
            const Eigen::Vector3d G = moment / mass;
            Eigen::MatrixXd phi(6, static_cast<int>(points.size()));
            for (std::size_t i = 0; i < points.size(); ++i)
                phi.col(static_cast<Eigen::Index>(i)) << points[i].second, (G - points[i].first).cross(points[i].second);
            Eigen::VectorXd b = Eigen::VectorXd::Zero(6);
            b[2] = 1.0;
            return coneDistance(phi, b);
        }

        double placementResidual(const std::vector<Pose> &poses, const std::string &object, bool pre, int *supportLink) const
        {
            double objectClearance = 0.0, supportClearance = 0.0;
            for (const auto &c : contacts)
                if (c.model == object || !standing(c.model))
                    (c.model == object ? objectClearance : supportClearance) =
                        std::max(c.model == object ? objectClearance : supportClearance, c.clearance);
            const double target = placementMargin + (pre ? objectClearance + supportClearance : 0.0);
            double best = std::numeric_limits<double>::infinity();
            auto support = [&](const ContactInfo &S) { return S.model != object && !standing(S.model); };
            for (const auto &M : contacts)
            {
                if (M.model != object)
                    continue;
                int link = -1;
                const double r = polygonResidual(poses, M, target, support, &link);
                if (r < best)
                {
                    best = r;
                    if (supportLink)
                        *supportLink = link;
                }
            }
            return std::isfinite(best) ? best : -1.0;
        }

        /** Penetration depth of two shapes. Primitives: FCL's contact depth. A mesh and a primitive: FCL
            gives no depth there, so it is the largest erosion of the primitive that still meets the mesh
            (bisection to 1e-5 m): how deep the mesh reaches into the primitive. Two meshes: any contact
            counts, as an infinite depth. */
        static double pairDepth(const Shape &a, const fcl::Transform3d &ta, const Shape &b, const fcl::Transform3d &tb)
        {
            const bool meshA = a.kind == Shape::Kind::Mesh, meshB = b.kind == Shape::Kind::Mesh;
            if (!meshA && !meshB)
            {
                fcl::CollisionRequestd request(64, true);
                fcl::CollisionResultd result;
                if (fcl::collide(a.geometry.get(), ta, b.geometry.get(), tb, request, result) == 0)
                    return 0.0;
                double depth = 0.0;
                for (std::size_t k = 0; k < result.numContacts(); ++k)
                    depth = std::max(depth, result.getContact(k).penetration_depth);
                return depth;
            }
            auto meets = [&](const fcl::CollisionGeometryd *ga, const fcl::CollisionGeometryd *gb) {
                fcl::CollisionRequestd request;
                fcl::CollisionResultd result;
                return fcl::collide(ga, ta, gb, tb, request, result) > 0;
            };
            if (!meets(a.geometry.get(), b.geometry.get()))
                return 0.0;
            if (meshA && meshB)
                return std::numeric_limits<double>::infinity();
            const Shape &primitive = meshA ? b : a;
            double lo = 0.0, hi = std::max({primitive.size.x(), primitive.size.y(), primitive.size.z()});
            while (hi - lo > 1e-5)
            {
                const double mid = 0.5 * (lo + hi);
                const auto g = eroded(primitive, mid);
                const bool hit = g && (meshA ? meets(a.geometry.get(), g.get()) : meets(g.get(), b.geometry.get()));
                (hit ? lo : hi) = mid;
            }
            return lo;
        }

        double penetration(const Eigen::VectorXd &q, const std::vector<Pose> &poses, std::string *pair) const
        {
            (void)q;
            double deepest = 0.0;
            for (const auto &p : pairs)
            {
                const LinkInfo &A = links[static_cast<std::size_t>(p.first)], &B = links[static_cast<std::size_t>(p.second)];
                for (const auto &sa : A.shapes)
                    for (const auto &sb : B.shapes)
                    {
                        const Pose Ta = poses[static_cast<std::size_t>(p.first)] * sa.origin;
                        const Pose Tb = poses[static_cast<std::size_t>(p.second)] * sb.origin;
                        if ((Ta * sa.center - Tb * sb.center).norm() > sa.radius + sb.radius)
                            continue;
                        const fcl::Transform3d fa(Ta.matrix()), fb(Tb.matrix());
                        const double depth = pairDepth(sa, fa, sb, fb);                        if (depth > deepest)
                        {
                            deepest = depth;
                            if (pair)
                                *pair = A.name + " | " + B.name;
                        }
                    }
            }
            return deepest;
        }

        double boundsError(const Eigen::VectorXd &q, std::string *what) const
        {
            double worst = 0.0;
            auto note = [&](double e, const std::string &name) {
                if (e > worst)
                {
                    worst = e;
                    if (what)
                        *what = name;
                }
            };
            for (const auto &j : joints)
            {
                switch (j.type)
                {
                    case JType::Revolute:
                    case JType::Prismatic:
                        note(std::max({0.0, j.lower[0] - q[j.iq], q[j.iq] - j.upper[0]}), j.name + " limits");
                        break;
                    case JType::Continuous:
                        note(std::abs(q.segment<2>(j.iq).norm() - 1.0), j.name + " (cos, sin) norm");
                        break;
                    case JType::Planar:
                        for (int k = 0; k < 2; ++k)
                            note(std::max({0.0, j.lower[k] - q[j.iq + k], q[j.iq + k] - j.upper[k]}), j.name + " bounds");
                        note(std::abs(q.segment<2>(j.iq + 2).norm() - 1.0), j.name + " (cos, sin) norm");
                        break;
                    case JType::Floating:
                        for (int k = 0; k < 3; ++k)
                            note(std::max({0.0, j.lower[k] - q[j.iq + k], q[j.iq + k] - j.upper[k]}), j.name + " bounds");
                        note(std::abs(q.segment<4>(j.iq + 3).norm() - 1.0), j.name + " quaternion norm");
                        break;
                    case JType::Fixed:
                        break;
                }
            }
            return worst;
        }

        /** Largest error of q against an endpoint (joints by name, objects by pose or grasp). */
        /** The largest difference between q and the endpoint's joints and object poses; `graspError`
            (if given) receives the largest residual of the grasps the endpoint names, which is a state
            constraint like any other grasp (held to the solver's tolerance, checked with the residual
            tolerance), not a value the endpoint gives. */
        double endpointError(const Eigen::VectorXd &q, const Endpoint &e, std::string *what,
                             double *graspError = nullptr) const
        {
            if (graspError)
                *graspError = 0.0;
            const std::vector<Pose> poses = fk(q);
            double worst = 0.0;
            auto note = [&](double err, const std::string &name) {
                if (err > worst)
                {
                    worst = err;
                    if (what)
                        *what = name;
                }
            };
            for (const auto &kv : e.joints)
                for (const auto &j : joints)
                    if (j.name == kv.first)
                    {
                        if (j.type == JType::Continuous)
                            note((q.segment<2>(j.iq) - Eigen::Vector2d(std::cos(kv.second), std::sin(kv.second))).norm(), j.name);
                        else if (j.nq == 1)
                            note(std::abs(q[j.iq] - kv.second), j.name);
                    }
            for (const auto &kv : e.objects)
            {
                const ModelInfo *m = findModel(kv.first);
                if (!m || m->rootLink < 0)
                    continue;
                const Pose &root = poses[static_cast<std::size_t>(m->rootLink)];
                if (kv.second.pose)
                    note(poseDistance(*kv.second.pose, root), "object " + kv.first);
                if (!kv.second.gripper.empty())
                {
                    const FrameInfo &g = *findFrame(grippers, kv.second.gripper), &h = *findFrame(handles, kv.second.handle);
                    const Pose handleInRoot = root.inverse() * frame(poses, h);
                    const double eg = poseDistance(frame(poses, g) * handleInRoot.inverse(), root);
                    if (graspError)
                        *graspError = std::max(*graspError, eg);
                    else
                        note(eg, "object " + kv.first + " (grasp)");
                }
            }
            return worst;
        }
    };

    World::World(const std::string &scenarioFile) : impl_(std::make_unique<Impl>())
    {
        YAML::Node root;
        try
        {
            root = YAML::LoadFile(scenarioFile);
        }
        catch (const std::exception &e)
        {
            fail("cannot read scenario '" + scenarioFile + "': " + e.what());
        }
        const fs::path dir = fs::path(scenarioFile).parent_path();
        if (!root["models"] || !root["models"].IsSequence())
            fail(scenarioFile + ": no models");
        for (const auto &m : root["models"])
            impl_->loadModel(m, dir, scenarioFile);
        std::size_t i = 0;
        for (const auto &m : root["models"])
        {
            if (m["documentation"])
                impl_->loadDocumentation(impl_->models[i], (dir / m["documentation"].as<std::string>()).lexically_normal().string());
            ++i;
        }
        if (const YAML::Node d = root["disable_collisions"])
            for (const auto &pair : d)
            {
                const int a = impl_->findLink(pair[0].as<std::string>()), b = impl_->findLink(pair[1].as<std::string>());
                if (a < 0 || b < 0)
                    fail(scenarioFile + ": disable_collisions: unknown link");
                impl_->disabled.insert({std::min(a, b), std::max(a, b)});
            }
        if (const YAML::Node g = root["graph"])
            if (g["placement_margin"])
                impl_->placementMargin = g["placement_margin"].as<double>();
        impl_->buildPairs();
        for (const auto &l : impl_->links)
            impl_->linkNames.push_back(l.name);
        if (root["start"])
            impl_->start = impl_->readEndpoint(root["start"], scenarioFile + ": start");
        if (const YAML::Node g = root["goal"])
        {
            if (g.IsSequence())
                for (std::size_t k = 0; k < g.size(); ++k)
                    impl_->goals.push_back(impl_->readEndpoint(g[k], scenarioFile + ": goal[" + std::to_string(k) + "]"));
            else
                impl_->goals.push_back(impl_->readEndpoint(g, scenarioFile + ": goal"));
        }
    }

    World::~World() = default;

    int World::nq() const
    {
        return impl_->nq;
    }

    std::vector<Pose> World::forwardKinematics(const Eigen::VectorXd &q) const
    {
        return impl_->fk(q);
    }

    const std::vector<std::string> &World::linkNames() const
    {
        return impl_->linkNames;
    }

    int World::linkIndex(const std::string &name) const
    {
        return impl_->findLink(name);
    }

    Pose World::framePose(const std::vector<Pose> &links, const std::string &name) const
    {
        if (const FrameInfo *f = impl_->findFrame(impl_->grippers, name))
            return impl_->frame(links, *f);
        if (const FrameInfo *f = impl_->findFrame(impl_->handles, name))
            return impl_->frame(links, *f);
        fail("unknown frame '" + name + "'");
    }

    std::vector<std::string> World::frameNames() const
    {
        std::vector<std::string> out;
        for (const auto &f : impl_->grippers)
            out.push_back(f.name);
        for (const auto &f : impl_->handles)
            out.push_back(f.name);
        return out;
    }

    std::vector<std::string> World::contactNames() const
    {
        std::vector<std::string> out;
        for (const auto &c : impl_->contacts)
            out.push_back(c.name);
        return out;
    }

    void World::contactPlane(const std::vector<Pose> &links, const std::string &contact, Eigen::Vector3d &centroid,
                             Eigen::Vector3d &normal) const
    {
        for (const auto &c : impl_->contacts)
            if (c.name == contact)
            {
                const Pose &P = links[static_cast<std::size_t>(c.link)];
                centroid = P * c.centroid;
                normal = P.linear() * c.normal;
                return;
            }
        fail("unknown contact '" + contact + "'");
    }

    std::vector<std::pair<std::string, int>> World::jointCoordinates() const
    {
        std::vector<std::pair<std::string, int>> out;
        for (const auto &j : impl_->joints)
            if (j.nq > 0)
                out.emplace_back(j.name, j.iq);
        return out;
    }

    Eigen::VectorXd World::randomConfiguration(std::mt19937 &rng) const
    {
        Eigen::VectorXd q(impl_->nq);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::normal_distribution<double> normal(0.0, 1.0);
        auto between = [&](double a, double b) { return a + (b - a) * unit(rng); };
        for (const auto &j : impl_->joints)
        {
            switch (j.type)
            {
                case JType::Fixed:
                    break;
                case JType::Revolute:
                case JType::Prismatic:
                    q[j.iq] = between(j.lower[0], j.upper[0]);
                    break;
                case JType::Continuous:
                {
                    const double t = between(-M_PI, M_PI);
                    q.segment<2>(j.iq) << std::cos(t), std::sin(t);
                    break;
                }
                case JType::Planar:
                {
                    const double t = between(-M_PI, M_PI);
                    q.segment<4>(j.iq) << between(j.lower[0], j.upper[0]), between(j.lower[1], j.upper[1]), std::cos(t),
                        std::sin(t);
                    break;
                }
                case JType::Floating:
                {
                    for (int k = 0; k < 3; ++k)
                        q[j.iq + k] = between(j.lower[k], j.upper[k]);
                    Eigen::Vector4d v(normal(rng), normal(rng), normal(rng), normal(rng));
                    v.normalize();
                    if (v[3] < 0.0)
                        v = -v;
                    q.segment<4>(j.iq + 3) = v;
                    break;
                }
            }
        }
        return q;
    }

    std::set<std::pair<std::string, std::string>> World::testedLinkPairs() const
    {
        std::set<std::pair<std::string, std::string>> out;
        for (const auto &p : impl_->pairs)
        {
            std::string a = impl_->links[static_cast<std::size_t>(p.first)].name, b = impl_->links[static_cast<std::size_t>(p.second)].name;
            if (b < a)
                std::swap(a, b);
            out.emplace(a, b);
        }
        return out;
    }

    double World::penetration(const Eigen::VectorXd &q, std::string *pair) const
    {
        return impl_->penetration(q, impl_->fk(q), pair);
    }

    double World::graspResidual(const std::vector<Pose> &links, const std::string &gripper, const std::string &handle,
                                bool pregrasp) const
    {
        const FrameInfo *g = impl_->findFrame(impl_->grippers, gripper), *h = impl_->findFrame(impl_->handles, handle);
        if (!g || !h)
            return -1.0;
        return impl_->graspResidual(links, *g, *h, pregrasp);
    }

    double World::placementResidual(const std::vector<Pose> &links, const std::string &object, bool preplacement,
                                    int *supportLink) const
    {
        return impl_->placementResidual(links, object, preplacement, supportLink);
    }

    double World::stanceResidual(const std::vector<Pose> &links, const std::string &contact, bool presupport) const
    {
        return impl_->stanceResidual(links, contact, presupport);
    }

    double World::stabilityResidual(const std::vector<Pose> &links, const std::set<std::string> &contacts) const
    {
        return impl_->stabilityResidual(links, contacts);
    }

    std::vector<std::string> World::objects() const
    {
        std::vector<std::string> out;
        for (const auto &m : impl_->models)
            if (m.hasHandle)
                out.push_back(m.name);
        return out;
    }

    bool World::placeable(const std::string &object) const
    {
        const ModelInfo *m = impl_->findModel(object);
        return m && (m->root == JType::Floating || m->root == JType::Planar);
    }

    std::string World::modelOf(const std::string &name)
    {
        return name.substr(0, name.find('/'));
    }

    double World::placementMargin() const
    {
        return impl_->placementMargin;
    }

    // ---------------------------------------------------------------------- the walk
    CheckReport World::check(const std::vector<PathState> &path, const CheckerTolerances &tol) const
    {
        const Impl &w = *impl_;
        CheckReport r;
        r.states = path.size();
        for (const char *kind : {"grasp", "pregrasp", "placement", "preplacement"})
            r.residuals[kind] = ResidualStat();
        if (path.empty())
        {
            r.problems.push_back("empty path");
            r.message = "empty path";
            return r;
        }
        auto note = [](ResidualStat &s, double value, int index, double limit, const std::string &what) {
            if (std::isnan(value))
                value = std::numeric_limits<double>::infinity();  // never a silent pass
            if (value > s.max)
            {
                s.max = value;
                s.index = index;
                s.what = what;
            }
            if (value > limit && s.firstViolation < 0)
                s.firstViolation = index;
        };
        const std::vector<std::string> objects = this->objects();
        // Leaf invariance: per object, who holds it ("" = nobody) and the reference relative poses of
        // its links. Held: the link of the handle rigidly in the gripper, and, for a free object (a
        // floating or planar root), every other link rigidly with it; the joints between a fixed
        // root and the handle's link are the mechanism the hand moves (a drawer). Not held: every
        // link still, relative to the link it rests on for a free object, in the world for a fixed
        // one (a drawer not held does not move).
        struct Hold
        {
            std::string gripper, handle;  // who holds it, by which handle ("" = nobody)
            int support{-1};
            std::vector<Pose> reference;
            bool started{false};
        };
        std::map<std::string, Hold> hold;
        std::map<std::string, std::vector<int>> modelLinks;
        for (std::size_t l = 0; l < w.links.size(); ++l)
            modelLinks[w.links[l].model].push_back(static_cast<int>(l));
        auto relative = [&](const std::vector<Pose> &poses, const std::string &object, const Hold &h) {
            const std::vector<int> &L = modelLinks[object];
            std::vector<Pose> out;
            out.reserve(L.size());
            if (!h.gripper.empty())
            {
                const FrameInfo *hf = w.findFrame(w.handles, h.handle);
                const int handleLink = hf ? hf->link : -1;
                const Pose G = framePose(poses, h.gripper);
                const Pose &H = poses[static_cast<std::size_t>(handleLink >= 0 ? handleLink : L.front())];
                out.push_back(Pose(G.inverse() * H));
                if (placeable(object))
                    for (int l : L)
                        out.push_back(Pose(H.inverse() * poses[static_cast<std::size_t>(l)]));
                return out;
            }
            const Pose S = h.support >= 0 ? poses[static_cast<std::size_t>(h.support)] : Pose::Identity();
            for (int l : L)
                out.push_back(Pose(S.inverse() * poses[static_cast<std::size_t>(l)]));
            return out;
        };
        auto deviation = [&](const std::vector<Pose> &a, const std::vector<Pose> &b) {
            if (a.size() != b.size())
                return std::numeric_limits<double>::infinity();
            double d = 0.0;
            for (std::size_t k = 0; k < a.size(); ++k)
                d = std::max(d, poseDistance(a[k], b[k]));
            return d;
        };
        std::map<std::string, StateSpec> specs;
        std::vector<Pose> previous;
        std::map<std::string, Pose> soleReference;  // a touching stance contact's link pose since it touched
        std::set<std::string> touchingBefore;
        for (std::size_t i = 0; i < path.size(); ++i)
        {
            const int index = static_cast<int>(i);
            const PathState &s = path[i];
            const std::string key = s.state.empty() ? "transition:" + s.transition : s.state;
            auto it = specs.find(key);
            if (it == specs.end())
            {
                StateSpec spec;
                try
                {
                    spec = s.state.empty() ? stateOfTransition(s.transition) : parseStateName(s.state);
                }
                catch (const std::exception &e)
                {
                    r.problems.push_back("state " + std::to_string(i) + ": " + e.what());
                    r.message = r.problems.back();
                    return r;
                }
                it = specs.emplace(key, spec).first;
            }
            const StateSpec &spec = it->second;
            if (s.q.size() != w.nq)
            {
                r.problems.push_back("state " + std::to_string(i) + " has " + std::to_string(s.q.size()) +
                                     " coordinates, the world " + std::to_string(w.nq));
                r.message = r.problems.back();
                return r;
            }
            const std::vector<Pose> poses = w.fk(s.q);

            // Constraints of the state.
            std::map<std::string, std::string> heldBy, heldHandle;  // object -> gripper, handle
            for (const auto &gh : spec.grasps)
            {
                const double e = graspResidual(poses, gh.first, gh.second, false);
                note(r.residuals["grasp"], e < 0 ? std::numeric_limits<double>::infinity() : e, index, tol.residual,
                     "grasp " + gh.first + " > " + gh.second);
                heldBy[modelOf(gh.second)] = gh.first;
                heldHandle[modelOf(gh.second)] = gh.second;
            }
            if (spec.waypoint == StateSpec::Waypoint::Pregrasp)
            {
                const double e = graspResidual(poses, spec.gripper, spec.handle, true);
                note(r.residuals["pregrasp"], e < 0 ? std::numeric_limits<double>::infinity() : e, index, tol.residual,
                     "pregrasp " + spec.gripper + " > " + spec.handle);
            }
            const std::string waypointObject = spec.waypoint == StateSpec::Waypoint::None ? "" : modelOf(spec.handle);
            for (const auto &o : objects)
            {
                if (!placeable(o))
                    continue;
                const bool held = heldBy.count(o) > 0;
                const bool pre = spec.waypoint == StateSpec::Waypoint::Preplace && o == waypointObject;
                const bool placedToo = spec.waypoint == StateSpec::Waypoint::Intersec && o == waypointObject;
                if (held && !pre && !placedToo)
                    continue;
                const double e = w.placementResidual(poses, o, pre, nullptr);
                note(r.residuals[pre ? "preplacement" : "placement"], e < 0 ? std::numeric_limits<double>::infinity() : e,
                     index, tol.residual, std::string(pre ? "preplacement " : "placement ") + o);
            }

            // Stances: the touching contacts placed on the environment, the lifted one of a
            // presupport way-point at its pre-placement, each robot stable on its touching contacts,
            // and a touching contact still (its leaf: where it stands) while it keeps touching.
            if (spec.hasStance)
            {
                std::set<std::string> touching = spec.stance;
                if (spec.waypoint == StateSpec::Waypoint::StanceIntersec)
                    touching.insert(spec.contact);
                for (const auto &c : touching)
                {
                    const double e = w.stanceResidual(poses, c, false);
                    note(r.residuals["stance"], e < 0 ? std::numeric_limits<double>::infinity() : e, index, tol.residual,
                         "stance " + c);
                }
                if (spec.waypoint == StateSpec::Waypoint::Presupport)
                {
                    const double e = w.stanceResidual(poses, spec.contact, true);
                    note(r.residuals["presupport"], e < 0 ? std::numeric_limits<double>::infinity() : e, index,
                         tol.residual, "presupport " + spec.contact);
                }
                std::map<std::string, std::set<std::string>> byRobot;
                for (const auto &c : spec.stance)
                    byRobot[modelOf(c)].insert(c);
                for (const auto &kv : byRobot)
                {
                    const double e = w.stabilityResidual(poses, kv.second);
                    note(r.residuals["stability"], e < 0 ? std::numeric_limits<double>::infinity() : e, index,
                         tol.residual, "stability of " + kv.first);
                }
                for (const auto &c : touching)
                {
                    const auto *info = w.findContact(c);
                    if (!info)
                        continue;
                    const Pose &now = poses[static_cast<std::size_t>(info->link)];
                    if (!touchingBefore.count(c))
                        soleReference[c] = now;
                    note(r.leaf, poseDistance(soleReference[c], now), index, tol.leaf, c + " (touching)");
                }
                touchingBefore = touching;
            }
            else
                touchingBefore.clear();

            // Leaf invariance.
            for (const auto &o : objects)
            {
                const ModelInfo *m = w.findModel(o);
                if (!m || m->rootLink < 0)
                    continue;
                Hold &h = hold[o];
                const auto held = heldBy.find(o);
                const std::string gripper = held == heldBy.end() ? "" : held->second;
                // At the intersection of a grasp and a placement both are true: keep the current status.
                const bool both = spec.waypoint == StateSpec::Waypoint::Intersec && o == waypointObject;
                const bool keep = h.started && (h.gripper == gripper || (both && h.gripper.empty()));
                double switchError = 0.0;
                if (!keep)
                {
                    // The status changes (grasp, release): this must happen at a configuration where the
                    // old and the new status both hold, the one before (labelled with the old motion,
                    // as ManipulationPath writes it) or this one (labelled with the new state, as a
                    // state's priority labels it). That one is the new reference.
                    const std::string handle = gripper.empty() ? "" : heldHandle.at(o);
                    auto satisfies = [&](const std::vector<Pose> &p, const std::string &g, const std::string &hd) {
                        const double e = g.empty() ? (placeable(o) ? w.placementResidual(p, o, false, nullptr) : 0.0)
                                                   : graspResidual(p, g, hd, false);
                        return e < 0.0 ? std::numeric_limits<double>::infinity() : e;
                    };
                    const std::vector<Pose> *reference = &poses;
                    if (h.started && !previous.empty())
                    {
                        const double newBefore = satisfies(previous, gripper, handle);
                        const double oldHere = satisfies(poses, h.gripper, h.handle);
                        if (newBefore <= tol.residual)
                            reference = &previous;
                        else if (oldHere > tol.residual)
                            switchError = std::min(newBefore, oldHere);
                    }
                    h.gripper = gripper;
                    h.handle = handle;
                    h.support = -1;
                    if (gripper.empty() && placeable(o))
                        w.placementResidual(*reference, o, false, &h.support);
                    h.reference = relative(*reference, o, h);
                    h.started = true;
                }
                const std::string what = o + (h.gripper.empty() ? " (not held)" : " (held by " + h.gripper + ")");
                note(r.leaf, deviation(h.reference, relative(poses, o, h)), index, tol.leaf, what);
                if (switchError > 0.0)
                    note(r.leaf, switchError, index, tol.leaf, what + ", status changed away from any intersection");
            }

            // Collisions.
            std::string pair = "(non-finite configuration)";
            const double depth = s.q.allFinite() ? w.penetration(s.q, poses, &pair) : std::numeric_limits<double>::infinity();
            if (depth > r.maxPenetration)
                r.maxPenetration = depth;
            if (depth > tol.penetration)
            {
                ++r.collisionStates;
                if (r.firstCollision < 0)
                {
                    r.firstCollision = index;
                    r.collisionPair = pair;
                }
            }

            // Jumps.
            if (!previous.empty())
            {
                double step = 0.0;
                for (std::size_t l = 0; l < w.links.size(); ++l)
                    for (const auto &p : w.links[l].points)
                        step = std::max(step, (poses[l] * p - previous[l] * p).norm());
                if (step > r.maxJump)
                {
                    r.maxJump = step;
                    r.jumpIndex = index;
                }
                if (step > tol.jump)
                    ++r.jumps;
            }

            // Limits.
            std::string what = "a non-finite coordinate";
            note(r.bounds, s.q.allFinite() ? w.boundsError(s.q, &what) : std::numeric_limits<double>::infinity(), index,
                 tol.bounds, what);
            previous = poses;
        }

        // Start and goal.
        std::string startWhat, goalWhat;
        r.startError = w.endpointError(path.front().q, w.start, &startWhat);
        r.startOk = r.startError <= tol.endpoint;
        r.goalError = std::numeric_limits<double>::infinity();
        bool goalGraspOk = w.goals.empty();
        for (const auto &g : w.goals)
        {
            std::string what;
            double graspError = 0.0;
            const double e = w.endpointError(path.back().q, g, &what, &graspError);
            if (e < r.goalError)
            {
                r.goalError = e;
                goalWhat = what;
                goalGraspOk = graspError <= tol.residual;
                if (!goalGraspOk)
                    goalWhat += ", its grasp's residual " + number(graspError);
            }
        }
        if (w.goals.empty())
            r.goalError = 0.0;
        r.goalOk = r.goalError <= tol.endpoint && goalGraspOk;

        // The verdict and the message.
        auto label = [&](int i) {
            if (i < 0)
                return std::string();
            const PathState &s = path[static_cast<std::size_t>(i)];
            std::string out = " at state " + std::to_string(i);
            if (s.segment >= 0)
                out += " (segment " + std::to_string(s.segment) + ")";
            if (!s.transition.empty())
                out += " transition \"" + s.transition + "\"";
            if (!s.state.empty())
                out += " state \"" + s.state + "\"";
            return out;
        };
        std::ostringstream msg;
        msg << path.size() << " states\n";
        for (const auto &kv : r.residuals)
        {
            msg << "  " << kv.first << " residual: max " << number(kv.second.max) << label(kv.second.index)
                << (kv.second.what.empty() ? "" : " (" + kv.second.what + ")") << "\n";
            if (kv.second.firstViolation >= 0)
                r.problems.push_back(kv.first + " residual above " + number(tol.residual) + label(kv.second.firstViolation) +
                                     " (max " + number(kv.second.max) + ", " + kv.second.what + ")");
        }
        msg << "  leaf deviation: max " << number(r.leaf.max) << label(r.leaf.index)
            << (r.leaf.what.empty() ? "" : " (" + r.leaf.what + ")") << "\n";
        if (r.leaf.firstViolation >= 0)
            r.problems.push_back("leaf deviation above " + number(tol.leaf) + label(r.leaf.firstViolation) + " (max " +
                                 number(r.leaf.max) + ", " + r.leaf.what + ")");
        msg << "  penetration: max " << number(r.maxPenetration) << " m, " << r.collisionStates << " state(s) in collision\n";
        if (r.collisionStates > 0)
            r.problems.push_back("collision between " + r.collisionPair + label(r.firstCollision) + " (" +
                                 std::to_string(r.collisionStates) + " state(s), deepest " + number(r.maxPenetration) + " m)");
        msg << "  largest step: " << number(r.maxJump) << " m" << label(r.jumpIndex) << "\n";
        if (r.jumps > 0)
            r.problems.push_back("jump of " + number(r.maxJump) + " m" + label(r.jumpIndex) + " (" + std::to_string(r.jumps) +
                                 " step(s) above " + number(tol.jump) + " m)");
        if (r.bounds.firstViolation >= 0)
            r.problems.push_back("out of bounds" + label(r.bounds.firstViolation) + " (" + r.bounds.what + ", by " +
                                 number(r.bounds.max) + ")");
        msg << "  start error " << number(r.startError) << ", goal error " << number(r.goalError) << "\n";
        if (!r.startOk)
            r.problems.push_back("start differs from the scenario's (" + startWhat + ", by " + number(r.startError) + ")");
        if (!r.goalOk)
            r.problems.push_back("goal differs from the scenario's (" + goalWhat + ", by " + number(r.goalError) + ")");
        r.ok = r.problems.empty();
        msg << (r.ok ? "  OK" : "  FAILED:");
        for (const auto &p : r.problems)
            msg << "\n    " << p;
        r.message = msg.str();
        return r;
    }
}  // namespace path_checker
