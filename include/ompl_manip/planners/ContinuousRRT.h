/* ompl_manip — Continuous Constrained RRT (thesis Alg. 2.3, after Dalibard et al. 2013).
 *
 * A bidirectional RRT on a FoliatedStateSpace: each iteration samples a
 * configuration on the leaf, extends the nearest node of one tree toward it
 * by at most `range` along the continuous projection of the straight path,
 * keeps the longest collision-free validated prefix (constrainedExtend of
 * Alg. 2.3), and tries to connect the other tree to the new node with a
 * full continuous motion. Every edge of both trees is a continuous
 * constrained path, so the solution is one too.
 */
#ifndef OMPL_MANIP_PLANNERS_CONTINUOUS_RRT_
#define OMPL_MANIP_PLANNERS_CONTINUOUS_RRT_

#include "ompl_manip/spaces/FoliatedStateSpace.h"

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighbors.h>

namespace ompl_manip
{
    namespace planners
    {
        OMPL_CLASS_FORWARD(ContinuousRRT);

        class ContinuousRRT : public ompl::base::Planner
        {
        public:
            explicit ContinuousRRT(const ompl::base::SpaceInformationPtr &si);
            ~ContinuousRRT() override;

            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            void clear() override;
            void setup() override;
            void getPlannerData(ompl::base::PlannerData &data) const override;

            /** \brief Longest extension (configuration-space distance); 0: 0.2 × maximum extent. */
            void setRange(double range)
            {
                range_ = range;
            }
            double getRange() const
            {
                return range_;
            }
            /** \brief Add the validated prefix of a failed extension (Alg. 2.3) rather than nothing. */
            void setKeepPrefix(bool keep)
            {
                keepPrefix_ = keep;
            }
            bool getKeepPrefix() const
            {
                return keepPrefix_;
            }

        private:
            struct Motion
            {
                ompl::base::State *state{nullptr};
                Motion *parent{nullptr};
                bool startTree{true};
            };
            using Tree = std::shared_ptr<ompl::NearestNeighbors<Motion *>>;

            /** \brief Extend the tree toward `target`; returns the new motion or nullptr. */
            Motion *extend(Tree &tree, bool startTree, const ompl::base::State *target);
            void freeMemory();

            ompl::base::StateSamplerPtr sampler_;
            Tree startTree_, goalTree_;
            double range_{0.0};
            bool keepPrefix_{true};
            std::pair<ompl::base::State *, ompl::base::State *> connection_{nullptr, nullptr};
        };
    }  // namespace planners
}  // namespace ompl_manip

#endif
