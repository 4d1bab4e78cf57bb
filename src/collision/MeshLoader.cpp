#include "ompl_manip/collision/MeshLoader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <stdexcept>

namespace ompl_manip
{
    namespace collision
    {
        namespace
        {
            void collect(const aiScene *scene, const aiNode *node, const aiMatrix4x4 &parent,
                         const Eigen::Vector3d &scale, TriangleMesh &out)
            {
                const aiMatrix4x4 transform = parent * node->mTransformation;
                for (unsigned int m = 0; m < node->mNumMeshes; ++m)
                {
                    const aiMesh *mesh = scene->mMeshes[node->mMeshes[m]];
                    const int offset = static_cast<int>(out.vertices.size());
                    for (unsigned int v = 0; v < mesh->mNumVertices; ++v)
                    {
                        const aiVector3D p = transform * mesh->mVertices[v];
                        out.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
                    }
                    for (unsigned int f = 0; f < mesh->mNumFaces; ++f)
                    {
                        const aiFace &face = mesh->mFaces[f];
                        if (face.mNumIndices != 3)
                            continue;  // points and lines have no volume
                        out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                                   offset + static_cast<int>(face.mIndices[1]),
                                                   offset + static_cast<int>(face.mIndices[2]));
                    }
                }
                for (unsigned int c = 0; c < node->mNumChildren; ++c)
                    collect(scene, node->mChildren[c], transform, scale, out);
            }
        }  // namespace

        TriangleMesh loadTriangleMesh(const std::string &file, const Eigen::Vector3d &scale)
        {
            if (!scale.allFinite() || (scale.array() == 0.0).any())
                throw std::runtime_error("mesh '" + file + "': invalid scale");
            Assimp::Importer importer;
            // Triangulate polygons, merge duplicate vertices; keep the file's units and axes
            // (a COLLADA <up_axis> is honoured by assimp's root node transform).
            const aiScene *scene =
                importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                            aiProcess_SortByPType | aiProcess_FindDegenerates);
            if (!scene || !scene->mRootNode)
                throw std::runtime_error("mesh '" + file + "': assimp cannot read it: " + importer.GetErrorString());
            TriangleMesh mesh;
            collect(scene, scene->mRootNode, aiMatrix4x4(), scale, mesh);
            if (mesh.triangles.empty())
                throw std::runtime_error("mesh '" + file + "': contains no triangle");
            return mesh;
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
