#include "ompl_manip/constraints/NewtonRaphsonSolver.h"

#include <algorithm>

#include <cmath>
#include <stdexcept>

namespace ompl_manip
{
    namespace constraints
    {
        const char *solverStatusName(SolverStatus status)
        {
            switch (status)
            {
                case SolverStatus::Success:
                    return "success";
                case SolverStatus::MaxIterations:
                    return "maximum iterations";
                case SolverStatus::Diverged:
                    return "diverged";
                case SolverStatus::Singular:
                    return "singular";
                case SolverStatus::OutOfBounds:
                    return "out of bounds";
                case SolverStatus::OtherLeaf:
                    return "on another leaf";
                case SolverStatus::InvalidInput:
                    return "invalid input";
            }
            return "unknown";
        }

        NewtonRaphsonSolver::NewtonRaphsonSolver(std::shared_ptr<const model::ConfigurationSpace> space,
                                                 ConstraintSet constraints, SolverSettings settings)
          : space_(std::move(space)), constraints_(std::move(constraints)), settings_(settings)
        {
            if (!space_)
                throw std::invalid_argument("NewtonRaphsonSolver: null configuration space");
            if (!constraints_.empty() && (constraints_.nq() != space_->nq() || constraints_.nv() != space_->nv()))
                throw std::invalid_argument("NewtonRaphsonSolver: constraints '" + constraints_.describe() +
                                            "' take configurations of size " + std::to_string(constraints_.nq()) +
                                            ", the space has " + std::to_string(space_->nq()));
            if (!(settings_.tolerance > 0.0) || settings_.maxIterations == 0)
                throw std::invalid_argument("NewtonRaphsonSolver: tolerance and maxIterations must be positive");
            allocate();
        }

        void NewtonRaphsonSolver::allocate()
        {
            const unsigned int L = constraints_.levels();
            const int nv = space_->nv();
            e_.resize(L);
            J_.resize(L);
            norms_.assign(L, 0.0);
            cod_.clear();
            for (unsigned int l = 0; l < L; ++l)
            {
                e_[l].resize(constraints_.rows(l));
                J_[l].resize(constraints_.rows(l), nv);
                cod_.emplace_back(constraints_.rows(l), nv);
            }
            dq_.resize(nv);
            if (L > 0)
            {
                // Sized by a first factorisation rather than by assigning LLT(n): a fresh LLT leaves its
                // info field uninitialised and copying it is undefined (UBSan stops the sanitizer build).
                gram_.setIdentity(constraints_.rows(0), constraints_.rows(0));
                llt_.compute(gram_);
                lambda_.resize(constraints_.rows(0));
            }
            step_.resize(nv);
            candidate_.resize(space_->nq());
            N_.resize(nv, nv);
            A_.resize(0, nv);
            stacked_.resize(constraints_.rows(), nv);
            stackedError_.resize(constraints_.rows());
            svd_ = Eigen::JacobiSVD<Eigen::MatrixXd, Eigen::HouseholderQRPreconditioner>(constraints_.rows(), nv);
        }

        unsigned int NewtonRaphsonSolver::evaluate(const Eigen::Ref<const Eigen::VectorXd> &q, bool withJacobian,
                                                   unsigned int upTo, unsigned int alreadyEvaluated, bool stopEarly)
        {
            const unsigned int L = constraints_.levels();
            unsigned int first = L;
            for (unsigned int l = 0; l < L && l <= upTo; ++l)
            {
                if (l < alreadyEvaluated)
                {
                    if (!(norms_[l] <= settings_.tolerance) && first == L)
                    {
                        first = l;
                        if (stopEarly)
                            return l;
                    }
                    continue;
                }
                if (withJacobian)
                {
                    Eigen::Ref<Eigen::MatrixXd> J(J_[l]);
                    constraints_.error(l, q, workspace_, e_[l], &J);
                }
                else
                    constraints_.error(l, q, workspace_, e_[l], nullptr);
                norms_[l] = e_[l].norm();
                if (!(norms_[l] <= settings_.tolerance) && first == L)  // NaN counts as unsatisfied
                {
                    first = l;
                    if (stopEarly)
                        return l;
                }
            }
            return first;
        }

