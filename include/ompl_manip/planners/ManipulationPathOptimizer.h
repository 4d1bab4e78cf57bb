/* ompl_manip — optimization of manipulation paths within leaves.
 *
 * OMPL's PathSimplifier shortens a PathGeometric motion by motion; on a manipulation path it cannot
 * shorten across the states of the Graph of Constraint, and it forgets the segments. This optimizer
 * works on the ManipulationPath itself (its segments: transition, leaf, interpolation points) and
 * returns a ManipulationPath that is never longer (ManipulationPath::length(), the configuration
 * distance along the IPs, which is also the length of the PathGeometric of the IPs):
 *
 *  - shortcuts: two IPs a, b of the path (a first) such that every IP between them lies in the
 *    state of the transition T of b's segment and on the leaf of T through a (a run of
 *    consecutive segments lying in one leaf of one transition), a in T's origin, and no junction
 *    of a way-point chain strictly between them (a configuration in a way-point state — pre-grasp,
 *    pre-placement, … — that the segments on both sides enter or leave). The chains that take the
 *    path from one state to another keep every junction. What is not such a chain is a detour on
 *    one leaf and may be cut out: a way-point touched by one segment only (an extension towards a
 *    pre-placement that went back into the grasp state), or a chain that comes back to the state
 *    it left (from the free state through a pre-grasp and back, the object untouched); the IPs
 *    from a to b are
 *    replaced by one projected motion a → b along T (TransitionProjector::projectPath on the leaf
 *    through a), which must reach b; the parts of a's and b's segments along T itself join it in
 *    one segment (not across a way-point configuration);
 *  - partial shortcuts: the same a, b and T, but only a random subset of the configuration-space
 *    components (joints, object roots) is moved straight from a to b, the others keep their
 *    values at each IP; the points so made are projected onto the leaf one after the other
 *    (projectPath from the previous one), the last one onto b;
 *  - merging: consecutive segments of one loop transition on one leaf become one segment (not at a
 *    way-point configuration);
 *  - full turns: a revolute joint whose range exceeds 2π (a UR arm's ±2π) reaches every angle in
 *    two ways. Where one chord of the path turns such a joint by more than half a turn one way and
 *    a later chord the other way, the part between them is turned by a full turn (same forward
 *    kinematics at every point: same constraint values, leaves and collisions) and the two chords
 *    re-projected, which shortens both: the grasp, the transfer and the release happen with the
 *    wrist on the other side of its range. This moves the configurations of the transitions
 *    between states within the intersection of their leaves (to an equivalent one); other moves
 *    along that intersection are not made.
 *
 * Every motion the optimizer makes (a shortcut, and the pieces of segments it cuts or merges
 * whose leaf would now be taken from another IP, or that are traversed in the other direction)
 * is walked by the planners' one walker (model::PathWalker along the path projector's
 * validatingCurve, all or nothing, at the space information's collision resolution, through
 * si->isValid): it is certified continuous and collision-free as MRRT's own edges are, or the
 * change is dropped. A change is kept only when it shortens the part it replaces by at least
 * 0.1 % (smaller gains are not worth a certification). Transitions between states happen where
 * they happened on the input path, or at the equivalent configuration a full turn gives.
 *
 * Work is bounded: the optimizer stops when the termination condition holds (it is also polled
 * inside every path projection and collision walk), after maxStallAttempts consecutive attempts
 * that did not shorten the whole path by 1 % (counted from the last time one did), or after
 * maxAttempts attempts.
 */
#ifndef OMPL_MANIP_PLANNERS_MANIPULATION_PATH_OPTIMIZER_
#define OMPL_MANIP_PLANNERS_MANIPULATION_PATH_OPTIMIZER_

#include "ompl_manip/model/PathWalker.h"
#include "ompl_manip/planners/ManipulationPath.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>

namespace ompl_manip
{
    namespace planners
    {
        OMPL_CLASS_FORWARD(ManipulationPathOptimizer);

        /** \brief What one optimize() call did. */
        struct PathOptimizationStatistics
        {
            double inputLength{0.0};   ///< ManipulationPath::length() of the input
            double outputLength{0.0};  ///< … of the result (≤ inputLength)
            std::size_t inputSegments{0}, outputSegments{0};
            std::size_t attempts{0};           ///< shortcut and partial shortcut attempts
            std::size_t shortcuts{0};          ///< accepted shortcuts
            std::size_t partialShortcuts{0};   ///< accepted partial shortcuts
            std::size_t merges{0};             ///< pairs of segments merged
            std::size_t turnShifts{0};         ///< parts of the path turned by a full turn of a joint
            std::size_t rejectedWalks{0};      ///< candidate motions refused by the walker (collision, projection)
            double seconds{0.0};
            bool interrupted{false};           ///< stopped by the termination condition
        };

        class ManipulationPathOptimizer
        {
        public:
            /** \brief `si` must be on a graph::GraphStateSpace (std::invalid_argument otherwise) and set up
                (its validity checker is the one the path is checked against). */
            explicit ManipulationPathOptimizer(const ompl::base::SpaceInformationPtr &si);
            ~ManipulationPathOptimizer();

            /** \brief The optimized path (a new one; `path` is not changed). Its space must be si's
                (std::invalid_argument otherwise). Stops when `ptc` holds, or as the file comment says. */
            ManipulationPath optimize(const ManipulationPath &path, const ompl::base::PlannerTerminationCondition &ptc,
                                      PathOptimizationStatistics *statistics = nullptr);
            /** \brief optimize() with a time budget in seconds. */
            ManipulationPath optimize(const ManipulationPath &path, double seconds,
                                      PathOptimizationStatistics *statistics = nullptr);

            /** \brief Fraction of the attempts that are partial shortcuts (default 0.5). */
            void setPartialShortcutFraction(double f)
            {
                partialFraction_ = f;
            }
            double getPartialShortcutFraction() const
            {
                return partialFraction_;
            }
            /** \brief Consecutive attempts that do not shorten the path by 1 % after which optimize() stops
                (default 100). */
            void setMaxStallAttempts(std::size_t n)
            {
                maxStall_ = n;
            }
            std::size_t getMaxStallAttempts() const
            {
                return maxStall_;
            }
            /** \brief Attempts after which optimize() stops in any case (default 5000). */
            void setMaxAttempts(std::size_t n)
            {
                maxAttempts_ = n;
            }
            std::size_t getMaxAttempts() const
            {
                return maxAttempts_;
            }
            /** \brief Reseed the optimizer's random choices (by default from OMPL's seed sequence). */
            void setSeed(std::uint_fast32_t seed)
            {
                rng_.setLocalSeed(seed);
            }

        private:
            struct Impl;
            std::unique_ptr<Impl> impl_;
            ompl::RNG rng_;
            double partialFraction_{0.5};
            std::size_t maxStall_{100};
            std::size_t maxAttempts_{5000};
        };

        /** \brief Optimize the solution path of a problem definition in place: when it is a
            ManipulationPathGeometric that still matchesSegments(), it is replaced (clearSolutionPaths,
            then addSolutionPath with the same planner name and approximation) by the
            ManipulationPathGeometric of the optimized path (its IPs, as MRRT adds them). Returns false,
            leaving the problem definition alone, when there is no such solution. */
        bool optimizeSolutionPath(const ompl::base::ProblemDefinitionPtr &pdef,
                                  const ompl::base::PlannerTerminationCondition &ptc,
                                  PathOptimizationStatistics *statistics = nullptr);
    }  // namespace planners
}  // namespace ompl_manip

#endif
