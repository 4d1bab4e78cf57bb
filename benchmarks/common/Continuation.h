/* ompl_manip benchmarks — an independent reference for "which branch does the projection of a
 * straight segment follow": dense continuation.
 *
 * The projectors under test (and both constrained state spaces) map the straight path
 * x(t) = a + t (b − a), t ∈ [0, 1], to the constraint set F = 0. Where that map is continuous, it
 * follows one branch of the set: the point of the set nearest to x(t) on the branch of a. This
 * class traces that point directly, by small steps of t (at most `step` of chord length), each
 * solved from the previous traced point, so it cannot leave the branch it started on: at every
 * t it solves the optimality conditions of min ‖r − x(t)‖ subject to F(r) = 0,
 *     r − x(t) + J(r)ᵀ μ = 0,   F(r) = 0        (J = ∂F/∂q, μ the multipliers),
 * by Newton's method from the previous r: the Hessian of the Lagrangian, I + ∂(J(r)ᵀμ)/∂r, by
 * central differences of J (the callback gives no second derivatives). A plain fixed-point
 * iteration would crawl where x(t) passes near a centre of curvature, where the nearest point
 * moves fast; Newton does not. A step is refused and halved when the iteration does not converge, when
 * J loses rank (σ_min < sigmaMin), when r leaves the bounds, or when r moves more than maxGap
 * (where the map is continuous, however steep — near a centre of curvature r moves much faster
 * than x — halving the step halves the motion; across a jump it does not); below minStep the
 * continuation fails there: the
 * projection of this segment has no continuous branch from a (a fold, a singularity, the end of
 * the branch inside the bounds), and so does a trace that runs out of its budget of corrections
 * (near a singularity the steps shrink toward minStep).
 *
 * It uses nothing of ompl_manip's solvers or projectors: F and J come from a user callback,
 * the linear algebra is Eigen's SelfAdjointEigenSolver (eigenvalues of J Jᵀ, for σ) and LLT (not a
 * JacobiSVD, whose instantiation collides with the one inside Debian's libompl), and the step rule
 * is its own. Euclidean coordinates only
 * (R^n; every problem of the benchmarks is).
 */
#ifndef OMPL_MANIP_BENCHMARKS_CONTINUATION_
#define OMPL_MANIP_BENCHMARKS_CONTINUATION_