        double NewtonRaphsonSolver::squaredError(unsigned int upTo) const
        {
            double s = 0.0;
            for (unsigned int l = 0; l <= upTo && l < norms_.size(); ++l)
                s += norms_[l] * norms_[l];
            return s;
        }

        SolverStatus NewtonRaphsonSolver::solve(Eigen::Ref<Eigen::VectorXd> q)
        {
            iterations_ = 0;
            errorNorm_ = 0.0;
            jacobianValid_ = false;
            if (q.size() != space_->nq() || !q.allFinite())
                return SolverStatus::InvalidInput;
            if (settings_.respectBounds)
                space_->enforceBounds(q);
            if (constraints_.empty())
                return SolverStatus::Success;
            const unsigned int L = constraints_.levels();
            bool clamped = false;
            double initial = -1.0;
            unsigned int evaluated = 0;  // levels whose error and Jacobian at q are already known
            for (;; ++iterations_)
            {
                const unsigned int k = evaluate(q, true, L, evaluated, true);
                evaluated = 0;
                errorNorm_ = std::sqrt(squaredError(k));
                if (k == L)
                {
                    jacobianAt_ = q;  // every level's error and Jacobian in e_ / J_ are at q
                    jacobianValid_ = true;
                    return SolverStatus::Success;
                }
                if (!std::isfinite(errorNorm_))
                    return SolverStatus::Diverged;
                if (initial < 0.0)
                    initial = errorNorm_;
                else if (errorNorm_ > settings_.divergenceFactor * std::max(1.0, initial))
                    return SolverStatus::Diverged;
                if (iterations_ >= settings_.maxIterations)
                    return clamped ? SolverStatus::OutOfBounds : SolverStatus::MaxIterations;

                // Descent direction (direction(k)); with bounds, an active set: a coordinate on a bound
                // that the step would push out of it is frozen (its Jacobian columns zeroed, at this q
                // only) and the direction recomputed, so that the other coordinates take over its part
                // instead of the clamp undoing it at every iteration.
                int rankK = direction(k);
                bool frozen = false;
                if (settings_.respectBounds)
                    for (int pass = 0; pass < space_->nv() && rankK > 0 && dq_.allFinite(); ++pass)
                    {
                        space_->blockedDirections(q, dq_, blocked_);
                        if (blocked_.empty())
                            break;
                        frozen = true;
                        for (unsigned int l = 0; l <= k; ++l)
                            for (int i : blocked_)
                                J_[l].col(i).setZero();
                        rankK = direction(k);
                    }
                if (rankK == 0 || !dq_.allFinite())
                    return frozen ? SolverStatus::OutOfBounds : SolverStatus::Singular;

                // Step length.
                double alpha = settings_.alpha;
                if (settings_.stepPolicy == StepPolicy::Sequence)
                    alpha = settings_.alpha -
                            (settings_.alpha - settings_.sequenceAlpha0) * std::pow(settings_.sequenceRate, iterations_);
                const double dqNorm = dq_.norm();
                if (dqNorm * alpha > settings_.maxStep)
                    alpha = settings_.maxStep / dqNorm;
                if (settings_.respectBounds)
                {
                    // Shorten the step to stay inside the bounds (keeps its direction); a step that
                    // leaves at once from a bound is clamped coordinate-wise below instead.
                    const double tMax = space_->maxStepWithinBounds(q, dq_);
                    if (tMax < alpha && tMax > 1e-3 * alpha)
                        alpha = tMax;
                }
                const double e2 = squaredError(k);
                for (;;)
                {
                    step_ = alpha * dq_;
                    space_->integrate(q, step_, candidate_);
                    bool wasClamped = false;
                    if (settings_.respectBounds && !space_->satisfiesBounds(candidate_, 0.0))
                    {
                        space_->enforceBounds(candidate_);
                        wasClamped = true;
                    }
                    if (settings_.stepPolicy != StepPolicy::LineSearch || alpha <= settings_.alphaMin)
                    {
                        clamped = wasClamped;
                        break;
                    }
                    // Evaluated with the Jacobian: an accepted candidate needs it next iteration.
                    // Levels below one that the candidate breaks are not evaluated (see the class
                    // comment); such a step is taken as it is, as a constant step would be: the
                    // next iteration restores the broken level first.
                    const unsigned int kc = evaluate(candidate_, true, k, 0, true);
                    if (kc < k)
                    {
                        clamped = wasClamped;
                        evaluated = kc + 1;
                        break;
                    }
                    const double c2 = squaredError(k);
                    if (c2 <= (1.0 - settings_.armijo * alpha) * e2)
                    {
                        clamped = wasClamped;
                        evaluated = k + 1;
                        break;
                    }
                    alpha *= 0.5;
                }
                if (!candidate_.allFinite())
                    return SolverStatus::Diverged;
                q = candidate_;
            }
        }

