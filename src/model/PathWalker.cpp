#include "ompl_manip/model/PathWalker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_manip
{
    namespace model
    {
        const char *walkEndName(WalkEnd end)
        {
            switch (end)
            {
                case WalkEnd::Complete:
                    return "complete";
                case WalkEnd::Invalid:
                    return "invalid sample";
                case WalkEnd::Unevaluable:
                    return "sample not evaluable";
                case WalkEnd::Gap:
                    return "gap between samples";
                case WalkEnd::Interrupted:
                    return "interrupted";
                case WalkEnd::Budget:
                    return "sample budget exhausted";
            }
            return "unknown";
        }

        PathWalker::Curve PathWalker::straight(const std::vector<Eigen::VectorXd> &points) const
        {
            const ConfigurationSpace *space = space_;
            const std::vector<Eigen::VectorXd> *P = &points;
            return [space, P](std::size_t i, double t, Eigen::Ref<Eigen::VectorXd> out) {
                space->interpolate((*P)[i], (*P)[i + 1], t, out);
                return true;
            };
        }

        double PathWalker::chordLength(const std::vector<Eigen::VectorXd> &points) const
        {
            double total = 0.0;
            for (std::size_t i = 1; i < points.size(); ++i)
                total += space_->distance(points[i - 1], points[i]);
            return total;
        }

        bool PathWalker::pointAt(const std::vector<Eigen::VectorXd> &points, const Curve &curve, double s,
                                 Eigen::Ref<Eigen::VectorXd> out) const
        {
            if (points.empty())
                return false;
            const double total = chordLength(points);
            if (!(s > 0.0) || !(total > 0.0))
            {
                out = points.front();
                return true;
            }
            if (s >= 1.0)
            {
                out = points.back();
                return true;
            }
            const double target = s * total;
            double acc = 0.0;
            for (std::size_t i = 1; i < points.size(); ++i)
            {
                const double d = space_->distance(points[i - 1], points[i]);
                if (acc + d >= target)
                {
                    const double local = d > 0.0 ? (target - acc) / d : 1.0;
                    if (local <= 0.0)
                    {
                        out = points[i - 1];
                        return true;
                    }
                    if (local >= 1.0)
                    {
                        out = points[i];
                        return true;
                    }
                    return curve(i - 1, local, out);
                }
                acc += d;
            }
            out = points.back();
            return true;
        }

        double PathWalker::parameterOf(const std::vector<Eigen::VectorXd> &points, std::size_t segment, double t) const
        {
            const double total = chordLength(points);
            if (!(total > 0.0))
                return 1.0;
            double acc = 0.0;
            for (std::size_t i = 1; i <= segment && i < points.size(); ++i)
                acc += space_->distance(points[i - 1], points[i]);
            if (segment + 1 < points.size())
                acc += t * space_->distance(points[segment], points[segment + 1]);
            return std::min(1.0, acc / total);
        }

        WalkResult PathWalker::walk(const std::vector<Eigen::VectorXd> &points, const Curve &curve,
                                    const Validity &valid, WalkOrder order, const WalkSettings &settings,
                                    const std::function<bool()> &interrupt, const Visitor &visit, bool checkFirst)
        {
            if (!(settings.step > 0.0) || !std::isfinite(settings.step))
                throw std::invalid_argument("PathWalker: the step must be positive and finite, got " +
                                            std::to_string(settings.step));
            WalkResult r;
            if (points.empty())
            {
                r.end = WalkEnd::Unevaluable;
                return r;
            }
            const bool deferred = order == WalkOrder::Bisection;
            const double tolerance = settings.step * (1.0 + 1e-9);
            r.lastValid = points.front();
            std::size_t stored = 0;
            auto store = [&](std::size_t segment, double t, const Eigen::VectorXd &q) {
                if (stored == samples_.size())
                    samples_.push_back(Sample{segment, t, q});
                else
                {
                    samples_[stored].segment = segment;
                    samples_[stored].t = t;
                    samples_[stored].q = q;
                }
                ++stored;
            };
            // Accept a sample: check it now (Prefix, AllOrNothing) or keep it for later (Bisection).
            auto accept = [&](std::size_t segment, double t, const Eigen::VectorXd &q, double step) -> bool {
                if (deferred)
                {
                    store(segment, t, q);
                    r.length += step;
                    return true;
                }
                if (valid && !valid(q))
                {
                    r.end = WalkEnd::Invalid;
                    return false;
                }
                r.segment = segment;
                r.t = t;
                r.lastValid = q;
                r.length += step;
                if (visit)
                    visit(segment, t, q);
                return true;
            };

            if (!points.front().allFinite())
            {
                r.end = WalkEnd::Unevaluable;
                return r;
            }
            if (checkFirst && !deferred && valid && !valid(points.front()))
            {
                r.end = WalkEnd::Invalid;
                return r;
            }
            if (checkFirst && deferred)
                store(0, 0.0, points.front());
            else if (visit && !deferred)
                visit(0, 0.0, points.front());
            q_.resize(points.front().size());
            for (std::size_t i = 0; i + 1 < points.size(); ++i)
            {
                const Eigen::VectorXd &a = points[i], &b = points[i + 1];
                const double d = b.allFinite() ? space_->distance(a, b) : std::numeric_limits<double>::quiet_NaN();
                if (!std::isfinite(d))
                {
                    r.end = WalkEnd::Unevaluable;
                    return r;
                }
                const double n = std::ceil(d / settings.step);
                if (!(n + static_cast<double>(r.samples) <= static_cast<double>(settings.maxSamples)))
                {
                    r.end = WalkEnd::Budget;
                    return r;
                }
                const double nominal = 1.0 / std::max(1.0, n);
                // The shortest parameter step: a curve that still moves more than `step` over it jumps
                // (a floor on the step itself, not a count per sample: approaching a jump by ever
                // shorter steps would never end otherwise).
                const double minDt = std::ldexp(nominal, -static_cast<int>(settings.maxHalvings));
                double t = 0.0, dt = nominal;
                previous_ = a;
                while (t < 1.0)
                {
                    if (interrupt && interrupt())
                    {
                        r.end = WalkEnd::Interrupted;
                        return r;
                    }
                    if (++r.samples > settings.maxSamples)
                    {
                        r.end = WalkEnd::Budget;
                        return r;
                    }
                    const double tn = t + dt >= 1.0 - 1e-12 ? 1.0 : t + dt;
                    if (tn >= 1.0)
                        q_ = b;
                    else if (!curve(i, tn, q_) || !q_.allFinite())
                    {
                        r.end = WalkEnd::Unevaluable;
                        return r;
                    }
                    const double gap = space_->distance(previous_, q_);
                    if (!(gap <= tolerance))
                    {
                        if (!(0.5 * dt >= minDt))
                        {
                            r.end = WalkEnd::Gap;
                            return r;
                        }
                        dt *= 0.5;
                        continue;
                    }
                    if (!accept(i, tn, q_, gap))
                        return r;
                    previous_ = q_;
                    t = tn;
                    dt = std::min(nominal, 2.0 * dt);
                }
            }
            if (!deferred)
                return r;

            // Bisection: check the stored samples by decreasing largest power-of-two divisor of their
            // (1-based) index — the middle first, then the quarters, …
            std::size_t h = 1;
            while (2 * h <= stored)
                h *= 2;
            for (; h >= 1; h /= 2)
                for (std::size_t k = h; k <= stored; k += 2 * h)
                {
                    if (interrupt && interrupt())
                    {
                        r.end = WalkEnd::Interrupted;
                        r.length = 0.0;
                        return r;
                    }
                    if (valid && !valid(samples_[k - 1].q))
                    {
                        r.end = WalkEnd::Invalid;
                        r.length = 0.0;
                        return r;
                    }
                }
            if (visit)
            {
                if (!checkFirst)
                    visit(0, 0.0, points.front());
                for (std::size_t k = 0; k < stored; ++k)
                    visit(samples_[k].segment, samples_[k].t, samples_[k].q);
            }
            if (stored > 0)
            {
                r.segment = samples_[stored - 1].segment;
                r.t = samples_[stored - 1].t;
                r.lastValid = samples_[stored - 1].q;
            }
            return r;
        }
    }  // namespace model
}  // namespace ompl_manip