#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace ompl_manip
{
    namespace benchmarks
    {
        struct ContinuationSettings
        {
            double step{2e-3};            ///< longest chord step between traced points
            double minStep{1e-7};         ///< give up below this chord step
            double residual{1e-9};        ///< ‖F(r)‖ at a traced point
            double stationarity{1e-7};    ///< ‖r − x + Jᵀμ‖ at a traced point (relative to ‖r − x‖ if above 1)
            unsigned int iterations{30};  ///< Newton iterations of the correction at one t
            double sigmaMin{1e-6};        ///< smallest singular value of J kept as non-singular
            double maxGap{1e-2};          ///< ‖Δr‖ ≤ maxGap between traced points, else the step is refused
            /** "Ends at b": r(1) is within this of b's own nearest point on the set (b satisfies the
                constraints only within the solver's tolerance ε, so it may be ε / σ off the set). */
            double endTolerance{1e-3};
            /** At most corrections + correctionsPerStep × (chord length / step) corrections per trace
                (a budget: where the traced point moves much faster than x(t), near a singularity, the
                steps shrink toward minStep and a trace could otherwise take minutes); running out of
                it counts as Failed. */
            unsigned long corrections{2000};
            double correctionsPerStep{20.0};
        };

        class Continuation
        {
        public:
            /** \brief F and its Jacobian at q: value (m) and jacobian (m × n) are sized by the caller. */
            using Function = std::function<void(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::VectorXd> value,
                                                Eigen::Ref<Eigen::MatrixXd> jacobian)>;

            enum class Outcome
            {
                Reached,    ///< traced to t = 1 and r(1) is within endTolerance of the expected end
                Elsewhere,  ///< traced to t = 1 but r(1) is not the expected end: another point / branch
                Failed      ///< the branch of a cannot be continued along this segment
            };

            Continuation(int n, int m, Function f, ContinuationSettings settings = ContinuationSettings())
              : n_(n), m_(m), f_(std::move(f)), settings_(settings), e_(m), eProbe_(m), J_(m, n), Jplus_(m, n), Jminus_(m, n)
              , lower_(Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity()))
              , upper_(Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity()))
            {
            }

            void setBounds(const Eigen::VectorXd &lower, const Eigen::VectorXd &upper)
            {
                lower_ = lower;
                upper_ = upper;
            }
            ContinuationSettings &settings()
            {
                return settings_;
            }

            /** \brief Trace from a (which must satisfy F within `residual` after one correction) along
                the straight path to b; `end`: where it should end (b itself if b is on the set, or a
                projector's last point). The traced end point goes to *last if not null. */
            Outcome trace(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Eigen::VectorXd &end,
                          Eigen::VectorXd *last = nullptr)
            {
                Eigen::VectorXd r = a;
                if (!correct(a, r))
                    return Outcome::Failed;
                const double length = (b - a).norm();
                double t = 0.0;
                double dt = length > 0.0 ? std::min(1.0, settings_.step / length) : 1.0;
                Eigen::VectorXd x(n_), candidate(n_);
                unsigned long corrections = 0;
                const double budget =
                    static_cast<double>(settings_.corrections) + settings_.correctionsPerStep * length / settings_.step;
                while (t < 1.0)
                {
                    if (static_cast<double>(++corrections) > budget)
                    {
                        if (last != nullptr)
                            *last = r;
                        return Outcome::Failed;
                    }
                    const double tn = std::min(1.0, t + dt);
                    x = a + tn * (b - a);
                    candidate = r;
                    const bool ok = correct(x, candidate) && (candidate - r).norm() <= settings_.maxGap;
                    if (!ok)
                    {
                        dt *= 0.5;
                        if (dt * length < settings_.minStep)
                        {
                            if (last != nullptr)
                                *last = r;
                            return Outcome::Failed;
                        }
                        continue;
                    }
                    r = candidate;
                    t = tn;
                    dt = std::min(length > 0.0 ? settings_.step / length : 1.0, 1.5 * dt);
                }
                if (last != nullptr)
                    *last = r;
                // Compare with the nearest point of the set to `end`, found from `end` itself.
                Eigen::VectorXd endOnSet = end;
                if (!correct(end, endOnSet))
                    endOnSet = end;
                return (r - endOnSet).norm() <= settings_.endTolerance ? Outcome::Reached : Outcome::Elsewhere;
            }

            /** \brief trace(a, b, b): whether the branch of a reaches b along the segment. */
            Outcome trace(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
            {
                return trace(a, b, b);
            }

            /** \brief Every consecutive pair of a chain of points traces to the next one. */
            bool verifyChain(const std::vector<Eigen::VectorXd> &points)
            {
                for (std::size_t i = 1; i < points.size(); ++i)
                    if (trace(points[i - 1], points[i]) != Outcome::Reached)
                        return false;
                return true;
            }

        private:
            /** The critical point of the distance to x on F = 0 near r (in place). */
            bool correct(const Eigen::VectorXd &x, Eigen::VectorXd &r)
            {
                const Eigen::Index n = n_, m = m_;
                if (m == 0)
                    return true;
                bool first = true;
                for (unsigned int k = 0; k <= settings_.iterations; ++k)
                {
                    if (!r.allFinite())
                        return false;
                    // Outside the bounds (beyond a rounding slack: a point of the set may lie on a bound).
                    if (((r - lower_).array() < -1e-9).any() || ((upper_ - r).array() < -1e-9).any())
                        return false;
                    f_(r, e_, J_);
                    if (!e_.allFinite() || !J_.allFinite())
                        return false;
                    // σ_min² = the smallest eigenvalue of J Jᵀ.
                    gram_.noalias() = J_ * J_.transpose();
                    eigen_.compute(gram_, Eigen::EigenvaluesOnly);
                    if (!(eigen_.eigenvalues()[0] > settings_.sigmaMin * settings_.sigmaMin))
                        return false;
                    const Eigen::VectorXd d = r - x;
                    if (first)
                    {
                        // Least-squares multipliers: r − x + Jᵀμ as small as possible.
                        llt_.compute(gram_);
                        mu_ = -llt_.solve(J_ * d);
                        first = false;
                    }
                    g_.resize(n + m);
                    g_.head(n) = d + J_.transpose() * mu_;
                    g_.tail(m) = e_;
                    if (e_.norm() <= settings_.residual &&
                        g_.head(n).norm() <= settings_.stationarity * std::max(1.0, d.norm()))
                        return true;
                    // Newton step on [[W, Jᵀ], [J, 0]] [Δr; Δμ] = −[g₁; g₂], W = I + ∂(Jᵀμ)/∂r. The first
                    // two iterations take W = I (close to the set μ is small, and Gauss-Newton converges
                    // about as fast for a fraction of the cost); the third computes the Hessian part by
                    // central differences of J and the following ones reuse it. Solved through the Schur
                    // complement S = J W⁻¹ Jᵀ; W not positive definite means that x(t) is beyond the
                    // centre of curvature: r is no longer a nearest point, the continuation stops.
                    W_.setIdentity(n, n);
                    if (k == 2)
                    {
                        const double h = 1e-6;
                        hessian_.resize(n, n);
                        for (Eigen::Index c = 0; c < n; ++c)
                        {
                            probe_ = r;
                            probe_[c] += h;
                            f_(probe_, eProbe_, Jplus_);
                            probe_[c] -= 2.0 * h;
                            f_(probe_, eProbe_, Jminus_);
                            hessian_.col(c) = (Jplus_ - Jminus_).transpose() * mu_ / (2.0 * h);
                        }
                        hessian_ = (0.5 * (hessian_ + hessian_.transpose())).eval();
                    }
                    if (k >= 2)
                        W_ += hessian_;
                    lltW_.compute(W_);
                    if (lltW_.info() != Eigen::Success)
                        return false;
                    WinvJt_ = lltW_.solve(J_.transpose());
                    S_.noalias() = J_ * WinvJt_;
                    llt_.compute(S_);
                    if (llt_.info() != Eigen::Success)
                        return false;
                    const Eigen::VectorXd Winvg = lltW_.solve(g_.head(n));
                    step_.resize(n + m);
                    step_.tail(m) = llt_.solve(g_.tail(m) - J_ * Winvg);
                    step_.head(n) = -(Winvg + WinvJt_ * step_.tail(m));
                    if (!step_.allFinite())
                        return false;
                    r += step_.head(n);
                    mu_ += step_.tail(m);
                }
                return false;
            }

            int n_, m_;
            Function f_;
            ContinuationSettings settings_;
            Eigen::VectorXd e_, eProbe_, mu_, g_, step_, probe_;
            Eigen::MatrixXd J_, Jplus_, Jminus_, gram_, hessian_, W_, WinvJt_, S_;
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen_;
            Eigen::LLT<Eigen::MatrixXd> llt_, lltW_;
            Eigen::VectorXd lower_, upper_;
        };
    }  // namespace benchmarks
}  // namespace ompl_manip

#endif