        int NewtonRaphsonSolver::direction(unsigned int k)
        {
            // Stack of tasks over levels 0..k (levels above k are satisfied and constrain the step
            // through their null space).
            int rankK = 0;
            if (k == 0)
                rankK = leastNormStep(J_[0], e_[0], cod_[0]);
            else
            {
                dq_.setZero();
                N_.setIdentity();
                for (unsigned int l = 0; l <= k; ++l)
                {
                    A_.noalias() = J_[l] * N_;
                    r_ = -e_[l];
                    r_.noalias() -= J_[l] * dq_;
                    cod_[l].setThreshold(settings_.singularThreshold);
                    cod_[l].compute(A_);
                    dq_.noalias() += cod_[l].solve(r_);
                    if (l < k)
                        N_.noalias() -= cod_[l].pseudoInverse() * A_;
                    else
                        rankK = static_cast<int>(cod_[l].rank());
                }
            }
            return rankK;
        }

        int NewtonRaphsonSolver::leastNormStep(const Eigen::MatrixXd &J, const Eigen::VectorXd &e,
                                               Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> &cod)
        {
            // Full row rank (the usual case): dq = −Jᵀ (J Jᵀ)⁻¹ e through a Cholesky factorisation of the
            // small m × m Gram matrix; a pivot below the threshold means rank deficiency, then the
            // complete orthogonal decomposition gives the minimum-norm least-squares step.
            const int m = static_cast<int>(J.rows());
            if (m <= J.cols() && m > 0)
            {
                gram_.noalias() = J * J.transpose();
                llt_.compute(gram_);
                if (llt_.info() == Eigen::Success)
                {
                    const auto &L = llt_.matrixLLT();
                    const double dmax = L.diagonal().maxCoeff(), dmin = L.diagonal().minCoeff();
                    if (dmin > std::sqrt(settings_.singularThreshold) * dmax && dmin > 1e-150)
                    {
                        lambda_ = -e;
                        llt_.solveInPlace(lambda_);
                        dq_.noalias() = J.transpose() * lambda_;
                        return m;
                    }
                }
            }
            cod.setThreshold(settings_.singularThreshold);
            cod.compute(J);
            dq_.noalias() = cod.solve(-e);
            return static_cast<int>(cod.rank());
        }

