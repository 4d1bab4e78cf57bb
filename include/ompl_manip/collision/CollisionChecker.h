/* ompl_manip — collision queries on a CollisionScene (one checker per thread). */
#ifndef OMPL_MANIP_COLLISION_COLLISION_CHECKER_
#define OMPL_MANIP_COLLISION_COLLISION_CHECKER_

#include "ompl_manip/collision/CollisionScene.h"
#include "ompl_manip/model/PathWalker.h"

#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>

#include <string>
#include <vector>

namespace ompl_manip
{
    namespace collision
    {
        /** \brief What made a configuration invalid. */
        struct CollisionReport
        {
            bool inCollision{false};
            bool outOfBounds{false};
            std::string firstLink;   ///< "model/link" of the first colliding pair
            std::string secondLink;
            std::string message;  ///< human-readable summary
        };

        class CollisionChecker
        {
        public:
            explicit CollisionChecker(CollisionSceneConstPtr scene);

            const CollisionSceneConstPtr &scene() const
            {
                return scene_;
            }

            /** \brief Collision-free and within the configuration-space bounds. Fills report (if given)
                with the first colliding pair by name. */
            bool isValid(const Eigen::Ref<const Eigen::VectorXd> &q, CollisionReport *report = nullptr);

            /** \brief Same, on poses already computed by Device::forwardKinematics in `data`. */
            bool isCollisionFree(const model::DeviceData &data, CollisionReport *report = nullptr);

            /** \brief Check the straight path q0 → q1 (ConfigurationSpace::interpolate) at points no
                farther apart than `resolution` (configuration-space distance), q1 included, q0 not.
                Returns true if all are valid; otherwise sets *validFraction (if given) to the
                parameter of the last valid point before the first invalid one. */
            bool isPathValid(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &q1,
                             double resolution, double *validFraction = nullptr, CollisionReport *report = nullptr);

            /** \brief Number of narrow-phase tests run since construction (for benchmarks). */
            std::size_t narrowPhaseTests() const
            {
                return narrowPhaseTests_;
            }

        private:
            CollisionSceneConstPtr scene_;
            model::DeviceData data_;
            std::vector<fcl::Transform3d> transforms_;
            std::vector<Eigen::Vector3d> centers_;      ///< world bounding-box centres
            std::vector<Eigen::Vector3d> halfExtents_;  ///< world axis-aligned half sides
            fcl::CollisionRequestd request_;
            fcl::CollisionResultd result_;
            Eigen::VectorXd q_;
            std::vector<Eigen::VectorXd> ends_;  // isPathValid: the two ends, for the walker
            std::size_t narrowPhaseTests_{0};
        };
    }  // namespace collision
}  // namespace ompl_manip

#endif
