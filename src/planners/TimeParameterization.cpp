#include "ompl_manip/planners/TimeParameterization.h"

#include "ompl_manip/graph/GraphStateSpace.h"
#include "ompl_manip/util/Text.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <stdexcept>

namespace ompl_manip
{
    namespace planners
    {
        TimingLimits TimingLimits::fromDevice(const model::Device &device, double acceleration, double defaultVelocity)
        {
            const int nv = device.configurationSpace().nv();
            if (!(acceleration > 0.0) || !std::isfinite(acceleration))
                throw std::invalid_argument("timing: the acceleration limit must be a positive number, not " +
                                            util::shortestDecimal(acceleration));
            if (!(defaultVelocity > 0.0) || !std::isfinite(defaultVelocity))
                throw std::invalid_argument("timing: the default velocity limit must be a positive number, not " +
                                            util::shortestDecimal(defaultVelocity));
            TimingLimits l;
            l.velocity = Eigen::VectorXd::Constant(nv, defaultVelocity);
            l.acceleration = Eigen::VectorXd::Constant(nv, acceleration);
            for (const auto &j : device.joints())
                if (j.nv > 0 && j.velocityLimit > 0.0)
                    l.velocity.segment(j.iv, j.nv).setConstant(j.velocityLimit);
            return l;
        }

        void TimingLimits::validate(int nv) const
        {
            if (velocity.size() != nv || acceleration.size() != nv)
                throw std::invalid_argument("timing limits: " + std::to_string(velocity.size()) + " velocity and " +
                                            std::to_string(acceleration.size()) + " acceleration limits for " +
                                            std::to_string(nv) + " velocity coordinates");
            for (int i = 0; i < nv; ++i)
                for (const auto &[name, value] : {std::make_pair("velocity", velocity[i]),
                                                  std::make_pair("acceleration", acceleration[i])})
                    if (!(value > 0.0) || !std::isfinite(value))
                        throw std::invalid_argument(std::string("timing limits: the ") + name + " limit of coordinate " +
                                                    std::to_string(i) + " is " + util::shortestDecimal(value) +
                                                    ", not a positive number");
        }

        void Trajectory::piece(std::size_t k, double tau, Eigen::VectorXd *x, Eigen::VectorXd *dx,
                               Eigen::VectorXd *ddx) const
        {
            const double T = knots_[k + 1].time - knots_[k].time;
            const Eigen::VectorXd &D = deltas_[k];
            const Eigen::VectorXd &v0 = knots_[k].v;
            const Eigen::VectorXd &v1 = knots_[k + 1].v;
            const double s = T > 0.0 ? std::clamp(tau / T, 0.0, 1.0) : 0.0;
            if (x)
                *x = (s * s * s - 2 * s * s + s) * T * v0 + (-2 * s * s * s + 3 * s * s) * D + (s * s * s - s * s) * T * v1;
            if (dx)
                *dx = T > 0.0 ? Eigen::VectorXd(((3 * s * s - 4 * s + 1) * T * v0 + (-6 * s * s + 6 * s) * D +
                                                 (3 * s * s - 2 * s) * T * v1) / T)
                              : Eigen::VectorXd(v0);
            if (ddx)
                *ddx = T > 0.0 ? Eigen::VectorXd(((6 * s - 4) * T * v0 + (-12 * s + 6) * D + (6 * s - 2) * T * v1) / (T * T))
                               : Eigen::VectorXd(Eigen::VectorXd::Zero(D.size()));
        }

        namespace
        {
            /* Peak |velocity| and |acceleration| per coordinate of the cubic with tangent displacement D, end
               velocities v0, v1 and duration T (exact: the acceleration is linear, the velocity quadratic). */
            void cubicPeaks(const Eigen::VectorXd &D, const Eigen::VectorXd &v0, const Eigen::VectorXd &v1, double T,
                            Eigen::VectorXd &vel, Eigen::VectorXd &acc)
            {
                const int n = static_cast<int>(D.size());
                vel.resize(n);
                acc.resize(n);
                for (int i = 0; i < n; ++i)
                {
                    const double a0 = (6 * D[i] - 4 * T * v0[i] - 2 * T * v1[i]) / (T * T);
                    const double a1 = (-6 * D[i] + 2 * T * v0[i] + 4 * T * v1[i]) / (T * T);
                    acc[i] = std::max(std::abs(a0), std::abs(a1));
                    double v = std::max(std::abs(v0[i]), std::abs(v1[i]));
                    // x'(s) = A s² + B s + C over s ∈ [0, 1] (velocity, already divided by T).
                    const double A = (3 * T * v0[i] - 6 * D[i] + 3 * T * v1[i]) / T;
                    const double B = (-4 * T * v0[i] + 6 * D[i] - 2 * T * v1[i]) / T;
                    if (std::abs(A) > 0.0)
                    {
                        const double s = -B / (2 * A);
                        if (s > 0.0 && s < 1.0)
                            v = std::max(v, std::abs(A * s * s + B * s + v0[i]));
                    }
                    vel[i] = v;
                }
            }

