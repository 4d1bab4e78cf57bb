#include "ompl_manip/model/PathWalker.h"

#include <algorithm>
#include <cstddef>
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
            if (points.size() == 1)
            {
                out = points.front();
                return true;
            }
            const auto at = locate(points, s);
            if (!(at.second > 0.0))
                out = points[at.first];
            else if (at.second >= 1.0)
                out = points[at.first + 1];
            else
                return curve(at.first, at.second, out);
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

        void PathWalker::store(std::size_t &stored, std::size_t segment, double t, const Eigen::VectorXd &q)
        {
            if (stored == samples_.size())
                samples_.push_back(Sample{segment, t, q});
            else
            {
                samples_[stored].segment = segment;
                samples_[stored].t = t;
                samples_[stored].q = q;
            }
            ++stored;
        }

        WalkEnd PathWalker::sampleSegment(const std::vector<Eigen::VectorXd> &points, std::size_t i, const Curve &curve,
                                          const WalkSettings &settings, const std::function<bool()> &interrupt,
                                          std::size_t &samples,
                                          const std::function<bool(double, const Eigen::VectorXd &, double)> &take)
        {
            const double tolerance = settings.step * (1.0 + 1e-9);
            const Eigen::VectorXd &a = points[i], &b = points[i + 1];
            const double d = b.allFinite() ? space_->distance(a, b) : std::numeric_limits<double>::quiet_NaN();
            if (!std::isfinite(d))
                return WalkEnd::Unevaluable;
            const double n = std::ceil(d / settings.step);
            if (!(n + static_cast<double>(samples) <= static_cast<double>(settings.maxSamples)))
                return WalkEnd::Budget;
            const double nominal = 1.0 / std::max(1.0, n);
            // The shortest parameter step: a curve that still moves more than `step` over it jumps
            // (a floor on the step itself, not a count per sample: approaching a jump by ever
            // shorter steps would never end otherwise).
            const double minDt = std::ldexp(nominal, -static_cast<int>(settings.maxHalvings));
            double t = 0.0, dt = nominal;
            q_.resize(a.size());
            previous_ = a;
            while (t < 1.0)
            {
                if (interrupt && interrupt())
                    return WalkEnd::Interrupted;
                if (++samples > settings.maxSamples)
                    return WalkEnd::Budget;
                const double tn = t + dt >= 1.0 - 1e-12 ? 1.0 : t + dt;
                if (tn >= 1.0)
                    q_ = b;
                else if (!curve(i, tn, q_) || !q_.allFinite())
                    return WalkEnd::Unevaluable;
                const double gap = space_->distance(previous_, q_);
                if (!(gap <= tolerance))
                {
                    if (!(0.5 * dt >= minDt))
                        return WalkEnd::Gap;
                    dt *= 0.5;
                    continue;
                }
                if (!take(tn, q_, gap))
                    return WalkEnd::Invalid;
                previous_ = q_;
                t = tn;
                dt = std::min(nominal, 2.0 * dt);
            }
            return WalkEnd::Complete;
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
            r.lastValid = points.front();
            std::size_t stored = 0;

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
                store(stored, 0, 0.0, points.front());
            else if (visit && !deferred)
                visit(0, 0.0, points.front());
            for (std::size_t i = 0; i + 1 < points.size(); ++i)
            {
                // Accept a sample: check it now (Prefix, AllOrNothing) or keep it for later (Bisection).
                const WalkEnd end = sampleSegment(
                    points, i, curve, settings, interrupt, r.samples, [&](double t, const Eigen::VectorXd &q, double gap) {
                        if (deferred)
                        {
                            store(stored, i, t, q);
                            r.length += gap;
                            return true;
                        }
                        if (valid && !valid(q))
                            return false;
                        r.segment = i;
                        r.t = t;
                        r.lastValid = q;
                        r.length += gap;
                        if (visit)
                            visit(i, t, q);
                        return true;
                    });
                if (end != WalkEnd::Complete)
                {
                    r.end = end;
                    return r;
                }
            }
            if (!deferred)
                return r;
            return checkStored(r, 0, stored, valid, interrupt, visit, checkFirst ? nullptr : &points.front());
        }

        WalkResult PathWalker::checkStored(WalkResult &r, std::size_t begin, std::size_t end, const Validity &valid,
                                           const std::function<bool()> &interrupt, const Visitor &visit,
                                           const Eigen::VectorXd *first)
        {
            // Bisection: check the stored samples [begin, end) by decreasing largest power-of-two divisor of
            // their (1-based) index — the middle first, then the quarters, …
            const std::size_t count = end - begin;
            std::size_t h = 1;
            while (2 * h <= count)
                h *= 2;
            for (; h >= 1; h /= 2)
                for (std::size_t k = h; k <= count; k += 2 * h)
                {
                    if (interrupt && interrupt())
                    {
                        r.end = WalkEnd::Interrupted;
                        r.length = 0.0;
                        return r;
                    }
                    if (valid && !valid(samples_[begin + k - 1].q))
                    {
                        r.end = WalkEnd::Invalid;
                        r.length = 0.0;
                        return r;
                    }
                }
            if (visit)
            {
                if (first)
                    visit(r.segment, r.t, *first);
                for (std::size_t k = begin; k < end; ++k)
                    visit(samples_[k].segment, samples_[k].t, samples_[k].q);
            }
            if (count > 0)
            {
                r.segment = samples_[end - 1].segment;
                r.t = samples_[end - 1].t;
                r.lastValid = samples_[end - 1].q;
            }
            return r;
        }

        std::pair<std::size_t, double> PathWalker::locate(const std::vector<Eigen::VectorXd> &points, double s) const
        {
            if (points.size() < 2 || !(s > 0.0))
                return {0, 0.0};
            const std::size_t last = points.size() - 2;
            const double total = chordLength(points);
            if (s >= 1.0 || !(total > 0.0))
                return {last, s >= 1.0 ? 1.0 : 0.0};
            const double target = s * total;
            double acc = 0.0;
            for (std::size_t i = 1; i < points.size(); ++i)
            {
                const double d = space_->distance(points[i - 1], points[i]);
                if (acc + d >= target)
                {
                    const double local = d > 0.0 ? (target - acc) / d : 1.0;
                    if (local < 1.0)
                        return {i - 1, std::max(0.0, local)};
                    if (i - 1 == last)
                        return {last, 1.0};
                    return {i, 0.0};
                }
                acc += d;
            }
            return {last, 1.0};
        }

        WalkEnd PathWalker::bridge(std::size_t i, const Curve &curve, double ta, const Eigen::VectorXd &qa, double tb,
                                   const Eigen::VectorXd &qb, const WalkSettings &settings,
                                   const std::function<bool()> &interrupt, std::size_t &samples, std::size_t &stored)
        {
            const double tolerance = settings.step * (1.0 + 1e-9);
            if (space_->distance(qa, qb) <= tolerance)
                return WalkEnd::Complete;
            const double nominal = tb - ta;
            if (!(nominal > 0.0))
                return WalkEnd::Gap;
            const double minDt = std::ldexp(nominal, -static_cast<int>(settings.maxHalvings));
            double t = ta, dt = nominal;
            Eigen::VectorXd previous = qa, q(qa.size());
            while (t < tb)
            {
                if (interrupt && interrupt())
                    return WalkEnd::Interrupted;
                if (++samples > settings.maxSamples)
                    return WalkEnd::Budget;
                const double tn = t + dt >= tb - 1e-12 ? tb : t + dt;
                if (tn >= tb)
                    q = qb;
                else if (!curve(i, tn, q) || !q.allFinite())
                    return WalkEnd::Unevaluable;
                if (!(space_->distance(previous, q) <= tolerance))
                {
                    if (!(0.5 * dt >= minDt))
                        return WalkEnd::Gap;
                    dt *= 0.5;
                    continue;
                }
                if (tn < tb)
                    store(stored, i, tn, q);
                previous = q;
                t = tn;
                dt = std::min(nominal, 2.0 * dt);
            }
            return WalkEnd::Complete;
        }

        WalkResult PathWalker::walkPart(const std::vector<Eigen::VectorXd> &points, const Curve &curve, double from,
                                        double to, const Eigen::Ref<const Eigen::VectorXd> &qFrom,
                                        const Eigen::Ref<const Eigen::VectorXd> &qTo, const Validity &valid,
                                        WalkOrder order, const WalkSettings &settings,
                                        const std::function<bool()> &interrupt, const Visitor &visit, bool checkFirst)
        {
            if (!(settings.step > 0.0) || !std::isfinite(settings.step))
                throw std::invalid_argument("PathWalker: the step must be positive and finite, got " +
                                            std::to_string(settings.step));
            WalkResult r;
            r.lastValid = qFrom;
            if (points.size() < 2 || !qFrom.allFinite() || !qTo.allFinite() || !std::isfinite(from) ||
                !std::isfinite(to))
            {
                r.end = WalkEnd::Unevaluable;
                return r;
            }
            from = std::min(1.0, std::max(0.0, from));
            to = std::min(1.0, std::max(0.0, to));
            const bool backward = to < from;
            const auto lo = locate(points, backward ? to : from), hi = locate(points, backward ? from : to);
            r.segment = backward ? hi.first : lo.first;
            r.t = backward ? hi.second : lo.second;
            const double posLo = static_cast<double>(lo.first) + lo.second;
            const double posHi = static_cast<double>(hi.first) + hi.second;
            constexpr double eps = 1e-12;

            // 1. The samples of the whole chain's walk strictly inside the part, in chain order (each
            //    segment's grid is sampled from its start, as walk() does, so that it is the same grid).
            std::size_t inner = 0;
            WalkEnd gridEnd = WalkEnd::Complete;
            for (std::size_t i = lo.first; i <= hi.first && i + 1 < points.size(); ++i)
            {
                bool passed = false;
                const WalkEnd end = sampleSegment(points, i, curve, settings, interrupt, r.samples,
                                                  [&](double t, const Eigen::VectorXd &q, double) {
                                                      const double pos = static_cast<double>(i) + t;
                                                      if (pos >= posHi - eps)
                                                      {
                                                          passed = true;
                                                          return false;
                                                      }
                                                      if (pos > posLo + eps)
                                                      {
                                                          if (inner == part_.size())
                                                              part_.push_back(Sample{i, t, q});
                                                          else
                                                              part_[inner] = Sample{i, t, q};
                                                          ++inner;
                                                      }
                                                      return true;
                                                  });
                if (passed)
                    break;
                if (end != WalkEnd::Complete)
                {
                    gridEnd = end;
                    break;
                }
            }
            // A chain sample at t = 1 is the next segment's start: name it so (the last segment's end aside).
            for (std::size_t k = 0; k < inner; ++k)
                if (part_[k].t >= 1.0 && part_[k].segment + 2 < points.size())
                {
                    ++part_[k].segment;
                    part_[k].t = 0.0;
                }

            // 2. The sequence in chain order — the low end, the inner samples, the high end — with samples
            //    bridging an end that is farther than the step from its neighbour; then in the part's
            //    direction. The first element is the part's start.
            const Eigen::VectorXd qLo = backward ? qTo : qFrom, qHi = backward ? qFrom : qTo;
            std::size_t stored = 0;
            store(stored, lo.first, lo.second, qLo);
            auto bridgeTo = [&](std::size_t segment, double t, const Eigen::VectorXd &q) {
                const Sample a = samples_[stored - 1];
                const double tb = segment == a.segment ? t : 1.0;
                return bridge(a.segment, curve, a.t, a.q, tb, q, settings, interrupt, r.samples, stored);
            };
            WalkEnd sequenceEnd = gridEnd;
            for (std::size_t k = 0; k < inner && sequenceEnd == WalkEnd::Complete; ++k)
            {
                if (k == 0)
                    sequenceEnd = bridgeTo(part_[0].segment, part_[0].t, part_[0].q);
                if (sequenceEnd == WalkEnd::Complete)
                    store(stored, part_[k].segment, part_[k].t, part_[k].q);
            }
            if (sequenceEnd == WalkEnd::Complete)
            {
                sequenceEnd = bridgeTo(hi.first, hi.second, qHi);
                if (sequenceEnd == WalkEnd::Complete)
                    store(stored, hi.first, hi.second, qHi);
            }
            if (sequenceEnd != WalkEnd::Complete && backward)
            {
                // Backward, the part cannot be walked from its start past a gap in the chain.
                r.end = sequenceEnd;
                return r;
            }
            if (backward)
                std::reverse(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(stored));

            // 3. Check in the part's direction.
            const bool deferred = order == WalkOrder::Bisection;
            if (!deferred)
            {
                if (checkFirst && valid && !valid(samples_.front().q))
                {
                    r.end = WalkEnd::Invalid;
                    return r;
                }
                if (visit)
                    visit(r.segment, r.t, samples_.front().q);
                for (std::size_t k = 1; k < stored; ++k)
                {
                    if (interrupt && interrupt())
                    {
                        r.end = WalkEnd::Interrupted;
                        return r;
                    }
                    const Sample &x = samples_[k];
                    if (valid && !valid(x.q))
                    {
                        r.end = WalkEnd::Invalid;
                        return r;
                    }
                    r.length += space_->distance(samples_[k - 1].q, x.q);
                    r.segment = x.segment;
                    r.t = x.t;
                    r.lastValid = x.q;
                    if (visit)
                        visit(x.segment, x.t, x.q);
                }
                r.end = sequenceEnd;
                return r;
            }
            if (sequenceEnd != WalkEnd::Complete)
            {
                r.end = sequenceEnd;
                return r;
            }
            for (std::size_t k = 1; k < stored; ++k)
                r.length += space_->distance(samples_[k - 1].q, samples_[k].q);
            // Bisection over the samples after the start (the start too if checkFirst).
            const Eigen::VectorXd start = samples_.front().q;
            return checkStored(r, checkFirst ? 0 : 1, stored, valid, interrupt, visit, checkFirst ? nullptr : &start);
        }
    }  // namespace model
}  // namespace ompl_manip
