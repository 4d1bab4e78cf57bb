/* ompl_manip — path projectors: project the straight path q0 → qe onto a constraint set
 * (thesis Sec. 2.1.3, 2.2.3).
 *
 * A projector returns interpolation points (IPs) q0 = p_0, p_1, …, p_n that
 * satisfy the constraints. For the continuous projectors (Progressive,
 * Global, Recursive Hermite) consecutive IPs carry a continuity certificate
 * (Lemma 2.1): the projection of the straight segment p_i → p_{i+1} is
 * continuous, so the path "project(straight(p_i, p_{i+1})(t))" is a
 * continuous constrained path. On success p_n = qe (or its projection); on
 * failure the IPs are the longest validated prefix, starting at q0.
 *
 * What the certificate rests on. A step a → b between consecutive IPs is
 * certified when (i) a is a regular point: the stacked Jacobian J(a) has full
 * rank over its active rows (NewtonRaphsonSolver::regularSigma; a
 * rank-deficient or singular point certifies nothing), and (ii) the change of J
 * along the whole chord a → b is provably below σ_r(a):
 * jacobianChangeBound(a, b) < σ_r(a), with constants computed for this chord
 * (ConstraintSet::jacobianChangeBound): frame functions bound ‖∂J/∂q_k‖ from the
 * distances of their joints to the frame at a, grown along the chord
 * (DeviceFunction::frameSegmentBound); rotation-valued errors compose in their
 * logarithm (Constraint::errorLipschitzOnSegment), +∞ where the chord may reach
 * the cut locus. With proven constants (ConstraintSet::lipschitzIsBound) (ii) is
 * Lemma 2.1's hypothesis on the segment. Two cases add an a-posteriori check
 * with the solver's own Jacobians at both ends, ‖J(b) − J(a)‖_F < σ_r(a)
 * (Lemma 2.2's condition measured at b), and a failing step is halved
 * (Progressive) or subdivided (Global): a constant that is only an estimate (a
 * stock ompl::base::Constraint, a user's setLipschitzConstant(K, false)), where
 * the interior of the step then rests on the estimate; and a step whose ends lie
 * on different pieces of a piecewise function (the placement function's closest
 * pair or clamp region), where the constants hold on each piece only. Where no
 * row is active at a (all inequalities inactive), the straight path is followed
 * in samples pointwiseStep apart, each its own projection.
 *
 * Bounded work: every call stops after at most ProjectorSettings::maxPointsPerCall
 * IPs (and N_max per unit length), λ is halved at most log2(λ / λ_min) times,
 * non-finite input is refused, and the interrupt is polled before every point
 * projection.
 *
 * A projector owns a NewtonRaphsonSolver (the constraints and their leaf,
 * i.e. right-hand sides) and scratch memory: one projector per thread.
 */
#ifndef OMPL_MANIP_PROJECTION_PATH_PROJECTOR_
#define OMPL_MANIP_PROJECTION_PATH_PROJECTOR_

#include "ompl_manip/constraints/NewtonRaphsonSolver.h"
#include "ompl_manip/model/PathWalker.h"
#include "ompl_manip/util/Interrupt.h"

