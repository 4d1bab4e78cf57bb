/* ompl_manip — a drop-in replacement for ompl::base::ProjectedStateSpace whose
 * geodesics are continuous by certificate (thesis Sec. 2.2).
 *
 * ompl::base::ProjectedStateSpace walks from `from` toward `to` in steps of
 * delta, projecting each step onto the manifold with Newton's method. Each
 * step is checked only by its length (at most lambda * delta), so when the
 * projection of the straight path is discontinuous (a fold of the manifold,
 * another inverse-kinematics branch, a singularity) the walk may cross to
 * another solution branch without noticing.
 *
 * ContinuousProjectedStateSpace projects the straight path from → to with a
 * projection::PathProjector (Progressive, Alg. 2.1, by default): its
 * interpolation points (IPs) carry a continuity certificate (Lemma 2.1), so
 * the projection of the straight segment between two consecutive IPs is a
 * continuous constrained path. The geodesic is that path sampled so that
 * consecutive states are at most about delta apart; a path the projector
 * cannot certify is refused, up to the last certified IP.
 *
 * Everything OMPL's constrained demos do works unchanged: the constructor is
 * ProjectedStateSpace's, and ConstrainedSpaceInformation,
 * ConstrainedValidStateSampler, ConstrainedMotionValidator, setDelta,
 * setLambda, the constraint's setTolerance / setMaxIterations (read at every
 * call), registerProjection, clear() and every geometric planner that works on
 * ProjectedStateSpace. The ambient space must be a
 * ompl::base::RealVectorStateSpace (its bounds bound the solver's iterates)
 * or an ompl_manip ConfigurationStateSpace whose components are all RealVector.
 *
 * A user ompl::base::Constraint is evaluated through constraints::OmplFunction
 * and projected by our NewtonRaphsonSolver. Its Lipschitz constant is unknown:
 * it is estimated by sampling once per setup and only sizes the steps; every
 * certified step must also pass the a-posteriori check of PathProjector (the
 * solver's Jacobians at both ends of the step differ by less than σ_r at its
 * start, Lemma 2.2), and a rank-deficient point certifies nothing (see
 * projection/PathProjector.h for exactly what is guaranteed). An ompl_manip
 * constraints::OmplConstraint is used through its own ConstraintSet, which
 * keeps its analytic Lipschitz bound (Appendix A) where that bound is proven.
 *
 * Thread safety: discreteGeodesic, interpolate, projectState and the samplers
 * may run on several threads at once (projectors come from a
 * util::WorkspacePool). The setters are configuration-time only.
 */
#ifndef OMPL_MANIP_SPACES_CONTINUOUS_PROJECTED_STATE_SPACE_
#define OMPL_MANIP_SPACES_CONTINUOUS_PROJECTED_STATE_SPACE_

#include "ompl_manip/constraints/NewtonRaphsonSolver.h"
#include "ompl_manip/projection/PathProjector.h"
#include "ompl_manip/util/WorkspacePool.h"

#include <ompl/base/spaces/constraint/ConstrainedStateSpace.h>

#include <atomic>
#include <memory>

namespace ompl_manip
{
    namespace spaces
    {
        OMPL_CLASS_FORWARD(ContinuousProjectedStateSpace);

        /** \brief Samples the ambient space (the ambient sampler) and projects onto the manifold
            through our solver; retries until the projection succeeds within bounds (at most
            ContinuousProjectedStateSpace::getSampleAttempts() times), so that every returned
            state satisfies the constraint. */
        class ContinuousProjectedStateSampler : public ompl::base::WrapperStateSampler
        {
        public:
            ContinuousProjectedStateSampler(const ContinuousProjectedStateSpace *space,
                                            ompl::base::StateSamplerPtr sampler);

            void sampleUniform(ompl::base::State *state) override;
            void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
            void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;

        private:
            const ContinuousProjectedStateSpace *cspace_;
        };

