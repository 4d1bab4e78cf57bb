/* bench_path_projection — the path projectors of thesis Sec. 2.2.4.2 (Tables 2.1 and 2.2):
 * Pointwise (the baseline), Progressive (Alg. 2.1), Global (Alg. 2.2) and the Recursive Hermite
 * projection (RHP, Hauser 2013), each with its default ProjectorSettings (N_max = 20,
 * λ_min = 0.001, ε = 1e-4, 40 solver iterations) and the Lipschitz constant K given below.
 *
 *   bench_path_projection [--runs N] [--passes N] [--segments N] [--pairs N] [--seed S]
 *
 * (defaults: 10 runs, 3 passes, 200 segments in (A), 60 pairs in (B), seed 7)
 *
 * Quadratic problems (Table 2.1), every segment projected --runs times (default 10):
 *  - Circle x² + y² − 1 = 0 on [-1, 1]², K = 2√2 (the thesis's value): segments (1, 0) →
 *    (cos θ, sin θ), θ = π/2 + kπ/40, k = 0..19 (θ ∈ [π/2, π); θ = π is singular).
 *  - Parabola y² − 1 = 0 on [-2, 2]², K = 2: segments (0, 1) → (τ, −1), τ = 0, 0.1, …, 2. The
 *    thesis states [-1, 1] × [0, 2], which contains neither its own end points (τ, −1) nor, for
 *    τ > 1, their x; a box that contains every segment keeps the bounds out of the comparison.
 *    No continuous path joins y = 1 to y = −1: every continuous projector must refuse.
 *  - Hyperbola x² − y² − 0.04 = 0 on [-2, 2]², K = 2 (not in the thesis): segments from the left
 *    branch (−√(y₀² + 0.04), y₀), y₀ = −1.5, −1.35, …, 1.5, to the right vertex (0.2, 0). The
 *    branches are disjoint (no continuous path) but, unlike the Parabola's, the segments avoid
 *    the singular point (0, 0). Lemma 2.1 makes one Newton iteration P_α continuous on a
 *    continuity ball; it says nothing of the converged projection, and Global's certificate (a
 *    union of two balls covers the segment) accepts most of these jumps.
 *
 * Every success is verified independently of the projectors, by the dense continuation of
 * common/Continuation.h: a projector claims that proj(straight(p_i, p_{i+1})) is a continuous
 * path between consecutive returned points; the continuation traces, from p_i, the point of the
 * constraint set nearest to straight(p_i, p_{i+1})(t) in chord steps of 1 mm (5 mrad for the UR5),
 * each solved from the previous traced point so that it cannot leave p_i's branch, and the piece
 * holds if the trace ends at p_{i+1} (within 1e-3). A piece whose trace ends elsewhere (another
 * branch) or cannot be continued (a fold, a singular point) is a jump. "verified" = fraction of
 * the successes whose every piece holds; a continuous method's unverified success is a false
 * positive. (This replaces a sampled pointwise projection whose gaps were bisected: that check
 * followed the projectors' own Newton map, not an independent branch.)
 *
 * UR5-like arm welding task (Table 2.2, Fig. 2.6): demos/models/ur5.urdf alone, gripper frame
 * demos::ur5GripperPlacement(), the gripper on the horizontal line through the "ready" pose
 * with fixed orientation (5 rows: y, z, orientation — as bench_projection); the projectors
 * certify with the constraint's segment constants (Constraint::errorLipschitzOnSegment: Appendix
 * A with the joint distances at each IP, the directional bound, the orientation's logarithm),
 * the trace below with the box-wide K (NewtonRaphsonSolver::lipschitzConstant). On this line the constraint set is a union of curves
 * (6 joints, 5 rows) along which wrist_2 stays at ±π/2 (|cos wrist_2| ≤ 1e-4 on every solution
 * we sampled); the elbow-up and elbow-down inverse-kinematics branches meet where arm and
 * forearm are aligned, at either end of the reach along the line (Fig. 2.6 (c) → (d)).
 *  (A) "ur5": segments across the elbow branches with a known continuous constrained path. A
 *      random configuration (joints in [-π, π]) is projected onto the line, and the constraint
 *      curve through it is traced by continuation (tangent = null vector of the 5 × 6 Jacobian,
 *      corrector = the solver, steps h = min(5 mrad, σ/(2K)), each accepted only if the
 *      corrected point is within bounds and K‖Δq‖ < σ) until the elbow joint changes sign; the
 *      segment joins the traced point an arc length s₁ before the crossing to the point s₂ after
 *      it (s₁, s₂ uniform in [0.1, 1.2] rad). The existence of a path is established by the trace
 *      (points on the constraint set, at most 5 mrad apart), not by any projector under test.
 *      False negative = refusal of such a segment.
 *  (B) "ur5_random", random UR5 pairs across the elbow: pairs of random projected configurations
 *      on either side of the elbow (elbow joints of opposite signs, same wrist_2 within 0.1) at
 *      most 3 rad apart, kept as feasible when the dense continuation of their straight segment
 *      from q0 reaches qe (a continuous constrained path exists, and it is the continuous branch
 *      of the projection of that very segment; no projector is involved). False refusal = a
 *      projector's refusal of a feasible pair; t_avg = its mean time per projection.
 *  (C) "ur5_flip": pairs whose wrist_2 differ by π (wrist flipped): no continuous path exists,
 *      every continuous projector must refuse (the robot's Parabola).
 * Sensitivity: Progressive and Global again on (A) and (B) with N_max = 40.
 *
 * Timing: every projection is timed alone (steady_clock). A pass projects every segment --runs
 * times; the whole pass is repeated --passes times; t_avg, t_max and t_med are the plain mean,
 * maximum and median over every projection of every pass (as the thesis reports them: on a shared
 * machine a scheduling hiccup counts, and t_med shows how much of the mean it is). The answers
 * (IPs, success) come from the first pass; every pass and run must give the same answer, else
 * the row says "(runs disagree)".
 *
 * Reported per method: t_avg / t_max / t_med per projection,
 * N_ip = interpolation points other than the segment's end points (returned points − 2 on a
 * success, − 1 on a refusal), d_min / d_avg / d_max = distance between consecutive returned
 * points (mm for the quadratic problems, rad for the UR5), success and refusal rates, verified.
 * The last line is one JSON object.
 */
