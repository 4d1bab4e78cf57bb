/* ompl_manip — the collision geometry of a Device and the pairs to test.
 *
 * CollisionScene is the description (built once, then only read): one FCL
 * geometry per URDF <collision> element, and the list of link pairs to check.
 * Pairs: every two links of different models, and links of the same model
 * (self-collision), except pairs that cannot change (both links static, or
 * rigidly attached), adjacent links (one joint with degrees of freedom
 * between them), and pairs disabled by the user or by SRDF
 * <disable_collisions>. A CollisionChecker (one per thread) runs the queries.
 *
 * Geometry is validated when the scene is built (std::runtime_error naming the URDF file, the
 * link, which <collision> of the link and the value): every primitive size (box sides, cylinder
 * radius and length, sphere radius) finite and in [kMinPrimitiveSize, kMaxPrimitiveSize]
 * = [1e-6, 1e3] m; every <origin> finite; meshes as documented in MeshLoader.h (scale, vertices,
 * node transforms, extent, assimp's warnings, COLLADA node graphs).
 */
#ifndef OMPL_MANIP_COLLISION_COLLISION_SCENE_
#define OMPL_MANIP_COLLISION_COLLISION_SCENE_

#include "ompl_manip/model/Device.h"

#include <fcl/geometry/collision_geometry.h>

#include <ompl/util/ClassForward.h>

#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ompl_manip
{
    namespace collision
    {
        /** \brief Smallest size of a URDF primitive (box side, radius, length), in m. */
        constexpr double kMinPrimitiveSize = 1e-6;
        /** \brief Largest size of a URDF primitive, in m. */
        constexpr double kMaxPrimitiveSize = 1e3;

        OMPL_CLASS_FORWARD(CollisionScene);
        using CollisionSceneConstPtr = std::shared_ptr<const CollisionScene>;

        /** \brief One collision shape attached to a link. */
        struct CollisionGeometry
        {
            std::shared_ptr<fcl::CollisionGeometryd> geometry;
            int link{0};
            model::Transform placement;  ///< in the link frame
            Eigen::Vector3d localCenter{Eigen::Vector3d::Zero()};  ///< bounding-box centre in the link frame
            Eigen::Vector3d localHalfExtents{Eigen::Vector3d::Zero()};  ///< bounding-box half sides, link frame axes
            Eigen::Matrix3d localAxes{Eigen::Matrix3d::Identity()};    ///< bounding-box axes in the link frame
        };

        /** \brief Two geometries to test. */
        struct CollisionPair
        {
            int first;
            int second;
        };

        class CollisionScene
        {
        public:
            /** \brief Build the geometry of every link of the device (meshes through assimp). Throws
                std::runtime_error naming the URDF file, link, <collision> and value when a mesh
                cannot be read or a size, scale or placement is out of the ranges above. */
            explicit CollisionScene(model::DeviceConstPtr device);

            const model::DeviceConstPtr &device() const
            {
                return device_;
            }

            /** \brief Never test these two links against each other (names are "model/link"). */
            void disableCollision(const std::string &linkA, const std::string &linkB);
            void disableCollision(int linkA, int linkB);
            /** \brief Test them again (if the default rules allow). */
            void enableCollision(int linkA, int linkB);
            /** \brief Read the <disable_collisions link1="" link2=""/> elements of an SRDF file whose
                link names belong to model `modelName`. Returns how many pairs were read. Throws
                std::runtime_error naming the file, line and link on bad input. */
            std::size_t loadDisabledCollisions(const std::string &srdfFile, const std::string &modelName);
            bool isDisabled(int linkA, int linkB) const;

            /** \brief Whether the default rules test the two links (ignoring user-disabled pairs). */
            bool defaultTested(int linkA, int linkB) const;

            const std::vector<CollisionGeometry> &geometries() const
            {
                return geometries_;
            }
            /** \brief The geometry pairs tested, rebuilt after each enable/disable. */
            const std::vector<CollisionPair> &pairs() const
            {
                return pairs_;
            }
            /** \brief Indices of the geometries of a link. */
            std::vector<int> geometriesOfLink(int link) const;

        private:
            void rebuildPairs();

            model::DeviceConstPtr device_;
            std::vector<CollisionGeometry> geometries_;
            std::vector<CollisionPair> pairs_;
            std::set<std::pair<int, int>> disabled_;
        };
    }  // namespace collision
}  // namespace ompl_manip

#endif
