#include "ompl_manip/collision/CollisionChecker.h"

#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cmath>

namespace ompl_manip
{
    namespace collision
    {
        CollisionChecker::CollisionChecker(CollisionSceneConstPtr scene)
          : scene_(std::move(scene))
          , data_(*scene_->device())
          , transforms_(scene_->geometries().size(), fcl::Transform3d::Identity())
          , centers_(scene_->geometries().size(), Eigen::Vector3d::Zero())
          , halfExtents_(scene_->geometries().size(), Eigen::Vector3d::Zero())
          , q_(scene_->device()->nq())
        {
            request_.num_max_contacts = 1;
            request_.enable_contact = false;
        }

        bool CollisionChecker::isValid(const Eigen::Ref<const Eigen::VectorXd> &q, CollisionReport *report)
        {
            const auto &space = scene_->device()->configurationSpace();
            if (!space.satisfiesBounds(q))
            {
                if (report)
                {
                    *report = CollisionReport();
                    report->outOfBounds = true;
                    report->message = space.boundsViolation(q);
                }
                return false;
            }
            scene_->device()->forwardKinematics(q, data_);
            return isCollisionFree(data_, report);
        }

        bool CollisionChecker::isCollisionFree(const model::DeviceData &data, CollisionReport *report)
        {
            const auto &geometries = scene_->geometries();
            for (std::size_t i = 0; i < geometries.size(); ++i)
            {
                const auto &g = geometries[i];
                const model::Transform &L = data.linkPoses[g.link];
                auto &T = transforms_[i];
                T.linear().noalias() = L.R * g.placement.R;
                T.translation().noalias() = L.R * g.placement.p;
                T.translation() += L.p;
                centers_[i].noalias() = L.R * g.localCenter;
                centers_[i] += L.p;
                // World axis-aligned box around the oriented box: |R| times the half sides.
                const Eigen::Matrix3d axes = L.R * g.localAxes;
                halfExtents_[i].noalias() = axes.cwiseAbs() * g.localHalfExtents;
            }
            for (const auto &pair : scene_->pairs())
            {
                const auto &a = geometries[pair.first], &b = geometries[pair.second];
                if (((centers_[pair.first] - centers_[pair.second]).cwiseAbs() -
                     (halfExtents_[pair.first] + halfExtents_[pair.second]))
                        .maxCoeff() > 0.0)
                    continue;  // bounding boxes apart
                result_.clear();
                ++narrowPhaseTests_;
                if (fcl::collide(a.geometry.get(), transforms_[pair.first], b.geometry.get(), transforms_[pair.second],
                                 request_, result_) > 0)
                {
                    if (report)
                    {
                        const auto &links = scene_->device()->links();
                        *report = CollisionReport();
                        report->inCollision = true;
                        report->firstLink = links[a.link].name;
                        report->secondLink = links[b.link].name;
                        report->message = "collision between '" + report->firstLink + "' and '" + report->secondLink + "'";
                    }
                    return false;
                }
            }
            if (report)
                *report = CollisionReport();
            return true;
        }

        bool CollisionChecker::isPathValid(const Eigen::Ref<const Eigen::VectorXd> &q0,
                                           const Eigen::Ref<const Eigen::VectorXd> &q1, double resolution,
                                           double *validFraction, CollisionReport *report)
        {
            if (!(resolution > 0.0))
                throw std::invalid_argument("CollisionChecker::isPathValid: resolution must be positive");
            const auto &space = scene_->device()->configurationSpace();
            ends_.resize(2);
            ends_[0] = q0;
            ends_[1] = q1;
            model::PathWalker walker(space);
            model::WalkSettings settings;
            settings.step = resolution;
            const auto r = walker.walk(ends_, walker.straight(ends_),
                                       [&](const Eigen::Ref<const Eigen::VectorXd> &q) { return isValid(q, report); },
                                       model::WalkOrder::Prefix, settings);
            if (validFraction)
            {
                const double d = space.distance(q0, q1);
                *validFraction = r.valid() ? 1.0 : (d > 0.0 ? std::min(1.0, r.t) : 0.0);
            }
            return r.valid();
        }
    }  // namespace collision
}  // namespace ompl_manip
