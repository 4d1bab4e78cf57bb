/* ompl_manip benchmarks — constrained planning problems stated the way OMPL's constrained
 * demos state them (an ambient RealVectorStateSpace, an ompl::base::Constraint, a validity
 * checker on ConstrainedStateSpace states), so that the same problem runs on
 * ompl::base::ProjectedStateSpace and on spaces::ContinuousProjectedStateSpace.
 *
 * (a) sphere: ‖x‖ = 1 in R³, from the south to the north pole through three obstacle bands,
 *     each with one narrow gap (at different longitudes);
 * (b) planar chain: 5 links in the plane (R⁵ joint angles), the tip on the line y = const,
 *     discs as obstacles and no self-intersection;
 * (c) UR5 welding: the gripper frame "ur5/gripper" of the UR5 table scene (demos/scenes) on a
 *     horizontal line with a fixed orientation (RelativeTransformation world → gripper, mask
 *     {false, true, true, true, true, true}, right-hand side from a reference configuration),
 *     collision-checked against the table and the pillar.
 */
#ifndef OMPL_MANIP_BENCHMARKS_CONSTRAINED_PROBLEMS_
#define OMPL_MANIP_BENCHMARKS_CONSTRAINED_PROBLEMS_

#include <ompl/base/Constraint.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Core>

#include <functional>
#include <string>

namespace ompl_manip
{
    namespace benchmarks
    {
        /** \brief Everything needed to set a constrained problem up on any ConstrainedStateSpace. */
        struct ConstrainedProblem
        {
            std::string name;  ///< one word: ompl_benchmark_statistics keeps the last word of an experiment name
            /** \brief A fresh ambient space (constrained spaces rename theirs: one per space). */
            std::function<std::shared_ptr<ompl::base::RealVectorStateSpace>()> makeAmbientSpace;
            ompl::base::ConstraintPtr constraint;
            /** \brief The validity checker, for the SpaceInformation of the constrained space. */
            std::function<ompl::base::StateValidityCheckerPtr(const ompl::base::SpaceInformationPtr &)> makeValidityChecker;
            Eigen::VectorXd start, goal;  ///< both satisfy the constraint and are valid
            double delta{0.05};           ///< ConstrainedStateSpace::setDelta
            double lambda{2.0};           ///< ConstrainedStateSpace::setLambda
            double range{0.0};            ///< RRTConnect range (0: the planner's default)
        };

        /** \brief ‖x‖ − 1 = 0 in R³ (as in OMPL's constrained planning tutorial). */
        class SphereConstraint : public ompl::base::Constraint
        {
        public:
            SphereConstraint() : ompl::base::Constraint(3, 1)
            {
            }
            void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override;
            void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override;
        };

        /** \brief Tip height of a planar serial chain (base at the origin, joint angles relative to
            the previous link, link k along (cos φ_k, sin φ_k) with φ_k = θ_1 + … + θ_k) equals `height`. */
        class ChainTipOnLineConstraint : public ompl::base::Constraint
        {
        public:
            ChainTipOnLineConstraint(std::vector<double> lengths, double height);
            void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override;
            void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override;
            const std::vector<double> &lengths() const
            {
                return lengths_;
            }

        private:
            std::vector<double> lengths_;
            double height_;
        };

        ConstrainedProblem sphereProblem();
        ConstrainedProblem planarChainProblem();
        ConstrainedProblem ur5WeldingProblem();

        /** \brief The densified solution and what it shows. */
        struct PathQuality
        {
            double maxViolation{0.0};       ///< max ‖F‖ over the densified states
            double maxChordViolation{0.0};  ///< max ‖F‖ at 4 points on each straight step between them
            double largestStep{0.0};        ///< longest step between consecutive densified states
            /** Steps a → b between consecutive densified states whose dense continuation
                (common/Continuation.h: the nearest point of the constraint set to the straight
                path a → b, traced from a in chord steps of at most 0.01) does not end at b, or
                cannot be continued: the step leaves a's branch. Independent of any step-length
                rule (both spaces keep their steps below lambda * delta by construction). */
            std::size_t jumps{0};
            /** Steps that refinement does not resolve: bisecting the step and projecting the midpoint
                (the constraint's project()), recursively 3 times, some half keeps more than 3/4 of
                its parent's length, or a projection fails. A continuous path refines into halves;
                a jump between branches does not, however short. */
            std::size_t discontinuities{0};
            std::size_t states{0};
            std::size_t unreachedEdges{0};  ///< solution edges whose geodesic did not reach the next state
        };

        /** \brief Densify the solution as PathGeometric::interpolate does on a ConstrainedSpaceInformation
            (every edge replaced by the space's geodesic, computed with interpolate = true; an edge whose
            geodesic stops short continues straight to the next solution state) and measure it.
            Thread safety: that of the space's discreteGeodesic and the constraint's project(). */
        PathQuality measurePath(const ompl::base::ConstrainedStateSpace &space, const ompl::geometric::PathGeometric &path);
    }  // namespace benchmarks
}  // namespace ompl_manip

#endif
