#include "ConstrainedProblems.h"

#include "DemoScenes.h"
#include "../common/Continuation.h"

#include <ompl_manip/collision/CollisionChecker.h>
#include <ompl_manip/constraints/Functions.h>
#include <ompl_manip/constraints/NewtonRaphsonSolver.h>
#include <ompl_manip/constraints/OmplConstraint.h>
#include <ompl_manip/util/WorkspacePool.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>

namespace ompl_manip
{
    namespace benchmarks
    {
        namespace ob = ompl::base;
        namespace
        {
            constexpr double pi = boost::math::constants::pi<double>();

            const Eigen::Map<Eigen::VectorXd> &vec(const ob::State *state)
            {
                return *state->as<ob::ConstrainedStateSpace::StateType>();
            }

            std::function<std::shared_ptr<ob::RealVectorStateSpace>()> boxSpace(Eigen::VectorXd low, Eigen::VectorXd high)
            {
                return [low, high]() {
                    auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(low.size()));
                    ob::RealVectorBounds bounds(static_cast<unsigned int>(low.size()));
                    for (int i = 0; i < low.size(); ++i)
                    {
                        bounds.setLow(i, low[i]);
                        bounds.setHigh(i, high[i]);
                    }
                    space->setBounds(bounds);
                    return space;
                };
            }

            /** Project with the constraint's own (OMPL) projection and insist on success. */
            Eigen::VectorXd onManifold(const ob::Constraint &constraint, Eigen::VectorXd x, const std::string &what)
            {
                if (!constraint.project(x) || !constraint.isSatisfied(x))
                    throw ompl::Exception("constrained problem: cannot project the " + what + " onto the constraint");
                return x;
            }

            // ---------------------------------------------------------------- (a) sphere
            /* Three bands of half-height 0.075 at z = -0.625, 0 and 0.625 block the way from pole
               to pole; each has one gap 0.16 wide, at longitudes 0, π/2 and π. */
            bool sphereValid(const ob::State *state)
            {
                const auto &x = vec(state);
                struct Band
                {
                    double z;
                    double gx, gy;  // the gap's direction in the xy plane
                };
                static const Band bands[] = {{-0.625, 1.0, 0.0}, {0.0, 0.0, 1.0}, {0.625, -1.0, 0.0}};
                for (const Band &b : bands)
                    if (std::abs(x[2] - b.z) < 0.075)
                    {
                        const double along = x[0] * b.gx + x[1] * b.gy;    // toward the gap
                        const double across = -x[0] * b.gy + x[1] * b.gx;  // sideways
                        return along > 0.0 && std::abs(across) < 0.08;
                    }
                return true;
            }

            class SphereValidityChecker : public ob::StateValidityChecker
            {
            public:
                explicit SphereValidityChecker(const ob::SpaceInformationPtr &si) : ob::StateValidityChecker(si)
                {
                }
                bool isValid(const ob::State *state) const override
                {
                    return sphereValid(state);
                }
            };

            // ---------------------------------------------------------------- (b) planar chain
            struct Disc
            {
                double x, y, r;
            };

            double segmentPointDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p)
            {
                const Eigen::Vector2d ab = b - a;
                const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
                return (a + t * ab - p).norm();
            }

            bool segmentsIntersect(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c,
                                   const Eigen::Vector2d &d)
            {
                auto cross = [](const Eigen::Vector2d &u, const Eigen::Vector2d &v) { return u.x() * v.y() - u.y() * v.x(); };
                const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
                const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
                return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
            }

            class ChainValidityChecker : public ob::StateValidityChecker
            {
            public:
                ChainValidityChecker(const ob::SpaceInformationPtr &si, std::vector<double> lengths, std::vector<Disc> discs)
                  : ob::StateValidityChecker(si), lengths_(std::move(lengths)), discs_(std::move(discs))
                {
                }
                bool isValid(const ob::State *state) const override
                {
                    if (!si_->satisfiesBounds(state))
                        return false;
                    const auto &theta = vec(state);
                    const std::size_t n = lengths_.size();
                    Eigen::Vector2d joints[16];
                    joints[0].setZero();
                    double phi = 0.0;
                    for (std::size_t k = 0; k < n; ++k)
                    {
                        phi += theta[static_cast<Eigen::Index>(k)];
                        joints[k + 1] = joints[k] + lengths_[k] * Eigen::Vector2d(std::cos(phi), std::sin(phi));
                    }
                    for (std::size_t k = 0; k < n; ++k)
                        for (const Disc &d : discs_)
                            if (segmentPointDistance(joints[k], joints[k + 1], Eigen::Vector2d(d.x, d.y)) < d.r)
                                return false;
                    for (std::size_t i = 0; i < n; ++i)
                        for (std::size_t j = i + 2; j < n; ++j)
                            if (segmentsIntersect(joints[i], joints[i + 1], joints[j], joints[j + 1]))
                                return false;
                    return true;
                }