        double NewtonRaphsonSolver::sigma(const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            if (jacobianValid_ && q.size() == jacobianAt_.size() && (q.array() == jacobianAt_.array()).all())
            {
                // solve() just converged at q: its per-level Jacobians are the ones at q.
                int row = 0;
                for (unsigned int l = 0; l < constraints_.levels(); ++l)
                {
                    stacked_.middleRows(row, J_[l].rows()) = J_[l];
                    row += static_cast<int>(J_[l].rows());
                }
            }
            else
            {
                Eigen::Ref<Eigen::MatrixXd> J(stacked_);
                constraints_.error(q, workspace_, stackedError_, &J);
            }
            rank_ = 0;
            activeRows_ = 0;
            if (stacked_.rows() == 0)
                return 0.0;
            if (!stacked_.allFinite())
            {
                activeRows_ = static_cast<int>(stacked_.rows());  // rank 0 < active rows: not regular
                return 0.0;
            }
            if (stacked_.rows() == 1)
            {
                const double s0 = stacked_.norm();  // one row: its norm is the singular value
                activeRows_ = s0 > 0.0 ? 1 : 0;
                rank_ = s0 > 1e-12 ? 1 : 0;
                return rank_ ? s0 : 0.0;
            }
            // Rows that are exactly zero (satisfied inequalities, the in-polygon rows of a placement)
            // only add zero singular values; the eigenvalues of a Gram matrix with zero rows carry
            // noise of √ε σ_max that would pass for a tiny non-zero σ. Leave them out.
            int nonZero = 0;
            for (int r = 0; r < stacked_.rows(); ++r)
                if (stacked_.row(r).squaredNorm() > 0.0)
                    ++nonZero;
            activeRows_ = nonZero;
            if (nonZero == 0)
                return 0.0;
            if (nonZero <= stacked_.cols())
            {
                // σ_i² are the eigenvalues of the small m × m Gram matrix J Jᵀ (several times cheaper
                // than an SVD of J). Squaring halves the relative precision, so singular values below
                // √ε · σ_max count as zero here.
                if (nonZero == stacked_.rows())
                    gram_.noalias() = stacked_ * stacked_.transpose();
                else
                {
                    compact_.resize(nonZero, stacked_.cols());
                    for (int r = 0, k = 0; r < stacked_.rows(); ++r)
                        if (stacked_.row(r).squaredNorm() > 0.0)
                            compact_.row(k++) = stacked_.row(r);
                    gram_.noalias() = compact_ * compact_.transpose();
                }
                eigen_.compute(gram_, Eigen::EigenvaluesOnly);
                const auto &lambda = eigen_.eigenvalues();  // increasing
                const double s0 = std::sqrt(std::max(lambda[lambda.size() - 1], 0.0));
                if (!(s0 > 0.0))
                    return 0.0;
                const double threshold =
                    std::max({settings_.singularThreshold * s0, std::sqrt(std::numeric_limits<double>::epsilon()) * s0, 1e-12});
                double smallest = s0;
                for (int i = static_cast<int>(lambda.size()) - 1; i >= 0; --i)
                {
                    const double si = std::sqrt(std::max(lambda[i], 0.0));
                    if (si > threshold)
                    {
                        smallest = si;
                        ++rank_;
                    }
                }
                return smallest;
            }
            svd_.compute(stacked_);
            const auto &s = svd_.singularValues();
            if (s.size() == 0 || !(s[0] > 0.0))
                return 0.0;
            const double threshold = std::max(settings_.singularThreshold * s[0], 1e-12);
            double smallest = s[0];
            for (int i = 0; i < s.size(); ++i)
                if (s[i] > threshold)
                {
                    smallest = s[i];
                    ++rank_;
                }
            return smallest;
        }

        void NewtonRaphsonSolver::jacobian(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::MatrixXd &J)
        {
            J.resize(constraints_.rows(), space_->nv());
            Eigen::Ref<Eigen::MatrixXd> ref(J);
            constraints_.error(q, workspace_, stackedError_, &ref);
        }

        bool NewtonRaphsonSolver::isSatisfied(const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            return constraints_.isSatisfied(q, workspace_, settings_.tolerance);
        }

        void NewtonRaphsonSolver::error(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::VectorXd> e)
        {
            constraints_.error(q, workspace_, e, nullptr);
        }

        double NewtonRaphsonSolver::lipschitzConstant()
        {
            if (lipschitz_ < -1.5)
            {
                lipschitz_ = constraints_.lipschitzConstant();
                if (lipschitz_ < 0.0)
                {
                    // Some function has no bound: estimate the stack by sampling, once.
                    double s = 0.0;
                    for (std::size_t i = 0; i < constraints_.size(); ++i)
                    {
                        const auto &f = *constraints_.constraint(i)->function();
                        const double K = f.lipschitzConstant() >= 0.0 ? f.lipschitzConstant()
                                                                       : estimateLipschitzConstant(f, *space_);
                        s += K * K;
                    }
                    lipschitz_ = std::sqrt(s);
                }
            }
            return lipschitz_;
        }
    }  // namespace constraints
}  // namespace ompl_manip
