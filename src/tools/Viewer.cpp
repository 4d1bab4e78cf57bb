#include "ompl_manip/tools/Viewer.h"

#include "ompl_manip/affordance/Documentation.h"
#include "ompl_manip/collision/MeshLoader.h"
#include "ompl_manip/model/Device.h"
#include "ompl_manip/tools/ScenarioWorld.h"
#include "ompl_manip/util/InstallLayout.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

namespace ompl_manip
{
    namespace tools
    {
        namespace fs = std::filesystem;

        std::vector<ViewerState> readPathStates(const std::string &file, int nq)
        {
            YAML::Node root;
            try
            {
                root = YAML::LoadFile(file);
            }
            catch (const std::exception &e)
            {
                throw std::runtime_error(file + ": cannot read the path file: " + e.what());
            }
            const YAML::Node states = root["states"];
            if (!states || !states.IsSequence())
                throw std::runtime_error(file + ": no \"states\" list (a path file of `ompl-manip plan`)");
            std::vector<ViewerState> out;
            for (std::size_t i = 0; i < states.size(); ++i)
            {
                const YAML::Node s = states[i];
                const std::string where = file + ": states[" + std::to_string(i) + "]";
                const YAML::Node q = s["q"];
                if (!q || !q.IsSequence() || static_cast<int>(q.size()) != nq)
                    throw std::runtime_error(where + ".q: expected " + std::to_string(nq) + " numbers (the scenario's "
                                             "configuration), got " + (q && q.IsSequence() ? std::to_string(q.size()) : "none"));
                ViewerState v;
                v.q.resize(nq);
                for (int k = 0; k < nq; ++k)
                {
                    try
                    {
                        v.q[k] = q[static_cast<std::size_t>(k)].as<double>();
                    }
                    catch (const std::exception &)
                    {
                        throw std::runtime_error(where + ".q[" + std::to_string(k) + "]: not a number \"" +
                                                 q[static_cast<std::size_t>(k)].as<std::string>("?") + "\"");
                    }
                    if (!std::isfinite(v.q[k]))
                        throw std::runtime_error(where + ".q[" + std::to_string(k) + "]: not a finite number");
                }
                if (s["transition"])
                    v.transition = s["transition"].as<std::string>("");
                if (s["state"])
                    v.state = s["state"].as<std::string>("");
                else if (s["graph_state"] && !s["graph_state"].IsNull())
                    v.state = s["graph_state"].as<std::string>("");
                if (s["segment"])
                    v.segment = s["segment"].as<int>(-1);
                out.push_back(std::move(v));
            }
            return out;
        }

        std::string viewerAssetsDirectory()
        {
            return (util::dataDirectory() / "viewer").string();
        }

        namespace
        {
            std::string quoted(const std::string &text)
            {
                std::string o = "\"";
                for (unsigned char c : text)
                {
                    if (c == '"' || c == '\\')
                        o += '\\';
                    if (c == '<')
                        o += "\\u003c";  // never "</script>" inside the script
                    else if (c < 0x20)
                        o += " ";
                    else
                        o += static_cast<char>(c);
                }
                return o + "\"";
            }

            void pose(std::ostream &out, const model::Transform &T)
            {
                const Eigen::Quaterniond r(T.R);
                out << "[" << T.p.x() << "," << T.p.y() << "," << T.p.z() << "," << r.x() << "," << r.y() << "," << r.z()
                    << "," << r.w() << "]";
            }

            void copyFile(const fs::path &from, const fs::path &to)
            {
                std::error_code ec;
                fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
                if (ec)
                    throw std::runtime_error("cannot copy '" + from.string() + "' to '" + to.string() + "': " + ec.message());
            }
        }  // namespace

