#include "ompl_manip/stability/NonNegativeLeastSquares.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_manip
{
    namespace stability
    {
        const char *nnlsStatusName(NnlsStatus status)
        {
            switch (status)
            {
                case NnlsStatus::Optimal:
                    return "optimal";
                case NnlsStatus::MaxIterations:
                    return "maximum iterations";
                case NnlsStatus::InvalidInput:
                    return "invalid input";
            }
            return "unknown";
        }

        NonNegativeLeastSquares::NonNegativeLeastSquares(double tolerance, unsigned int maxIterations)
          : tolerance_(tolerance), maxIterations_(maxIterations)
        {
        }

        void NonNegativeLeastSquares::solvePassive(const Eigen::Ref<const Eigen::MatrixXd> &A,
                                                   const Eigen::Ref<const Eigen::VectorXd> &b)
        {
            columns_.clear();
            for (int i = 0; i < static_cast<int>(passive_.size()); ++i)
                if (passive_[static_cast<std::size_t>(i)])
                    columns_.push_back(i);
            z_.setZero();
            if (columns_.empty())
                return;
            Ap_.resize(A.rows(), static_cast<Eigen::Index>(columns_.size()));
            for (std::size_t k = 0; k < columns_.size(); ++k)
                Ap_.col(static_cast<Eigen::Index>(k)) = A.col(columns_[k]);
            // The minimum-norm least-squares solution: passive columns may be dependent (more
            // contact points than the six wrench dimensions).
            cod_.compute(Ap_);
            zp_ = cod_.solve(b);
            for (std::size_t k = 0; k < columns_.size(); ++k)
                z_[columns_[k]] = zp_[static_cast<Eigen::Index>(k)];
        }

        NnlsStatus NonNegativeLeastSquares::solve(const Eigen::Ref<const Eigen::MatrixXd> &A,
                                                  const Eigen::Ref<const Eigen::VectorXd> &b, Eigen::VectorXd &x)
        {
            const Eigen::Index m = A.rows(), n = A.cols();
            iterations_ = 0;
            x.setZero(n);
            passive_.assign(static_cast<std::size_t>(n), 0);
            w_.setZero(n);
            if (b.size() != m || !A.allFinite() || !b.allFinite())
                return NnlsStatus::InvalidInput;
            if (n == 0)
                return NnlsStatus::Optimal;
            z_.setZero(n);
            // The dual's threshold: its rounding error, which grows with A and with the magnitudes
            // that enter the residual b − A x: b, and the terms of A x, which may cancel (bounded by
            // max |A_ij| ‖x‖₁; recomputed as x changes).
            const double unit = 10.0 * std::numeric_limits<double>::epsilon() * A.cwiseAbs().colwise().sum().maxCoeff() *
                                static_cast<double>(std::max(m, n));
            const double bMax = b.cwiseAbs().maxCoeff(), aMax = A.cwiseAbs().maxCoeff();
            usedTolerance_ = tolerance_ > 0.0 ? tolerance_ : unit * bMax;
            const unsigned int budget = maxIterations_ > 0 ? maxIterations_ : static_cast<unsigned int>(3 * n);
            r_ = b;
            w_.noalias() = A.transpose() * r_;
            // In exact arithmetic a coordinate with w_j > 0 joins with a positive least-squares value
            // (the method's classical argument). One whose value is not positive is a rounding artefact
            // of a dual at the noise level: it is not chosen again until another coordinate has
            // joined, and if no other coordinate qualifies the point is optimal to rounding.
            Eigen::Index banned = -1;
            for (;;)
            {
                // The held coordinate whose gradient descends the most.
                Eigen::Index j = -1;
                double best = usedTolerance_;
                for (Eigen::Index i = 0; i < n; ++i)
                    if (!passive_[static_cast<std::size_t>(i)] && i != banned && w_[i] > best)
                    {
                        best = w_[i];
                        j = i;
                    }
                if (j < 0)
                    return NnlsStatus::Optimal;
                if (iterations_ >= budget)
                    return NnlsStatus::MaxIterations;
                ++iterations_;
                passive_[static_cast<std::size_t>(j)] = 1;
                // Inner loop: at most |P| passes, each returns at least one coordinate to the held set.
                for (Eigen::Index pass = 0; pass <= n; ++pass)
                {
                    solvePassive(A, b);
                    double alpha = std::numeric_limits<double>::infinity();
                    Eigen::Index blocking = -1;
                    for (Eigen::Index i = 0; i < n; ++i)
                        if (passive_[static_cast<std::size_t>(i)] && z_[i] <= 0.0)
                        {
                            const double a = x[i] - z_[i] > 0.0 ? x[i] / (x[i] - z_[i]) : 0.0;
                            if (a < alpha)
                            {
                                alpha = a;
                                blocking = i;
                            }
                        }
                    if (blocking < 0)
                    {
                        x = z_;  // within the orthant
                        break;
                    }
                    x += alpha * (z_ - x);
                    x[blocking] = 0.0;
                    // Back to the held set: the coordinate that blocked the step and any other the cut
                    // brought to zero (to rounding).
                    if (pass == 0 && blocking == j)
                        banned = j;  // its own least-squares value is not positive: rounding (see below)
                    const double zero = 64.0 * std::numeric_limits<double>::epsilon() * x.cwiseAbs().maxCoeff();
                    for (Eigen::Index i = 0; i < n; ++i)
                        if (passive_[static_cast<std::size_t>(i)] && x[i] <= zero)
                        {
                            passive_[static_cast<std::size_t>(i)] = 0;
                            x[i] = 0.0;
                        }
                }
                if (banned != j)
                    banned = -1;
                r_.noalias() = A * x;
                if (tolerance_ <= 0.0)
                    usedTolerance_ = unit * std::max(bMax, aMax * x.lpNorm<1>());
                r_ = b - r_;
                w_.noalias() = A.transpose() * r_;
            }
        }
    }  // namespace stability
}  // namespace ompl_manip