        class ContinuousProjectedStateSpace : public ompl::base::ConstrainedStateSpace
        {
        public:
            /** \brief Interpolation points per delta of path length the projector may create before it
                gives up, when ProjectorSettings::maxPointsPerUnitLength is not positive (the default
                here): N_max = DEFAULT_POINTS_PER_DELTA / delta, 200 per unit at OMPL's delta = 0.05.
                The thesis's N_max = 20 suits its Lipschitz constants; with the Appendix A bound of
                an arm (K ≈ 8.5 for the UR5 gripper pose, σ_r ≈ 0.1) the continuity radius σ_r / K is
                about 0.01, far below 1 / 20. The geodesic is validated every delta whatever the IP
                density, so this caps the projector's work at 10 IPs per validated state. */
            static constexpr double DEFAULT_POINTS_PER_DELTA = 10.0;

            /** \brief Same arguments as ompl::base::ProjectedStateSpace. Throws ompl::Exception if the
                ambient space is not a vector space or does not match the constraint. */
            ContinuousProjectedStateSpace(const ompl::base::StateSpacePtr &ambientSpace,
                                          const ompl::base::ConstraintPtr &constraint);
            ~ContinuousProjectedStateSpace() override;

            /** @name ConstrainedStateSpace
                @{ */

            ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
            ompl::base::StateSamplerPtr allocStateSampler() const override;

            /** \brief Project the straight path from → to with the path projector, then walk its
                interpolation points (IPs): between two IPs farther than delta apart, the projections of
                the straight segment between them (PathProjector::interpolate, continuous by the
                certificate) are inserted, and where IPs are closer than delta only some become states,
                so that consecutive states are at most delta apart. (A sampled step longer than delta
                even after halving the parameter step ten times is accepted up to lambda * delta and
                refused beyond: a safety net the certificate makes moot.) Every state after `from` is
                checked with the SpaceInformation's validity checker unless `interpolate` is true; the
                walk stops before the first invalid state, or when the length exceeds
                lambda * distance(from, to). `from` must satisfy the constraint. If geodesic is not null
                it receives a copy of `from`, the intermediate states and the last state reached (a copy
                of `to` if reached); the caller frees them. Returns whether `to` was reached: the
                projector certified the whole path, `to` satisfies the constraint, and nothing stopped
                the walk. */
            bool discreteGeodesic(const ompl::base::State *from, const ompl::base::State *to, bool interpolate = false,
                                  std::vector<ompl::base::State *> *geodesic = nullptr) const override;

            /** \brief As ompl::base::ConstrainedStateSpace::interpolate: the state of the discrete
                geodesic from → to (discreteGeodesic with interpolate = true, the same states the motion
                validator checks) at fraction t of its length (geodesicInterpolate). t = 0 is `from`;
                t = 1 is the last state the geodesic reaches. */
            void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                             ompl::base::State *state) const override;

            /** \brief ConstrainedStateSpace::setup(), then rebuild the solver model if the ambient
                bounds changed since construction. */
            void setup() override;

            /** \brief ConstrainedStateSpace::clear() and resetStatistics() (OMPL's benchmarks call
                clear() before every run, so the statistics are per run). */
            void clear() override;

            void printSettings(std::ostream &out) const override;

            /** @} */

            /** @name Projection
                @{ */

            /** \brief Project a state in place through our solver (tolerance and iteration limit from
                the constraint). Returns whether it now satisfies the constraint within bounds. */
            bool projectState(ompl::base::State *state) const;
            bool project(Eigen::Ref<Eigen::VectorXd> x) const;

