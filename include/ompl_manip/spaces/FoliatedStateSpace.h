/* ompl_manip — FoliatedStateSpace: a leaf of a foliated constrained space, as an OMPL state space.
 *
 * The ambient space is a model::ConfigurationSpace (revolute, prismatic,
 * SO(2), planar and SO(3)/SE(3) joints alike — what ProjectedStateSpace,
 * whose ambient space must be R^n, cannot do). A ConstraintSet with its
 * right-hand sides (the leaf) defines the manifold; states satisfy it:
 * sampling projects, interpolation follows the continuous projection of the
 * straight path (a PathProjector, Progressive by default), and
 * FoliatedMotionValidator checks motions through the projector and the
 * collision layer. Each state also carries the constraint-graph state and
 * the leaf index that Manipulation-RRT uses (-1 when unused).
 *
 * A state that interpolate() puts on a certified motion records that motion
 * (its ends and the state's parameter on its curve, StateType::motionEnds):
 * a motion between two states of one recorded motion, or between such a
 * state and an end of its motion, is then that piece of the recorded curve —
 * what OMPL's PathSimplifier (which keeps path[i] → interpolate(path[i],
 * path[i+1], t) without checking it) and PathGeometric::interpolate() expect
 * of a motion cut at an interpolated state — not a new projection of its chord.
 *
 * Stock OMPL planners (RRTConnect, RRT, PRM, KPIECE1, …) plan on one leaf
 * with it: set FoliatedMotionValidator on the SpaceInformation
 * (FoliatedStateSpace::installMotionValidator(si)).
 */
#ifndef OMPL_MANIP_SPACES_FOLIATED_STATE_SPACE_
#define OMPL_MANIP_SPACES_FOLIATED_STATE_SPACE_

#include "ompl_manip/projection/PathProjector.h"
#include "ompl_manip/spaces/ConfigurationStateSpace.h"
#include "ompl_manip/util/WorkspacePool.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <atomic>
#include <functional>

namespace ompl_manip
{
    namespace spaces
    {
        OMPL_CLASS_FORWARD(FoliatedStateSpace);

        class FoliatedStateSpace : public ConfigurationStateSpace
        {
        public:
            class StateType : public ConfigurationStateSpace::StateType
            {
            public:
                int graphState{-1};  ///< constraint-graph state (Manipulation-RRT), -1 if none
                int leaf{-1};        ///< leaf index (Manipulation-RRT), -1 if none
                /** The transition of the constraint graph whose motion produced this state (a state of
                    a manipulation path, or one that interpolate() made), -1 if none. It says which
                    transition and leaf interpolation from or to this state follows
                    (graph::GraphStateSpace); not part of equalStates. */
                int transition{-1};
                /** The motion this state lies on (see the file comment), set by interpolate() and by the
                    motion validator's last valid state when that motion's projected curve reaches its end:
                    its ends (2 nq values: from, then to), its transition (-1 off a graph) and this state's
                    chord-length parameter on its curve (negative: no motion recorded). Allocated with the
                    state, copied and serialized with it; not part of equalStates. A record whose curve no
                    longer passes through the state (its configuration changed since) is ignored. */
                double *motionEnds{nullptr};
                double motionParameter{-1.0};
                int motionTransition{-1};
            };

            /** \brief A motion s1 → s2 that is a piece of a recorded motion (motionPiece()): that motion's ends
                and transition, and the parameters of s1 and s2 on its curve. */
            struct MotionPiece
            {
                Eigen::VectorXd from, to;
                int transition{-1};
                double begin{0.0}, end{1.0};
            };

            FoliatedStateSpace(ConfigurationSpaceConstPtr space, constraints::ConstraintSet constraints,
                               projection::ProjectorType projector = projection::ProjectorType::Progressive,
                               projection::ProjectorSettings projectorSettings = projection::ProjectorSettings(),
                               constraints::SolverSettings solverSettings = constraints::SolverSettings());

            /** \brief The constraints and the current leaf (their right-hand sides). */
            const constraints::ConstraintSet &constraints() const
            {
                return constraints_;
            }
            /** \brief Choose the leaf: the right-hand sides, or the leaf through q. Call before planning
                (projectors made earlier are rebuilt). */
            void setLeaf(const Eigen::Ref<const Eigen::VectorXd> &leaf);
            void setLeafFromConfiguration(const Eigen::Ref<const Eigen::VectorXd> &q);

