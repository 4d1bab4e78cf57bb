#include "ompl_manip/planners/ManipulationPathOptimizer.h"

#include "ompl_manip/graph/GraphStateSpace.h"
#include "ompl_manip/planners/ManipulationPathGeometric.h"

#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_manip
{
    namespace planners
    {
        namespace
        {
            /* A segment of the path being optimized. `segment` is what will be emitted; `checked` says
               whether its curve is the one a walk certified (the input's segments, and pieces of them
               whose generating first IP, hence their leaf and chords, did not change). */
            struct Piece
            {
                ManipulationSegment segment;
                bool checked{true};

                std::size_t size() const
                {
                    return segment.points.size();
                }
                /** The i-th IP in traversal order. */
                const Eigen::VectorXd &at(std::size_t i) const
                {
                    const std::size_t n = segment.points.size();
                    return segment.points[segment.reversed ? n - 1 - i : i];
                }
            };

            double chainLength(const model::ConfigurationSpace &cs, const std::vector<Eigen::VectorXd> &points)
            {
                double l = 0.0;
                for (std::size_t i = 1; i < points.size(); ++i)
                    l += cs.distance(points[i - 1], points[i]);
                return l;
            }
        }  // namespace

        namespace
        {
            /** Relative shortening below which a candidate motion is not worth a change. */
            constexpr double minimumGain = 1e-3;
            /** Relative shortening of the whole path that resets the stall count. */
            constexpr double progressGain = 1e-2;
        }  // namespace

        struct ManipulationPathOptimizer::Impl
        {
            ompl::base::SpaceInformationPtr si;
            graph::GraphStateSpacePtr space;
            const graph::ConstraintGraph *graph{nullptr};
            const model::ConfigurationSpace *cs{nullptr};
            model::PathWalker walker;
            ompl::base::State *scratch{nullptr};
            double tolerance{1e-4};

            // During optimize():
            graph::GraphStateSpace::WorkspacePool::Handle *ws{nullptr};
            const ompl::base::PlannerTerminationCondition *ptc{nullptr};
            std::vector<int> touched;  // transitions whose projector got our interrupt
            PathOptimizationStatistics *stats{nullptr};

            Impl(const ompl::base::SpaceInformationPtr &s, graph::GraphStateSpacePtr gs)
              : si(s), space(std::move(gs)), graph(&space->graph()), cs(&space->configurationSpace()), walker(*cs)
            {
                scratch = si->allocState();
                tolerance = space->solverSettings().tolerance;
            }
            ~Impl()
            {
                si->freeState(scratch);
            }

            bool interrupted() const
            {
                return ptc && (*ptc)();
            }

            graph::TransitionProjector &projector(int transition)
            {
                graph::TransitionProjector &tp = space->transitionProjector(**ws, transition);
                if (std::find(touched.begin(), touched.end(), transition) == touched.end())
                {
                    touched.push_back(transition);
                    tp.setInterrupt([this]() { return interrupted(); });
                }
                return tp;
            }

            void releaseProjectors()
            {
                // The projectors belong to the space's workspace pool: no interrupt of ours stays behind.
                for (int t : touched)
                    space->transitionProjector(**ws, t).setInterrupt({});
                touched.clear();
            }

            bool isValid(const Eigen::Ref<const Eigen::VectorXd> &q)
            {
                space->configuration(scratch) = q;
                return si->isValid(scratch);
            }

            model::WalkSettings walkSettings() const
            {
                model::WalkSettings w;
                w.step = si->getStateValidityCheckingResolution() * space->getMaximumExtent();
                return w;
            }

            /** The planners' walk of a segment (IPs in generation order, leaf from the first): continuous,
                on the constraints, collision-free, all or nothing. */
            bool certify(int transition, const std::vector<Eigen::VectorXd> &points)
            {
                if (points.size() < 2)
                    return false;
                graph::TransitionProjector &tp = projector(transition);
                tp.setLeafFrom(points.front());
                const bool ok = walker
                                    .walk(points, tp.pathProjector().validatingCurve(points),
                                          [this](const Eigen::Ref<const Eigen::VectorXd> &q) { return isValid(q); },
                                          model::WalkOrder::Bisection, walkSettings(), [this]() { return interrupted(); })
                                    .valid();
                if (!ok && stats)
                    ++stats->rejectedWalks;
                return ok;
            }

            bool certify(Piece &p)
            {
                if (p.checked)
                    return true;
                p.checked = certify(p.segment.transition, p.segment.points);
                return p.checked;
            }

            Piece makePiece(int transition, std::vector<Eigen::VectorXd> points, bool reversed, bool checked)
            {
                Piece p;
                p.segment.transition = transition;
                p.segment.name = graph->transition(transition).name;
                p.segment.points = std::move(points);
                p.segment.reversed = reversed;
                p.segment.leaf = graph->leafOf(transition, p.segment.points.front(), (**ws).functions);
                p.checked = checked;
                return p;
            }

            /** IPs [from, to] (traversal order) of a piece, as a piece of its own: same orientation; its
                curve is unchanged (checked) iff its generating first IP is the piece's. */
            Piece subPiece(const Piece &p, std::size_t from, std::size_t to)
            {
                const std::size_t n = p.size();
                const std::size_t g0 = p.segment.reversed ? n - 1 - to : from;
                const std::size_t g1 = p.segment.reversed ? n - 1 - from : to;
                std::vector<Eigen::VectorXd> pts(p.segment.points.begin() + static_cast<std::ptrdiff_t>(g0),
                                                 p.segment.points.begin() + static_cast<std::ptrdiff_t>(g1 + 1));
                if (g0 == 0)
                {
                    Piece q = p;
                    q.segment.points = std::move(pts);
                    return q;
                }
                return makePiece(p.segment.transition, std::move(pts), p.segment.reversed, false);
            }

            /** Whether the configuration between pieces k and k+1 (the last IP of k) is a way-point
                configuration (pre-grasp, pre-placement, …): in a way-point state that one of the two
                transitions leaves or enters. A shortcut may end there but not pass it. */
            bool waypointJunction(const std::vector<Piece> &pieces, std::size_t k)
            {
                if (k + 1 >= pieces.size())
                    return false;
                const Eigen::VectorXd &q = pieces[k].at(pieces[k].size() - 1);
                for (std::size_t p : {k, k + 1})
                {
                    const auto &T = graph->transition(pieces[p].segment.transition);
                    for (int state : {T.origin, T.destination})
                        if (graph->state(state).waypoint && graph->contains(state, q, (**ws).functions, tolerance))
                            return true;
                }
                return false;
            }

            /** Whether the configuration between pieces k and k+1 is a junction of a way-point chain:
                in a way-point state W that both transitions enter or leave (pre-grasp between the
                approach and the grasp). A shortcut never passes one. A way-point configuration that
                only one side touches (an extension towards a pre-placement that went back into the
                grasp state instead of placing) is a detour, not a chain, and may be cut out. */
            bool chainJunction(const std::vector<Piece> &pieces, std::size_t k)
            {
                if (k + 1 >= pieces.size())
                    return false;
                const Eigen::VectorXd &q = pieces[k].at(pieces[k].size() - 1);
                const auto &A = graph->transition(pieces[k].segment.transition);
                const auto &B = graph->transition(pieces[k + 1].segment.transition);
                for (int W : {A.origin, A.destination})
                    if (graph->state(W).waypoint && (B.origin == W || B.destination == W) &&
                        graph->contains(W, q, (**ws).functions, tolerance))
                        return true;
                return false;
            }

            /** The chain junctions of the input path: they stay junctions (a later change may replace
                a segment next to one by a loop, after which chainJunction() alone would not see it). */
            std::vector<Eigen::VectorXd> junctions;
            bool isChainJunction(const Eigen::VectorXd &q) const
            {
                for (const auto &j : junctions)
                    if (j == q)
                        return true;
                return false;
            }

            /** Merge consecutive pieces of one transition on one leaf (each merge certified). */
            void mergePass(std::vector<Piece> &pieces)
            {
                for (std::size_t k = 0; k + 1 < pieces.size() && !interrupted();)
                {
                    Piece &a = pieces[k];
                    const Piece &b = pieces[k + 1];
                    const int t = a.segment.transition;
                    const auto &T = graph->transition(t);
                    if (t != b.segment.transition || T.destination != T.origin || waypointJunction(pieces, k) ||
                        !graph->sameLeaf(t, a.at(0), b.at(b.size() - 1), (**ws).functions, tolerance))
                    {
                        ++k;
                        continue;
                    }
                    // Traversal order, then the orientation of the first piece when both share it.
                    std::vector<Eigen::VectorXd> traversal;
                    for (std::size_t i = 0; i < a.size(); ++i)
                        traversal.push_back(a.at(i));
                    for (std::size_t i = 1; i < b.size(); ++i)
                        traversal.push_back(b.at(i));
                    const bool reversed = a.segment.reversed && b.segment.reversed;
                    if (reversed)
                        std::reverse(traversal.begin(), traversal.end());
                    Piece merged = makePiece(t, std::move(traversal), reversed, false);
                    if (certify(merged))
                    {
                        pieces[k] = std::move(merged);
                        pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(k + 1));
                        if (stats)
                            ++stats->merges;
                    }
                    else
                        ++k;
                }
            }

            /** The earliest IP (piece, index in traversal order) from which every IP up to the first of
                piece j lies in T_j's state on T_j's leaf through that first IP, with no way-point
                configuration strictly between. */
            std::pair<std::size_t, std::size_t> runStart(const std::vector<Piece> &pieces, std::size_t j)
            {
                const int t = pieces[j].segment.transition;
                const auto &T = graph->transition(t);
                const Eigen::VectorXd &ref = pieces[j].at(0);
                auto &fws = (**ws).functions;
                std::pair<std::size_t, std::size_t> start{j, 0};
                for (std::size_t i = j; i-- > 0;)
                {
                    // The first IP of piece i+1 is the last of piece i; it is in the run. A way-point
                    // configuration may be an end of the shortcut but not inside it.
                    if (isChainJunction(pieces[i].at(pieces[i].size() - 1)))
                        return start;
                    for (std::size_t m = pieces[i].size() - 1; m-- > 0;)
                    {
                        const Eigen::VectorXd &q = pieces[i].at(m);
                        if (!graph->contains(T.state, q, fws, tolerance) || !graph->sameLeaf(t, ref, q, fws, tolerance))
                            return start;
                        start = {i, m};
                    }
                }
                return start;
            }
        };

        ManipulationPathOptimizer::ManipulationPathOptimizer(const ompl::base::SpaceInformationPtr &si)
        {
            auto space = si ? std::dynamic_pointer_cast<graph::GraphStateSpace>(si->getStateSpace()) : nullptr;
            if (!space)
                throw std::invalid_argument("ManipulationPathOptimizer: the space information is not on a GraphStateSpace");
            impl_ = std::make_unique<Impl>(si, std::move(space));
        }

        ManipulationPathOptimizer::~ManipulationPathOptimizer() = default;

        ManipulationPath ManipulationPathOptimizer::optimize(const ManipulationPath &path, double seconds,
                                                             PathOptimizationStatistics *statistics)
        {
            return optimize(path, ompl::base::timedPlannerTerminationCondition(seconds), statistics);
        }

        ManipulationPath ManipulationPathOptimizer::optimize(const ManipulationPath &path,
                                                             const ompl::base::PlannerTerminationCondition &ptc,
                                                             PathOptimizationStatistics *statistics)
        {
            Impl &I = *impl_;
            if (path.space() != I.space)
                throw std::invalid_argument("ManipulationPathOptimizer::optimize: the path is not on the optimizer's "
                                            "GraphStateSpace '" + I.space->getName() + "'");
            const auto started = ompl::time::now();
            PathOptimizationStatistics local;
            PathOptimizationStatistics &stats = statistics ? *statistics : local;
            stats = PathOptimizationStatistics();
            const auto &cs = *I.cs;
            stats.inputLength = path.length();
            stats.inputSegments = path.segments().size();

            // The segments as pieces, without repeated IPs (the first of equal ones is kept, so that the
            // generating first IP, and with it every chord's curve, stays); a loop that goes nowhere is
            // dropped, a transition to another state that goes nowhere (a change of state in place) kept.
            std::vector<Piece> pieces;
            bool known = !path.segments().empty();
            for (const auto &s : path.segments())
            {
                if (s.transition < 0 || s.transition >= static_cast<int>(I.graph->transitionCount()) ||
                    s.points.size() < 2)
                {
                    known = false;
                    break;
                }
                Piece p{s, true};
                auto &P = p.segment.points;
                P.erase(std::unique(P.begin(), P.end(),
                                    [&](const Eigen::VectorXd &x, const Eigen::VectorXd &y) { return cs.distance(x, y) == 0.0; }),
                        P.end());
                const auto &T = I.graph->transition(s.transition);
                if (P.size() < 2 && T.origin == T.destination)
                    continue;
                if (P.size() < 2)
                    P.push_back(P.front());
                pieces.push_back(std::move(p));
            }
            if (!known || pieces.empty())
            {
                // A single-point path, or segments this optimizer does not know: nothing to shorten.
                stats.outputLength = stats.inputLength;
                stats.outputSegments = stats.inputSegments;
                return path;
            }

            auto ws = I.space->workspace();
            I.ws = &ws;
            I.ptc = &ptc;
            I.stats = &stats;
            struct Release
            {
                Impl &impl;
                ~Release()
                {
                    impl.releaseProjectors();
                    impl.ws = nullptr;
                    impl.ptc = nullptr;
                    impl.stats = nullptr;
                }
            } release{I};

            // The chains the path traverses: maximal runs of segments k … m joined at chain junctions.
            // A chain that leads from one state to another (free → grasp: the motion before it lies in
            // another state than the one after) keeps every junction; one that comes back to the state
            // it left (an approach to a pre-grasp from the free state, then back to the free state) is a
            // detour, which a shortcut on that state's leaf may remove whole.
            I.junctions.clear();
            {
                const std::size_t n = pieces.size();
                std::vector<bool> flagged(n, false);
                for (std::size_t k = 0; k + 1 < n; ++k)
                    flagged[k] = I.chainJunction(pieces, k);
                for (std::size_t k = 0; k + 1 < n;)
                {
                    if (!flagged[k])
                    {
                        ++k;
                        continue;
                    }
                    std::size_t m = k;
                    while (m + 1 < n && flagged[m])
                        ++m;  // segments k … m, junctions k … m-1
                    const auto stateOf = [&](std::size_t piece) {
                        return I.graph->transition(pieces[piece].segment.transition).state;
                    };
                    const int before = k > 0 ? stateOf(k - 1) : stateOf(k);
                    const int after = m + 1 < n ? stateOf(m + 1) : stateOf(m);
                    if (before != after)
                        for (std::size_t j = k; j < m; ++j)
                            I.junctions.push_back(pieces[j].at(pieces[j].size() - 1));
                    k = m;
                }
            }
            I.mergePass(pieces);

            // The IPs in traversal order: (piece, index); the first IP of a piece after the first is the
            // last of the previous one and is listed once, as the last of the previous piece.
            std::vector<std::pair<std::size_t, std::size_t>> ips;
            std::vector<std::pair<std::size_t, std::size_t>> starts;  // runStart per piece (lazily)
            std::vector<bool> startKnown;
            auto index = [&]() {
                ips.clear();
                for (std::size_t k = 0; k < pieces.size(); ++k)
                    for (std::size_t m = (k == 0 ? 0 : 1); m < pieces[k].size(); ++m)
                        ips.emplace_back(k, m);
                starts.assign(pieces.size(), {0, 0});
                startKnown.assign(pieces.size(), false);
            };
            auto flat = [&](std::size_t piece, std::size_t m) {
                // Position of (piece, m) in ips (m = 0 of a later piece is the previous piece's last IP).
                std::size_t pos = 0;
                for (std::size_t k = 0; k < piece; ++k)
                    pos += pieces[k].size() - (k == 0 ? 0 : 1);
                return piece == 0 ? m : pos + m - 1;
            };
            index();

            // One attempt: the IPs from `from` to `to` (positions in ips) replaced by a motion along the
            // transition of to's piece, moving all components (partial = false) or a random subset.
            auto attempt = [&](std::size_t from, std::size_t to, bool partial) -> bool {
                ++stats.attempts;
                const auto [j, beta] = ips[to];
                const auto [i, alpha] = ips[from];
                const int t = pieces[j].segment.transition;
                const auto &T = I.graph->transition(t);
                const Eigen::VectorXd a = pieces[i].at(alpha);
                const Eigen::VectorXd b = pieces[j].at(beta);
                if (!I.graph->contains(T.origin, a, ws->functions, I.tolerance))
                    return false;
                // The IPs now between a and b, in order, and their length.
                std::vector<Eigen::VectorXd> between;
                for (std::size_t p = from + 1; p < to; ++p)
                    between.push_back(pieces[ips[p].first].at(ips[p].second));
                double oldLength = 0.0;
                {
                    const Eigen::VectorXd *prev = &a;
                    for (const auto &q : between)
                    {
                        oldLength += cs.distance(*prev, q);
                        prev = &q;
                    }
                    oldLength += cs.distance(*prev, b);
                }
                graph::TransitionProjector &tp = I.projector(t);
                tp.setLeafFrom(a);
                std::vector<Eigen::VectorXd> points{a};
                projection::PathProjection r;
                if (!partial)
                {
                    if (!tp.projectPath(a, b, r) || r.points.size() < 2)
                        return false;
                    points = std::move(r.points);
                }
                else
                {
                    // Components that move between a and b; a random proper subset of them goes straight.
                    std::vector<int> moving;
                    const auto &components = cs.components();
                    for (std::size_t c = 0; c < components.size(); ++c)
                        if (components[c].nv > 0 && !a.segment(components[c].iq, components[c].nq)
                                                          .isApprox(b.segment(components[c].iq, components[c].nq), 1e-12))
                            moving.push_back(static_cast<int>(c));
                    if (moving.size() < 2 || between.empty())
                        return false;
                    std::vector<int> chosen;
                    while (chosen.empty() || chosen.size() == moving.size())
                    {
                        chosen.clear();
                        for (int c : moving)
                            if (rng_.uniformBool())
                                chosen.push_back(c);
                    }
                    // Targets: at most 16 of the IPs between, evenly spaced, then b.
                    const std::size_t stride = std::max<std::size_t>(1, (between.size() + 15) / 16);
                    double walked = 0.0;
                    Eigen::VectorXd straight(cs.nq()), target(cs.nq());
                    const Eigen::VectorXd *prev = &a;
                    for (std::size_t k = 0; k < between.size(); ++k)
                    {
                        walked += cs.distance(*prev, between[k]);
                        prev = &between[k];
                        if ((k + 1) % stride != 0)
                            continue;
                        cs.interpolate(a, b, oldLength > 0.0 ? walked / oldLength : 0.0, straight);
                        target = between[k];
                        for (int c : chosen)
                            target.segment(components[c].iq, components[c].nq) =
                                straight.segment(components[c].iq, components[c].nq);
                        if (!tp.projectPath(points.back(), target, r) || r.points.size() < 2)
                            return false;
                        points.insert(points.end(), r.points.begin() + 1, r.points.end());
                    }
                    const Eigen::VectorXd last = points.back();
                    if (!tp.projectPath(last, b, r) || r.points.size() < 2)
                        return false;
                    points.insert(points.end(), r.points.begin() + 1, r.points.end());
                }
                if (cs.distance(points.back(), b) > 1e-6)
                    return false;
                points.back() = b;
                // A change must be worth its certification: at least 0.1 % of the part it replaces.
                const double newLength = chainLength(cs, points);
                if (!(newLength < oldLength * (1.0 - minimumGain)))
                    return false;
                // The new path: pieces before i, i's part up to a, the motion, j's part from b, the rest. The
                // parts of pieces along the motion's own transition join the motion in one segment (a
                // motion along a transition to another state keeps going to its end).
                std::vector<Piece> next(pieces.begin(), pieces.begin() + static_cast<std::ptrdiff_t>(i));
                std::vector<Eigen::VectorXd> chain;
                // Not across a way-point configuration: a's piece ends there, the chain keeps its segments.
                const bool joinPrefix = alpha > 0 && pieces[i].segment.transition == t &&
                                        !(alpha + 1 == pieces[i].size() && I.waypointJunction(pieces, i));
                const bool joinSuffix = beta + 1 < pieces[j].size();
                if (joinPrefix)
                    for (std::size_t m = 0; m < alpha; ++m)
                        chain.push_back(pieces[i].at(m));
                chain.insert(chain.end(), points.begin(), points.end());
                if (joinSuffix)
                    for (std::size_t m = beta + 1; m < pieces[j].size(); ++m)
                        chain.push_back(pieces[j].at(m));
                if (alpha > 0 && !joinPrefix)
                    next.push_back(I.subPiece(pieces[i], 0, alpha));
                Piece joined = I.makePiece(t, std::move(chain), false, false);
                const bool loop = T.origin == T.destination;
                if (I.certify(joined))
                    next.push_back(std::move(joined));
                else if (loop && (joinPrefix || joinSuffix))
                {
                    // Separately: the parts keep their own curves where they can.
                    if (joinPrefix)
                        next.push_back(I.subPiece(pieces[i], 0, alpha));
                    next.push_back(I.makePiece(t, std::move(points), false, false));
                    if (joinSuffix)
                        next.push_back(I.subPiece(pieces[j], beta, pieces[j].size() - 1));
                }
                else
                    return false;
                next.insert(next.end(), pieces.begin() + static_cast<std::ptrdiff_t>(j + 1), pieces.end());
                for (Piece &p : next)
                    if (!I.certify(p))
                        return false;
                pieces = std::move(next);
                index();
                return true;
            };

            auto startOf = [&](std::size_t j) {
                if (!startKnown[j])
                {
                    const auto s = I.runStart(pieces, j);
                    starts[j] = {flat(s.first, s.second), 0};
                    startKnown[j] = true;
                }
                return starts[j].first;
            };

            // Full turns: a revolute joint whose range exceeds 2π reaches each of its angles in two ways.
            // A part of the path (IPs k1 … k2-1) with that joint turned by a full turn (s = ±1) has the
            // same forward kinematics everywhere, hence the same constraint values, leaves and
            // collisions; only the two chords into and out of it change (re-projected, certified), and
            // the path gets shorter where those chords moved the joint more than half a turn.
            std::vector<std::pair<std::size_t, int>> turnCoordinates;  // (component, coordinate in it)
            for (std::size_t i = 0; i < cs.components().size(); ++i)
            {
                const auto &c = cs.components()[i];
                if (c.type == model::ComponentType::RealVector && c.angular)
                    for (int k = 0; k < c.nq; ++k)
                        if (c.upper[k] - c.lower[k] > 2 * M_PI + 1e-9)
                            turnCoordinates.emplace_back(i, k);
            }
            auto shiftAttempt = [&](std::pair<std::size_t, int> which, std::size_t k1, std::size_t k2, double sign) -> bool {
                ++stats.attempts;
                const auto &component = cs.components()[which.first];
                const int local = which.second;
                const int coordinate = component.iq + local;
                const double turn = 2 * M_PI * sign;
                auto at = [&](std::size_t p) -> const Eigen::VectorXd & { return pieces[ips[p].first].at(ips[p].second); };
                for (std::size_t p = k1; p < k2; ++p)
                {
                    const double v = at(p)[coordinate] + turn;
                    if (v < component.lower[local] || v > component.upper[local])
                        return false;
                }
                auto shifted = [&](std::size_t p) {
                    Eigen::VectorXd q = at(p);
                    if (p >= k1 && p < k2)
                        q[coordinate] += turn;
                    return q;
                };
                // The chords of each piece, in order: a chord p is (p-1 → p), of piece ips[p].first.
                auto connect = [&](std::size_t p, std::vector<Eigen::VectorXd> &points) -> bool {
                    const int t = pieces[ips[p].first].segment.transition;
                    graph::TransitionProjector &tp = I.projector(t);
                    const Eigen::VectorXd from = shifted(p - 1), to = shifted(p);
                    tp.setLeafFrom(from);
                    projection::PathProjection r;
                    if (!tp.projectPath(from, to, r) || r.points.size() < 2 || cs.distance(r.points.back(), to) > 1e-6)
                        return false;
                    r.points.back() = to;
                    points = std::move(r.points);
                    return true;
                };
                std::vector<Piece> next;
                std::vector<std::size_t> connected;  // pieces holding a re-projected chord: certified first
                double newLength = 0.0;
                std::size_t p = 1;
                while (p < ips.size())
                {
                    const std::size_t piece = ips[p].first;
                    std::vector<Eigen::VectorXd> chain{shifted(p - 1)};
                    bool changed = false, allShifted = true;
                    for (; p < ips.size() && ips[p].first == piece; ++p)
                    {
                        const bool moved = (p - 1 >= k1 && p - 1 < k2) || (p >= k1 && p < k2);
                        allShifted = allShifted && p - 1 >= k1 && p < k2;
                        changed = changed || moved;
                        if (p == k1 || p == k2)
                        {
                            std::vector<Eigen::VectorXd> points;
                            if (!connect(p, points))
                                return false;
                            connected.push_back(next.size());
                            chain.insert(chain.end(), points.begin() + 1, points.end());
                        }
                        else
                            chain.push_back(shifted(p));
                    }
                    newLength += chainLength(cs, chain);
                    if (!changed)
                        next.push_back(pieces[piece]);
                    else if (allShifted)
                    {
                        // The whole piece turned: its own IPs and orientation.
                        Piece q = pieces[piece];
                        for (auto &x : q.segment.points)
                            x[coordinate] += turn;
                        q.checked = false;
                        next.push_back(std::move(q));
                    }
                    else
                        next.push_back(I.makePiece(pieces[piece].segment.transition, std::move(chain), false, false));
                }
                double oldLength = 0.0;
                for (const Piece &q : pieces)
                    oldLength += chainLength(cs, q.segment.points);
                if (!(newLength < oldLength * (1.0 - minimumGain)))
                    return false;
                // The pieces with a new chord first (where a collision is likely), then the turned ones.
                for (std::size_t k : connected)
                    if (!I.certify(next[k]))
                        return false;
                for (Piece &q : next)
                    if (!I.certify(q))
                        return false;
                // The kept chain junctions inside the turned part are turned with it (they stay kept).
                for (auto &junction : I.junctions)
                    for (std::size_t p = k1; p < k2; ++p)
                        if (junction == at(p))
                        {
                            junction[coordinate] += turn;
                            break;
                        }
                pieces = std::move(next);
                index();
                ++stats.turnShifts;
                return true;
            };
            // One pass over the pairs of chords that move a turn joint by more than half a turn, the
            // first one way and the second the other (a full turn then shortens both).
            auto shiftPass = [&]() -> bool {
                bool any = false;
                for (const auto &which : turnCoordinates)
                {
                    const int c = cs.components()[which.first].iq + which.second;
                    bool again = true;
                    while (again && !ptc() && stats.attempts < maxAttempts_)
                    {
                        again = false;
                        std::vector<std::pair<std::size_t, double>> chords;  // (p, change of the joint)
                        for (std::size_t p = 1; p < ips.size(); ++p)
                        {
                            const double d = pieces[ips[p].first].at(ips[p].second)[c] -
                                             pieces[ips[p - 1].first].at(ips[p - 1].second)[c];
                            if (std::abs(d) > M_PI)
                                chords.emplace_back(p, d);
                        }
                        std::size_t tried = 0;  // at most maxStall_ pairs per pass and joint
                        for (std::size_t x = 0; x < chords.size() && !again && !ptc() && tried < maxStall_; ++x)
                            for (std::size_t y = x + 1; y < chords.size() && !again && !ptc() && tried < maxStall_; ++y)
                            {
                                const double sign = chords[x].second < 0.0 ? 1.0 : -1.0;
                                if ((chords[y].second > 0.0) != (sign > 0.0))
                                    continue;
                                ++tried;
                                if (shiftAttempt(which, chords[x].first, chords[y].first, sign))
                                    again = any = true;
                            }
                    }
                }
                return any;
            };

            // Rounds: every whole run at once (from its earliest IP to the last IP of each piece, last
            // piece first), random shortcuts and partial shortcuts until they stall, then full turns;
            // again while a full turn changed the path.
            for (int round = 0; round < 4 && !ptc(); ++round)
            {
                for (std::size_t j = pieces.size(); j-- > 0 && !ptc();)
                {
                    if (j >= pieces.size())
                        continue;
                    const std::size_t to = flat(j, pieces[j].size() - 1);
                    const std::size_t from = startOf(j);
                    if (to >= from + 2 && attempt(from, to, false))
                        ++stats.shortcuts;
                }
                // Stalled: maxStall_ attempts in a row that did not bring the length 1 % below what it
                // was when the count started (small gains keep coming on a long path; they are not
                // worth the time).
                std::size_t stall = 0;
                auto lengthNow = [&]() {
                    double l = 0.0;
                    for (const Piece &q : pieces)
                        l += chainLength(cs, q.segment.points);
                    return l;
                };
                double reference = lengthNow();
                while (!ptc() && stall < maxStall_ && stats.attempts < maxAttempts_ && ips.size() >= 3)
                {
                    const std::size_t to = static_cast<std::size_t>(rng_.uniformInt(2, static_cast<int>(ips.size()) - 1));
                    const std::size_t j = ips[to].first;
                    const std::size_t start = startOf(j);
                    if (to < start + 2)
                    {
                        ++stall;
                        continue;
                    }
                    const std::size_t from = static_cast<std::size_t>(
                        rng_.uniformInt(static_cast<int>(start), static_cast<int>(to) - 2));
                    const bool partial = rng_.uniform01() < partialFraction_;
                    if (attempt(from, to, partial))
                    {
                        ++(partial ? stats.partialShortcuts : stats.shortcuts);
                        const double l = lengthNow();
                        if (l < reference * (1.0 - progressGain))
                        {
                            reference = l;
                            stall = 0;
                            continue;
                        }
                    }
                    ++stall;
                }
                if (turnCoordinates.empty() || !shiftPass())
                    break;
            }
            I.mergePass(pieces);

            ManipulationPath out(path.space());
            for (Piece &p : pieces)
                out.append(std::move(p.segment));
            stats.outputLength = out.length();
            stats.outputSegments = out.segments().size();
            stats.interrupted = ptc();
            stats.seconds = ompl::time::seconds(ompl::time::now() - started);
            if (stats.outputLength > stats.inputLength)
                return path;  // cannot happen (each change shortens); the input, never a longer path
            return out;
        }

        bool optimizeSolutionPath(const ompl::base::ProblemDefinitionPtr &pdef,
                                  const ompl::base::PlannerTerminationCondition &ptc,
                                  PathOptimizationStatistics *statistics)
        {
            if (!pdef || !pdef->hasSolution())
                return false;
            const auto solutions = pdef->getSolutions();
            auto mp = std::dynamic_pointer_cast<ManipulationPathGeometric>(solutions.front().path_);
            if (!mp || !mp->matchesSegments())
                return false;
            const ompl::base::SpaceInformationPtr &si = pdef->getSpaceInformation();
            ManipulationPathOptimizer optimizer(si);
            const ManipulationPath optimized = optimizer.optimize(mp->manipulationPath(), ptc, statistics);
            auto path = std::make_shared<ManipulationPathGeometric>(si, optimized, mp->step());
            pdef->clearSolutionPaths();
            pdef->addSolutionPath(path, solutions.front().approximate_, solutions.front().difference_,
                                  solutions.front().plannerName_);
            return true;
        }
    }  // namespace planners
}  // namespace ompl_manip
