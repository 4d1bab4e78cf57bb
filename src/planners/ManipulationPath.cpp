#include "ompl_manip/planners/ManipulationPath.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <stdexcept>

namespace ompl_manip
{
    namespace planners
    {
        double ManipulationPath::length() const
        {
            double l = 0.0;
            const auto &cs = space_->configurationSpace();
            for (const auto &s : segments_)
                for (std::size_t i = 1; i < s.points.size(); ++i)
                    l += cs.distance(s.points[i - 1], s.points[i]);
            return l;
        }

        std::vector<LabelledConfiguration> ManipulationPath::densify(double step) const
        {
            std::vector<LabelledConfiguration> out;
            const auto &cs = space_->configurationSpace();
            if (!(step > 0.0) || !std::isfinite(step))
                throw std::invalid_argument("ManipulationPath::densify: step " + std::to_string(step) +
                                            " is not a positive number");
            model::PathWalker walker(cs);
            model::WalkSettings settings;
            settings.step = step;
            for (std::size_t k = 0; k < segments_.size(); ++k)
            {
                const auto &s = segments_[k];
                const int segment = static_cast<int>(k);
                std::vector<LabelledConfiguration> samples;
                auto ws = space_->workspace();
                auto &tp = space_->transitionProjector(*ws, s.transition);
                tp.setLeafFrom(s.points.front());
                // The one walker: samples at most `step` apart in configuration-space distance, on the
                // segment's certified curve; a sample it cannot project ends the walk (an error here:
                // the segment was certified when it was made).
                const auto r = walker.walk(s.points, tp.pathProjector().curve(s.points), {}, model::WalkOrder::Prefix,
                                           settings, {}, [&](std::size_t, double, const Eigen::VectorXd &q) {
                                               samples.push_back({q, segment, s.transition});
                                           });
                if (!r.valid())
                    throw std::runtime_error("ManipulationPath::densify: segment " + std::to_string(k) + " ('" + s.name +
                                             "') cannot be densified at step " + std::to_string(step) + ": " +
                                             model::walkEndName(r.end) + " after " + std::to_string(samples.size()) +
                                             " samples");
                if (s.reversed)
                    std::reverse(samples.begin(), samples.end());
                // The first sample of a segment is the last of the previous one. A sample equal to the
                // one before it (a segment that goes nowhere) is left out: a motion of zero length is no
                // motion (GraphMotionValidator refuses it), and PathGeometric::check() would fail on it.
                std::size_t first = (k > 0 && !out.empty()) ? 1 : 0;
                for (std::size_t i = first; i < samples.size(); ++i)
                    if (out.empty() || !(cs.distance(out.back().q, samples[i].q) == 0.0))
                        out.push_back(std::move(samples[i]));
            }
            return out;
        }

        std::vector<LabelledConfiguration> ManipulationPath::interpolationPoints() const
        {
            std::vector<LabelledConfiguration> out;
            const auto &cs = space_->configurationSpace();
            for (std::size_t k = 0; k < segments_.size(); ++k)
            {
                const auto &s = segments_[k];
                const std::size_t n = s.points.size();
                // As densify(): an IP equal to the one before it is left out.
                for (std::size_t i = (k == 0 ? 0 : 1); i < n; ++i)
                {
                    const Eigen::VectorXd &q = s.points[s.reversed ? n - 1 - i : i];
                    if (out.empty() || !(cs.distance(out.back().q, q) == 0.0))
                        out.push_back({q, static_cast<int>(k), s.transition});
                }
            }
            return out;
        }

        ompl::geometric::PathGeometric ManipulationPath::toPathGeometric(const ompl::base::SpaceInformationPtr &si,
                                                                         double step) const
        {
            ompl::geometric::PathGeometric path(si);
            appendStates(step > 0.0 ? densify(step) : interpolationPoints(), path);
            return path;
        }