            double peakRatio(const Eigen::VectorXd &vel, const Eigen::VectorXd &acc, const TimingLimits &l)
            {
                double r = 0.0;
                for (int i = 0; i < vel.size(); ++i)
                    r = std::max({r, vel[i] / l.velocity[i], std::sqrt(acc[i] / l.acceleration[i])});
                return r;
            }
        }  // namespace

        TrajectorySample Trajectory::at(double t) const
        {
            if (knots_.empty())
                return TrajectorySample();
            t = std::clamp(t, 0.0, duration());
            auto it = std::upper_bound(knots_.begin(), knots_.end(), t,
                                       [](double value, const TrajectorySample &k) { return value < k.time; });
            if (it == knots_.end())
                return knots_.back();
            const std::size_t k = static_cast<std::size_t>(it - knots_.begin()) - 1;
            if (t == knots_[k].time)
                return knots_[k];
            TrajectorySample s;
            s.time = t;
            Eigen::VectorXd x;
            piece(k, t - knots_[k].time, &x, &s.v, nullptr);
            s.q.resize(knots_[k].q.size());
            space_->integrate(knots_[k].q, x, s.q);
            s.segment = knots_[k + 1].segment;
            s.transition = knots_[k + 1].transition;
            return s;
        }

        std::vector<TrajectorySample> Trajectory::sample(double period) const
        {
            if (!(period > 0.0) || !std::isfinite(period))
                throw std::invalid_argument("Trajectory::sample: the period must be a positive number, not " +
                                            util::shortestDecimal(period));
            std::vector<double> times;
            const double D = duration();
            for (std::size_t i = 0; static_cast<double>(i) * period < D; ++i)
                times.push_back(static_cast<double>(i) * period);
            for (std::size_t k : stops_)
                times.push_back(knots_[k].time);
            times.push_back(D);
            std::sort(times.begin(), times.end());
            times.erase(std::unique(times.begin(), times.end()), times.end());
            std::vector<TrajectorySample> out;
            out.reserve(times.size());
            for (double t : times)
                out.push_back(at(t));
            return out;
        }

        void Trajectory::peakRatios(double &velocity, double &acceleration) const
        {
            velocity = acceleration = 0.0;
            Eigen::VectorXd vel, acc;
            for (std::size_t k = 0; k + 1 < knots_.size(); ++k)
            {
                const double T = knots_[k + 1].time - knots_[k].time;
                if (!(T > 0.0))
                    continue;
                cubicPeaks(deltas_[k], knots_[k].v, knots_[k + 1].v, T, vel, acc);
                for (int i = 0; i < vel.size(); ++i)
                {
                    velocity = std::max(velocity, vel[i] / limits_.velocity[i]);
                    acceleration = std::max(acceleration, acc[i] / limits_.acceleration[i]);
                }
            }
        }

        namespace
        {
            void writeNumbers(std::ostream &out, const Eigen::VectorXd &v)
            {
                out << "[";
                for (int i = 0; i < v.size(); ++i)
                    out << (i ? ", " : "") << v[i];
                out << "]";
            }
            std::string transitionName(const graph::ConstraintGraph &graph, int t)
            {
                if (t < 0 || t >= static_cast<int>(graph.transitionCount()))
                    return "";
                std::string o;
                for (char c : graph.transition(t).name)
                {
                    if (c == '"' || c == '\\')
                        o += '\\';
                    o += c;
                }
                return o;
            }
        }  // namespace

