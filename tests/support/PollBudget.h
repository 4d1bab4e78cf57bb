/* A planning budget for the test suites: a number of polls of the termination condition instead
 * of a time limit.
 *
 * A planner polls its condition a fixed number of times per step (MRRT per extension and, through
 * util::InterruptScope, inside its projections and collision walks), so a solve under this budget
 * does the same work, and returns the same result for the same seeds, on any machine, under any
 * load and under AddressSanitizer. A test whose verdict depends on whether a run solves within a
 * time limit would otherwise pass or fail with the load of the machine. A planner that stops
 * polling is caught by the test's ctest timeout, not here. */
#ifndef OMPL_MANIP_TESTS_SUPPORT_POLL_BUDGET_
#define OMPL_MANIP_TESTS_SUPPORT_POLL_BUDGET_

#include <ompl/base/PlannerTerminationCondition.h>

#include <cstddef>
#include <memory>

namespace ompl_manip_tests
{
    /** \brief A condition that holds from its (polls + 1)-th evaluation on (a fresh count per call). */
    inline ompl::base::PlannerTerminationCondition pollBudget(std::size_t polls)
    {
        auto count = std::make_shared<std::size_t>(0);
        return ompl::base::PlannerTerminationCondition([count, polls]() { return ++*count > polls; });
    }
}  // namespace ompl_manip_tests

#endif
