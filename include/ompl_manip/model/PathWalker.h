/* ompl_manip — the one path walker: checks a path of the configuration space for validity
 * at a configuration-space step, whatever the path is made of.
 *
 * A path is a chain of points P_0 … P_n (interpolation points) and, between
 * consecutive points, a curve c_i(t), t ∈ [0, 1], c_i(0) = P_i, c_i(1) = P_{i+1}
 * (the straight geodesic for a plain motion, the projection of the straight
 * segment onto a constraint leaf for a constrained one). The walker samples
 * each curve so that CONSECUTIVE SAMPLES ARE AT MOST `step` APART in
 * configuration-space distance — it measures the distance between the
 * samples it evaluates, not only their parameters: where a curve moves
 * faster than its chord, the parameter step is halved until the spacing holds
 * (down to 2^-maxHalvings of its nominal parameter step; past that the curve jumps and the
 * walk stops there) — and calls a validity predicate on each sample.
 *
 * Orders:
 *  - Prefix: samples in path order, each checked as soon as it is evaluated;
 *    stops at the first invalid one: the result is the longest valid prefix.
 *  - AllOrNothing: the same, for callers that only want the verdict.
 *  - Bisection: every sample is evaluated in path order first (spacing
 *    enforced), then checked in van der Corput order (the middle first, then
 *    the quarters, …) so that a collision in the middle of a long motion is
 *    found early; all or nothing.
 * A sample the curve cannot evaluate (a projection that fails), a gap, a
 * non-finite configuration, the interrupt or the sample budget ends the walk:
 * nothing is ever skipped.
 *
 * A part of a chain (walkPart: between two chord-length parameters, either way) is walked on the
 * samples the whole chain's walk takes: the grid of each segment depends on that segment only, so
 * every sample strictly inside the part is one that walk() checks on the whole chain, and the part
 * adds its two ends (and, where an end is farther than `step` from its neighbour, samples between
 * them). A part of a valid chain is therefore valid when its end is.
 *
 * The walker owns scratch memory only (reused from call to call): one per
 * thread. It knows no constraints and no collision: the projection and
 * collision layers give it their curves and predicates.
 */
#ifndef OMPL_MANIP_MODEL_PATH_WALKER_
#define OMPL_MANIP_MODEL_PATH_WALKER_

#include "ompl_manip/model/ConfigurationSpace.h"