#include <ompl/util/ClassForward.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace projection
    {
        OMPL_CLASS_FORWARD(PathProjector);

        /** \brief Parameters shared by the projectors; defaults from the thesis (Sec. 2.2.3). */
        struct ProjectorSettings
        {
            double maxPointsPerUnitLength{20.0};  ///< N_max: at most this many IPs per unit of path length
            double lambdaMin{0.001};              ///< λ_min: shortest interpolation step before giving up
            unsigned int reductionIterations{40};  ///< Global: error-reduction sweeps without a new IP
            double lipschitz{-1.0};  ///< K; negative: from the constraints (Appendix A or a sampled estimate)
            double pointwiseStep{0.05};  ///< Pointwise: discretisation step (configuration-space distance)
            double hermiteStep{0.01};    ///< RHP: stop subdividing when the Hermite curve is this close (β)
            double hermiteMaxDepth{20};  ///< RHP: recursion depth limit
            /** Hard cap on the IPs of one call (and Pointwise samples), whatever the path's length. */
            unsigned int maxPointsPerCall{10000};
        };

        /** \brief Result of a path projection. */
        struct PathProjection
        {
            bool success{false};
            std::vector<Eigen::VectorXd> points;  ///< interpolation points, points.front() == q0
            /** \brief Length (configuration-space distance along the IPs) of the path. */
            double length() const;
            void clear()
            {
                success = false;
                points.clear();
            }
        };

        enum class ProjectorType
        {
            Pointwise,
            Progressive,
            Global,
            RecursiveHermite
        };
        const char *projectorTypeName(ProjectorType type);
        /** \brief From "pointwise", "progressive", "global", "hermite"/"rhp"; throws std::invalid_argument. */
        ProjectorType projectorTypeFromName(const std::string &name);

        class PathProjector
        {
        public:
            PathProjector(std::shared_ptr<const model::ConfigurationSpace> space, constraints::ConstraintSet constraints,
                          ProjectorSettings settings = ProjectorSettings(),
                          constraints::SolverSettings solverSettings = constraints::SolverSettings());
            virtual ~PathProjector() = default;

            virtual ProjectorType type() const = 0;
            const char *name() const
            {
                return projectorTypeName(type());
            }
            /** \brief Whether consecutive IPs are certified continuous (all but Pointwise). */
            virtual bool isContinuous() const
            {
                return true;
            }

            /** \brief Project the straight path q0 → qe. q0 must satisfy the constraints (else failure with
                no point). Returns result.success. */
            bool project(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &qe,
                         PathProjection &result);

            /** \brief The point at parameter t ∈ [0, 1] of the projected segment between two consecutive
                IPs: proj(straight(a, b)(t)). Returns false if the projection fails. */
            bool interpolate(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                             double t, Eigen::Ref<Eigen::VectorXd> out);

            /** \brief The curve through the IPs `points` (interpolate() between consecutive ones), for
                model::PathWalker. `points` must outlive the curve. */
            model::PathWalker::Curve curve(const std::vector<Eigen::VectorXd> &points);
            /** \brief The same curve for a walk that validates the path: a point outside the regions
                (setRegions) fails, so the walk stops there as at a collision. Densifying a path that
                was validated uses curve(): the regions are part of validity, like collisions, checked
                at the walk's resolution. */
            model::PathWalker::Curve validatingCurve(const std::vector<Eigen::VectorXd> &points);

            /** \brief K used for the continuity radius σ_r / K. */
            double lipschitzConstant();
            /** \brief σ_r at q (smallest non-zero singular value of the constraint Jacobian). */
            double sigma(const Eigen::Ref<const Eigen::VectorXd> &q)
            {
                return solver_.sigma(q);
            }
            /** \brief Whether the step a → b is certified (see the file comment): a regular, b inside the
                continuity ball of a, and, for estimated constants, the a-posteriori Jacobian check. */
            bool stepCertified(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b);
            /** \brief Whether the certificate needs the a-posteriori Jacobian check (some K is not proven). */
            bool checksJacobians();

            constraints::NewtonRaphsonSolver &solver()
            {
                return solver_;
            }
            /** \brief The constraints, to set the leaf (right-hand sides). */
            constraints::ConstraintSet &constraints()
            {
                return solver_.constraints();
            }
            ProjectorSettings &settings()
            {
                return settings_;
            }
            const model::ConfigurationSpace &space() const
            {
                return *space_;
            }

            /** \brief A condition polled before every point projection (e.g. a planner's termination
                condition): once it returns true, project() stops and returns the validated prefix. The
                condition of an util::InterruptScope living on the calling thread is polled as well. */
            void setInterrupt(std::function<bool()> interrupt)
            {
                interrupt_ = std::move(interrupt);
            }
            bool interrupted() const
            {
                return (interrupt_ && interrupt_()) || util::interruptRequested();
            }

            /** \brief Region constraints (DifferentiableFunction::isRegion, e.g. static stability) that
                every point of the path must satisfy without being projected onto them: project()
                keeps the IPs up to the first one outside (the result then fails: that last IP is
                outside, its segment is where the path leaves), and a walk along validatingCurve()
                stops where the path leaves them, as at a collision, giving the valid prefix. Error
                norm within the solver's tolerance, each constraint at its right-hand side. */
            void setRegions(constraints::ConstraintSet regions)
            {
                regions_ = std::move(regions);
            }
            const constraints::ConstraintSet &regions() const
            {
                return regions_;
            }
            /** \brief Whether q satisfies every region constraint. */
            bool inRegions(const Eigen::Ref<const Eigen::VectorXd> &q);

            /** \brief Number of Newton-Raphson projections run since construction (statistics). */
            std::size_t projections() const
            {
                return projections_;
            }

        protected:
            /** \brief The algorithm: q0 satisfies the constraints; fill result.points (starting with q0). */
            virtual bool doProject(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &qe,
                                   PathProjection &result) = 0;
            /** \brief Project q in place through the solver (counted). */
            bool projectPoint(Eigen::Ref<Eigen::VectorXd> q);
            /** \brief Euclidean norm of q1 ⊖ q0 over the coordinates the constraints depend on (the ‖·‖₂ of
                Lemma 2.1). */
            double tangentDistance(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &q1);
            /** \brief A bound of ‖J(q) − J(q0)‖_F for every q on the segment q0 → q1, which Lemma 2.1
                compares with σ(q0): ConstraintSet::jacobianChangeBound, √(Σᵢ (Kᵢ ‖q1 ⊖ q0‖ᵢ)²) over
                the constraints i, each with its constant on this very segment (Appendix A with the
                joint distances at q0, composed with the logarithm of rotation-valued errors) and the
                norm over the coordinates it depends on. Not symmetric: the ball is centred at q0.
                With a user-given Lipschitz constant, it is that constant times tangentDistance; with
                an unknown constant (stock OMPL constraints), the sampled estimate times it. */
            double jacobianChangeBound(const Eigen::Ref<const Eigen::VectorXd> &q0,
                                       const Eigen::Ref<const Eigen::VectorXd> &q1);
            /** \brief σ_r at a regular point a (0 elsewhere), keeping J(a) for the a-posteriori check. */
            double certifiedSigma(const Eigen::Ref<const Eigen::VectorXd> &a);
            /** \brief Step a → b inside the ball of radius sigmaA = certifiedSigma(a) (called right after it). */
            bool insideBall(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                            double sigmaA);
            /** \brief Alg. 2.1 (ProgressiveProjector; Global starts with it where no row is active). */
            bool progressive(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &qe,
                             PathProjection &result);
            /** \brief The IP budget of a path of (tangent) length d: N_max · d, at most maxPointsPerCall. */
            double pointBudget(double d) const;

            std::shared_ptr<const model::ConfigurationSpace> space_;
            ProjectorSettings settings_;
            constraints::NewtonRaphsonSolver solver_;
            Eigen::VectorXd v_;  // tangent scratch
            /** 1 for the velocity coordinates the constraints depend on, 0 elsewhere: the step of
                Lemma 2.1 is measured over those only (ConstraintSet::velocityDependency). */
            Eigen::VectorXd dependency_;
            int knownConstants_{-1};  // every function has a constant: -1 not decided yet
            bool piecewise_{false};   // some function is piecewise (decided with checkJacobians_)
            std::size_t projections_{0};
            std::function<bool()> interrupt_;
            Eigen::MatrixXd Ja_, Jb_;  // a-posteriori check: J at the centre of the ball, at the candidate
            int checkJacobians_{-1};  // -1: not decided yet
            constraints::ConstraintSet regions_;
            Eigen::VectorXd regionError_;
        };

        /** \brief Discretise at settings().pointwiseStep and project each sample: the baseline that jumps
            between solution branches without noticing (no certificate). */
        class PointwiseProjector : public PathProjector
        {
        public:
            using PathProjector::PathProjector;
            ProjectorType type() const override
            {
                return ProjectorType::Pointwise;
            }
            bool isContinuous() const override
            {
                return false;
            }

        protected:
            bool doProject(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &qe,
                           PathProjection &result) override;
        };

        /** \brief Progressive projection (Alg. 2.1): each new IP is the projection of a point toward qe
            taken inside the continuity ball of the previous IP. */
        class ProgressiveProjector : public PathProjector
        {
        public:
            using PathProjector::PathProjector;
            ProjectorType type() const override
            {
                return ProjectorType::Progressive;
            }

        protected:
            bool doProject(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &qe,
                           PathProjection &result) override;
        };

        /** \brief Global projection (Alg. 2.2): all IPs move together toward the manifold by Newton
            iterations; IPs are inserted where consecutive IPs do not lie in one continuity ball.
            Alg. 2.2 only asks the balls of consecutive IPs to overlap: that keeps one Newton iteration
            continuous on the segment but lets the converged projection switch branches between
            them (a hyperbola's two branches, say). Here the final IPs must satisfy Progressive's
            condition, one IP inside the ball of the other (stepCertified), which is what Lemma 2.1
            certifies. */
        class GlobalProjector : public PathProjector
        {
        public:
            using PathProjector::PathProjector;
            ProjectorType type() const override
            {
                return ProjectorType::Global;
            }

        protected:
            bool doProject(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &qe,
                           PathProjection &result) override;
        };

        /** \brief Recursive Hermite projection (Hauser 2013, thesis Sec. 1.1.2.2): subdivide the path
            at its middle, project the middle point, and recurse while the Hermite curve through the
            projected points deviates from the straight chord; fails when the path stretches (the
            projected middle is farther than the halves' length allows). */
        class RecursiveHermiteProjector : public PathProjector
        {
        public:
            using PathProjector::PathProjector;
            ProjectorType type() const override
            {
                return ProjectorType::RecursiveHermite;
            }

        protected:
            bool doProject(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &qe,
                           PathProjection &result) override;

        private:
            bool recurse(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Eigen::VectorXd &ta,
                         const Eigen::VectorXd &tb, int depth, std::vector<Eigen::VectorXd> &out);
            Eigen::MatrixXd tangentBasis(const Eigen::VectorXd &q);
        };

        /** \brief A projector of the given type. */
        PathProjectorPtr makeProjector(ProjectorType type, std::shared_ptr<const model::ConfigurationSpace> space,
                                       constraints::ConstraintSet constraints,
                                       ProjectorSettings settings = ProjectorSettings(),
                                       constraints::SolverSettings solverSettings = constraints::SolverSettings());
    }  // namespace projection
}  // namespace ompl_manip

#endif
