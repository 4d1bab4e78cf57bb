/* ompl_manip demos — hand-built manipulation problems with their Graph of Constraint
 * (thesis Sec. 3.1.1, 3.2.1, Fig. 3.1 and 3.9). The documentation layer builds such
 * graphs from files; these stay as fixed references for tests and benchmarks.
 *
 *  (a) planarDisc:  the planar 3-link arm moves a disc along a table line. Grasp is
 *      continuous (the disc's angle relative to the hand is free) and placement is
 *      continuous (position on the line and angle free): both foliated, the crossed
 *      foliation case of Sec. 3.2.1.
 *  (b) ur5Bottle:   the UR5-like arm moves a bottle standing on the table to another
 *      place, with an axial grasp (rotation about the bottle's axis free) and a
 *      continuous placement (x, y, yaw free): Fig. 3.1 / 3.9.
 *  (c) ur5Trivial:  the UR5-like arm alone around the pillar, a graph of one state with
 *      one loop transition and no constraint: MRRT there is an RRT-Connect.
 *
 * Graph of (a) and (b), states by priority: "grasp" (S1) then "placement" (S0).
 * Transitions (after Fig. 3.9):
 *    transit   placement → placement, in placement, f = placement parameters
 *    approach  placement → grasp,     in placement, f = placement parameters
 *    transfer  grasp → grasp,         in grasp,     f = grasp parameter
 *    release   grasp → placement,     in grasp,     f = grasp parameter
 *    retreat   grasp → placement,     in placement, f = placement parameters
 *              (leaves a grasp standing the object down: the reverse of approach)
 *  and, with crossed foliation (Sec. 3.2.3), "approach (cf)" crossing "transfer" and
 *  "release (cf)" crossing "transit".
 */
#ifndef OMPL_MANIP_DEMOS_MANIPULATION_PROBLEMS_
#define OMPL_MANIP_DEMOS_MANIPULATION_PROBLEMS_

#include <ompl_manip/tools/ManipulationProblem.h>

#include <string>
#include <vector>

namespace ompl_manip
{
    namespace demos
    {
        using tools::ManipulationProblem;
        using tools::makeGraphSetup;
        using tools::validityResolution;

        /** \param crossedFoliation add the crossed-foliation transitions (MRRT can also switch them off) */
        ManipulationProblem makePlanarDiscProblem(bool crossedFoliation = true);
        ManipulationProblem makeUr5BottleProblem(bool crossedFoliation = true);
        ManipulationProblem makeUr5TrivialProblem();

    }  // namespace demos
}  // namespace ompl_manip

#endif