#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace ompl_manip
{
    namespace model
    {
        enum class WalkOrder
        {
            Prefix,
            AllOrNothing,
            Bisection
        };

        /** \brief Why a walk ended. */
        enum class WalkEnd
        {
            Complete,     ///< every sample valid, the last point reached
            Invalid,      ///< a sample failed the validity predicate
            Unevaluable,  ///< the curve could not give a sample (e.g. a projection failed)
            Gap,          ///< consecutive samples stayed farther than `step` apart after every halving
            Interrupted,  ///< the interrupt fired
            Budget        ///< more than maxSamples samples
        };
        const char *walkEndName(WalkEnd end);

        struct WalkSettings
        {
            double step{0.02};           ///< largest configuration-space distance between consecutive samples
            /** The parameter step may be halved down to 2^-maxHalvings of its nominal value (chord / step
                samples per segment) to bring samples within step; a curve that still moves farther over
                that parameter step jumps. */
            unsigned int maxHalvings{12};
            std::size_t maxSamples{1000000};  ///< hard cap on samples per walk
        };

        /** \brief The outcome. For Prefix, the last valid sample is (segment, t) with configuration
            lastValid; `length` is the configuration-space length walked along the samples up to it
            (for the other orders: the whole length if valid, else 0). */
        struct WalkResult
        {
            WalkEnd end{WalkEnd::Complete};
            std::size_t segment{0};  ///< segment i (curve P_i → P_{i+1}) of the last valid sample
            double t{0.0};           ///< its parameter on that segment
            Eigen::VectorXd lastValid;
            double length{0.0};
            std::size_t samples{0};  ///< samples evaluated
            bool valid() const
            {
                return end == WalkEnd::Complete;
            }
        };

        class PathWalker
        {
        public:
            /** \brief The point at t ∈ (0, 1) of the curve from P_segment to P_segment+1; false if it
                cannot be evaluated. Not called at t = 0 or t = 1 (the points themselves). */
            using Curve = std::function<bool(std::size_t segment, double t, Eigen::Ref<Eigen::VectorXd> out)>;
            using Validity = std::function<bool(const Eigen::Ref<const Eigen::VectorXd> &q)>;
            /** \brief Called on each accepted sample in path order (Prefix / AllOrNothing: after its
                check; Bisection: only when the whole path is valid), the first point included. */
            using Visitor = std::function<void(std::size_t segment, double t, const Eigen::VectorXd &q)>;

            explicit PathWalker(const ConfigurationSpace &space) : space_(&space)
            {
            }

            /** \brief Walk the chain `points` with `curve` between them. `valid` may be empty (every
                sample valid: a densification). The first point is not checked (it is the motion's
                start, valid by assumption) unless checkFirst. */
            WalkResult walk(const std::vector<Eigen::VectorXd> &points, const Curve &curve, const Validity &valid,
                            WalkOrder order, const WalkSettings &settings, const std::function<bool()> &interrupt = {},
                            const Visitor &visit = {}, bool checkFirst = false);

            /** \brief Walk the part of the chain between the chord-length parameters `from` and `to` (those of
                pointAt(); to < from walks it backwards), from qFrom to qTo, the points of the chain at those
                parameters as the caller holds them (a state's own configuration, equal to pointAt's up to
                rounding). The samples are qFrom, every sample of walk(points, …) strictly between the two
                ends, in the part's direction, and qTo; where an end lies farther than `step` from its
                neighbour, samples of the curve between them are added (halving, as walk() does). Orders,
                checkFirst, interrupt, budget and visitor as walk(); the part's samples are evaluated before
                any is checked. WalkResult::segment and t give the last valid sample's place on the whole
                chain (parameterOf() turns it into a chord-length parameter), `length` the length walked
                along the part. */
            WalkResult walkPart(const std::vector<Eigen::VectorXd> &points, const Curve &curve, double from, double to,
                                const Eigen::Ref<const Eigen::VectorXd> &qFrom, const Eigen::Ref<const Eigen::VectorXd> &qTo,
                                const Validity &valid, WalkOrder order, const WalkSettings &settings,
                                const std::function<bool()> &interrupt = {}, const Visitor &visit = {},
                                bool checkFirst = false);

            /** \brief The segment and local parameter of the chord-length parameter s ∈ [0, 1] (as pointAt()
                finds them): local ∈ [0, 1), except 1 on the last segment at s = 1. */
            std::pair<std::size_t, double> locate(const std::vector<Eigen::VectorXd> &points, double s) const;

            /** \brief The point at parameter s ∈ [0, 1] of the chain, s measured along the chords
                P_i → P_{i+1} (configuration-space distance): the curve of the chord that holds it, at
                the chord's local fraction. False if the curve cannot evaluate it. */
            bool pointAt(const std::vector<Eigen::VectorXd> &points, const Curve &curve, double s,
                         Eigen::Ref<Eigen::VectorXd> out) const;
            /** \brief The chord-length parameter (as pointAt) of the point at t on segment `segment`. */
            double parameterOf(const std::vector<Eigen::VectorXd> &points, std::size_t segment, double t) const;
            /** \brief Total chord length of the chain. */
            double chordLength(const std::vector<Eigen::VectorXd> &points) const;

            /** \brief The straight geodesic P_i → P_{i+1} of the space (ConfigurationSpace::interpolate). */
            Curve straight(const std::vector<Eigen::VectorXd> &points) const;

        private:
            struct Sample
            {
                std::size_t segment;
                double t;
                Eigen::VectorXd q;
            };
            /** Sample segment i as every walk does (its grid depends on that segment only): take(t, q, gap)
                on each sample in order, t = 1 being P_{i+1}; a false return stops (Invalid is returned).
                Counts evaluations in `samples`. */
            WalkEnd sampleSegment(const std::vector<Eigen::VectorXd> &points, std::size_t i, const Curve &curve,
                                  const WalkSettings &settings, const std::function<bool()> &interrupt,
                                  std::size_t &samples,
                                  const std::function<bool(double t, const Eigen::VectorXd &q, double gap)> &take);
            /** Append to samples_ the samples of the curve on segment i strictly between (ta, qa) and (tb, qb)
                that keep consecutive ones within the step (halving, as sampleSegment). */
            WalkEnd bridge(std::size_t i, const Curve &curve, double ta, const Eigen::VectorXd &qa, double tb,
                           const Eigen::VectorXd &qb, const WalkSettings &settings,
                           const std::function<bool()> &interrupt, std::size_t &samples, std::size_t &stored);
            void store(std::size_t &stored, std::size_t segment, double t, const Eigen::VectorXd &q);
            /** Bisection order over samples_[begin, end); visits `first` (if given) then the range on success. */
            WalkResult checkStored(WalkResult &r, std::size_t begin, std::size_t end, const Validity &valid,
                                   const std::function<bool()> &interrupt, const Visitor &visit,
                                   const Eigen::VectorXd *first);
            const ConfigurationSpace *space_;
            std::vector<Sample> samples_;
            std::vector<Sample> part_;  // walkPart: the grid samples inside the part, in chain order
            Eigen::VectorXd q_, previous_;
        };
    }  // namespace model
}  // namespace ompl_manip

#endif