#include "DemoScenes.h"
#include "common/Continuation.h"

#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/projection/PathProjector.h>

#include <ompl/util/RandomNumbers.h>

#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace ompl_manip;
using projection::ProjectorType;
using Clock = std::chrono::steady_clock;
using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

namespace
{
    const ProjectorType kMethods[] = {ProjectorType::Pointwise, ProjectorType::Progressive, ProjectorType::Global,
                                      ProjectorType::RecursiveHermite};
    constexpr int kMethodCount = 4;

    const char *label(ProjectorType type)
    {
        switch (type)
        {
            case ProjectorType::Pointwise:
                return "Pointwise";
            case ProjectorType::Progressive:
                return "Progressive";
            case ProjectorType::Global:
                return "Global";
            case ProjectorType::RecursiveHermite:
                return "RHP";
        }
        return "?";
    }
    std::string key(ProjectorType type)
    {
        return type == ProjectorType::RecursiveHermite ? "rhp" : projection::projectorTypeName(type);
    }
    double seconds(Clock::time_point since)
    {
        return std::chrono::duration<double>(Clock::now() - since).count();
    }
    std::string fmt(double v, int precision = 3)
    {
        std::ostringstream s;
        s << std::setprecision(precision) << v;
        return s.str();
    }

    struct Segment
    {
        Vec q0, qe;
    };

    /** The independent reference (common/Continuation.h): the dense nearest-point continuation of
        a straight segment a → b from a, on the constraint set `set`, in chord steps of `step`. */
    class Reference
    {
    public:
        Reference(std::shared_ptr<const model::ConfigurationSpace> space, const constraints::ConstraintSet &set,
                  double step)
          : space_(std::move(space)), set_(set), continuation_(space_->nq(), set.rows(), evaluator(), settings(step))
        {
            Vec low(space_->nq()), high(space_->nq());
            for (const model::Component &c : space_->components())
            {
                low.segment(c.iq, c.nq) = c.lower;
                high.segment(c.iq, c.nq) = c.upper;
            }
            continuation_.setBounds(low, high);
        }

        /** Whether the branch of a reaches b along the straight segment (b on the set). */
        benchmarks::Continuation::Outcome trace(const Vec &a, const Vec &b)
        {
            return continuation_.trace(a, b);
        }
        /** A returned chain of interpolation points: every piece p_i → p_{i+1} traces from p_i to
            p_{i+1} (the projector claims proj(straight(p_i, p_{i+1})) is continuous: its branch from
            p_i must end at p_{i+1}, else the chain jumps between branches). */
        bool verify(const std::vector<Vec> &points)
        {
            return continuation_.verifyChain(points);
        }

    private:
        benchmarks::Continuation::Function evaluator()
        {
            return [this](const Eigen::Ref<const Vec> &q, Eigen::Ref<Vec> value, Eigen::Ref<Mat> jacobian) {
                set_.error(q, workspace_, value, &jacobian);
            };
        }
        static benchmarks::ContinuationSettings settings(double step)
        {
            benchmarks::ContinuationSettings s;
            s.step = step;
            s.maxGap = 5.0 * step;
            return s;
        }

