#include "ompl_manip/projection/PathProjector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_manip
{
    namespace projection
    {
        const char *projectorTypeName(ProjectorType type)
        {
            switch (type)
            {
                case ProjectorType::Pointwise:
                    return "pointwise";
                case ProjectorType::Progressive:
                    return "progressive";
                case ProjectorType::Global:
                    return "global";
                case ProjectorType::RecursiveHermite:
                    return "hermite";
            }
            return "unknown";
        }

        ProjectorType projectorTypeFromName(const std::string &name)
        {
            if (name == "pointwise")
                return ProjectorType::Pointwise;
            if (name == "progressive")
                return ProjectorType::Progressive;
            if (name == "global")
                return ProjectorType::Global;
            if (name == "hermite" || name == "rhp" || name == "recursive-hermite")
                return ProjectorType::RecursiveHermite;
            throw std::invalid_argument("unknown path projector '" + name +
                                        "' (expected pointwise, progressive, global or hermite)");
        }

        double PathProjection::length() const
        {
            double l = 0.0;
            for (std::size_t i = 1; i < points.size(); ++i)
                l += (points[i] - points[i - 1]).norm();
            return l;
        }

        PathProjector::PathProjector(std::shared_ptr<const model::ConfigurationSpace> space,
                                     constraints::ConstraintSet constraints, ProjectorSettings settings,
                                     constraints::SolverSettings solverSettings)
          : space_(std::move(space)), settings_(settings), solver_(space_, std::move(constraints), solverSettings)
          , v_(space_->nv())
        {
            const std::vector<bool> mask = solver_.constraints().velocityDependency();
            dependency_ = Eigen::VectorXd::Ones(space_->nv());
            for (std::size_t i = 0; i < mask.size() && static_cast<int>(i) < dependency_.size(); ++i)
                dependency_[static_cast<Eigen::Index>(i)] = mask[i] ? 1.0 : 0.0;
        }

        double PathProjector::lipschitzConstant()
        {
            const double K = settings_.lipschitz > 0.0 ? settings_.lipschitz : solver_.lipschitzConstant();
            return std::max(K, 1e-9);  // a zero K (constant Jacobian) means an infinite continuity radius
        }

        double PathProjector::tangentDistance(const Eigen::Ref<const Eigen::VectorXd> &q0,
                                              const Eigen::Ref<const Eigen::VectorXd> &q1)
        {
            // ‖J(q1) − J(q0)‖ ≤ K ‖q1 ⊖ q0‖ holds with the norm over the coordinates J depends on.
            space_->difference(q0, q1, v_);
            return v_.cwiseProduct(dependency_).norm();
        }

        double PathProjector::jacobianChangeBound(const Eigen::Ref<const Eigen::VectorXd> &q0,
                                                  const Eigen::Ref<const Eigen::VectorXd> &q1)
        {
            space_->difference(q0, q1, v_);
            if (settings_.lipschitz > 0.0)
                return settings_.lipschitz * v_.cwiseProduct(dependency_).norm();
            const auto &set = solver_.constraints();
            if (knownConstants_ < 0)
                knownConstants_ = set.size() > 0 && set.lipschitzIsKnown() ? 1 : 0;
            if (knownConstants_ == 1)
                return set.jacobianChangeBound(q0, v_, solver_.workspace());
            return lipschitzConstant() * v_.cwiseProduct(dependency_).norm();  // a sampled estimate
        }

        bool PathProjector::checksJacobians()
        {
            if (checkJacobians_ < 0)
            {
                const auto &set = solver_.constraints();
                checkJacobians_ = settings_.lipschitz > 0.0 ? 0 : (set.lipschitzIsBound() ? 0 : 1);
                piecewise_ = settings_.lipschitz <= 0.0 && set.hasPiecewiseFunction();
            }
            return checkJacobians_ == 1;
        }

        double PathProjector::certifiedSigma(const Eigen::Ref<const Eigen::VectorXd> &a)
        {
            const double s = solver_.regularSigma(a);
            if (s > 0.0 && (checksJacobians() || piecewise_))
                Ja_ = solver_.sigmaJacobian();
            return s;
        }

        bool PathProjector::insideBall(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                                       double sigmaA)
        {
            if (!(sigmaA > 0.0))
                return false;
            if (!(jacobianChangeBound(a, b) < sigmaA))  // NaN and +∞ refuse
                return false;
            // The constants are proofs on each smooth piece: a step between two pieces (a placement
            // whose closest pair or clamp region changes) gets the a-posteriori check as well.
            if (!checksJacobians() && !(piecewise_ && !solver_.constraints().samePieces(a, b, solver_.workspace())))
                return true;
            solver_.jacobian(b, Jb_);
            return (Jb_ - Ja_).norm() < sigmaA;
        }

        bool PathProjector::stepCertified(const Eigen::Ref<const Eigen::VectorXd> &a,
                                          const Eigen::Ref<const Eigen::VectorXd> &b)
        {
            return insideBall(a, b, certifiedSigma(a));
        }

        double PathProjector::pointBudget(double d) const
        {
            const double n = settings_.maxPointsPerUnitLength * d;
            return std::isfinite(n) ? std::min(n, static_cast<double>(settings_.maxPointsPerCall))
                                    : static_cast<double>(settings_.maxPointsPerCall);
        }

        bool PathProjector::projectPoint(Eigen::Ref<Eigen::VectorXd> q)
        {
            if (interrupted())
                return false;
            ++projections_;
            return solver_.solve(q) == constraints::SolverStatus::Success;
        }

        bool PathProjector::interpolate(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                                        double t, Eigen::Ref<Eigen::VectorXd> out)
        {
            space_->interpolate(a, b, t, out);
            return projectPoint(out);
        }

        bool PathProjector::inRegions(const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            const double tolerance = solver_.settings().tolerance;
            for (std::size_t i = 0; i < regions_.size(); ++i)
            {
                const auto &c = *regions_.constraint(i);
                regionError_.resize(c.size());
                c.error(q, regions_.rightHandSide(i), solver_.workspace(), regionError_, nullptr);
                if (!(regionError_.norm() <= tolerance))
                    return false;
            }
            return true;
        }

        model::PathWalker::Curve PathProjector::curve(const std::vector<Eigen::VectorXd> &points)
        {
            const std::vector<Eigen::VectorXd> *P = &points;
            return [this, P](std::size_t i, double t, Eigen::Ref<Eigen::VectorXd> out) {
                return interpolate((*P)[i], (*P)[i + 1], t, out);
            };
        }

        model::PathWalker::Curve PathProjector::validatingCurve(const std::vector<Eigen::VectorXd> &points)
        {
            if (regions_.empty())
                return curve(points);
            const std::vector<Eigen::VectorXd> *P = &points;
            return [this, P](std::size_t i, double t, Eigen::Ref<Eigen::VectorXd> out) {
                return interpolate((*P)[i], (*P)[i + 1], t, out) && inRegions(out);
            };
        }

        bool PathProjector::project(const Eigen::Ref<const Eigen::VectorXd> &q0, const Eigen::Ref<const Eigen::VectorXd> &qe,
                                    PathProjection &result)
        {
            result.clear();
            if (q0.size() != space_->nq() || qe.size() != space_->nq())
                throw std::invalid_argument(std::string(name()) + " projector: configurations of size " +
                                            std::to_string(q0.size()) + " and " + std::to_string(qe.size()) +
                                            ", expected " + std::to_string(space_->nq()));
            if (!q0.allFinite() || !solver_.isSatisfied(q0) || !inRegions(q0))
                return false;
            if (!qe.allFinite())
            {
                result.points.emplace_back(q0);
                return false;
            }
            if (solver_.constraints().empty())
            {
                // Nothing to project onto: the straight path itself (bounds enforced at its end).
                result.points.emplace_back(q0);
                result.points.emplace_back(qe);
                space_->enforceBounds(result.points.back());
                result.success = true;
                return true;
            }
            result.success = doProject(q0, qe, result);
            if (!regions_.empty())
                for (std::size_t i = 1; i < result.points.size(); ++i)
                    if (!inRegions(result.points[i]))
                    {
                        // Up to the first IP outside: its segment is where the path leaves the regions,
                        // which a walk along curve() finds (interpolate() fails outside).
                        result.points.resize(i + 1);
                        result.success = false;
                        break;
                    }
            return result.success;
        }

        // ------------------------------------------------------------------ Pointwise
        bool PointwiseProjector::doProject(const Eigen::Ref<const Eigen::VectorXd> &q0,
                                           const Eigen::Ref<const Eigen::VectorXd> &qe, PathProjection &result)
        {
            result.points.emplace_back(q0);
            const double d = space_->distance(q0, qe);
            const double samples = std::ceil(d / settings_.pointwiseStep);
            if (!(samples <= settings_.maxPointsPerCall))  // also refuses NaN
                return false;
            // samples <= maxPointsPerCall (an unsigned int): a long long holds it whatever its value.
            const long long n = std::max(1LL, static_cast<long long>(samples));
            Eigen::VectorXd q(space_->nq());
            for (long long k = 1; k <= n; ++k)
            {
                if (!interpolate(q0, qe, static_cast<double>(k) / static_cast<double>(n), q))
                    return false;
                result.points.push_back(q);
            }
            return true;
        }

        // ------------------------------------------------------------------ Progressive (Alg. 2.1)
        bool ProgressiveProjector::doProject(const Eigen::Ref<const Eigen::VectorXd> &q0,
                                             const Eigen::Ref<const Eigen::VectorXd> &qe, PathProjection &result)
        {
            return progressive(q0, qe, result);
        }

        bool PathProjector::progressive(const Eigen::Ref<const Eigen::VectorXd> &q0,
                                        const Eigen::Ref<const Eigen::VectorXd> &qeIn, PathProjection &result)
        {
            Eigen::VectorXd qe = qeIn;
            result.points.push_back(q0);
            if (!solver_.isSatisfied(qe) && !projectPoint(qe))
                return false;
            const double maxPoints = pointBudget(tangentDistance(q0, qe));
            Eigen::VectorXd current = q0, q(space_->nq());
            for (unsigned int depth = 0;; ++depth)
            {
                if (interrupted())
                    return false;
                const double d = tangentDistance(current, qe);
                if (!std::isfinite(d))
                    return false;
                if (d == 0.0)
                {
                    // The motion only moves coordinates the constraints do not depend on.
                    result.points.push_back(qe);
                    return true;
                }
                const double sigma = certifiedSigma(current);
                if (sigma > 0.0 && insideBall(current, qe, sigma))
                {
                    result.points.push_back(qe);
                    return true;
                }
                if (depth > maxPoints)  // Alg. 2.1, line 3
                    return false;
                if (!(sigma > 0.0))
                {
                    // Not a regular point. Where no row is active (every inequality inactive) the
                    // straight path is its own projection: follow it in samples pointwiseStep apart.
                    if (solver_.activeRows() != 0)
                        return false;
                    const double step = std::min(1.0, settings_.pointwiseStep / d);
                    if (!interpolate(current, qe, step, q))
                        return false;
                    result.points.push_back(q);
                    if (step >= 1.0)
                        return true;
                    current = q;
                    continue;
                }
                // The step σ / K_eff along the direction to qe, K_eff = change / d (≤ K), never past qe.
                // Segment constants shrink with the segment: grow λ to (near) the fixed point
                // λ = σ / K(λ) of the chord current → q(λ) (a few rounds; the projected point is
                // checked below).
                // A segment constant may be +∞ on a long chord (it could reach a logarithm's cut
                // locus) and finite on a shorter one: halve the chord until it is finite.
                double lambda = d;
                double change = jacobianChangeBound(current, qe);
                while (std::isinf(change) && lambda >= settings_.lambdaMin)
                {
                    lambda *= 0.5;
                    space_->interpolate(current, qe, lambda / d, q);
                    change = jacobianChangeBound(current, q);
                }
                if (std::isnan(change))
                    return false;
                if (change > 0.0)
                    lambda = std::min(lambda, sigma * lambda / change);
                for (int round = 0; round < 3 && lambda < d; ++round)
                {
                    space_->interpolate(current, qe, lambda / d, q);
                    const double c = jacobianChangeBound(current, q);  // K(λ) λ
                    if (!(c > 0.0))
                        break;
                    const double grown = std::min(d, 0.95 * sigma * lambda / c);
                    if (!(grown > 1.05 * lambda))
                        break;
                    lambda = grown;
                }
                for (;;)
                {
                    if (!(lambda >= settings_.lambdaMin) || interrupted())
                        return false;
                    const bool projected = interpolate(current, qe, std::min(1.0, lambda / d), q);
                    lambda *= 0.5;
                    if (projected && insideBall(current, q, sigma))
                        break;
                }
                // A step that does not move (the projection falls back onto the current IP) makes no
                // progress: the path is refused rather than walked in place until the budget ends.
                if (!(tangentDistance(current, q) > 1e-9))
                    return false;
                result.points.push_back(q);
                current = q;
            }
        }

        // ------------------------------------------------------------------ Global (Alg. 2.2)
        bool GlobalProjector::doProject(const Eigen::Ref<const Eigen::VectorXd> &q0,
                                        const Eigen::Ref<const Eigen::VectorXd> &qe, PathProjection &result)
        {
            // Where no row is active at the start (every inequality inactive), there is no continuity ball
            // to grow: follow the straight path as Progressive does (samples pointwiseStep apart).
            if (!(solver_.regularSigma(q0) > 0.0) && solver_.activeRows() == 0)
                return progressive(q0, qe, result);
            const double K = lipschitzConstant();
            const double maxPoints = std::max(2.0, pointBudget(tangentDistance(q0, qe)));
            std::vector<Eigen::VectorXd> &Q = result.points;
            std::vector<double> sigma;
            std::vector<bool> satisfied;
            Q.emplace_back(q0);
            Q.emplace_back(qe);
            sigma.push_back(solver_.regularSigma(q0));
            sigma.push_back(solver_.regularSigma(qe));
            satisfied.push_back(true);
            satisfied.push_back(solver_.isSatisfied(qe));
            bool endKept = true;  // the last IP is (the projection of) qe
            unsigned int sweepsWithoutInsertion = 0;
            Eigen::VectorXd q(space_->nq());

            const unsigned int savedIterations = solver_.settings().maxIterations;
            bool repeat = true;
            while (repeat)
            {
                repeat = false;
                if (interrupted())
                {
                    endKept = false;
                    break;
                }
                // One Newton-Raphson iteration P_α on every IP that violates the constraints.
                solver_.settings().maxIterations = 1;
                for (std::size_t k = 1; k < Q.size(); ++k)
                    if (!satisfied[k])
                    {
                        ++projections_;
                        const auto status = solver_.solve(Q[k]);
                        satisfied[k] = status == constraints::SolverStatus::Success || solver_.isSatisfied(Q[k]);
                        sigma[k] = solver_.regularSigma(Q[k]);
                        repeat = true;
                    }
                solver_.settings().maxIterations = savedIterations;

                bool inserted = false;
                for (std::size_t k = 0; k + 1 < Q.size(); ++k)
                {
                    if (!(sigma[k] >= K * settings_.lambdaMin))
                    {
                        // Too close to a singularity (or rank-deficient): keep the validated prefix only.
                        Q.resize(k + 1);
                        sigma.resize(k + 1);
                        satisfied.resize(k + 1);
                        endKept = false;
                        break;
                    }
                    // One IP inside the other's continuity ball (the larger ball decides).
                    const bool fromK = sigma[k] >= sigma[k + 1];
                    const double change = fromK ? jacobianChangeBound(Q[k], Q[k + 1]) : jacobianChangeBound(Q[k + 1], Q[k]);
                    const double radius = std::max(sigma[k], sigma[k + 1]);
                    if (!(change < radius))
                    {
                        // A new IP inside the larger ball, on the straight segment between the two.
                        const double f = std::isfinite(change) && change > 0.0 ? 0.9 * radius / change : 0.5;
                        const double t = sigma[k] >= sigma[k + 1] ? std::min(0.5, f) : std::max(0.5, 1.0 - f);
                        space_->interpolate(Q[k], Q[k + 1], t, q);
                        Q.insert(Q.begin() + static_cast<std::ptrdiff_t>(k) + 1, q);
                        sigma.insert(sigma.begin() + static_cast<std::ptrdiff_t>(k) + 1, solver_.regularSigma(q));
                        satisfied.insert(satisfied.begin() + static_cast<std::ptrdiff_t>(k) + 1, solver_.isSatisfied(q));
                        repeat = inserted = true;
                        if (Q.size() > maxPoints)
                        {
                            Q.pop_back();
                            sigma.pop_back();
                            satisfied.pop_back();
                            endKept = false;
                        }
                        ++k;  // the new pair (q, q_{k+1}) is examined next sweep
                    }
                }
                if (!endKept)
                    break;  // qe was dropped (singular IP or too many IPs): the path is refused, keep the prefix
                if (inserted)
                    sweepsWithoutInsertion = 0;
                else if (repeat && ++sweepsWithoutInsertion > settings_.reductionIterations)
                    break;  // local minimum of the error: give up
            }
            // Keep the prefix of satisfied IPs whose steps are certified (one IP inside the other's ball,
            // the a-posteriori Jacobian check where a constant is estimated).
            std::size_t valid = 1;
            while (valid < Q.size() && satisfied[valid])
            {
                const bool forward = sigma[valid - 1] >= sigma[valid];
                const auto &a = forward ? Q[valid - 1] : Q[valid];
                const auto &b = forward ? Q[valid] : Q[valid - 1];
                if (!stepCertified(a, b))
                    break;
                ++valid;
            }
            const bool complete = endKept && valid == Q.size();
            Q.resize(valid);
            return complete;
        }

        // ------------------------------------------------------------------ Recursive Hermite (Hauser 2013)
        Eigen::MatrixXd RecursiveHermiteProjector::tangentBasis(const Eigen::VectorXd &q)
        {
            // Projector onto the null space of the constraint Jacobian at q.
            const int nv = space_->nv();
            Eigen::MatrixXd J(solver_.constraints().rows(), nv);
            Eigen::VectorXd e(solver_.constraints().rows());
            Eigen::Ref<Eigen::MatrixXd> Jref(J);
            solver_.constraints().error(q, solver_.workspace(), e, &Jref);
            Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J);
            return Eigen::MatrixXd::Identity(nv, nv) - cod.pseudoInverse() * J;
        }

        bool RecursiveHermiteProjector::recurse(const Eigen::VectorXd &a, const Eigen::VectorXd &b,
                                                const Eigen::VectorXd &ta, const Eigen::VectorXd &tb, int depth,
                                                std::vector<Eigen::VectorXd> &out)
        {
            const double d = tangentDistance(a, b);
            if (d <= settings_.hermiteStep)
            {
                out.push_back(b);
                return true;
            }
            if (!(depth <= settings_.hermiteMaxDepth) || out.size() >= settings_.maxPointsPerCall || interrupted())
                return false;
            // Middle of the cubic Hermite curve a → b with end tangents ta, tb (in the tangent space at a).
            Eigen::VectorXd ab(space_->nv());
            space_->difference(a, b, ab);
            const Eigen::VectorXd mid = 0.5 * ab + 0.125 * (ta - tb);
            Eigen::VectorXd m(space_->nq());
            space_->integrate(a, mid, m);
            if (!projectPoint(m))
                return false;
            // The projected middle must shorten both halves: otherwise the path stretches (a jump).
            const double c = 0.75;
            if (tangentDistance(a, m) > c * d || tangentDistance(m, b) > c * d)
                return false;
            const Eigen::MatrixXd N = tangentBasis(m);
            const Eigen::VectorXd tm = N * ab;  // the chord direction, on the tangent space at m
            if (!recurse(a, m, 0.5 * ta, 0.5 * tm, depth + 1, out))
                return false;
            return recurse(m, b, 0.5 * tm, 0.5 * tb, depth + 1, out);
        }

        bool RecursiveHermiteProjector::doProject(const Eigen::Ref<const Eigen::VectorXd> &q0,
                                                  const Eigen::Ref<const Eigen::VectorXd> &qeIn, PathProjection &result)
        {
            Eigen::VectorXd a = q0, b = qeIn;
            result.points.push_back(a);
            if (!solver_.isSatisfied(b) && !projectPoint(b))
                return false;
            Eigen::VectorXd ab(space_->nv());
            space_->difference(a, b, ab);
            const Eigen::VectorXd ta = tangentBasis(a) * ab, tb = tangentBasis(b) * ab;
            return recurse(a, b, ta, tb, 0, result.points);
        }

        PathProjectorPtr makeProjector(ProjectorType type, std::shared_ptr<const model::ConfigurationSpace> space,
                                       constraints::ConstraintSet constraints, ProjectorSettings settings,
                                       constraints::SolverSettings solverSettings)
        {
            switch (type)
            {
                case ProjectorType::Pointwise:
                    return std::make_shared<PointwiseProjector>(std::move(space), std::move(constraints), settings,
                                                                solverSettings);
                case ProjectorType::Progressive:
                    return std::make_shared<ProgressiveProjector>(std::move(space), std::move(constraints), settings,
                                                                  solverSettings);
                case ProjectorType::Global:
                    return std::make_shared<GlobalProjector>(std::move(space), std::move(constraints), settings,
                                                             solverSettings);
                case ProjectorType::RecursiveHermite:
                    return std::make_shared<RecursiveHermiteProjector>(std::move(space), std::move(constraints),
                                                                       settings, solverSettings);
            }
            throw std::invalid_argument("makeProjector: unknown projector type");
        }
    }  // namespace projection
}  // namespace ompl_manip
