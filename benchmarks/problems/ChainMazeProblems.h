/* ompl_manip benchmarks — planar kinematic chains in a maze, written the way an OMPL user
 * writes a constrained problem: an ompl::base::RealVectorStateSpace of joint angles, a stock
 * ompl::base::Constraint subclass with an analytic Jacobian, a StateValidityChecker on
 * ConstrainedStateSpace states. Nothing in here uses ompl_manip: the same ConstrainedProblem
 * runs on ompl::base::ProjectedStateSpace and on spaces::ContinuousProjectedStateSpace (same
 * constructor).
 *
 * The chain: N links of length 1, base fixed at the origin, joint k turns link k relative to
 * link k − 1 (φ_k = θ_1 + … + θ_k is the absolute angle of link k), θ ∈ [−π, π]^N.
 * The constraint (one row, in the spirit of OMPL's ConstrainedPlanningKinematicChain demo,
 * whose tip stays at a fixed height): the tip lies on the horizontal line y = h,
 *     f(θ) = Σ_k l_k sin φ_k − h,   ∂f/∂θ_j = Σ_{k ≥ j} l_k cos φ_k.
 * The maze (axis-aligned rectangles, symmetric about the y axis, every length scaled by
 * s = N / 5 so that chain10 is chain5 at twice the size with twice as many joints): a ceiling
 * block above the middle of the line, two pillars between the base and the line, two posts
 * beside the base, a floor under the base and side walls. Valid = within bounds, no link
 * segment meets a rectangle, no two non-adjacent links intersect.
 * Start: the first valid configuration with the tip at x ≤ −2.2 s among deterministic random
 * seeds (a fixed ompl::RNG seed) projected by the constraint's own project(); goal: its mirror
 * image (θ_1 → π − θ_1, θ_k → −θ_k), valid by the symmetry of the maze. To go from one to the
 * other the chain turns over under the ceiling, between the pillars.
 *
 * "chain5_open" is the same 5-link chain with its tip on y = 1 (OMPL's demo: y = link length)
 * and no obstacle at all, from OMPL's demo start (stretched along +x, last link up) to a
 * curled configuration with the tip at x ≈ −2.6 that RRTConnect did not reach within 5 s on
 * either space in our runs: every run spends its whole time limit exploring free space, which
 * is what exposes a planner or a state space that does not honour the limit (the
 * ContinuousProjectedStateSpace hang of the chain benchmarks; README, "Hang of RRTConnect on
 * chains").
 */
#ifndef OMPL_MANIP_BENCHMARKS_CHAIN_MAZE_PROBLEMS_
#define OMPL_MANIP_BENCHMARKS_CHAIN_MAZE_PROBLEMS_

#include "ConstrainedProblems.h"

#include <ompl/base/Constraint.h>

#include <Eigen/Core>

#include <vector>

namespace ompl_manip
{
    namespace benchmarks
    {
        /** \brief The chain's constraint: its tip on the line y = height (ConstrainedProblems.h). */
        using PlanarChainTipConstraint = ChainTipOnLineConstraint;

        /** \brief An axis-aligned rectangle [x0, x1] × [y0, y1]. */
        struct Rectangle
        {
            double x0, y0, x1, y1;
        };

        /** \brief A planar chain and its maze. */
        struct ChainMaze
        {
            std::vector<double> lengths;
            double height{0.0};  ///< the tip's line y = height
            std::vector<Rectangle> obstacles;

            unsigned int links() const
            {
                return static_cast<unsigned int>(lengths.size());
            }
            /** \brief Joint positions p_0 = 0, …, p_N = tip. */
            void joints(const Eigen::Ref<const Eigen::VectorXd> &theta, std::vector<Eigen::Vector2d> &out) const;
            /** \brief Bounds ±π, no link meets an obstacle, no two non-adjacent links intersect. */
            bool isValid(const Eigen::Ref<const Eigen::VectorXd> &theta) const;
        };

        /** \brief The maze of an N-link chain (see the file comment). */
        ChainMaze chainMaze(unsigned int links);

        /** \brief "chain<N>_maze": the maze above with its start and goal (delta 0.05, lambda 2, as
            OMPL's defaults). Throws ompl::Exception if no valid start is found. */
        ConstrainedProblem chainMazeProblem(unsigned int links);

        /** \brief The 5-link chain without obstacles (tip on y = 1): see "chain5_open" above. */
        ChainMaze chainOpen();
        ConstrainedProblem chainOpenProblem();
    }  // namespace benchmarks
}  // namespace ompl_manip

#endif