        std::shared_ptr<const model::ConfigurationSpace> space_;
        constraints::ConstraintSet set_;
        constraints::FunctionWorkspace workspace_;
        benchmarks::Continuation continuation_;
    };

    /** What one method did on one set of segments. */
    struct Outcome
    {
        std::vector<double> times;  // every projection of every pass (segment × run × pass), seconds
        double ipSum{0.0};
        std::size_t results{0}, successes{0};
        double dMin{std::numeric_limits<double>::infinity()}, dSum{0.0}, dMax{0.0};
        std::size_t dCount{0};
        std::vector<char> success;  // per segment (last run; every run gives the same answer)
        std::size_t verified{0};    // successful segments whose chain passes the reference (every piece traces)
        bool consistent{true};

        double tAvg() const
        {
            double s = 0.0;
            for (double t : times)
                s += t;
            return times.empty() ? 0.0 : s / times.size();
        }
        double tMax() const
        {
            return times.empty() ? 0.0 : *std::max_element(times.begin(), times.end());
        }
        double tMedian() const
        {
            if (times.empty())
                return 0.0;
            std::vector<double> t = times;
            std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
            return t[t.size() / 2];
        }
        double nip() const
        {
            return results ? ipSum / results : 0.0;
        }
        double successRate() const
        {
            return results ? static_cast<double>(successes) / results : 0.0;
        }
        std::size_t segmentSuccesses() const
        {
            return static_cast<std::size_t>(std::count(success.begin(), success.end(), 1));
        }
        std::size_t falsePositives() const
        {
            return segmentSuccesses() - verified;
        }
        double verifiedRate() const
        {
            const std::size_t s = segmentSuccesses();
            return s ? static_cast<double>(verified) / s : 1.0;
        }
        double dAvg() const
        {
            return dCount ? dSum / dCount : 0.0;
        }
        /** Fraction of the segments whose entry in `feasible` is set that were refused. */
        double falseNegative(const std::vector<char> &feasible) const
        {
            std::size_t n = 0, refused = 0;
            for (std::size_t i = 0; i < success.size(); ++i)
                if (feasible.empty() || feasible[i])
                {
                    ++n;
                    refused += !success[i];
                }
            return n ? static_cast<double>(refused) / n : 0.0;
        }
    };

    int gPasses = 3;  // timing passes (--passes); t_avg is the average over all of them

    Outcome run(projection::PathProjector &projector, const std::vector<Segment> &segments, int runs,
                Reference &reference)
    {
        Outcome o;
        projection::PathProjection result;
        const auto &space = projector.space();
        for (int p = 0; p < gPasses; ++p)
        {
            for (std::size_t k = 0; k < segments.size(); ++k)
            {
                const Segment &s = segments[k];
                bool last = false;
                for (int r = 0; r < runs; ++r)
                {
                    const auto t0 = Clock::now();
                    const bool ok = projector.project(s.q0, s.qe, result);
                    o.times.push_back(seconds(t0));
                    if ((r > 0 && ok != last) || (p > 0 && ok != static_cast<bool>(o.success[k])))
                        o.consistent = false;
                    last = ok;
                    if (p > 0)
                        continue;  // the statistics of the answers come from the first pass
                    ++o.results;
                    o.successes += ok;
                    const double n = static_cast<double>(result.points.size());
                    o.ipSum += std::max(0.0, ok ? n - 2.0 : n - 1.0);
                    for (std::size_t i = 1; i < result.points.size(); ++i)
                    {
                        const double d = space.distance(result.points[i - 1], result.points[i]);
                        o.dMin = std::min(o.dMin, d);
                        o.dMax = std::max(o.dMax, d);
                        o.dSum += d;
                        ++o.dCount;
                    }
                }
                if (p > 0)
                    continue;
                o.success.push_back(last);
                if (last && reference.verify(result.points))
                    ++o.verified;
            }
        }
        return o;
    }

    std::vector<projection::PathProjectorPtr> projectors(const std::shared_ptr<const model::ConfigurationSpace> &space,
                                                         const constraints::ConstraintSet &set, double K,
                                                         double maxPointsPerUnitLength = 20.0)
    {
        projection::ProjectorSettings settings;
        settings.lipschitz = K;
        settings.maxPointsPerUnitLength = maxPointsPerUnitLength;
        std::vector<projection::PathProjectorPtr> p;
        for (ProjectorType t : kMethods)
            p.push_back(projection::makeProjector(t, space, set, settings));
        return p;
    }

