/* ompl_manip — Interruptible<P>: an OMPL planner P whose calls into ompl_manip stop when its
 * termination condition holds.
 *
 * P::solve runs inside a util::InterruptScope holding the planner's termination condition (see
 * util/Interrupt.h): the path projections and motion walks that P's calls to interpolate() and
 * checkMotion() start on ompl_manip's spaces poll it, so once the time is up the step in flight
 * ends at its next point projection or collision sample, the motion is refused and the planner's
 * loop ends — also RRTConnect's connect loop, which does not poll the condition itself. Name,
 * parameters, planner data and everything else are P's:
 *
 *     auto planner = std::make_shared<ompl_manip::planners::Interruptible<ompl::geometric::RRTConnect>>(si);
 *
 * MRRT hands its condition to its projectors and walks itself, ContinuousRRT opens the same scope
 * in its solve(): neither needs the wrapper.
 * Calls that P makes from threads of its own are not covered (the scope lives on the thread that
 * calls solve()).
 */
#ifndef OMPL_MANIP_PLANNERS_INTERRUPTIBLE_
#define OMPL_MANIP_PLANNERS_INTERRUPTIBLE_

#include "ompl_manip/util/Interrupt.h"

#include <ompl/base/Planner.h>

namespace ompl_manip
{
    namespace planners
    {
        template <typename P>
        class Interruptible : public P
        {
        public:
            using P::P;
            using P::solve;

            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override
            {
                util::InterruptScope scope([&ptc]() { return ptc(); });
                return P::solve(ptc);
            }
        };
    }  // namespace planners
}  // namespace ompl_manip

#endif
