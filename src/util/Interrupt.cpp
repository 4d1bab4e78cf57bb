#include "ompl_manip/util/Interrupt.h"

namespace ompl_manip
{
    namespace util
    {
        namespace
        {
            thread_local const InterruptScope *innermost = nullptr;
        }

        InterruptScope::InterruptScope(std::function<bool()> condition)
          : condition_(std::move(condition)), enclosing_(innermost)
        {
            innermost = this;
        }

        InterruptScope::~InterruptScope()
        {
            innermost = enclosing_;
        }

        bool InterruptScope::holds() const
        {
            for (const InterruptScope *s = this; s; s = s->enclosing_)
                if (s->condition_ && s->condition_())
                    return true;
            return false;
        }

        bool interruptRequested()
        {
            return innermost && innermost->holds();
        }
    }  // namespace util
}  // namespace ompl_manip