    /** One row per method; `scale` converts distances for display, `timeScale` times. */
    void printTable(const std::string &title, const Outcome (&o)[kMethodCount], double timeScale,
                    const std::string &timeUnit, double scale, const std::string &unit,
                    const std::vector<char> *feasible)
    {
        std::cout << "\n" << title << "\n"
                  << std::left << std::setw(12) << "method" << std::setw(22) << ("t_avg / t_max (" + timeUnit + ")")
                  << std::setw(9) << "t_med"
                  << std::setw(8) << "N_ip" << std::setw(30) << ("d_min / d_avg / d_max (" + unit + ")")
                  << std::setw(9) << "success" << std::setw(9) << "refused" << std::setw(10) << "verified"
                  << (feasible ? "false negative" : "") << "\n";
        for (int m = 0; m < kMethodCount; ++m)
        {
            const Outcome &r = o[m];
            const std::string d =
                r.dCount ? fmt(scale * r.dMin) + " / " + fmt(scale * r.dAvg()) + " / " + fmt(scale * r.dMax) : "-";
            const std::string verified =
                r.segmentSuccesses() ? fmt(r.verifiedRate()) + (r.falsePositives() ? "*" : "") : "-";
            std::cout << std::left << std::setw(12) << label(kMethods[m]) << std::setw(22)
                      << (fmt(timeScale * r.tAvg()) + " / " + fmt(timeScale * r.tMax())) << std::setw(9)
                      << fmt(timeScale * r.tMedian()) << std::setw(8)
                      << fmt(r.nip()) << std::setw(30) << d << std::setw(9) << fmt(r.successRate()) << std::setw(9)
                      << fmt(1.0 - r.successRate()) << std::setw(10) << verified;
            if (feasible)
                std::cout << (kMethods[m] == ProjectorType::Pointwise ? std::string("-")
                                                                       : fmt(r.falseNegative(*feasible)));
            std::cout << (r.consistent ? "" : "  (runs disagree)") << "\n";
        }
    }

    std::shared_ptr<model::ConfigurationSpace> box2(double lo, double hi)
    {
        auto s = std::make_shared<model::ConfigurationSpace>();
        s->addRealVector("xy", Eigen::Vector2d::Constant(lo), Eigen::Vector2d::Constant(hi));
        return s;
    }

    constraints::ConstraintSet single(const constraints::DifferentiableFunctionConstPtr &f)
    {
        constraints::ConstraintSet set;
        set.add(std::make_shared<constraints::Constraint>(f));
        return set;
    }

    /** A 2-D problem of Table 2.1: run every method, print, return the outcomes. */
    void quadratic(const std::string &title, const std::shared_ptr<model::ConfigurationSpace> &space,
                   const constraints::ConstraintSet &set, double K, const std::vector<Segment> &segments, int runs,
                   Outcome (&out)[kMethodCount])
    {
        Reference reference(space, set, 1e-3);
        auto p = projectors(space, set, K);
        for (int m = 0; m < kMethodCount; ++m)
            out[m] = run(*p[m], segments, runs, reference);
        printTable(title + ", " + std::to_string(segments.size()) + " segments x " + std::to_string(runs) + " runs",
                   out, 1e6, "us", 1e3, "mm", nullptr);
    }

    bool allRefused(const Outcome (&o)[kMethodCount])
    {
        for (int m = 0; m < kMethodCount; ++m)
            if (kMethods[m] != ProjectorType::Pointwise && o[m].successes != 0)
                return false;
        return true;
    }

    // ------------------------------------------------------------------ UR5
    struct Ur5
    {
        model::DeviceConstPtr device;
        std::shared_ptr<const model::ConfigurationSpace> space;
        constraints::ConstraintSet welding;
        int elbow{-1}, wrist2{-1};  // coordinates in q
    };

    Ur5 makeUr5()
    {
        Ur5 u;
        model::DeviceBuilder builder;
        builder.addUrdfModel("ur5", demos::modelDirectory() + "/ur5.urdf");
        const int gripper = builder.addFrame("ur5/gripper", "ur5/gripper_link", demos::ur5GripperPlacement());
        u.device = builder.build();
        u.space = std::shared_ptr<const model::ConfigurationSpace>(u.device, &u.device->configurationSpace());
        auto line = std::make_shared<constraints::RelativeTransformation>("gripper on line", u.device, -1, gripper);
        u.welding.add(
            std::make_shared<constraints::Constraint>(line, std::vector<bool>{false, true, true, true, true, true}));
        // The line through the gripper at the "ready" pose, tool pointing down (bench_projection).
        const Vec qRef = u.device->configuration({{"ur5/shoulder_lift_joint", -1.3},
                                                  {"ur5/elbow_joint", 2.0},
                                                  {"ur5/wrist_1_joint", -2.2708},
                                                  {"ur5/wrist_2_joint", -1.5708}});
        u.welding.rightHandSideFromConfiguration(qRef);
        u.elbow = u.device->joints()[u.device->jointIndex("ur5/elbow_joint")].iq;
        u.wrist2 = u.device->joints()[u.device->jointIndex("ur5/wrist_2_joint")].iq;
        return u;
    }