            /** \brief The path projector of the geodesics (Progressive by default). Pointwise has no
                continuity certificate: it reproduces ProjectedStateSpace's behaviour. */
            void setProjector(projection::ProjectorType type);
            projection::ProjectorType getProjector() const
            {
                return projectorType_;
            }
            /** \brief Projector parameters (N_max, λ_min, K, …). A non-positive lipschitz means "from the
                constraints": the analytic bound of an OmplConstraint, else a sampled estimate. A
                non-positive maxPointsPerUnitLength (the default) means DEFAULT_POINTS_PER_DELTA / delta. */
            void setProjectorSettings(const projection::ProjectorSettings &settings);
            const projection::ProjectorSettings &getProjectorSettings() const
            {
                return projectorSettings_;
            }
            /** \brief Solver parameters (step policy, line search, …); the tolerance and the iteration
                limit are always the constraint's getTolerance() / getMaxIterations(). */
            void setSolverSettings(const constraints::SolverSettings &settings);
            const constraints::SolverSettings &getSolverSettings() const
            {
                return solverSettings_;
            }
            /** \brief The Lipschitz constant K the projectors use (continuity radius σ_r / K). */
            double getLipschitzConstant() const
            {
                return lipschitz_;
            }
            /** \brief How many times the samplers retry a failed projection (default 100). */
            void setSampleAttempts(unsigned int attempts);
            unsigned int getSampleAttempts() const
            {
                return sampleAttempts_;
            }

            /** \brief The solver's model of the ambient space and the constraints it projects onto. */
            const model::ConfigurationSpace &configurationSpace() const
            {
                return *configurationSpace_;
            }
            const constraints::ConstraintSet &constraintSet() const
            {
                return constraintSet_;
            }

            /** @} */

            /** @name Statistics (since construction, the last clear() or resetStatistics())
                @{ */

            /** \brief discreteGeodesic calls. */
            std::size_t getGeodesicCount() const
            {
                return geodesics_.load();
            }
            /** \brief Geodesics the projector refused: it could not certify the projection of the
                straight path as continuous all the way (or the target could not be projected), or a
                step longer than lambda * delta was found while sampling a certified segment. */
            std::size_t getRefusedGeodesicCount() const
            {
                return refused_.load();
            }
            /** \brief The largest step between consecutive states of every geodesic returned (or walked)
                since the last reset: a value above lambda * delta would be a jump (it never is, by
                construction). */
            double getLargestStep() const
            {
                return largestStep_.load();
            }
            void resetStatistics();

            /** @} */

        private:
            struct Workspace;
            using WorkspaceHandle = util::WorkspacePool<Workspace>::Handle;

            /** \brief Read the ambient bounds into configurationSpace_, (re)create the projector pool
                and compute K. */
            void build();
            void resetPool();
            /** \brief N_max in effect (automatic unless set). */
            double maxPointsPerUnitLength() const;
            std::unique_ptr<projection::PathProjector> makeProjector() const;
            /** \brief A workspace whose solver has the constraint's current tolerance and iteration limit. */
            WorkspaceHandle acquire() const;
            /** \brief Truncate the IPs to the prefix whose polyline length is within maxLength (returns
                whether nothing was cut); fills the cumulative lengths. */
            bool truncateToLength(std::vector<Eigen::VectorXd> &points, double maxLength,
                                  std::vector<double> &cumulative) const;
            void recordStep(double step) const;

            std::shared_ptr<model::ConfigurationSpace> configurationSpace_;
            constraints::ConstraintSet constraintSet_;
            projection::ProjectorType projectorType_{projection::ProjectorType::Progressive};
            projection::ProjectorSettings projectorSettings_;
            constraints::SolverSettings solverSettings_;
            double lipschitz_{-1.0};
            unsigned int sampleAttempts_{100};
            Eigen::VectorXd boundsLow_, boundsHigh_;
            std::unique_ptr<util::WorkspacePool<Workspace>> pool_;

            mutable std::atomic<std::size_t> geodesics_{0};
            mutable std::atomic<std::size_t> refused_{0};
            mutable std::atomic<double> largestStep_{0.0};
        };
    }  // namespace spaces
}  // namespace ompl_manip

#endif
