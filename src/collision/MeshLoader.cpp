#include "ompl_manip/collision/MeshLoader.h"
#include "ompl_manip/util/Text.h"

#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <assimp/Logger.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Dense>

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace ompl_manip
{
    namespace collision
    {
        namespace
        {
            std::string triple(double x, double y, double z)
            {
                return "(" + util::shortestDecimal(x) + ", " + util::shortestDecimal(y) + ", " + util::shortestDecimal(z) + ")";
            }

            std::string range(double lo, double hi)
            {
                return "[" + util::shortestDecimal(lo) + ", " + util::shortestDecimal(hi) + "]";
            }

            std::string lower(std::string s)
            {
                std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
                return s;
            }

            std::string extension(const std::string &file)
            {
                const auto dot = file.find_last_of('.');
                const auto slash = file.find_last_of("/\\");
                if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
                    return "";
                return lower(file.substr(dot + 1));
            }

            /* ---------------------------------------------------------------- assimp's log */

            /* Collects the messages of one severity while attached to assimp's logger. */
            class CollectingStream : public Assimp::LogStream
            {
            public:
                explicit CollectingStream(std::vector<std::string> &messages) : messages_(messages)
                {
                }
                void write(const char *message) override
                {
                    std::string m(message ? message : "");
                    // DefaultLogger prefixes "Warn,  T0: " / "Error, T0: "; drop it, and keep one line.
                    const auto colon = m.find(": ");
                    if ((m.rfind("Warn,", 0) == 0 || m.rfind("Error,", 0) == 0) && colon != std::string::npos)
                        m.erase(0, colon + 2);
                    std::replace(m.begin(), m.end(), '\n', ' ');
                    while (!m.empty() && std::isspace(static_cast<unsigned char>(m.back())))
                        m.pop_back();
                    messages_.push_back(m);
                }

            private:
                std::vector<std::string> &messages_;
            };

            /* Messages about appearance only: collision geometry has no material and no texture. */
            bool aboutAppearance(const std::string &message)
            {
                const std::string m = lower(message);
                return m.find("material") != std::string::npos || m.find("texture") != std::string::npos ||
                       m.find("no object detected to attach a new mesh instance") != std::string::npos;
            }

            /* assimp's DefaultLogger is global: one import at a time goes through this loader. */
            std::mutex &importMutex()
            {
                static std::mutex mutex;
                return mutex;
            }

            /* While alive (and importMutex() held): assimp's warnings and errors are collected. A
               logger is created for the duration when none exists (so no file is written and a
               fresh logger does not skip a message repeated from an earlier import). */
            class LogCapture
            {
            public:
                LogCapture() : warnStream_(messages_), errorStream_(errors_)
                {
                    created_ = Assimp::DefaultLogger::isNullLogger();
                    if (created_)
                        Assimp::DefaultLogger::create("", Assimp::Logger::NORMAL, 0);
                    Assimp::DefaultLogger::get()->attachStream(&warnStream_, Assimp::Logger::Warn);
                    Assimp::DefaultLogger::get()->attachStream(&errorStream_, Assimp::Logger::Err);
                }
                ~LogCapture()
                {
                    Assimp::DefaultLogger::get()->detachStream(&warnStream_, Assimp::Logger::Warn);
                    Assimp::DefaultLogger::get()->detachStream(&errorStream_, Assimp::Logger::Err);
                    if (created_)
                        Assimp::DefaultLogger::kill();
                }
                LogCapture(const LogCapture &) = delete;
                LogCapture &operator=(const LogCapture &) = delete;

                /* Throw naming the file for the first warning or error that is not about appearance. */
                void check(const std::string &file, const std::string &stage) const
                {
                    std::vector<std::string> bad;
                    for (const auto &m : errors_)
                        if (!aboutAppearance(m))
                            bad.push_back("error: " + m);
                    for (const auto &m : messages_)
                        if (!aboutAppearance(m))
                            bad.push_back("warning: " + m);
                    if (bad.empty())
                        return;
                    std::string text = "mesh '" + file + "': assimp " + bad.front() + " (" + stage + ")";
                    if (bad.size() > 1)
                        text += " and " + std::to_string(bad.size() - 1) + " more message(s)";
                    throw std::runtime_error(text);
                }

                /* The reason of a failed import, then every other message. */
                std::string reason(const std::string &importerError) const
                {
                    std::string text = importerError;
                    for (const auto &m : errors_)
                        if (m != importerError)
                            text += "; assimp error: " + m;
                    for (const auto &m : messages_)
                        text += "; assimp warning: " + m;
                    return text;
                }

            private:
                std::vector<std::string> messages_, errors_;
                CollectingStream warnStream_, errorStream_;
                bool created_{false};
            };

            /* ---------------------------------------------------------------- COLLADA pre-check */

            bool isZip(const std::string &head)
            {
                return head.size() >= 4 && head.compare(0, 4, std::string("PK\x03\x04", 4)) == 0;
            }

            std::string describeNode(const tinyxml2::XMLElement *node)
            {
                const char *id = node->Attribute("id");
                const char *name = node->Attribute("name");
                std::string s = "<node";
                if (id)
                    s += std::string(" id=\"") + id + "\"";
                else if (name)
                    s += std::string(" name=\"") + name + "\"";
                return s + "> at line " + std::to_string(node->GetLineNum());
            }

            /* The checks of the header on a COLLADA document, before assimp (whose recursion over
               <instance_node> never ends on a cycle) reads it. Iterative throughout. */
            void checkCollada(const std::string &file)
            {
                const std::string where = "mesh '" + file + "' (COLLADA)";
                tinyxml2::XMLDocument doc;
                const tinyxml2::XMLError status = doc.LoadFile(file.c_str());
                if (status == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED)
                    throw std::runtime_error(where + ": elements nested deeper than " +
                                             std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) + " (line " +
                                             std::to_string(doc.ErrorLineNum()) + ")");
                if (status != tinyxml2::XML_SUCCESS)
                    throw std::runtime_error(where + ": malformed XML at line " + std::to_string(doc.ErrorLineNum()) +
                                             ": " + doc.ErrorStr());

                // Every element, iteratively: the nodes, and the units of the assets.
                std::vector<const tinyxml2::XMLElement *> nodes;
                std::unordered_map<const tinyxml2::XMLElement *, int> index;
                std::multimap<std::string, int> byId;
                std::vector<const tinyxml2::XMLElement *> pending;
                if (doc.RootElement())
                    pending.push_back(doc.RootElement());
                while (!pending.empty())
                {
                    const tinyxml2::XMLElement *e = pending.back();
                    pending.pop_back();
                    const std::string name = e->Name();
                    if (name == "node")
                    {
                        index[e] = static_cast<int>(nodes.size());
                        if (const char *id = e->Attribute("id"))
                            byId.emplace(id, static_cast<int>(nodes.size()));
                        nodes.push_back(e);
                    }
                    else if (name == "unit" && e->Parent() && e->Parent()->ToElement() &&
                             std::string(e->Parent()->ToElement()->Name()) == "asset")
                    {
                        if (const char *meter = e->Attribute("meter"))
                        {
                            char *end = nullptr;
                            const double value = std::strtod(meter, &end);
                            const bool parsed = end != meter && *end == '\0';
                            if (!parsed || !std::isfinite(value) || value < kMinMeshScale || value > kMaxMeshScale)
                                throw std::runtime_error(where + ": <unit meter=\"" + meter + "\"> at line " +
                                                         std::to_string(e->GetLineNum()) + " is not a number in " +
                                                         range(kMinMeshScale, kMaxMeshScale));
                        }
                    }
                    // Children pushed last first: elements are visited in document order.
                    const std::size_t first = pending.size();
                    for (const tinyxml2::XMLElement *c = e->FirstChildElement(); c; c = c->NextSiblingElement())
                        pending.push_back(c);
                    std::reverse(pending.begin() + static_cast<std::ptrdiff_t>(first), pending.end());
                }

                // Edges: a node to the nodes nested in it and to those its <instance_node> name.
                std::vector<std::vector<int>> children(nodes.size());
                for (std::size_t i = 0; i < nodes.size(); ++i)
                    for (const tinyxml2::XMLElement *c = nodes[i]->FirstChildElement(); c; c = c->NextSiblingElement())
                    {
                        const std::string name = c->Name();
                        if (name == "node")
                            children[i].push_back(index.at(c));
                        else if (name == "instance_node")
                        {
                            const char *url = c->Attribute("url");
                            const std::string at = where + ": <instance_node url=\"" + (url ? url : "") +
                                                   "\"> at line " + std::to_string(c->GetLineNum()) + " in " +
                                                   describeNode(nodes[i]);
                            if (!url || url[0] != '#')
                                throw std::runtime_error(at + ": only a reference to a node of the same file "
                                                              "(\"#id\") is supported");
                            const auto count = byId.count(url + 1);
                            if (count == 0)
                                throw std::runtime_error(at + ": no <node> has id \"" + std::string(url + 1) + "\"");
                            if (count > 1)
                                throw std::runtime_error(at + ": " + std::to_string(count) + " <node> elements have id \"" +
                                                         std::string(url + 1) + "\"");
                            children[i].push_back(byId.find(url + 1)->second);
                        }
                    }

                // Depth-first search with an explicit stack: a node met again while on the stack
                // closes a cycle; in post-order, each node's longest path and instance count.
                enum : char
                {
                    White,
                    Grey,
                    Black
                };
                std::vector<char> colour(nodes.size(), White);
                std::vector<int> depth(nodes.size(), 0);
                std::vector<long> instances(nodes.size(), 0);
                std::vector<std::pair<int, std::size_t>> stack;  // node, next child
                for (std::size_t start = 0; start < nodes.size(); ++start)
                {
                    if (colour[start] != White)
                        continue;
                    colour[start] = Grey;
                    stack.emplace_back(static_cast<int>(start), 0);
                    while (!stack.empty())
                    {
                        auto &[n, next] = stack.back();
                        if (next < children[n].size())
                        {
                            const int c = children[n][next++];
                            if (colour[c] == Grey)
                                throw std::runtime_error(where + ": the node graph has a cycle through " +
                                                         describeNode(nodes[c]) + " (reached again from " +
                                                         describeNode(nodes[n]) + ")");
                            if (colour[c] == White)
                            {
                                colour[c] = Grey;
                                stack.emplace_back(c, 0);
                            }
                            continue;
                        }
                        int d = 0;
                        long count = 1;
                        for (const int c : children[n])
                        {
                            d = std::max(d, depth[c]);
                            count = std::min(count + instances[c], kMaxColladaNodeInstances + 1);
                        }
                        depth[n] = d + 1;
                        instances[n] = count;
                        if (depth[n] > kMaxColladaNodeDepth)
                            throw std::runtime_error(where + ": " + describeNode(nodes[n]) + " starts a path of more than " +
                                                     std::to_string(kMaxColladaNodeDepth) + " nested or instanced nodes");
                        if (instances[n] > kMaxColladaNodeInstances)
                            throw std::runtime_error(where + ": " + describeNode(nodes[n]) + " expands into more than " +
                                                     std::to_string(kMaxColladaNodeInstances) + " node instances");
                        colour[n] = Black;
                        stack.pop_back();
                    }
                }
            }

            /* ---------------------------------------------------------------- the scene */

            Eigen::Matrix4d toEigen(const aiMatrix4x4 &m)
            {
                Eigen::Matrix4d r;
                r << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
                return r;
            }

            std::string nodeName(const aiNode *node)
            {
                return "node '" + std::string(node->mName.C_Str()) + "'";
            }

            /* Every vertex of the file as assimp read it, before post-processing merges them. */
            void checkVertices(const std::string &file, const aiScene *scene)
            {
                for (unsigned int m = 0; m < scene->mNumMeshes; ++m)
                {
                    const aiMesh *mesh = scene->mMeshes[m];
                    if (!mesh || (mesh->mNumVertices > 0 && !mesh->mVertices))
                        throw std::runtime_error("mesh '" + file + "': mesh " + std::to_string(m) + " has no vertex data");
                    for (unsigned int v = 0; v < mesh->mNumVertices; ++v)
                    {
                        const aiVector3D &p = mesh->mVertices[v];
                        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                            throw std::runtime_error("mesh '" + file + "': vertex " + std::to_string(v) + " of mesh " +
                                                     std::to_string(m) + " ('" + mesh->mName.C_Str() +
                                                     "') is not finite " + triple(p.x, p.y, p.z));
                    }
                }
            }

            /* The scene's triangles in the file frame times scale, walked iteratively. */
            TriangleMesh collect(const std::string &file, const aiScene *scene, const Eigen::Vector3d &scale)
            {
                TriangleMesh out;
                std::size_t degenerate = 0;
                const long maxCount = std::numeric_limits<int>::max();
                std::vector<std::pair<const aiNode *, Eigen::Matrix4d>> stack{{scene->mRootNode, Eigen::Matrix4d::Identity()}};
                while (!stack.empty())
                {
                    const aiNode *node = stack.back().first;
                    const Eigen::Matrix4d parent = stack.back().second;
                    stack.pop_back();
                    const Eigen::Matrix4d local = toEigen(node->mTransformation);
                    if (!local.allFinite())
                        throw std::runtime_error("mesh '" + file + "': the transform of " + nodeName(node) +
                                                 " is not finite (row 1 " + triple(local(0, 0), local(0, 1), local(0, 2)) +
                                                 ", translation " + triple(local(0, 3), local(1, 3), local(2, 3)) + ")");
                    if ((local.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-6)
                        throw std::runtime_error("mesh '" + file + "': the transform of " + nodeName(node) +
                                                 " is not affine (last row " + util::shortestDecimal(local(3, 0)) + " " + util::shortestDecimal(local(3, 1)) +
                                                 " " + util::shortestDecimal(local(3, 2)) + " " + util::shortestDecimal(local(3, 3)) + ")");
                    const Eigen::Matrix4d transform = parent * local;
                    if (node->mNumMeshes > 0)
                    {
                        const Eigen::Matrix3d A = transform.topLeftCorner<3, 3>();
                        const Eigen::Vector3d sigma = Eigen::JacobiSVD<Eigen::Matrix3d>(A).singularValues();
                        if (!sigma.allFinite() || sigma.minCoeff() < kMinMeshScale || sigma.maxCoeff() > kMaxMeshScale)
                            throw std::runtime_error(
                                "mesh '" + file + "': the accumulated transform of " + nodeName(node) +
                                " scales by " + triple(sigma(0), sigma(1), sigma(2)) +
                                " (singular values), outside " + range(kMinMeshScale, kMaxMeshScale) +
                                (sigma.minCoeff() == 0.0 ? ": it is singular (a <unit meter=\"0\"> or a zero matrix?)" : ""));
                        // Orientation of the whole map x -> scale .* (A x + t): reversed → reverse windings.
                        const bool flip = (A.determinant() < 0) != (scale.prod() < 0);
                        for (unsigned int k = 0; k < node->mNumMeshes; ++k)
                        {
                            if (node->mMeshes[k] >= scene->mNumMeshes)
                                throw std::runtime_error("mesh '" + file + "': " + nodeName(node) + " names mesh " +
                                                         std::to_string(node->mMeshes[k]) + " of " +
                                                         std::to_string(scene->mNumMeshes));
                            const aiMesh *mesh = scene->mMeshes[node->mMeshes[k]];
                            if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
                                continue;  // points and lines have no surface
                            if (static_cast<long>(out.vertices.size()) + mesh->mNumVertices > maxCount)
                                throw std::runtime_error("mesh '" + file + "': more than " + std::to_string(maxCount) +
                                                         " vertices");
                            const int offset = static_cast<int>(out.vertices.size());
                            for (unsigned int v = 0; v < mesh->mNumVertices; ++v)
                            {
                                const aiVector3D &p = mesh->mVertices[v];
                                const Eigen::Vector3d x =
                                    (transform * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>().cwiseProduct(scale);
                                if (!x.allFinite() || x.cwiseAbs().maxCoeff() > kMaxMeshCoordinate)
                                    throw std::runtime_error(
                                        "mesh '" + file + "': vertex " + std::to_string(v) + " of mesh " +
                                        std::to_string(node->mMeshes[k]) + " lies at " + triple(x.x(), x.y(), x.z()) +
                                        " after transforms and scale, beyond " + util::shortestDecimal(kMaxMeshCoordinate) + " m");
                                out.vertices.push_back(x);
                            }
                            for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
                            {
                                const aiFace &face = mesh->mFaces[f];
                                if (face.mNumIndices != 3)
                                    continue;  // a point or a line
                                for (unsigned int i = 0; i < 3; ++i)
                                    if (face.mIndices[i] >= mesh->mNumVertices)
                                        throw std::runtime_error("mesh '" + file + "': face " + std::to_string(f) +
                                                                 " of mesh " + std::to_string(node->mMeshes[k]) +
                                                                 " names vertex " + std::to_string(face.mIndices[i]) +
                                                                 " of " + std::to_string(mesh->mNumVertices));
                                Eigen::Vector3i t(offset + static_cast<int>(face.mIndices[0]),
                                                  offset + static_cast<int>(face.mIndices[1]),
                                                  offset + static_cast<int>(face.mIndices[2]));
                                const Eigen::Vector3d &a = out.vertices[t[0]], &b = out.vertices[t[1]],
                                                      &c = out.vertices[t[2]];
                                const double longest =
                                    std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
                                if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
                                    !((b - a).cross(c - a).norm() > 1e-12 * longest))
                                {
                                    ++degenerate;
                                    continue;
                                }
                                if (flip)
                                    std::swap(t[1], t[2]);
                                if (static_cast<long>(out.triangles.size()) >= maxCount)
                                    throw std::runtime_error("mesh '" + file + "': more than " +
                                                             std::to_string(maxCount) + " triangles");
                                out.triangles.push_back(t);
                            }
                        }
                    }
                    for (unsigned int c = 0; c < node->mNumChildren; ++c)
                        stack.emplace_back(node->mChildren[c], transform);
                }
                if (out.triangles.empty())
                    throw std::runtime_error("mesh '" + file + "': contains no triangle" +
                                             (degenerate ? " of non-zero area (" + std::to_string(degenerate) +
                                                               " degenerate triangle(s))"
                                                         : std::string()));
                Eigen::Vector3d lo = out.vertices.front(), hi = lo;
                for (const auto &v : out.vertices)
                {
                    lo = lo.cwiseMin(v);
                    hi = hi.cwiseMax(v);
                }
                const Eigen::Vector3d size = hi - lo;
                if (size.maxCoeff() < kMinMeshExtent)
                    throw std::runtime_error("mesh '" + file + "': its bounding box " + triple(size.x(), size.y(), size.z()) +
                                             " m is smaller than " + util::shortestDecimal(kMinMeshExtent) + " m");
                return out;
            }
        }  // namespace

        void validateMeshScale(const std::string &file, const Eigen::Vector3d &scale)
        {
            static const char *const axes[] = {"x", "y", "z"};
            for (int i = 0; i < 3; ++i)
                if (!std::isfinite(scale[i]) || std::abs(scale[i]) < kMinMeshScale || std::abs(scale[i]) > kMaxMeshScale)
                    throw std::runtime_error("mesh '" + file + "': scale " + triple(scale.x(), scale.y(), scale.z()) +
                                             ": component " + axes[i] + " = " + util::shortestDecimal(scale[i]) +
                                             " is not a number of absolute value in " +
                                             range(kMinMeshScale, kMaxMeshScale));
        }

        TriangleMesh loadTriangleMesh(const std::string &file, const Eigen::Vector3d &scale)
        {
            validateMeshScale(file, scale);
            std::string head;
            {
                std::ifstream in(file, std::ios::binary);
                if (!in)
                    throw std::runtime_error("mesh '" + file + "': cannot open the file");
                head.resize(4096);
                in.read(&head[0], static_cast<std::streamsize>(head.size()));
                head.resize(static_cast<std::size_t>(in.gcount()));
            }
            const std::string ext = extension(file);
            if (isZip(head) || ext == "zae")
                throw std::runtime_error("mesh '" + file + "': a zip archive (." + ext +
                                         "), whose contents cannot be checked; unpack it");
            if (ext == "dae" || lower(head).find("<collada") != std::string::npos)
                checkCollada(file);

            std::lock_guard<std::mutex> lock(importMutex());
            LogCapture log;
            Assimp::Importer importer;
            // Read as in the file (vertex indices as assimp numbers them), check, then post-process:
            // validate, triangulate polygons, merge duplicate vertices, split points and lines off;
            // keep the file's units and axes (a COLLADA <up_axis> is honoured by the root transform).
            const aiScene *scene = importer.ReadFile(file, 0);
            if (!scene || !scene->mRootNode)
                throw std::runtime_error("mesh '" + file + "': assimp cannot read it: " +
                                         log.reason(importer.GetErrorString()));
            log.check(file, "reading");
            checkVertices(file, scene);
            scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                                 aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
            if (!scene || !scene->mRootNode)
                throw std::runtime_error("mesh '" + file + "': assimp's post-processing refused it: " +
                                         log.reason(importer.GetErrorString()));
            log.check(file, "post-processing");
            return collect(file, scene, scale);
        }

        MeshModelPtr loadMeshModel(const std::string &file, const Eigen::Vector3d &scale)
        {
            const TriangleMesh mesh = loadTriangleMesh(file, scale);
            auto model = std::make_shared<MeshModel>();
            std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
            std::vector<fcl::Triangle> triangles;
            triangles.reserve(mesh.triangles.size());
            for (const auto &t : mesh.triangles)
                triangles.emplace_back(t[0], t[1], t[2]);
            model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
            model->addSubModel(vertices, triangles);
            model->endModel();
            model->computeLocalAABB();
            return model;
        }
    }  // namespace collision
}  // namespace ompl_manip