        void Trajectory::writeJson(std::ostream &out, double period, const graph::ConstraintGraph &graph) const
        {
            const auto samples = sample(period);
            const auto precision = out.precision(10);
            out << "{\"duration\": " << duration() << ", \"period\": " << period << ", \"velocity_limits\": ";
            writeNumbers(out, limits_.velocity);
            out << ", \"acceleration_limits\": ";
            writeNumbers(out, limits_.acceleration);
            out << ", \"samples\": [";
            for (std::size_t i = 0; i < samples.size(); ++i)
            {
                const auto &s = samples[i];
                out << (i ? ",\n  " : "\n  ") << "{\"t\": " << s.time << ", \"segment\": " << s.segment
                    << ", \"transition\": \"" << transitionName(graph, s.transition) << "\", \"q\": ";
                writeNumbers(out, s.q);
                out << ", \"v\": ";
                writeNumbers(out, s.v);
                out << "}";
            }
            out << "\n]}\n";
            out.precision(precision);
        }

        void Trajectory::writeCsv(std::ostream &out, double period, const graph::ConstraintGraph &graph) const
        {
            const auto samples = sample(period);
            const auto precision = out.precision(10);
            const int nq = knots_.empty() ? 0 : static_cast<int>(knots_.front().q.size());
            const int nv = knots_.empty() ? 0 : static_cast<int>(knots_.front().v.size());
            out << "time,segment,transition";
            for (int i = 0; i < nq; ++i)
                out << ",q" << i;
            for (int i = 0; i < nv; ++i)
                out << ",v" << i;
            out << "\n";
            for (const auto &s : samples)
            {
                // RFC 4180: the name quoted, inner quotes doubled.
                std::string name = s.transition >= 0 && s.transition < static_cast<int>(graph.transitionCount())
                                       ? graph.transition(s.transition).name
                                       : std::string();
                std::string quoted = "\"";
                for (char ch : name)
                    quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
                out << s.time << "," << s.segment << "," << quoted << "\"";
                for (int i = 0; i < nq; ++i)
                    out << "," << s.q[i];
                for (int i = 0; i < nv; ++i)
                    out << "," << s.v[i];
                out << "\n";
            }
            out.precision(precision);
        }

