/* ompl_manip — the termination condition of the planner running on this thread, for the
 * computations it calls.
 *
 * A stock OMPL planner does not hand its termination condition to the state space or to the
 * motion validator (RRTConnect's connect loop does not even poll it between its steps), so a
 * long path projection or motion walk would run to its end after the planner's time is up.
 * planners::Interruptible<P> runs P::solve inside an InterruptScope holding the planner's
 * condition: while the scope lives, interruptRequested() on that thread polls it, and the path
 * projectors (before every point projection) and the motion walks (before every sample) stop as
 * soon as it holds. What they give then is what they give on any other failure — the validated
 * prefix of a projection, a refused motion, an interpolation that does not move — so an
 * interrupted motion is refused, never accepted, and the planner's next step goes nowhere.
 *
 * Before the condition holds, and outside any scope, nothing changes: every result is that of an
 * uninterrupted call. This is the one piece of context, besides the workspace pool's scratch, that
 * const methods read beyond their arguments: the caller's termination condition, never a memory
 * of earlier calls. A scope lives on its thread only (two planners in two threads each see their
 * own) and scopes nest (any condition of an enclosing scope interrupts).
 */
#ifndef OMPL_MANIP_UTIL_INTERRUPT_
#define OMPL_MANIP_UTIL_INTERRUPT_

#include <functional>

namespace ompl_manip
{
    namespace util
    {
        class InterruptScope
        {
        public:
            /** \brief Until destruction, interruptRequested() on this thread also polls `condition`. */
            explicit InterruptScope(std::function<bool()> condition);
            ~InterruptScope();
            InterruptScope(const InterruptScope &) = delete;
            InterruptScope &operator=(const InterruptScope &) = delete;

            /** \brief Whether this scope's condition, or that of a scope around it, holds. */
            bool holds() const;

        private:
            std::function<bool()> condition_;
            const InterruptScope *enclosing_;
        };

        /** \brief Whether the condition of an InterruptScope living on this thread holds (false when no
            scope lives on it). */
        bool interruptRequested();
    }  // namespace util
}  // namespace ompl_manip

#endif
