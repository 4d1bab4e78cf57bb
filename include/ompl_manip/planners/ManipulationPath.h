/* ompl_manip — a manipulation path: a sequence of constrained segments, each labelled with the
 * transition of the Graph of Constraint that admits it (thesis Def. 3.3, 3.6).
 *
 * A segment is a continuous constrained path given by its interpolation
 * points (IPs): between consecutive IPs a, b the path is
 * proj(straight(a, b)(t)) onto the transition's state ∩ leaf (the leaf is
 * the parametrization's value at the segment's first IP, as generated). A
 * segment is `reversed` when it is traversed from its last IP to its first
 * (a bidirectional planner follows the edges of the goal side backward): it is
 * then the reverse of a path the transition admits.
 *
 * A planner's solution reaches OMPL as a ManipulationPathGeometric (its own
 * header): the PathGeometric of these segments that carries them.
 */
#ifndef OMPL_MANIP_PLANNERS_MANIPULATION_PATH_
#define OMPL_MANIP_PLANNERS_MANIPULATION_PATH_

#include "ompl_manip/graph/GraphStateSpace.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <ostream>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace planners
    {
        OMPL_CLASS_FORWARD(ManipulationPath);

        struct ManipulationSegment
        {
            int transition{-1};
            std::string name;        ///< the transition's name
            Eigen::VectorXd leaf;    ///< T.f at the generating start (points.front())
            std::vector<Eigen::VectorXd> points;  ///< IPs in generation order
            bool reversed{false};    ///< traversed from points.back() to points.front()

            const Eigen::VectorXd &first() const
            {
                return reversed ? points.back() : points.front();
            }
            const Eigen::VectorXd &last() const
            {
                return reversed ? points.front() : points.back();
            }
        };

        /** \brief A configuration of a densified path with the transition it moves along. */
        struct LabelledConfiguration
        {
            Eigen::VectorXd q;
            int segment{-1};
            int transition{-1};
        };

        class ManipulationPath
        {
        public:
            explicit ManipulationPath(graph::GraphStateSpacePtr space) : space_(std::move(space))
            {
            }

            const std::vector<ManipulationSegment> &segments() const
            {
                return segments_;
            }
            void append(ManipulationSegment segment)
            {
                segments_.push_back(std::move(segment));
            }
            bool empty() const
            {
                return segments_.empty();
            }
            /** \brief The space whose graph labels the segments. */
            const graph::GraphStateSpacePtr &space() const
            {
                return space_;
            }
            /** \brief Total configuration-space length along the IPs. */
            double length() const;

            /** \brief Configurations along the path in traversal order, at most `step` apart (configuration-
                space distance) inside each segment, each on its segment's continuous projected path; a
                configuration equal to the one before it is left out (a segment of zero length adds none). */
            std::vector<LabelledConfiguration> densify(double step) const;
            /** \brief The IPs in traversal order, without repeats (an IP equal to the one before it is left
                out: OMPL's motion validation refuses a motion of zero length) (consecutive IPs of a segment are joined by the projection of
                the straight segment between them, which GraphStateSpace::interpolate reproduces). */
            std::vector<LabelledConfiguration> interpolationPoints() const;
            /** \brief The densified path (at most `step` apart; step <= 0: the IPs only) as an OMPL path of
                GraphStateSpace states, graph states labelled. */
            ompl::geometric::PathGeometric toPathGeometric(const ompl::base::SpaceInformationPtr &si, double step) const;
            /** \brief Append configurations of this path (densify() or interpolationPoints()) to `path` as
                GraphStateSpace states: each labelled with its transition (so that interpolate() and the
                motion validator follow that segment's transition and leaf) and with its graph state (the
                highest-priority one it satisfies, else its transition's state). */
            void appendStates(const std::vector<LabelledConfiguration> &configurations,
                              ompl::geometric::PathGeometric &path) const;

            /** \brief "transition × IPs (length)" per segment, one per line. */
            void printSummary(std::ostream &out) const;
            /** \brief JSON: {"segments": [{"transition", "reversed", "leaf", "points"}], "states": [{"q",
                "transition"}]} with the densified states. */
            void writeJson(std::ostream &out, double step) const;
            /** \brief CSV: one densified state per line: segment,transition,q0,q1,… with a header. */
            void writeCsv(std::ostream &out, double step) const;

        private:
            graph::GraphStateSpacePtr space_;
            std::vector<ManipulationSegment> segments_;
        };
    }  // namespace planners
}  // namespace ompl_manip

#endif