        std::string writeViewer(const ScenarioWorld &world, const std::vector<ViewerState> &states,
                                const ViewerOptions &options)
        {
            const model::Device &device = *world.device();
            const fs::path dir(options.outputDirectory.empty() ? std::string(".") : options.outputDirectory);
            fs::create_directories(dir);
            const fs::path assets(options.assetsDirectory.empty() ? viewerAssetsDirectory() : options.assetsDirectory);
            fs::path three = assets / "three.min.js";
            if (!fs::exists(three))
                three = assets.parent_path() / "viewer-vendor" / "three.min.js";
            for (const fs::path &f : {assets / "viewer.html", assets / "viewer.js", three})
                if (!fs::exists(f))
                    throw std::runtime_error("the viewer's file '" + f.string() +
                                             "' is missing (three.min.js is fetched by npm when the project is built)");
            copyFile(assets / "viewer.html", dir / "index.html");
            copyFile(assets / "viewer.js", dir / "viewer.js");
            copyFile(three, dir / "three.min.js");

            std::vector<ViewerState> frames = states;
            if (frames.empty())
            {
                ViewerState s;
                s.q = world.start();
                s.state = "start";
                frames.push_back(s);
                for (const auto &g : world.goals())
                {
                    ViewerState t;
                    t.q = g;
                    t.state = "goal";
                    frames.push_back(t);
                }
            }
            if (frames.size() > options.maxFrames && options.maxFrames >= 2)
            {
                std::vector<ViewerState> kept;
                const std::size_t n = frames.size();
                for (std::size_t i = 0; i < options.maxFrames; ++i)
                    kept.push_back(frames[i * (n - 1) / (options.maxFrames - 1)]);
                frames = std::move(kept);
            }

            std::ostringstream out;
            out << std::setprecision(7);
            out << "window.OMPL_MANIP_VIEW = {\"scenario\": " << quoted(world.scenario().name) << ",\n\"links\": [";
            const auto &links = device.links();
            for (std::size_t l = 0; l < links.size(); ++l)
            {
                const auto &link = links[l];
                out << (l ? ",\n" : "\n") << "{\"name\": " << quoted(link.name) << ", \"model\": " << quoted(link.model)
                    << ", \"geometries\": [";
                for (std::size_t k = 0; k < link.collisions.size(); ++k)
                {
                    const auto &g = link.collisions[k];
                    out << (k ? ", " : "") << "{\"origin\": ";
                    pose(out, g.origin);
                    switch (g.type)
                    {
                        case model::GeometrySpec::Type::Box:
                            out << ", \"type\": \"box\", \"size\": [" << g.size.x() << "," << g.size.y() << "," << g.size.z() << "]";
                            break;
                        case model::GeometrySpec::Type::Cylinder:
                            out << ", \"type\": \"cylinder\", \"radius\": " << g.size.x() << ", \"length\": " << g.size.y();
                            break;
                        case model::GeometrySpec::Type::Sphere:
                            out << ", \"type\": \"sphere\", \"radius\": " << g.size.x();
                            break;
                        case model::GeometrySpec::Type::Mesh:
                        {
                            const collision::TriangleMesh mesh = collision::loadTriangleMesh(g.meshFile, g.scale);
                            out << ", \"type\": \"mesh\", \"file\": " << quoted(fs::path(g.meshFile).filename().string())
                                << ", \"vertices\": [";
                            for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
                                out << (v ? "," : "") << mesh.vertices[v].x() << "," << mesh.vertices[v].y() << ","
                                    << mesh.vertices[v].z();
                            out << "], \"triangles\": [";
                            for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
                                out << (t ? "," : "") << mesh.triangles[t].x() << "," << mesh.triangles[t].y() << ","
                                    << mesh.triangles[t].z();
                            out << "]";
                            break;
                        }
                    }
                    out << "}";
                }
                out << "]}";
            }
            out << "],\n\"markers\": [";
            // Grippers, handles and contact polygons of the documentation, in their links' frames.
            bool firstMarker = true;
            for (const auto &model : world.scenario().models)
            {
                if (model.documentation.empty())
                    continue;
                const affordance::Documentation doc = affordance::parseDocumentationFile(model.documentation);
                auto frame = [&](const std::string &kind, const std::string &name, const std::string &link,
                                 const model::Transform &placement) {
                    const int li = device.findLink(model.name + "/" + link);
                    if (li < 0)
                        return;
                    out << (firstMarker ? "\n" : ",\n") << "{\"kind\": \"" << kind << "\", \"name\": "
                        << quoted(model.name + "/" + name) << ", \"link\": " << li << ", \"pose\": ";
                    pose(out, placement);
                    out << "}";
                    firstMarker = false;
                };
                for (const auto &g : doc.grippers)
                    frame("gripper", g.name, g.link, g.pose);
                for (const auto &h : doc.handles)
                    frame("handle", h.name, h.link, h.pose);
                for (const auto &c : doc.contacts)
                {
                    const int li = device.findLink(model.name + "/" + c.link);
                    if (li < 0)
                        continue;
                    out << (firstMarker ? "\n" : ",\n") << "{\"kind\": \"contact\", \"name\": "
                        << quoted(model.name + "/" + c.name) << ", \"link\": " << li << ", \"vertices\": [";
                    for (std::size_t v = 0; v < c.vertices.size(); ++v)
                        out << (v ? "," : "") << c.vertices[v].x() << "," << c.vertices[v].y() << "," << c.vertices[v].z();
                    out << "]}";
                    firstMarker = false;
                }
            }
            out << "],\n\"frames\": [";
            model::DeviceData data(device);
            for (std::size_t i = 0; i < frames.size(); ++i)
            {
                const auto &f = frames[i];
                device.forwardKinematics(f.q, data);
                out << (i ? ",\n" : "\n") << "{\"segment\": " << f.segment << ", \"transition\": " << quoted(f.transition)
                    << ", \"state\": " << quoted(f.state) << ", \"poses\": [";
                for (std::size_t l = 0; l < links.size(); ++l)
                {
                    out << (l ? "," : "");
                    pose(out, data.linkPoses[l]);
                }
                out << "]}";
            }
            out << "]};\n";
            const fs::path scene = dir / "scene.js";
            std::ofstream file(scene);
            file << out.str();
            if (!file)
                throw std::runtime_error("cannot write '" + scene.string() + "'");
            return (dir / "index.html").string();
        }
    }  // namespace tools
}  // namespace ompl_manip