    /** A random configuration (joints uniform in [-π, π]) projected onto the line. */
    bool randomOnLine(const Ur5 &u, constraints::NewtonRaphsonSolver &solver, ompl::RNG &rng, Vec &q)
    {
        q.resize(u.space->nq());
        for (int i = 0; i < q.size(); ++i)
            q[i] = rng.uniformReal(-M_PI, M_PI);
        return solver.solve(q) == constraints::SolverStatus::Success && u.space->satisfiesBounds(q) &&
               solver.sigma(q) > 0.02;
    }

    /** Set (A): trace the constraint curve from a random configuration until the elbow changes
        sign; the segment joins the point s₁ before the crossing to the point s₂ after it. */
    bool traceAcrossElbow(const Ur5 &u, constraints::NewtonRaphsonSolver &solver, double K, ompl::RNG &rng,
                          Segment &segment)
    {
        Vec q;
        if (!randomOnLine(u, solver, rng, q))
            return false;
        const double s1 = rng.uniformReal(0.1, 1.2), s2 = rng.uniformReal(0.1, 1.2);
        const int nv = u.space->nv(), m = u.welding.rows();
        Mat J(m, nv);
        Vec e(m), t(nv), tn(nv), qn(u.space->nq());
        Eigen::HouseholderQR<Mat> qr(nv, m);
        std::vector<Vec> trace{q};
        std::vector<double> arc{0.0};
        int crossing = -1;
        const double direction = rng.uniform01() < 0.5 ? -1.0 : 1.0;
        for (int step = 0; step < 20000; ++step)
        {
            const double sigma = solver.sigma(q);
            if (!(sigma > 1e-3) || solver.rank() != m)
                return false;  // too close to a singular point to trace safely
            // The tangent: the last column of Q in Jᵀ = QR spans the null space of J (rank m = nv − 1).
            Eigen::Ref<Mat> Jr(J);
            u.welding.error(q, solver.workspace(), e, &Jr);
            qr.compute(J.transpose());
            tn = qr.householderQ() * Vec::Unit(nv, nv - 1);
            if (step == 0)
                tn *= direction;
            else if (tn.dot(t) < 0.0)
                tn = -tn;
            t = tn;
            double h = std::min(0.005, 0.5 * sigma / K);
            bool ok = false;
            for (int tries = 0; tries < 8 && !ok; ++tries, h *= 0.5)
            {
                qn = q + h * t;
                ok = solver.solve(qn) == constraints::SolverStatus::Success && u.space->satisfiesBounds(qn) &&
                     K * u.space->distance(q, qn) < sigma;
            }
            if (!ok)
                return false;
            arc.push_back(arc.back() + u.space->distance(q, qn));
            if (crossing < 0 && (qn[u.elbow] > 0.0) != (q[u.elbow] > 0.0))
                crossing = static_cast<int>(trace.size());
            trace.push_back(qn);
            q = qn;
            if (crossing >= 0 && arc.back() - arc[crossing] >= s2)
                break;
        }
        if (crossing < 0 || arc.back() - arc[crossing] < s2 || arc[crossing] < 0.1)
            return false;
        int start = crossing;
        while (start > 0 && arc[crossing] - arc[start] < s1)
            --start;
        segment.q0 = trace[start];
        segment.qe = trace.back();
        return true;
    }

    /** (B): pairs at most this far apart (rad), so that their straight segment stays near the
        constraint curve for a dense continuation to follow it. */
    constexpr double kMaxPairChord = 3.0;

    double averageChord(const model::ConfigurationSpace &space, const std::vector<Segment> &segments)
    {
        double c = 0.0;
        for (const auto &s : segments)
            c += space.distance(s.q0, s.qe);
        return segments.empty() ? 0.0 : c / segments.size();
    }
}  // namespace