        Trajectory timeParameterize(const ManipulationPath &path, const TimingLimits &limits, double step)
        {
            const auto &cs = path.space()->configurationSpace();
            const int nv = cs.nv();
            limits.validate(nv);
            if (!(step > 0.0) || !std::isfinite(step))
                throw std::invalid_argument("timeParameterize: the step must be a positive number, not " +
                                            util::shortestDecimal(step));
            Trajectory traj;
            traj.space_ = &cs;
            traj.owner_ = path.space();
            traj.limits_ = limits;
            if (path.empty())
                return traj;

            // Knots: the densified path without repeated configurations; stops at the ends of segments.
            std::vector<LabelledConfiguration> dense = path.densify(step);
            auto &knots = traj.knots_;
            Eigen::VectorXd delta(nv);
            for (auto &c : dense)
            {
                if (!knots.empty())
                {
                    cs.difference(knots.back().q, c.q, delta);
                    if (delta.norm() < 1e-12)
                    {
                        knots.back().segment = c.segment;
                        continue;
                    }
                    traj.deltas_.push_back(delta);
                }
                TrajectorySample k;
                k.q = std::move(c.q);
                k.v = Eigen::VectorXd::Zero(nv);
                k.segment = c.segment;
                k.transition = c.transition;
                knots.push_back(std::move(k));
            }
            // A knot is the last of its segment when the next one is of another segment.
            auto &stops = traj.stops_;
            stops.push_back(0);
            for (std::size_t k = 1; k + 1 < knots.size(); ++k)
                if (knots[k + 1].segment != knots[k].segment)
                    stops.push_back(k);
            if (knots.size() > 1)
                stops.push_back(knots.size() - 1);

            const Eigen::VectorXd vmax = limits.velocity * (1.0 - 1e-9);
            const Eigen::VectorXd amax = limits.acceleration * (1.0 - 1e-9);
            Eigen::VectorXd vel, acc;
            std::vector<double> times(knots.size(), 0.0);  // interval durations, T_k at index k
            for (std::size_t s = 0; s + 1 < stops.size(); ++s)
            {
                const std::size_t k0 = stops[s], k1 = stops[s + 1];
                const std::size_t n = k1 - k0;  // intervals
                std::vector<double> h(n), A(n), cap(n + 1, 0.0), u(n + 1, 0.0);
                std::vector<Eigen::VectorXd> d(n), c(n + 1, Eigen::VectorXd::Zero(nv));
                for (std::size_t i = 0; i < n; ++i)
                {
                    const Eigen::VectorXd &D = traj.deltas_[k0 + i];
                    h[i] = D.norm();
                    d[i] = D / h[i];
                    A[i] = std::numeric_limits<double>::infinity();
                    for (int j = 0; j < nv; ++j)
                        if (d[i][j] != 0.0)
                            A[i] = std::min(A[i], 0.5 * amax[j] / std::abs(d[i][j]));
                }
                for (std::size_t i = 1; i < n; ++i)
                {
                    c[i] = (traj.deltas_[k0 + i - 1] + traj.deltas_[k0 + i]) / (h[i - 1] + h[i]);
                    const Eigen::VectorXd kappa = (d[i] - d[i - 1]) / (0.5 * (h[i - 1] + h[i]));
                    double m = std::numeric_limits<double>::infinity();
                    for (int j = 0; j < nv; ++j)
                    {
                        if (c[i][j] != 0.0)
                            m = std::min(m, std::pow(vmax[j] / std::abs(c[i][j]), 2));
                        if (kappa[j] != 0.0)
                            m = std::min(m, 0.5 * amax[j] / std::abs(kappa[j]));
                    }
                    cap[i] = m;
                }
                auto pass = [&]() {
                    for (std::size_t i = 0; i <= n; ++i)
                        u[i] = cap[i];
                    for (std::size_t i = 0; i < n; ++i)
                        u[i + 1] = std::min(u[i + 1], u[i] + 2 * A[i] * h[i]);
                    for (std::size_t i = n; i-- > 0;)
                        u[i] = std::min(u[i], u[i + 1] + 2 * A[i] * h[i]);
                    for (std::size_t i = 0; i <= n; ++i)
                        knots[k0 + i].v = c[i] * std::sqrt(std::max(0.0, u[i]));
                    for (std::size_t i = 0; i < n; ++i)
                    {
                        const double sum = std::sqrt(u[i]) + std::sqrt(u[i + 1]);
                        double T = sum > 0.0 ? 2 * h[i] / sum : 0.0;
                        if (!(T > 0.0) || !std::isfinite(T))
                        {
                            // Rest to rest: peak velocity 1.5 D / T, peak acceleration 6 D / T².
                            const Eigen::VectorXd &D = traj.deltas_[k0 + i];
                            T = 0.0;
                            for (int j = 0; j < nv; ++j)
                                T = std::max({T, 1.5 * std::abs(D[j]) / vmax[j], std::sqrt(6 * std::abs(D[j]) / amax[j])});
                        }
                        times[k0 + i] = T;
                    }
                };
                pass();
                // Pieces above a limit: lower the speeds at their knots and rerun the pass.
                for (int iteration = 0; iteration < 40; ++iteration)
                {
                    bool slowed = false;
                    for (std::size_t i = 0; i < n; ++i)
                    {
                        cubicPeaks(traj.deltas_[k0 + i], knots[k0 + i].v, knots[k0 + i + 1].v, times[k0 + i], vel, acc);
                        const double r = peakRatio(vel, acc, TimingLimits{vmax, amax});
                        if (r > 1.0)
                        {
                            const double f = 1.0 / (r * r * 1.05);
                            cap[i] = std::min(cap[i], u[i] * f);
                            cap[i + 1] = std::min(cap[i + 1], u[i + 1] * f);
                            slowed = true;
                        }
                    }
                    if (!slowed)
                        break;
                    pass();
                }
                // The last resort: the whole segment slowed uniformly (velocities × 1/r, accelerations × 1/r²).
                double r = 0.0;
                for (std::size_t i = 0; i < n; ++i)
                {
                    cubicPeaks(traj.deltas_[k0 + i], knots[k0 + i].v, knots[k0 + i + 1].v, times[k0 + i], vel, acc);
                    r = std::max(r, peakRatio(vel, acc, TimingLimits{vmax, amax}));
                }
                if (r > 1.0)
                {
                    r *= 1.0 + 1e-9;
                    for (std::size_t i = 0; i <= n; ++i)
                        knots[k0 + i].v /= r;
                    for (std::size_t i = 0; i < n; ++i)
                        times[k0 + i] *= r;
                }
            }
            for (std::size_t k = 1; k < knots.size(); ++k)
                knots[k].time = knots[k - 1].time + times[k - 1];
            return traj;
        }
    }  // namespace planners
}  // namespace ompl_manip