        void ManipulationPath::appendStates(const std::vector<LabelledConfiguration> &configurations,
                                            ompl::geometric::PathGeometric &path) const
        {
            const auto &si = path.getSpaceInformation();
            if (!si || si->getStateSpace() != space_)
                throw std::invalid_argument("ManipulationPath::appendStates: the path's space information is not "
                                            "on the manipulation path's GraphStateSpace '" + space_->getName() + "'");
            ompl::base::State *state = si->allocState();
            for (const auto &c : configurations)
            {
                space_->configuration(state) = c.q;
                const auto &T = space_->graph().transition(c.transition);
                auto *gs = state->as<graph::GraphStateSpace::StateType>();
                // The transition label makes interpolate() and the motion validator follow this
                // segment's own transition and leaf (GraphStateSpace::motionTransition).
                gs->transition = c.transition;
                gs->leaf = -1;
                if (space_->labelState(state) < 0)
                    gs->graphState = T.state;
                path.append(state);
            }
            si->freeState(state);
        }

        void ManipulationPath::printSummary(std::ostream &out) const
        {
            const auto &cs = space_->configurationSpace();
            for (std::size_t k = 0; k < segments_.size(); ++k)
            {
                const auto &s = segments_[k];
                double l = 0.0;
                for (std::size_t i = 1; i < s.points.size(); ++i)
                    l += cs.distance(s.points[i - 1], s.points[i]);
                out << std::setw(3) << k << "  " << s.name << (s.reversed ? " (reversed)" : "") << ": " << s.points.size()
                    << " IPs, length " << l << "\n";
            }
        }

        namespace
        {
            void writeVector(std::ostream &out, const Eigen::VectorXd &v)
            {
                out << "[";
                for (int i = 0; i < v.size(); ++i)
                    out << (i ? ", " : "") << v[i];
                out << "]";
            }

            std::string escaped(const std::string &s)
            {
                std::string o;
                for (char c : s)
                {
                    if (c == '"' || c == '\\')
                        o += '\\';
                    o += c;
                }
                return o;
            }
        }  // namespace

        void ManipulationPath::writeJson(std::ostream &out, double step) const
        {
            out << std::setprecision(10) << "{\n  \"segments\": [\n";
            for (std::size_t k = 0; k < segments_.size(); ++k)
            {
                const auto &s = segments_[k];
                out << "    {\"transition\": \"" << escaped(s.name) << "\", \"reversed\": " << (s.reversed ? "true" : "false")
                    << ", \"leaf\": ";
                writeVector(out, s.leaf);
                out << ", \"points\": [";
                for (std::size_t i = 0; i < s.points.size(); ++i)
                {
                    out << (i ? ", " : "");
                    writeVector(out, s.points[i]);
                }
                out << "]}" << (k + 1 < segments_.size() ? "," : "") << "\n";
            }
            out << "  ],\n  \"states\": [\n";
            const auto states = densify(step);
            for (std::size_t i = 0; i < states.size(); ++i)
            {
                const auto &T = space_->graph().transition(states[i].transition);
                out << "    {\"transition\": \"" << escaped(T.name) << "\", \"state\": \""
                    << escaped(space_->graph().state(T.state).name) << "\", \"segment\": " << states[i].segment
                    << ", \"q\": ";
                writeVector(out, states[i].q);
                out << "}" << (i + 1 < states.size() ? "," : "") << "\n";
            }
            out << "  ]\n}\n";
        }

        void ManipulationPath::writeCsv(std::ostream &out, double step) const
        {
            out << std::setprecision(10) << "segment,transition";
            for (int i = 0; i < space_->configurationSpace().nq(); ++i)
                out << ",q" << i;
            out << "\n";
            for (const auto &c : densify(step))
            {
                std::string name = space_->graph().transition(c.transition).name;
                if (name.find_first_of(",\"\n") != std::string::npos)
                {
                    // RFC 4180: quoted, inner quotes doubled.
                    std::string quoted = "\"";
                    for (char ch : name)
                        quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
                    name = quoted + "\"";
                }
                out << c.segment << "," << name;
                for (int i = 0; i < c.q.size(); ++i)
                    out << "," << c.q[i];
                out << "\n";
            }
        }
    }  // namespace planners
}  // namespace ompl_manip
