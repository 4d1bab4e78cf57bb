/* ompl_manip — GraphStateSpace: a FoliatedStateSpace over a whole Graph of Constraint.
 *
 * Each state carries its graph state (FoliatedStateSpace::StateType::graphState).
 * The sampler draws a graph state, then a configuration in it (uniform in the
 * ambient space, projected onto the state's validation constraints). A motion
 * between two states is valid only when a transition of the graph admits it
 * (Def. 3.3): it leaves the first state's graph state, the second state lies in
 * the transition's state on the same leaf, the continuous projection of the
 * straight path reaches it, and the densified projected path is collision-free
 * (GraphMotionValidator) — or a transition admits the reverse motion s2 → s1
 * (OMPL treats a motion and its reverse as one: PathSimplifier::shortcutPath
 * checks s0 → s1 and may keep s1 → s0). Interpolation follows the same
 * projected path.
 * A motion between states that interpolate() put on one certified motion (or
 * between such a state and an end of its motion) is that piece of the motion's
 * curve, on the motion's transition and leaf (FoliatedStateSpace::StateType::
 * motionEnds): what OMPL's PathSimplifier and PathGeometric expect of the pieces
 * of a motion they cut.
 *
 * With it, stock OMPL planners (RRTConnect, …) run on manipulation problems:
 * they are the baselines Manipulation-RRT is compared to. MRRT takes the graph
 * from this space.
 */
#ifndef OMPL_MANIP_GRAPH_GRAPH_STATE_SPACE_
#define OMPL_MANIP_GRAPH_GRAPH_STATE_SPACE_

#include "ompl_manip/graph/ConstraintGraph.h"
#include "ompl_manip/spaces/FoliatedStateSpace.h"

namespace ompl_manip
{
    namespace graph
    {
        OMPL_CLASS_FORWARD(GraphStateSpace);

        class GraphStateSpace : public spaces::FoliatedStateSpace
        {
        public:
            using StateType = spaces::FoliatedStateSpace::StateType;
            struct Workspace;

            /** \brief The graph is validated here (std::invalid_argument on error). */
            GraphStateSpace(ConstraintGraphConstPtr graph,
                            projection::ProjectorType projector = projection::ProjectorType::Progressive,
                            projection::ProjectorSettings projectorSettings = projection::ProjectorSettings(),
                            constraints::SolverSettings solverSettings = constraints::SolverSettings());

            const ConstraintGraph &graph() const
            {
                return *graph_;
            }
            const ConstraintGraphConstPtr &graphPtr() const
            {
                return graph_;
            }

            /** \brief The graph state of a state: its graphState if set, else the state of its configuration
                by priority (-1 if none). */
            int graphStateOf(const ompl::base::State *state) const;
            /** \brief Set state->graphState from its configuration (returns it, -1 if no state contains it). */
            int labelState(ompl::base::State *state) const;

            /** \brief The transition admitting a motion from s1 to s2 by Def. 3.3 ignoring collisions and
                continuity (origin, T.state, same leaf), preferring those that end in s2's graph state;
                -1 if none. Chains are skipped (their sub-transitions are tried). */
            int admittingTransition(const ompl::base::State *s1, const ompl::base::State *s2) const;

            /** \brief The transition a motion s1 → s2 follows: the transition label of s2, else of s1,
                if it admits the pair (both in its state, on one leaf), else admittingTransition(s1, s2),
                else admittingTransition(s2, s1) (the reverse of an admitted motion lies on the same leaf of
                the same transition: OMPL's PathSimplifier::shortcutPath checks a motion one way and keeps it
                the other, so the validator's verdict must not depend on the direction). Interpolation and
                the motion validator both use it: a segment of a manipulation path is interpolated along its
                own transition and leaf. */
            int motionTransition(const ompl::base::State *s1, const ompl::base::State *s2) const;
            /** \brief Both configurations lie in the transition's state on one of its leaves. */
            bool admits(int transition, const Eigen::Ref<const Eigen::VectorXd> &q1,
                        const Eigen::Ref<const Eigen::VectorXd> &q2, Workspace &ws) const;
            /** \brief The certified curve of the motion between q1 and q2 along a transition, the same for
                q1 → q2 and q2 → q1: of the two configurations, c1 is the first in lexicographic order
                (FoliatedStateSpace::canonicalOrder) and c2 the other; the curve is the projection of the
                straight path from c1 on c1's leaf, or, if only that one is certified, the reverse of the
                projection from c2 on c2's leaf. When it joins them (the return value), `path` holds its IPs
                from c1 to c2 and `reversed` says whether c1 is q2; otherwise `path` is the validated prefix
                of the projection from q1 (reversed false). The transition's projector in ws keeps the leaf
                of the curve in `path`. */
            bool motionCurve(int transition, const Eigen::Ref<const Eigen::VectorXd> &q1,
                             const Eigen::Ref<const Eigen::VectorXd> &q2, Workspace &ws,
                             projection::PathProjection &path, bool &reversed) const;
            /** \brief motionCurve's IPs from q1 to q2 (the prefix from q1 if the curve does not join them). */
            bool motionPath(int transition, const Eigen::Ref<const Eigen::VectorXd> &q1,
                            const Eigen::Ref<const Eigen::VectorXd> &q2, Workspace &ws,
                            projection::PathProjection &path) const;
            /** \brief The motion s1 → s2 along `transition` as the whole of its own curve (motionCurve):
                `piece` names that curve's ends (c1, c2) and s1's and s2's parameters on it (0 and 1, or 1 and
                0); true iff the curve joins them. */
            bool ordinaryCurve(const ompl::base::State *s1, const ompl::base::State *s2, int transition, Workspace &ws,
                               MotionPiece &piece, projection::PathProjection &path) const;