            projection::ProjectorType projectorType() const
            {
                return projectorType_;
            }
            void setProjectorType(projection::ProjectorType type);
            const projection::ProjectorSettings &projectorSettings() const
            {
                return projectorSettings_;
            }
            const constraints::SolverSettings &solverSettings() const
            {
                return solverSettings_;
            }

            /** \brief Project a configuration onto the leaf (true on success). */
            bool project(Eigen::Ref<Eigen::VectorXd> q) const;
            bool project(ompl::base::State *state) const;
            /** \brief Whether the configuration satisfies the constraints within the solver tolerance. */
            bool isSatisfied(const Eigen::Ref<const Eigen::VectorXd> &q) const;
            bool isSatisfied(const ompl::base::State *state) const;
            /** \brief Continuous projection of the straight path from → to (IPs in result). */
            bool projectPath(const Eigen::Ref<const Eigen::VectorXd> &from, const Eigen::Ref<const Eigen::VectorXd> &to,
                             projection::PathProjection &result) const;
            /** \brief The certified curve of the motion between q1 and q2, the same for q1 → q2 and q2 → q1
                (what OMPL's PathSimplifier assumes: it checks s0 → s1 and may keep s1 → s0): the projection of
                the straight path from c1, the first of the two in canonicalOrder, or, if only that one is
                certified, the reverse of the projection from c2, the other. When it joins them (the return
                value), `path` holds its IPs from c1 to c2 and `reversed` says whether c1 is q2; otherwise
                `path` is the validated prefix of the projection from q1 (reversed false). */
            bool motionCurve(const Eigen::Ref<const Eigen::VectorXd> &q1, const Eigen::Ref<const Eigen::VectorXd> &q2,
                             projection::PathProjection &path, bool &reversed) const;
            /** \brief Lexicographic order of the coordinates (true if equal): which end of a motion its curve
                starts from. */
            static bool canonicalOrder(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b);

            /** \brief The point at parameter t of the projected segment between two consecutive IPs. */
            bool interpolateSegment(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                                    double t, Eigen::Ref<Eigen::VectorXd> out) const;

            /** \brief Along the continuous projection of from → to (or of its validated prefix). */
            void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                             ompl::base::State *state) const override;
            void copyState(ompl::base::State *destination, const ompl::base::State *source) const override;
            bool equalStates(const ompl::base::State *a, const ompl::base::State *b) const override;
            ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
            ompl::base::State *allocState() const override;
            void freeState(ompl::base::State *state) const override;
            void printState(const ompl::base::State *state, std::ostream &out) const override;
            void printSettings(std::ostream &out) const override;
            /** \brief Serialized as q, then graph state, leaf index and transition, then the recorded motion
                (transition, parameter, ends). */
            unsigned int getSerializationLength() const override;
            void serialize(void *serialization, const ompl::base::State *state) const override;
            void deserialize(ompl::base::State *state, const void *serialization) const override;

            /** \brief The point at t of a motion from → to whose projected path is P (from P.front()):
                on the path at fraction t of its length if it reached `to`; otherwise by the length
                t · d(from, to) along P, or `from` itself unless that brings it at least half that length
                closer to `to` (see the implementation: what keeps RRTConnect's connect loop finite). True iff
                `out` is the point at t of a curve that reached `to`. */
            bool pointOnMotion(const std::vector<Eigen::VectorXd> &P, const model::PathWalker::Curve &curve, bool reached,
                               const Eigen::Ref<const Eigen::VectorXd> &from, const Eigen::Ref<const Eigen::VectorXd> &to,
                               double t, Eigen::Ref<Eigen::VectorXd> out) const;
            /** \brief Whether s1 → s2 is a piece of a motion recorded in s2 or s1: both on one recorded motion,
                or one of them on a recorded motion that the other ends (configuration within 1e-9 of that
                end). Looks at the records only; the caller recomputes the motion's curve and checks that it
                passes through both (onMotionCurve). */
            bool motionPiece(const ompl::base::State *s1, const ompl::base::State *s2, MotionPiece &piece) const;
            /** \brief Whether q is the point at parameter u of the curve through P (pointAt, within 1e-5). */
            bool onMotionCurve(const std::vector<Eigen::VectorXd> &P, const model::PathWalker::Curve &curve, double u,
                               const Eigen::Ref<const Eigen::VectorXd> &q) const;
            /** \brief Record in `state` the motion from → to (transition, parameter u) / erase the record. */
            void recordMotion(ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &from,
                              const Eigen::Ref<const Eigen::VectorXd> &to, int transition, double u) const;
            void clearMotion(ompl::base::State *state) const;
            /** \brief Walk the piece between the parameters `begin` and `end` (end < begin: backwards) of the curve
                through P, from s1 to s2, on the samples the whole motion's walk takes
                (model::PathWalker::walkPart), s1 included: as walkMotion, the fraction being that of the piece;
                `label` gets the last valid state and its parameter on the whole curve. */
            bool walkPiece(ompl::base::SpaceInformation *si, const std::vector<Eigen::VectorXd> &P,
                           const model::PathWalker::Curve &curve, double begin, double end, const ompl::base::State *s1,
                           const ompl::base::State *s2, ompl::base::State *lastValid, double *fraction,
                           const std::function<void(ompl::base::State *, double)> &label) const;

