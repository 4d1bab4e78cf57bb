/* ompl_manip — triangle meshes through assimp, as FCL bounding-volume hierarchies. */
#ifndef OMPL_MANIP_COLLISION_MESH_LOADER_
#define OMPL_MANIP_COLLISION_MESH_LOADER_

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <Eigen/Core>

#include <memory>
#include <string>

namespace ompl_manip
{
    namespace collision
    {
        using MeshModel = fcl::BVHModel<fcl::OBBRSSd>;
        using MeshModelPtr = std::shared_ptr<MeshModel>;

        /** \brief A mesh file's triangles, all meshes of the file merged, vertices scaled per axis. */
        struct TriangleMesh
        {
            std::vector<Eigen::Vector3d> vertices;
            std::vector<Eigen::Vector3i> triangles;
        };

        /** \brief Read a mesh file (STL, DAE, OBJ and every format assimp reads), applying the scene's
            node transforms and the given scale. Throws std::runtime_error naming the file when it
            cannot be read or holds no triangle. */
        TriangleMesh loadTriangleMesh(const std::string &file, const Eigen::Vector3d &scale = Eigen::Vector3d::Ones());

        /** \brief The same mesh as an FCL OBBRSS hierarchy, ready for collision queries. */
        MeshModelPtr loadMeshModel(const std::string &file, const Eigen::Vector3d &scale = Eigen::Vector3d::Ones());
    }  // namespace collision
}  // namespace ompl_manip

#endif