            /** \brief When s1 → s2 is a piece of a motion recorded in s2 or s1 (FoliatedStateSpace::motionPiece)
                whose transition admits its ends: that motion's certified curve (motionCurve, joining its ends;
                the transition's projector in ws keeps the motion's leaf) if it passes through s1 and s2 at
                their parameters. False otherwise: the motion is then an ordinary one. */
            bool pieceCurve(const ompl::base::State *s1, const ompl::base::State *s2, Workspace &ws, MotionPiece &piece,
                            projection::PathProjection &path) const;

            /** \brief Continuous projection of the straight path s1 → s2 along a transition (leaf from s1). */
            bool projectAlong(int transition, const Eigen::Ref<const Eigen::VectorXd> &from,
                              const Eigen::Ref<const Eigen::VectorXd> &to, projection::PathProjection &result) const;
            /** \brief The point at t of the projected segment a → b of a transition (leaf from `leafFrom`). */
            bool interpolateAlong(int transition, const Eigen::Ref<const Eigen::VectorXd> &leafFrom,
                                  const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                                  double t, Eigen::Ref<Eigen::VectorXd> out) const;
            /** \brief Project a configuration onto the validation constraints of a graph state. */
            bool projectOntoState(int graphState, Eigen::Ref<Eigen::VectorXd> q) const;

            void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                             ompl::base::State *state) const override;
            ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
            void printSettings(std::ostream &out) const override;
            /** \brief OMPL's checks except the geodesic ones (interpolation continued from a midpoint, the
                triangle inequality through it): between two random states of different leaves no
                transition admits a motion, and interpolate() falls back to a move on the first state's
                leaf; along admitted motions it follows a projected path, not an ambient geodesic (as
                ompl::base::ConstrainedStateSpace also relaxes them). */
            void sanityChecks() const override;

            /** \brief Install the GraphMotionValidator on si (call before si->setup()). */
            static void installMotionValidator(const ompl::base::SpaceInformationPtr &si);

            /** \brief Per-thread solvers: one TransitionProjector per transition, one solver per state. */
            struct Workspace
            {
                std::vector<std::unique_ptr<TransitionProjector>> transitions;
                std::vector<std::unique_ptr<constraints::NewtonRaphsonSolver>> states;
                constraints::FunctionWorkspace functions;
            };
            using WorkspacePool = util::WorkspacePool<Workspace>;
            /** \brief A workspace of the pool (released when the handle goes out of scope). */
            WorkspacePool::Handle workspace() const
            {
                return pool_->acquire();
            }
            /** \brief The projector of a transition inside a workspace (built on first use). */
            TransitionProjector &transitionProjector(Workspace &ws, int transition) const;

        private:
            ConstraintGraphConstPtr graph_;
            std::shared_ptr<WorkspacePool> pool_;
        };

        /** \brief Draws a graph state uniformly (every state, way-point states included), then a
            configuration in it. */
        /** \brief The SpaceInformation of a GraphStateSpace. Its printProperties() (which
            ompl::tools::Benchmark writes into every log) measures sampling, the probability of valid
            states and the length of valid motions on propertySamples samples instead of OMPL's 1000:
            each sample of a graph space is a projection, each motion a certified walk, and on the
            largest rearrangement graph OMPL's 3000-odd measurements took about ten minutes before
            the first run. */
        class GraphSpaceInformation : public ompl::base::SpaceInformation
        {
        public:
            explicit GraphSpaceInformation(const GraphStateSpacePtr &space);
            void printProperties(std::ostream &out = std::cout) const override;
            static constexpr unsigned int propertySamples = 50;
        };

        class GraphStateSampler : public ompl::base::StateSampler
        {
        public:
            explicit GraphStateSampler(const GraphStateSpace *space);
            void sampleUniform(ompl::base::State *state) override;
            void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
            void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;

        private:
            void finish(ompl::base::State *state, int graphState);
            const GraphStateSpace *graphSpace_;
            spaces::ConfigurationStateSampler ambient_;
            unsigned int attempts_{10};
        };

        /** \brief A motion is valid when a transition admits it or its reverse (GraphStateSpace::motionTransition),
            its curve (GraphStateSpace::motionCurve, the same both ways, or the piece of a recorded motion)
            joins its ends and the densified path is collision-free, both ends included. */
        class GraphMotionValidator : public spaces::FoliatedMotionValidator
        {
        public:
            explicit GraphMotionValidator(const ompl::base::SpaceInformationPtr &si);
            explicit GraphMotionValidator(ompl::base::SpaceInformation *si);

        protected:
            bool walk(const ompl::base::State *s1, const ompl::base::State *s2, ompl::base::State *lastValid,
                      double *fraction) const override;

        private:
            const GraphStateSpace *space_;
        };
    }  // namespace graph
}  // namespace ompl_manip

#endif