int main(int argc, char **argv)
{
    int runs = 10;
    std::size_t wanted = 200, wantedPairs = 60;
    unsigned long seed = 7;
    for (int i = 1; i < argc; ++i)
    {
        if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--segments") && i + 1 < argc)
            wanted = std::max(1ul, std::strtoul(argv[++i], nullptr, 10));
        else if (!std::strcmp(argv[i], "--passes") && i + 1 < argc)
            gPasses = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--pairs") && i + 1 < argc)
            wantedPairs = std::max(1ul, std::strtoul(argv[++i], nullptr, 10));
        else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
            seed = std::strtoul(argv[++i], nullptr, 10);
        else
        {
            std::cerr << "usage: " << argv[0] << " [--runs N] [--passes N] [--segments N] [--pairs N] [--seed S]\n";
            return 2;
        }
    }
    const auto wallStart = Clock::now();
    std::ostringstream json;
    json << std::setprecision(4) << "{";

    // ---------------------------------------------------------------- Table 2.1
    const double circleK = 2.0 * std::sqrt(2.0);
    auto circleSet = single(std::make_shared<constraints::VectorFunction>(
        "circle", 2, 1, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x.squaredNorm() - 1.0; },
        [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) { J = 2.0 * x.transpose(); }, circleK));
    std::vector<Segment> circle;
    for (int k = 0; k < 20; ++k)
    {
        const double theta = M_PI / 2.0 + k * M_PI / 40.0;
        circle.push_back({Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(std::cos(theta), std::sin(theta))});
    }
    Outcome circleOut[kMethodCount];
    quadratic("Circle x^2 + y^2 = 1 on [-1,1]^2, K = 2 sqrt 2: (1,0) -> (cos t, sin t), t in [pi/2, pi)",
              box2(-1.0, 1.0), circleSet, circleK, circle, runs, circleOut);

    auto parabolaSet = single(std::make_shared<constraints::VectorFunction>(
        "parabola", 2, 1, [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[1] * x[1] - 1.0; },
        [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) {
            J(0, 0) = 0.0;
            J(0, 1) = 2.0 * x[1];
        },
        2.0));
    std::vector<Segment> parabola;
    for (int k = 0; k <= 20; ++k)
        parabola.push_back({Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.1 * k, -1.0)});
    Outcome parabolaOut[kMethodCount];
    quadratic("Parabola y^2 = 1 on [-2,2]^2, K = 2: (0,1) -> (tau,-1), tau = 0, 0.1, ..., 2", box2(-2.0, 2.0),
              parabolaSet, 2.0, parabola, runs, parabolaOut);
    const bool parabolaAllDetected = allRefused(parabolaOut);
    std::cout << "every continuous method refused every Parabola segment: " << (parabolaAllDetected ? "yes" : "NO")
              << "; Pointwise 'succeeded' (with a jump y = 1 -> y = -1) on " << parabolaOut[0].segmentSuccesses()
              << " of " << parabola.size()
              << " and failed on the others, where a sample falls exactly on the singular line y = 0\n";

    const double c = 0.04;
    auto hyperbolaSet = single(std::make_shared<constraints::VectorFunction>(
        "hyperbola", 2, 1,
        [c](const Eigen::Ref<const Vec> &x, Eigen::Ref<Vec> v) { v[0] = x[0] * x[0] - x[1] * x[1] - c; },
        [](const Eigen::Ref<const Vec> &x, Eigen::Ref<Mat> J) {
            J(0, 0) = 2.0 * x[0];
            J(0, 1) = -2.0 * x[1];
        },
        2.0));
    std::vector<Segment> hyperbola;
    for (int k = 0; k <= 20; ++k)
    {
        const double y0 = -1.5 + 0.15 * k;
        hyperbola.push_back({Eigen::Vector2d(-std::sqrt(y0 * y0 + c), y0), Eigen::Vector2d(std::sqrt(c), 0.0)});
    }
    Outcome hyperbolaOut[kMethodCount];
    quadratic("Hyperbola x^2 - y^2 = 0.04 on [-2,2]^2, K = 2: left branch (-sqrt(y0^2+c), y0) -> right vertex (0.2, 0)",
              box2(-2.0, 2.0), hyperbolaSet, 2.0, hyperbola, runs, hyperbolaOut);
    const bool hyperbolaAllDetected = allRefused(hyperbolaOut);
    std::cout << "every continuous method refused every Hyperbola segment: " << (hyperbolaAllDetected ? "yes" : "NO");
    for (int m = 1; m < kMethodCount; ++m)
        std::cout << "; " << label(kMethods[m]) << " false positives " << hyperbolaOut[m].falsePositives() << "/"
                  << hyperbola.size();
    std::cout << "\n";

    const std::pair<const char *, const Outcome *> quadratics[] = {
        {"circle", circleOut}, {"parabola", parabolaOut}, {"hyperbola", hyperbolaOut}};
    for (const auto &q : quadratics)
        for (int m = 0; m < kMethodCount; ++m)
        {
            const std::string k = std::string(q.first) + "_" + key(kMethods[m]);
            const Outcome &o = q.second[m];
            json << "\"" << k << "_us\": " << 1e6 * o.tAvg() << ", \"" << k << "_max_us\": " << 1e6 * o.tMax()
                 << ", \"" << k << "_median_us\": " << 1e6 * o.tMedian()
                 << ", \"" << k << "_nip\": " << o.nip() << ", \"" << k << "_success\": " << o.successRate() << ", \""
                 << k << "_false_positives\": " << o.falsePositives() << ", ";
        }
    json << "\"parabola_all_detected\": " << (parabolaAllDetected ? "true" : "false")
         << ", \"hyperbola_all_detected\": " << (hyperbolaAllDetected ? "true" : "false") << ", ";

    // ---------------------------------------------------------------- Table 2.2
    const Ur5 u = makeUr5();
    constraints::NewtonRaphsonSolver solver(u.space, u.welding);
    const double K = solver.lipschitzConstant();
    ompl::RNG rng(seed);
    // The projectors certify with the constraints' own segment constants (Appendix A with the
    // joint distances at each IP, the directional bound): K below is the box-wide constant, for
    // the report and the trace only.
    auto p = projectors(u.space, u.welding, -1.0);
    auto p40 = projectors(u.space, u.welding, -1.0, 40.0);
    Reference reference(u.space, u.welding, 5e-3);
    std::cout << "\nUR5 welding line: box-wide K = " << K
              << " (Appendix A); the projectors use the segment constants, seed " << seed << "\n";

    const std::vector<char> all;  // empty: count every segment

    // (A) traced branch switches.
    auto t0 = Clock::now();
    std::vector<Segment> traced;
    for (std::size_t attempts = 0; traced.size() < wanted && attempts < 50 * wanted; ++attempts)
    {
        Segment s;
        if (traceAcrossElbow(u, solver, K, rng, s))
            traced.push_back(s);
    }
    std::size_t tracedStraight = 0;
    for (const auto &s : traced)
        tracedStraight += reference.trace(s.q0, s.qe) == benchmarks::Continuation::Outcome::Reached;
    const double tracedSeconds = seconds(t0);
    Outcome A[kMethodCount], A40[2];
    for (int m = 0; m < kMethodCount; ++m)
        A[m] = run(*p[m], traced, runs, reference);
    for (int m = 1; m <= 2; ++m)
        A40[m - 1] = run(*p40[m], traced, runs, reference);
    printTable("(A) UR5, " + std::to_string(traced.size()) +
                   " segments across the elbow branches with a traced continuous path (chord " +
                   fmt(averageChord(*u.space, traced)) + " rad on average) x " + std::to_string(runs) + " runs",
               A, 1e3, "ms", 1.0, "rad", &all);
    std::cout << "dense continuation of the straight segment reaches its end on " << tracedStraight << " / "
              << traced.size() << " (generation " << fmt(tracedSeconds) << " s)\n";

    // (B) random pairs across the elbow branches, kept when the dense continuation of their straight
    // segment reaches the goal (a continuous constrained path exists; no projector is involved).
    t0 = Clock::now();
    std::vector<Segment> pairs;
    std::size_t candidates = 0, reached = 0, elsewhere = 0, failed = 0;
    {
        std::vector<Vec> pool;
        Vec q;
        while (pairs.size() < wantedPairs && candidates < 30 * wantedPairs)
        {
            if (!randomOnLine(u, solver, rng, q))
                continue;
            auto partner = std::find_if(pool.begin(), pool.end(), [&](const Vec &o) {
                return (o[u.elbow] > 0.0) != (q[u.elbow] > 0.0) && std::abs(o[u.wrist2] - q[u.wrist2]) < 0.1 &&
                       u.space->distance(o, q) <= kMaxPairChord;
            });
            if (partner == pool.end())
            {
                pool.push_back(q);
                continue;
            }
            ++candidates;
            const auto outcome = reference.trace(*partner, q);
            reached += outcome == benchmarks::Continuation::Outcome::Reached;
            elsewhere += outcome == benchmarks::Continuation::Outcome::Elsewhere;
            failed += outcome == benchmarks::Continuation::Outcome::Failed;
            if (outcome == benchmarks::Continuation::Outcome::Reached)
                pairs.push_back({*partner, q});
            pool.erase(partner);
        }
    }
    const double pairsSeconds = seconds(t0);
    Outcome B[kMethodCount], B40[2];
    for (int m = 0; m < kMethodCount; ++m)
        B[m] = run(*p[m], pairs, runs, reference);
    for (int m = 1; m <= 2; ++m)
        B40[m - 1] = run(*p40[m], pairs, runs, reference);
    printTable("(B) UR5, random pairs across the elbow: " + std::to_string(pairs.size()) + " feasible of " +
                   std::to_string(candidates) + " candidates (chord " + fmt(averageChord(*u.space, pairs)) +
                   " rad on average) x " + std::to_string(runs) + " runs",
               B, 1e3, "ms", 1.0, "rad", &all);
    std::cout << "candidates: continuation of the straight segment reached the goal " << reached
              << ", ended elsewhere (another branch) " << elsewhere << ", could not be continued " << failed
              << " (generation " << fmt(pairsSeconds) << " s); false negative = refusal of a feasible pair\n";

    // (C) wrist flips: no continuous path.
    std::vector<Segment> flips;
    {
        Vec a, b;
        while (flips.size() < 20)
            if (randomOnLine(u, solver, rng, a) && randomOnLine(u, solver, rng, b) &&
                std::abs(std::abs(a[u.wrist2] - b[u.wrist2]) - M_PI) < 0.1)
                flips.push_back({a, b});
    }
    Outcome C[kMethodCount];
    for (int m = 0; m < kMethodCount; ++m)
        C[m] = run(*p[m], flips, runs, reference);
    printTable("(C) UR5, " + std::to_string(flips.size()) + " wrist-flip pairs (no continuous path) x " +
                   std::to_string(runs) + " runs",
               C, 1e3, "ms", 1.0, "rad", nullptr);
    const bool flipAllDetected = allRefused(C);
    std::cout << "every continuous method refused every wrist flip: " << (flipAllDetected ? "yes" : "NO") << "\n";

    std::cout << "\nSensitivity to N_max (false negatives; t_avg ms):\n";
    for (int m = 1; m <= 2; ++m)
        std::cout << "  " << std::left << std::setw(12) << label(kMethods[m]) << "(A) N_max 20: "
                  << fmt(A[m].falseNegative(all)) << " (" << fmt(1e3 * A[m].tAvg()) << ")  N_max 40: "
                  << fmt(A40[m - 1].falseNegative(all)) << " (" << fmt(1e3 * A40[m - 1].tAvg())
                  << ")   (B) N_max 20: " << fmt(B[m].falseNegative(all)) << " (" << fmt(1e3 * B[m].tAvg())
                  << ")  N_max 40: " << fmt(B40[m - 1].falseNegative(all)) << " (" << fmt(1e3 * B40[m - 1].tAvg())
                  << ")\n";

    for (int m = 0; m < kMethodCount; ++m)
    {
        const std::string k = key(kMethods[m]);
        json << "\"ur5_" << k << "_ms\": " << 1e3 * A[m].tAvg() << ", \"ur5_" << k
             << "_max_ms\": " << 1e3 * A[m].tMax() << ", \"ur5_" << k << "_median_ms\": " << 1e3 * A[m].tMedian()
             << ", \"ur5_" << k << "_nip\": " << A[m].nip() << ", \"ur5_" << k
             << "_false_positives\": " << A[m].falsePositives();
        if (kMethods[m] != ProjectorType::Pointwise)
            json << ", \"ur5_" << k << "_false_negative\": " << A[m].falseNegative(all);
        json << ", ";
    }
    json << "\"ur5_segments\": " << traced.size() << ", ";
    for (int m = 0; m < kMethodCount; ++m)
    {
        const std::string k = key(kMethods[m]);
        json << "\"ur5_random_" << k << "_ms\": " << 1e3 * B[m].tAvg() << ", \"ur5_random_" << k
             << "_false_positives\": " << B[m].falsePositives();
        if (kMethods[m] != ProjectorType::Pointwise)
            json << ", \"ur5_random_" << k << "_false_refusals\": " << B[m].falseNegative(all);
        json << ", ";
    }
    json << "\"ur5_random_segments\": " << pairs.size() << ", \"ur5_random_candidates\": " << candidates
         << ", \"ur5_random_continuation_elsewhere\": " << elsewhere << ", \"ur5_random_continuation_failed\": " << failed
         << ", \"ur5_straight_continuation_reached\": " << tracedStraight << ", ";
    for (int m = 1; m <= 2; ++m)
        json << "\"ur5_" << key(kMethods[m]) << "_nmax40_false_negative\": " << A40[m - 1].falseNegative(all)
             << ", \"ur5_random_" << key(kMethods[m]) << "_nmax40_false_negative\": "
             << B40[m - 1].falseNegative(all)
             << ", ";
    for (int m = 0; m < kMethodCount; ++m)
        json << "\"ur5_flip_" << key(kMethods[m]) << "_refused\": " << 1.0 - C[m].successRate() << ", ";
    json << "\"ur5_flip_all_detected\": " << (flipAllDetected ? "true" : "false") << ", \"ur5_K\": " << K
         << ", \"runs\": " << runs << ", \"passes\": " << gPasses << ", \"seed\": " << seed << ", \"seconds\": " << seconds(wallStart) << "}";
    std::cout << "\n" << json.str() << std::endl;
    return 0;
}
