#include "ompl_manip/collision/CollisionScene.h"

#include "ompl_manip/collision/MeshLoader.h"
#include "ompl_manip/util/Text.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

namespace ompl_manip
{
    namespace collision
    {
        namespace
        {
            std::pair<int, int> ordered(int a, int b)
            {
                return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
            }

            std::string triple(const Eigen::Vector3d &v)
            {
                return util::shortestDecimal(v.x()) + " " + util::shortestDecimal(v.y()) + " " + util::shortestDecimal(v.z());
            }

            /* A primitive's size: finite and in the physical range of meshes (MeshLoader.h). */
            void checkSize(const std::string &where, const char *what, double value)
            {
                if (!(std::isfinite(value) && value >= kMinPrimitiveSize && value <= kMaxPrimitiveSize))
                    throw std::runtime_error(where + what + " = " + util::shortestDecimal(value) + " is not a length in [" +
                                             util::shortestDecimal(kMinPrimitiveSize) + ", " + util::shortestDecimal(kMaxPrimitiveSize) + "] m");
            }
        }  // namespace

        CollisionScene::CollisionScene(model::DeviceConstPtr device) : device_(std::move(device))
        {
            if (!device_)
                throw std::invalid_argument("CollisionScene: null device");
            // Meshes read once per (file, scale), shared by every link that uses them.
            std::map<std::pair<std::string, std::vector<double>>, std::shared_ptr<fcl::CollisionGeometryd>> meshes;
            const auto &links = device_->links();
            for (std::size_t l = 0; l < links.size(); ++l)
                for (std::size_t k = 0; k < links[l].collisions.size(); ++k)
                {
                    const auto &spec = links[l].collisions[k];
                    const std::string where = "URDF '" + spec.sourceFile + "', link '" + links[l].name + "', <collision> " +
                                              std::to_string(k + 1) + " of " +
                                              std::to_string(links[l].collisions.size()) + ": ";
                    CollisionGeometry g;
                    g.link = static_cast<int>(l);
                    g.placement = spec.origin;
                    if (!spec.origin.p.allFinite() || !spec.origin.R.allFinite())
                        throw std::runtime_error(where + "<origin> is not finite (xyz " + triple(spec.origin.p) + ")");
                    switch (spec.type)
                    {
                        case model::GeometrySpec::Type::Box:
                            checkSize(where, "<box size> x", spec.size.x());
                            checkSize(where, "<box size> y", spec.size.y());
                            checkSize(where, "<box size> z", spec.size.z());
                            g.geometry = std::make_shared<fcl::Boxd>(spec.size.x(), spec.size.y(), spec.size.z());
                            break;
                        case model::GeometrySpec::Type::Cylinder:
                            checkSize(where, "<cylinder radius>", spec.size.x());
                            checkSize(where, "<cylinder length>", spec.size.y());
                            g.geometry = std::make_shared<fcl::Cylinderd>(spec.size.x(), spec.size.y());
                            break;
                        case model::GeometrySpec::Type::Sphere:
                            checkSize(where, "<sphere radius>", spec.size.x());
                            g.geometry = std::make_shared<fcl::Sphered>(spec.size.x());
                            break;
                        case model::GeometrySpec::Type::Mesh:
                        {
                            try
                            {
                                // Before the scale becomes a key: a NaN would break the map's ordering.
                                validateMeshScale(spec.meshFile, spec.scale);
                                auto key = std::make_pair(
                                    spec.meshFile, std::vector<double>{spec.scale.x(), spec.scale.y(), spec.scale.z()});
                                auto it = meshes.find(key);
                                if (it == meshes.end())
                                    it = meshes.emplace(key, loadMeshModel(spec.meshFile, spec.scale)).first;
                                g.geometry = it->second;
                            }
                            catch (const std::exception &e)
                            {
                                throw std::runtime_error(where + e.what());
                            }
                            break;
                        }
                    }
                    g.geometry->computeLocalAABB();
                    // The geometry's own axis-aligned box, carried as an oriented box of the link.
                    const auto &box = g.geometry->aabb_local;
                    g.localCenter = g.placement.act(0.5 * (box.min_ + box.max_));
                    g.localHalfExtents = 0.5 * (box.max_ - box.min_);
                    g.localAxes = g.placement.R;
                    geometries_.push_back(g);
                }
            rebuildPairs();
        }

