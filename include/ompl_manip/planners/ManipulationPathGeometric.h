/* ompl_manip — the OMPL path of a manipulation path: an ompl::geometric::PathGeometric whose states
 * are a ManipulationPath's configurations and which carries that ManipulationPath (its segments:
 * transition, leaf, interpolation points).
 *
 * MRRT adds its solution to the problem definition as one, so code that only knows OMPL finds the
 * manipulation structure with
 *
 *     auto mp = std::dynamic_pointer_cast<planners::ManipulationPathGeometric>(pdef->getSolutionPath());
 *     if (mp && mp->matchesSegments()) ... mp->segments() ...
 *
 * The states are made once, at construction: ManipulationPath::densify(step) for a step > 0, its
 * interpolation points for a step <= 0 (MRRT uses the IPs: PathGeometric::interpolate() densifies
 * them along each segment's curve, GraphStateSpace::interpolate following the state's transition
 * label), labelled as ManipulationPath::appendStates labels them; madeStates() keeps them with
 * their segment and transition.
 *
 * PathGeometric's methods are not virtual: whoever changes the states in place (PathSimplifier,
 * SimpleSetup::simplifySolution, which Benchmark runs unless Request::simplify is off,
 * PathGeometric::interpolate, subdivide, reverse, append, keepAfter, an assignment through a
 * PathGeometric reference, ...) leaves the carried segments as they were: they then describe the
 * path as it was made, not the states. matchesSegments() tells: it is true exactly while the state
 * count and every state's configuration are, bit for bit, those of madeStates(). Copies and
 * assignments between ManipulationPathGeometric copy the states and the record together, so a
 * copy matches its segments when the original does.
 */
#ifndef OMPL_MANIP_PLANNERS_MANIPULATION_PATH_GEOMETRIC_
#define OMPL_MANIP_PLANNERS_MANIPULATION_PATH_GEOMETRIC_

#include "ompl_manip/planners/ManipulationPath.h"

#include <ompl/geometric/PathGeometric.h>

#include <memory>
#include <vector>

namespace ompl_manip
{
    namespace planners
    {
        OMPL_CLASS_FORWARD(ManipulationPathGeometric);

        class ManipulationPathGeometric : public ompl::geometric::PathGeometric
        {
        public:
            /** \brief The states of `path` at `step` (<= 0: its IPs) on `si`, which must be on the path's
                GraphStateSpace (std::invalid_argument otherwise; std::runtime_error from densify() if a
                segment cannot be densified). The path is copied: later changes to the caller's
                ManipulationPath do not reach this one. */
            ManipulationPathGeometric(const ompl::base::SpaceInformationPtr &si, const ManipulationPath &path,
                                      double step);
            ManipulationPathGeometric(const ManipulationPathGeometric &other) = default;
            ManipulationPathGeometric &operator=(const ManipulationPathGeometric &other) = default;
            ~ManipulationPathGeometric() override = default;

            /** \brief The manipulation path the states were made from. */
            const ManipulationPath &manipulationPath() const
            {
                return *manipulation_;
            }
            const std::vector<ManipulationSegment> &segments() const
            {
                return manipulation_->segments();
            }
            /** \brief The densification step the states were made with (<= 0: the IPs). */
            double step() const
            {
                return step_;
            }
            /** \brief The states as made, in order: configuration, segment index, transition. */
            const std::vector<LabelledConfiguration> &madeStates() const
            {
                return made_;
            }
            /** \brief Whether the states still are madeStates() (same count, configurations equal bit for
                bit): then state i lies on segment madeStates()[i].segment. False once anything moved,
                added or removed a state. */
            bool matchesSegments() const;

        private:
            std::shared_ptr<const ManipulationPath> manipulation_;  // immutable: shared by copies
            double step_{0.0};
            std::vector<LabelledConfiguration> made_;
        };
    }  // namespace planners
}  // namespace ompl_manip

#endif
