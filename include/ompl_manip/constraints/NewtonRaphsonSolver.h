/* ompl_manip — the Newton-Raphson constraint solver (thesis Eq. 2.2, Sec. 2.2.1, 2.3.2).
 *
 * Iterates q ← q ⊕ (−α J† e) until every level of the ConstraintSet is
 * satisfied (‖e_level‖ ≤ ε). Levels are a hierarchy: the first unsatisfied
 * level is solved in the null space of the levels above it (which are
 * satisfied, and kept so to first order), and levels below it are not even
 * evaluated (a stability criterion below contact constraints is only
 * evaluated in contact). Settings are the description; every buffer is a
 * member sized once, so solve() allocates nothing after the first call.
 * One solver per thread.
 */
#ifndef OMPL_MANIP_CONSTRAINTS_NEWTON_RAPHSON_SOLVER_
#define OMPL_MANIP_CONSTRAINTS_NEWTON_RAPHSON_SOLVER_

#include "ompl_manip/constraints/Constraint.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace ompl_manip
{
    namespace constraints
    {
        OMPL_CLASS_FORWARD(NewtonRaphsonSolver);

        enum class SolverStatus
        {
            Success,        ///< every level within tolerance
            MaxIterations,  ///< the iteration budget ran out
            Diverged,       ///< the error grew beyond bound or became non-finite (q is the last finite iterate)
            Singular,       ///< the Jacobian of the unsatisfied level has rank 0: no direction reduces the error
            OutOfBounds,    ///< not satisfied, and the last step was clamped by the configuration-space bounds
            InvalidInput,   ///< q of the wrong size or not finite
            OtherLeaf       ///< converged onto a leaf of the right value on another piece (graph::TransitionProjector)
        };
        const char *solverStatusName(SolverStatus status);

        enum class StepPolicy
        {
            Constant,    ///< q ← q ⊕ α dq with a fixed α
            LineSearch,  ///< backtracking from α = 1 until the error decreases (Armijo)
            Sequence     ///< α_n = α_max − (α_max − α_0) ρⁿ: short first steps, then full ones
        };

        /** \brief Solver parameters; defaults are the thesis's (ε = 1e-4, 40 iterations). */
        struct SolverSettings
        {
            double tolerance{1e-4};
            unsigned int maxIterations{40};
            StepPolicy stepPolicy{StepPolicy::LineSearch};
            double alpha{1.0};             ///< Constant: the step; LineSearch: the first trial; Sequence: α_max
            double alphaMin{1.0 / 128.0};  ///< LineSearch: the shortest trial step
            double armijo{1e-4};           ///< LineSearch: sufficient decrease factor
            double sequenceAlpha0{0.2};    ///< Sequence: α_0
            double sequenceRate{0.8};      ///< Sequence: ρ
            double singularThreshold{1e-10};  ///< relative threshold of the rank decisions
            double divergenceFactor{1e6};     ///< ‖e‖ > factor · max(1, ‖e₀‖) means divergence
            double maxStep{std::numeric_limits<double>::infinity()};  ///< longest step ‖α dq‖ allowed
            bool respectBounds{true};  ///< clamp every iterate into the configuration-space bounds
        };

        class NewtonRaphsonSolver
        {
        public:
            NewtonRaphsonSolver(std::shared_ptr<const model::ConfigurationSpace> space, ConstraintSet constraints,
                                SolverSettings settings = SolverSettings());

            /** \brief Project q in place. */
            SolverStatus solve(Eigen::Ref<Eigen::VectorXd> q);

            /** \brief The constraints; change their right-hand sides (the leaf) through this. */
            ConstraintSet &constraints()
            {
                return constraints_;
            }
            const ConstraintSet &constraints() const
            {
                return constraints_;
            }
            SolverSettings &settings()
            {
                return settings_;
            }
            const SolverSettings &settings() const
            {
                return settings_;
            }
            const model::ConfigurationSpace &space() const
            {
                return *space_;
            }

            /** \brief After solve(): iterations run, error norm of the last evaluated levels. */
            unsigned int iterations() const
            {
                return iterations_;
            }
            double errorNorm() const
            {
                return errorNorm_;
            }

            /** \brief σ_r: the smallest non-zero singular value of the Jacobian of every level stacked,
                at q (Lemma 2.1). Returns 0 if the Jacobian is zero. */
            double sigma(const Eigen::Ref<const Eigen::VectorXd> &q);
            /** \brief Rank of that Jacobian at q (computed with sigma). */
            int rank() const
            {
                return rank_;
            }
            /** \brief Rows of that Jacobian that are not exactly zero (computed with sigma): inactive
                inequalities and the in-polygon rows of a placement are exactly zero. */
            int activeRows() const
            {
                return activeRows_;
            }
            /** \brief σ_r at q if the Jacobian there has full rank over its active rows (rank = active
                rows > 0, the hypothesis of Lemma 2.1 with r = the number of active rows), else 0: a
                rank-deficient point carries no continuity certificate. */
            double regularSigma(const Eigen::Ref<const Eigen::VectorXd> &q)
            {
                const double s = sigma(q);
                return rank_ > 0 && rank_ == activeRows_ && std::isfinite(s) ? s : 0.0;
            }
            /** \brief The stacked Jacobian of every level at the q of the last sigma() call. */
            const Eigen::MatrixXd &sigmaJacobian() const
            {
                return stacked_;
            }
            /** \brief The stacked Jacobian of every level's error at q (rows() × nv). */
            void jacobian(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::MatrixXd &J);

            /** \brief ‖e‖ ≤ ε at every level. */
            bool isSatisfied(const Eigen::Ref<const Eigen::VectorXd> &q);
            /** \brief The stacked error of every level at q (rows() values). */
            void error(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::VectorXd> e);
            /** \brief The Lipschitz constant of the stacked Jacobian (ConstraintSet::lipschitzConstant),
                or the sampled estimate if a function has no bound (computed once, then cached here). */
            double lipschitzConstant();

            FunctionWorkspace &workspace()
            {
                return workspace_;
            }

        private:
            /** \brief Errors of levels up to `upTo` (included) at q, Jacobians if wanted, skipping the
                first `alreadyEvaluated` levels (known at q). Returns the first unsatisfied level
                (levels() if none), stopping there if stopEarly; fills norms_. */
            unsigned int evaluate(const Eigen::Ref<const Eigen::VectorXd> &q, bool withJacobian, unsigned int upTo,
                                  unsigned int alreadyEvaluated, bool stopEarly);
            /** \brief dq_: the descent direction of levels 0..k from e_ and J_; returns the rank of level k's
                (projected) Jacobian. */
            int direction(unsigned int k);
            /** \brief dq_ = −J† e; returns the rank of J. */
            int leastNormStep(const Eigen::MatrixXd &J, const Eigen::VectorXd &e,
                              Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> &cod);
            double squaredError(unsigned int upTo) const;
            void allocate();

            std::shared_ptr<const model::ConfigurationSpace> space_;
            ConstraintSet constraints_;
            SolverSettings settings_;
            FunctionWorkspace workspace_;

            std::vector<Eigen::VectorXd> e_;  // per level
            std::vector<Eigen::MatrixXd> J_;  // per level
            std::vector<double> norms_;
            std::vector<Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>> cod_;
            Eigen::VectorXd dq_, step_, r_, candidate_, lambda_;
            std::vector<int> blocked_;  // velocity coordinates frozen on a bound (solve())
            Eigen::MatrixXd gram_, compact_;  // compact_: the non-zero rows of the stacked Jacobian
            Eigen::LLT<Eigen::MatrixXd> llt_;
            Eigen::MatrixXd N_, A_, stacked_;
            Eigen::VectorXd stackedError_;
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen_;  // σ² from J Jᵀ (sigma())
            Eigen::VectorXd jacobianAt_;  // q of the last successful solve(): J_ holds its Jacobians
            bool jacobianValid_{false};
            Eigen::JacobiSVD<Eigen::MatrixXd, Eigen::HouseholderQRPreconditioner> svd_;  // not the instantiation libompl uses (see sigma())
            unsigned int iterations_{0};
            double errorNorm_{0.0};
            int rank_{0};
            int activeRows_{0};
            double lipschitz_{-2.0};  // -2: not computed yet
        };
    }  // namespace constraints
}  // namespace ompl_manip

#endif
