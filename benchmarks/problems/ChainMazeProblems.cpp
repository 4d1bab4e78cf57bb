#include "ChainMazeProblems.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace ompl_manip
{
    namespace benchmarks
    {
        namespace ob = ompl::base;
        namespace
        {
            constexpr double pi = boost::math::constants::pi<double>();

            /** Whether the segment a → b meets the closed rectangle r (Liang–Barsky clipping). */
            bool segmentMeetsRectangle(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Rectangle &r)
            {
                double t0 = 0.0, t1 = 1.0;
                const Eigen::Vector2d d = b - a;
                const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
                const double q[4] = {a.x() - r.x0, r.x1 - a.x(), a.y() - r.y0, r.y1 - a.y()};
                for (int i = 0; i < 4; ++i)
                {
                    if (p[i] == 0.0)
                    {
                        if (q[i] < 0.0)
                            return false;  // parallel to this side and outside it
                        continue;
                    }
                    const double t = q[i] / p[i];
                    if (p[i] < 0.0)
                        t0 = std::max(t0, t);
                    else
                        t1 = std::min(t1, t);
                    if (t0 > t1)
                        return false;
                }
                return true;
            }

            double cross(const Eigen::Vector2d &u, const Eigen::Vector2d &v)
            {
                return u.x() * v.y() - u.y() * v.x();
            }

            /** Whether the segments a → b and c → d intersect (touching counts). */
            bool segmentsIntersect(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c,
                                   const Eigen::Vector2d &d)
            {
                const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
                const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
                if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
                    return true;
                // Collinear or touching cases: an end point on the other segment.
                auto onSegment = [](const Eigen::Vector2d &p, const Eigen::Vector2d &q, const Eigen::Vector2d &x) {
                    return std::min(p.x(), q.x()) <= x.x() && x.x() <= std::max(p.x(), q.x()) &&
                           std::min(p.y(), q.y()) <= x.y() && x.y() <= std::max(p.y(), q.y());
                };
                return (d1 == 0.0 && onSegment(a, b, c)) || (d2 == 0.0 && onSegment(a, b, d)) ||
                       (d3 == 0.0 && onSegment(c, d, a)) || (d4 == 0.0 && onSegment(c, d, b));
            }

            class ChainMazeValidityChecker : public ob::StateValidityChecker
            {
            public:
                ChainMazeValidityChecker(const ob::SpaceInformationPtr &si, ChainMaze maze)
                  : ob::StateValidityChecker(si), maze_(std::move(maze))
                {
                }
                bool isValid(const ob::State *state) const override
                {
                    return maze_.isValid(*state->as<ob::ConstrainedStateSpace::StateType>());
                }

            private:
                ChainMaze maze_;
            };
        }  // namespace

        void ChainMaze::joints(const Eigen::Ref<const Eigen::VectorXd> &theta, std::vector<Eigen::Vector2d> &out) const
        {
            out.assign(lengths.size() + 1, Eigen::Vector2d::Zero());
            double phi = 0.0;
            for (std::size_t k = 0; k < lengths.size(); ++k)
            {
                phi += theta[static_cast<Eigen::Index>(k)];
                out[k + 1] = out[k] + lengths[k] * Eigen::Vector2d(std::cos(phi), std::sin(phi));
            }
        }

        bool ChainMaze::isValid(const Eigen::Ref<const Eigen::VectorXd> &theta) const
        {
            if (theta.size() != static_cast<Eigen::Index>(lengths.size()) || !theta.allFinite() ||
                (theta.array().abs() > pi).any())
                return false;
            thread_local std::vector<Eigen::Vector2d> p;
            joints(theta, p);
            const std::size_t n = lengths.size();
            for (std::size_t k = 0; k < n; ++k)
                for (const Rectangle &r : obstacles)
                    if (segmentMeetsRectangle(p[k], p[k + 1], r))
                        return false;
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t j = i + 2; j < n; ++j)
                    if (segmentsIntersect(p[i], p[i + 1], p[j], p[j + 1]))
                        return false;
            return true;
        }

        ChainMaze chainMaze(unsigned int links)
        {
            if (links < 3)
                throw ompl::Exception("chainMaze: at least 3 links, not " + std::to_string(links));
            const double s = links / 5.0;
            ChainMaze maze;
            maze.lengths.assign(links, 1.0);
            maze.height = 2.0 * s;
            // Left half (x < 0), mirrored below: {x0, y0, x1, y1} in units of s.
            const Rectangle left[] = {
                {-1.0, 2.8, 0.0, 4.5},    // ceiling over the middle of the line (half of it)
                {-1.9, 0.6, -1.5, 1.4},   // pillar between the base and the line
                {-1.6, -0.8, -1.2, -0.1}, // post beside the base
                {-5.0, -2.6, 0.0, -1.8},  // floor (half)
                {-5.6, -2.6, -4.8, 4.5},  // side wall
            };
            for (const Rectangle &r : left)
            {
                maze.obstacles.push_back({s * r.x0, s * r.y0, s * r.x1, s * r.y1});
                maze.obstacles.push_back({-s * r.x1, s * r.y0, -s * r.x0, s * r.y1});
            }
            return maze;
        }

        ConstrainedProblem chainMazeProblem(unsigned int links)
        {
            const ChainMaze maze = chainMaze(links);
            const double s = links / 5.0;
            ConstrainedProblem p;
            p.name = "chain" + std::to_string(links) + "_maze";
            p.makeAmbientSpace = [links]() {
                auto space = std::make_shared<ob::RealVectorStateSpace>(links);
                space->setBounds(-pi, pi);
                return space;
            };
            auto constraint = std::make_shared<PlanarChainTipConstraint>(maze.lengths, maze.height);
            p.constraint = constraint;
            p.makeValidityChecker = [maze](const ob::SpaceInformationPtr &si) {
                return std::make_shared<ChainMazeValidityChecker>(si, maze);
            };
            // The start: deterministic seeds (a fixed-seed generator of our own), each projected by the
            // constraint's own Newton method; the first valid one with the tip far left.
            ompl::RNG rng(20240601ul + links);
            Eigen::VectorXd theta(links);
            std::vector<Eigen::Vector2d> joints;
            bool found = false;
            for (unsigned int attempt = 0; attempt < 200000 && !found; ++attempt)
            {
                for (unsigned int k = 0; k < links; ++k)
                    theta[k] = rng.uniformReal(-pi, pi);
                if (!constraint->project(theta) || !constraint->isSatisfied(theta) || !maze.isValid(theta))
                    continue;
                maze.joints(theta, joints);
                found = joints.back().x() <= -2.2 * s;
            }
            if (!found)
                throw ompl::Exception("chainMazeProblem: no valid start found for " + std::to_string(links) + " links");
            p.start = theta;
            p.goal = theta;
            p.goal[0] = theta[0] >= 0.0 ? pi - theta[0] : -pi - theta[0];
            p.goal.tail(links - 1) = -theta.tail(links - 1);
            if (!maze.isValid(p.goal) || !constraint->isSatisfied(p.goal))
                throw ompl::Exception("chainMazeProblem: the mirrored goal is not valid");
            return p;
        }

        ChainMaze chainOpen()
        {
            ChainMaze chain;
            chain.lengths.assign(5, 1.0);
            chain.height = 1.0;
            return chain;
        }

        ConstrainedProblem chainOpenProblem()
        {
            const ChainMaze chain = chainOpen();
            ConstrainedProblem p;
            p.name = "chain5_open";
            p.makeAmbientSpace = []() {
                auto space = std::make_shared<ob::RealVectorStateSpace>(5);
                space->setBounds(-pi, pi);
                return space;
            };
            auto constraint = std::make_shared<PlanarChainTipConstraint>(chain.lengths, chain.height);
            p.constraint = constraint;
            p.makeValidityChecker = [chain](const ob::SpaceInformationPtr &si) {
                return std::make_shared<ChainMazeValidityChecker>(si, chain);
            };
            p.start = Eigen::VectorXd::Zero(5);
            p.start[4] = 0.5 * pi;
            // The first projected random configuration with the tip at x <= -2 drawn by ompl::RNG(2)
            // (found once, written out so that the problem does not depend on the generator).
            p.goal.resize(5);
            p.goal << -2.5258874356910517, 0.97397060583850614, -2.7335879051350238, -0.31760725870104112,
                0.72325492555154813;
            if (!chain.isValid(p.start) || !chain.isValid(p.goal) || !constraint->isSatisfied(p.start) ||
                !constraint->isSatisfied(p.goal))
                throw ompl::Exception("chainOpenProblem: start or goal not valid");
            return p;
        }
    }  // namespace benchmarks
}  // namespace ompl_manip