        bool CollisionScene::defaultTested(int a, int b) const
        {
            if (a == b)
                return false;
            const auto &links = device_->links();
            const auto &sa = links[a].supportJoints, &sb = links[b].supportJoints;
            if (sa.empty() && sb.empty())
                return false;  // both static
            if (sa == sb)
                return false;  // rigidly attached: their distance never changes
            // Adjacent: links of one model whose rigid bodies (links merged through fixed joints) are
            // connected by one joint. A root joint to the world is virtual: links of different
            // models are never adjacent.
            if (links[a].model != links[b].model || links[a].model.empty())
                return true;
            auto bodyRoot = [&](int l) {
                while (links[l].parentJoint >= 0 && device_->joints()[links[l].parentJoint].type == model::JointType::Fixed)
                    l = links[l].parentLink;
                return l;
            };
            const int ra = bodyRoot(a), rb = bodyRoot(b);
            auto parentBody = [&](int root) { return links[root].parentLink >= 0 ? bodyRoot(links[root].parentLink) : -1; };
            if (parentBody(ra) == rb || parentBody(rb) == ra)
                return false;
            return true;
        }

        bool CollisionScene::isDisabled(int a, int b) const
        {
            return disabled_.count(ordered(a, b)) > 0;
        }

        void CollisionScene::disableCollision(int a, int b)
        {
            const int n = static_cast<int>(device_->links().size());
            if (a < 0 || b < 0 || a >= n || b >= n)
                throw std::invalid_argument("CollisionScene::disableCollision: link index out of range");
            disabled_.insert(ordered(a, b));
            rebuildPairs();
        }

        void CollisionScene::disableCollision(const std::string &linkA, const std::string &linkB)
        {
            disableCollision(device_->linkIndex(linkA), device_->linkIndex(linkB));
        }

        void CollisionScene::enableCollision(int a, int b)
        {
            disabled_.erase(ordered(a, b));
            rebuildPairs();
        }

        std::size_t CollisionScene::loadDisabledCollisions(const std::string &srdfFile, const std::string &modelName)
        {
            tinyxml2::XMLDocument doc;
            if (doc.LoadFile(srdfFile.c_str()) != tinyxml2::XML_SUCCESS)
                throw std::runtime_error("SRDF '" + srdfFile + "': " +
                                         (doc.ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND
                                              ? std::string("cannot open the file")
                                              : "malformed XML at line " + std::to_string(doc.ErrorLineNum()) + ": " +
                                                    doc.ErrorStr()));
            const tinyxml2::XMLElement *root = doc.RootElement();
            std::size_t count = 0;
            for (auto *e = root->FirstChildElement("disable_collisions"); e;
                 e = e->NextSiblingElement("disable_collisions"))
            {
                const char *l1 = e->Attribute("link1");
                const char *l2 = e->Attribute("link2");
                const std::string where = "SRDF '" + srdfFile + "' line " + std::to_string(e->GetLineNum()) +
                                          " <disable_collisions>: ";
                if (!l1 || !l2)
                    throw std::runtime_error(where + "needs attributes link1 and link2");
                // A name with a '/' already names its model ("table/top"), else it is in modelName.
                auto full = [&](const char *name) {
                    const std::string s(name);
                    return s.find('/') == std::string::npos ? modelName + "/" + s : s;
                };
                const int a = device_->findLink(full(l1)), b = device_->findLink(full(l2));
                if (a < 0)
                    throw std::runtime_error(where + "unknown link '" + full(l1) + "'");
                if (b < 0)
                    throw std::runtime_error(where + "unknown link '" + full(l2) + "'");
                disabled_.insert(ordered(a, b));
                ++count;
            }
            rebuildPairs();
            return count;
        }

        std::vector<int> CollisionScene::geometriesOfLink(int link) const
        {
            std::vector<int> result;
            for (std::size_t i = 0; i < geometries_.size(); ++i)
                if (geometries_[i].link == link)
                    result.push_back(static_cast<int>(i));
            return result;
        }

        void CollisionScene::rebuildPairs()
        {
            pairs_.clear();
            for (std::size_t i = 0; i < geometries_.size(); ++i)
                for (std::size_t j = i + 1; j < geometries_.size(); ++j)
                {
                    const int a = geometries_[i].link, b = geometries_[j].link;
                    if (defaultTested(a, b) && !isDisabled(a, b))
                        pairs_.push_back(CollisionPair{static_cast<int>(i), static_cast<int>(j)});
                }
        }
    }  // namespace collision
}  // namespace ompl_manip