            private:
                std::vector<double> lengths_;
                std::vector<Disc> discs_;
            };

            // ---------------------------------------------------------------- (c) UR5 welding
            /** Collision checking of ConstrainedStateSpace states (their configuration is the Eigen map
                of the state; spaces::CollisionValidityChecker expects ConfigurationStateSpace states). */
            class ConstrainedCollisionChecker : public ob::StateValidityChecker
            {
            public:
                ConstrainedCollisionChecker(const ob::SpaceInformationPtr &si, collision::CollisionSceneConstPtr scene)
                  : ob::StateValidityChecker(si)
                  , scene_(std::move(scene))
                  , checkers_([s = scene_]() { return std::make_unique<collision::CollisionChecker>(s); })
                {
                }
                bool isValid(const ob::State *state) const override
                {
                    auto checker = checkers_.acquire();
                    return checker->isValid(vec(state));
                }

            private:
                collision::CollisionSceneConstPtr scene_;
                util::WorkspacePool<collision::CollisionChecker> checkers_;
            };
        }  // namespace

        void SphereConstraint::function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const
        {
            out[0] = x.norm() - 1.0;
        }

        void SphereConstraint::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const
        {
            out = x.transpose().normalized();
        }

        ChainTipOnLineConstraint::ChainTipOnLineConstraint(std::vector<double> lengths, double height)
          : ob::Constraint(static_cast<unsigned int>(lengths.size()), 1), lengths_(std::move(lengths)), height_(height)
        {
        }

        void ChainTipOnLineConstraint::function(const Eigen::Ref<const Eigen::VectorXd> &x,
                                                Eigen::Ref<Eigen::VectorXd> out) const
        {
            double phi = 0.0, y = 0.0;
            for (std::size_t k = 0; k < lengths_.size(); ++k)
            {
                phi += x[static_cast<Eigen::Index>(k)];
                y += lengths_[k] * std::sin(phi);
            }
            out[0] = y - height_;
        }

        void ChainTipOnLineConstraint::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x,
                                                Eigen::Ref<Eigen::MatrixXd> out) const
        {
            // ∂y/∂θ_j = Σ_{k ≥ j} l_k cos φ_k: accumulate from the tip.
            const Eigen::Index n = static_cast<Eigen::Index>(lengths_.size());
            double phi = x.sum(), sum = 0.0;
            for (Eigen::Index k = n - 1; k >= 0; --k)
            {
                sum += lengths_[static_cast<std::size_t>(k)] * std::cos(phi);
                out(0, k) = sum;
                phi -= x[k];
            }
        }

        ConstrainedProblem sphereProblem()
        {
            ConstrainedProblem p;
            p.name = "sphere";
            p.makeAmbientSpace = boxSpace(Eigen::Vector3d::Constant(-2.0), Eigen::Vector3d::Constant(2.0));
            p.constraint = std::make_shared<SphereConstraint>();
            p.makeValidityChecker = [](const ob::SpaceInformationPtr &si) {
                return std::make_shared<SphereValidityChecker>(si);
            };
            p.start = Eigen::Vector3d(0.0, 0.0, -1.0);
            p.goal = Eigen::Vector3d(0.0, 0.0, 1.0);
            return p;
        }

        ConstrainedProblem planarChainProblem()
        {
            // 5 links of 0.4 m; the tip on y = 1 slides from x ≈ -1.5 to x ≈ 1.5: the chain turns
            // over from an arc leaning left to its mirror image, between a disc above the line (no
            // reaching over) and two discs on either side under the arcs. (A disc between the base
            // and the line, inside both arcs, would make the problem infeasible: the chain would
            // have to pass through it to turn over.)
            const std::vector<double> lengths(5, 0.4);
            const double height = 1.0;
            const std::vector<Disc> discs = {{0.0, 1.3, 0.2}, {-0.65, 0.45, 0.15}, {0.65, 0.45, 0.15}};
            ConstrainedProblem p;
            p.name = "planar_chain";
            p.makeAmbientSpace = boxSpace(Eigen::VectorXd::Constant(5, -pi), Eigen::VectorXd::Constant(5, pi));
            auto constraint = std::make_shared<ChainTipOnLineConstraint>(lengths, height);
            p.constraint = constraint;
            p.makeValidityChecker = [lengths, discs](const ob::SpaceInformationPtr &si) {
                return std::make_shared<ChainValidityChecker>(si, lengths, discs);
            };
            // Start: an arc leaning left, the tip at x ≈ -1.5; the goal is its mirror image.
            Eigen::VectorXd start(5);
            start << 1.9, 0.4, 0.3, 0.3, 0.189;
            p.start = onManifold(*constraint, start, "chain start");
            p.goal = p.start;
            p.goal[0] = pi - p.start[0];
            p.goal.tail(4) = -p.start.tail(4);
            return p;
        }

        ConstrainedProblem ur5WeldingProblem()
        {
            auto scene = demos::makeUr5TableScene(false);
            const model::DeviceConstPtr device = scene.device;
            auto cs = std::shared_ptr<const model::ConfigurationSpace>(device, &device->configurationSpace());
            if (!cs->isVectorSpace() || cs->nq() != 6)
                throw ompl::Exception("ur5WeldingProblem: expected the six revolute joints of the UR5 table scene");
            auto pose = std::make_shared<constraints::RelativeTransformation>("gripper pose", device, -1,
                                                                               scene.gripperFrame);

            // Reference: the scene's goal posture (tool down, right of the pillar) moved onto the line
            // y = -0.16 beside the pillar, same height and orientation.
            constraints::SolverSettings settings;
            settings.maxIterations = 100;
            constraints::ConstraintSet full;
            full.add(std::make_shared<constraints::Constraint>(pose));
            full.rightHandSideFromConfiguration(scene.goal);
            Eigen::VectorXd rhs = full.rightHandSide(0);
            rhs[1] = -0.16;
            constraints::NewtonRaphsonSolver solver(cs, full, settings);
            // Continuation along the line x ↦ pose(x) on the reference posture's branch.
            auto moveTo = [&](Eigen::VectorXd q, double fromX, double toX) {
                const int steps = static_cast<int>(std::ceil(std::abs(toX - fromX) / 0.01));
                for (int k = 0; k <= steps; ++k)
                {
                    Eigen::VectorXd r = rhs;
                    r[0] = fromX + (toX - fromX) * (steps > 0 ? static_cast<double>(k) / steps : 1.0);
                    solver.constraints().setRightHandSide(0, r);
                    if (solver.solve(q) != constraints::SolverStatus::Success)
                        throw ompl::Exception("ur5WeldingProblem: the line is out of reach at x = " + std::to_string(r[0]));
                }
                return q;
            };
            const double xRef = rhs[0];
            const Eigen::VectorXd qRef = moveTo(scene.goal, xRef, xRef);

            constraints::ConstraintSet line;
            line.add(std::make_shared<constraints::Constraint>(pose, std::vector<bool>{false, true, true, true, true, true}));
            line.rightHandSideFromConfiguration(qRef);

            ConstrainedProblem p;
            p.name = "ur5_welding";
            Eigen::VectorXd low(cs->nq()), high(cs->nq());
            for (const model::Component &c : cs->components())
            {
                low.segment(c.iq, c.nq) = c.lower;
                high.segment(c.iq, c.nq) = c.upper;
            }
            p.makeAmbientSpace = boxSpace(low, high);
            constraints::SolverSettings lineSettings;  // thesis defaults; OMPL sets tolerance / iterations
            p.constraint = std::make_shared<constraints::OmplConstraint>(cs, line, lineSettings);
            auto collisionScene = scene.collision;
            p.makeValidityChecker = [collisionScene](const ob::SpaceInformationPtr &si) {
                return std::make_shared<ConstrainedCollisionChecker>(si, collisionScene);
            };
            // Weld from x = -0.45 (left of the base, past the near-singular stretch around x = -0.25)
            // to x = 0.45 (beside the pillar).
            p.start = onManifold(*p.constraint, moveTo(qRef, xRef, -0.45), "ur5 start");
            p.goal = onManifold(*p.constraint, moveTo(qRef, xRef, 0.45), "ur5 goal");
            collision::CollisionChecker checker(scene.collision);
            collision::CollisionReport report;
            for (const Eigen::VectorXd *q : {&p.start, &p.goal})
                if (!checker.isValid(*q, &report))
                    throw ompl::Exception("ur5WeldingProblem: " + std::string(q == &p.start ? "start" : "goal") +
                                          " in collision: " + report.message);
            return p;
        }

        namespace
        {
            /** Whether the step a → b survives `depth` bisections with projected midpoints. */
            bool refines(const ob::Constraint &constraint, const Eigen::VectorXd &a, const Eigen::VectorXd &b, int depth)
            {
                const double length = (b - a).norm();
                if (depth == 0 || length < 1e-9)
                    return true;
                Eigen::VectorXd m = 0.5 * (a + b);
                if (!constraint.project(m) || !m.allFinite())
                    return false;
                if (std::max((m - a).norm(), (b - m).norm()) > 0.75 * length)
                    return false;
                return refines(constraint, a, m, depth - 1) && refines(constraint, m, b, depth - 1);
            }
        }  // namespace

        PathQuality measurePath(const ob::ConstrainedStateSpace &space, const ompl::geometric::PathGeometric &path)
        {
            PathQuality quality;
            const ob::Constraint &constraint = *space.getConstraint();
            const unsigned int n = space.getAmbientDimension(), m = constraint.getCoDimension();
            ContinuationSettings cs;
            cs.step = 0.01;   // densified steps are at most lambda * delta (0.1 here): ~10 traced points each
            cs.maxGap = 0.03;
            cs.endTolerance = 1e-3;
            Continuation continuation(
                static_cast<int>(n), static_cast<int>(m),
                [&constraint](const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::Ref<Eigen::VectorXd> value,
                              Eigen::Ref<Eigen::MatrixXd> jacobian) {
                    constraint.function(q, value);
                    constraint.jacobian(q, jacobian);
                },
                cs);
            // No bounds: the states are within them (the validity checkers see to it), and a step
            // along a joint limit has its unconstrained nearest points just beyond it.
            Eigen::VectorXd f(constraint.getCoDimension()), x(space.getAmbientDimension());
            const Eigen::VectorXd *previous = nullptr;
            Eigen::VectorXd last(space.getAmbientDimension()), current(space.getAmbientDimension());
            auto visit = [&](const Eigen::Ref<const Eigen::VectorXd> &state) {
                constraint.function(state, f);
                quality.maxViolation = std::max(quality.maxViolation, f.norm());
                if (previous != nullptr)
                {
                    const double step = (state - last).norm();
                    quality.largestStep = std::max(quality.largestStep, step);
                    current = state;
                    if (continuation.trace(last, current) != Continuation::Outcome::Reached)
                        ++quality.jumps;
                    if (!refines(constraint, last, current, 3))
                        ++quality.discontinuities;
                    for (int k = 1; k <= 4; ++k)
                    {
                        x = last + (state - last) * (k / 5.0);
                        constraint.function(x, f);
                        quality.maxChordViolation = std::max(quality.maxChordViolation, f.norm());
                    }
                }
                last = state;
                previous = &last;
                ++quality.states;
            };
            if (path.getStateCount() == 0)
                return quality;
            visit(vec(path.getState(0)));
            std::vector<ob::State *> geodesic;
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                geodesic.clear();
                const bool reached = space.discreteGeodesic(path.getState(i), path.getState(i + 1), true, &geodesic);
                // geodesic[0] is a copy of the edge's first state (already visited).
                for (std::size_t k = 1; k < geodesic.size(); ++k)
                    visit(vec(geodesic[k]));
                if (!reached)
                {
                    ++quality.unreachedEdges;
                    visit(vec(path.getState(i + 1)));
                }
                else if (geodesic.empty() || !space.equalStates(geodesic.back(), path.getState(i + 1)))
                    visit(vec(path.getState(i + 1)));
                for (ob::State *s : geodesic)
                    space.freeState(s);
            }
            return quality;
        }
    }  // namespace benchmarks
}  // namespace ompl_manip
