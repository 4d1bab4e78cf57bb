/* ompl_manip — triangle meshes through assimp, as FCL bounding-volume hierarchies.
 *
 * What a mesh must satisfy to load (each failure is a std::runtime_error whose message starts
 * with "mesh '<file>'" and names the element and the value at fault):
 *
 * - Scale (the URDF <mesh scale="x y z">): every component finite and of absolute value in
 *   [kMinMeshScale, kMaxMeshScale] = [1e-6, 1e3]. A negative component (a mirror) is accepted and
 *   handled: when the whole linear map applied to the file's vertices (node transforms times
 *   scale) reverses orientation, the winding of every triangle is reversed, so that triangles keep
 *   facing outwards for FCL.
 * - COLLADA (a .dae file, or any file whose first 4 KiB contain "<COLLADA"), checked with tinyxml2
 *   before assimp sees it: well-formed XML of at most tinyxml2's element depth (100); every
 *   <asset><unit meter> a finite number in [kMinMeshScale, kMaxMeshScale]; every
 *   <instance_node url="#id"> names a <node> of the same file (one node per id); the graph of
 *   nodes (nesting and <instance_node> references) has no cycle; no path through it holds more
 *   than kMaxColladaNodeDepth = 256 nodes, and no node expands into more than
 *   kMaxColladaNodeInstances = 100000 node instances. Zip archives (.zae, .3mf, ...) are refused:
 *   their contents cannot be checked.
 * - assimp's own warnings and errors while reading the file and post-processing it are errors,
 *   except those about appearance, which collision geometry never uses (messages mentioning a
 *   material or a texture, and the OBJ importer's "No object detected to attach a new mesh
 *   instance" that follows a missing material). Informational messages are ignored. Imports are
 *   serialized by a process-wide mutex, since assimp's logger is global; an assimp import that a
 *   host program runs at the same time outside this loader may lend us its messages.
 * - Every vertex of the file finite (the index named is assimp's, per mesh, before merging).
 * - Every node transform finite and affine (last row 0 0 0 1 within 1e-6); the accumulated
 *   transform of a node that carries meshes has singular values in
 *   [kMinMeshScale, kMaxMeshScale] (a COLLADA <unit meter="0">, a zero or NaN <matrix>, ...).
 * - Face indices inside their mesh; vertex and triangle counts that fit FCL's int.
 * - At least one non-degenerate triangle. Degenerate triangles (a repeated index, or a cross
 *   product of norm at most 1e-12 times the squared longest edge) have no surface and are left
 *   out, as are points and lines.
 * - After transforms and scale: every coordinate of absolute value at most kMaxMeshCoordinate
 *   = 1e3 m, and the largest side of the bounding box at least kMinMeshExtent = 1e-6 m.
 */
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

        /** \brief Smallest absolute value of a mesh scale component, a COLLADA unit or a singular
            value of a node transform. */
        constexpr double kMinMeshScale = 1e-6;
        /** \brief Largest absolute value of the same. */
        constexpr double kMaxMeshScale = 1e3;
        /** \brief Largest absolute value of a mesh coordinate after transforms and scale (m). */
        constexpr double kMaxMeshCoordinate = 1e3;
        /** \brief Smallest largest side of a mesh's bounding box after transforms and scale (m). */
        constexpr double kMinMeshExtent = 1e-6;
        /** \brief Most nodes on one path through a COLLADA file's node graph (nesting and
            <instance_node> references together). */
        constexpr int kMaxColladaNodeDepth = 256;
        /** \brief Most node instances one COLLADA node may expand into. */
        constexpr long kMaxColladaNodeInstances = 100000;

        /** \brief A mesh file's triangles, all meshes of the file merged, vertices scaled per axis. */
        struct TriangleMesh
        {
            std::vector<Eigen::Vector3d> vertices;
            std::vector<Eigen::Vector3i> triangles;
        };

        /** \brief Throw std::runtime_error naming the file, the component and its value unless every
            component of the scale is finite with absolute value in [kMinMeshScale, kMaxMeshScale]. */
        void validateMeshScale(const std::string &file, const Eigen::Vector3d &scale);

        /** \brief Read a mesh file (STL, DAE, OBJ and every format assimp reads), applying the scene's
            node transforms and the given scale. Throws std::runtime_error naming the file, the
            element and the value when it cannot be read or breaks a rule above. */
        TriangleMesh loadTriangleMesh(const std::string &file, const Eigen::Vector3d &scale = Eigen::Vector3d::Ones());

        /** \brief The same mesh as an FCL OBBRSS hierarchy, ready for collision queries. */
        MeshModelPtr loadMeshModel(const std::string &file, const Eigen::Vector3d &scale = Eigen::Vector3d::Ones());
    }  // namespace collision
}  // namespace ompl_manip

#endif