            /** \brief Walk the projected path P of a motion from s1 for validity (model::PathWalker, the
                validity-checking resolution as configuration-space step); the last valid state (labelled
                by `label` if given, with its chord-length parameter on P) and its fraction of the motion. True
                iff reached and all valid. */
            bool walkMotion(ompl::base::SpaceInformation *si, const std::vector<Eigen::VectorXd> &P, bool reached,
                            const ompl::base::State *s1, ompl::base::State *lastValid, double *fraction,
                            const std::function<model::PathWalker::Curve(const std::vector<Eigen::VectorXd> &)> &makeCurve,
                            const std::function<void(ompl::base::State *, double)> &label = {}) const;

            /** \brief Install the FoliatedMotionValidator on si (call before si->setup()). */
            static void installMotionValidator(const ompl::base::SpaceInformationPtr &si);

            /** \brief Statistics since construction. */
            std::size_t pathProjections() const
            {
                return pathProjections_;
            }
            std::size_t pathProjectionFailures() const
            {
                return pathProjectionFailures_;
            }

        private:
            /** The motion s1 → s2 as the whole of its curve (motionCurve; piece: its ends c1, c2 and the
                parameters of s1 and s2, 0 and 1 or 1 and 0); true iff the curve joins them. */
            bool ordinaryCurve(const ompl::base::State *s1, const ompl::base::State *s2, MotionPiece &piece,
                               projection::PathProjection &path) const;
            /** The certified curve of the recorded motion of `piece` on this leaf, through s1 and s2. */
            bool pieceCurve(const ompl::base::State *s1, const ompl::base::State *s2, MotionPiece &piece,
                            projection::PathProjection &path) const;
            friend class FoliatedMotionValidator;
            using ProjectorPool = util::WorkspacePool<projection::PathProjector>;
            void rebuildPool();

            constraints::ConstraintSet constraints_;
            projection::ProjectorType projectorType_;
            projection::ProjectorSettings projectorSettings_;
            constraints::SolverSettings solverSettings_;
            std::shared_ptr<ProjectorPool> projectors_;
            mutable std::atomic<std::size_t> pathProjections_{0}, pathProjectionFailures_{0};
        };

        /** \brief Samples uniformly in the ambient space and projects onto the leaf (retries a few
            times when a projection fails). */
        class FoliatedStateSampler : public ompl::base::StateSampler
        {
        public:
            explicit FoliatedStateSampler(const FoliatedStateSpace *space);
            void sampleUniform(ompl::base::State *state) override;
            void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
            void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;

        private:
            const FoliatedStateSpace *foliated_;
            ConfigurationStateSampler ambient_;
            unsigned int attempts_{10};
        };

        /** \brief A motion is valid when its curve (FoliatedStateSpace::motionCurve, the same both ways, or
            the piece of a recorded motion) joins its ends and every sample of it at the validity-checking
            resolution is valid, both ends included: s1 → s2 and s2 → s1 are accepted or refused together. */
        class FoliatedMotionValidator : public ompl::base::MotionValidator
        {
        public:
            explicit FoliatedMotionValidator(const ompl::base::SpaceInformationPtr &si);
            explicit FoliatedMotionValidator(ompl::base::SpaceInformation *si);
            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
            bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                             std::pair<ompl::base::State *, double> &lastValid) const override;

        protected:
            /** \brief Walk the projected path s1 → s2: whether the whole motion is valid; stores in
                *fraction (if not null) the parameter (fraction of its length) of the last valid point and
                that point in lastValid (if not null). Spaces with other motions override it. */
            virtual bool walk(const ompl::base::State *s1, const ompl::base::State *s2, ompl::base::State *lastValid,
                              double *fraction) const;

        private:
            const FoliatedStateSpace *space_;
        };
    }  // namespace spaces
}  // namespace ompl_manip

#endif
