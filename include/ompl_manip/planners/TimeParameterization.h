/* ompl_manip — time parameterization of a manipulation path under velocity and acceleration limits.
 *
 * The knots of the trajectory are the configurations of ManipulationPath::densify(step), in order:
 * the trajectory passes through each of them exactly, at its knot time. The robot stops (zero
 * velocity) at the first and last knot of every segment: at every transition between states of
 * the Graph of Constraint (a grasp, a release, a way-point), as a manipulation executes.
 *
 * Between two knots p_k, p_{k+1} the motion is a cubic Hermite curve in the tangent space at p_k
 * (q(τ) = p_k ⊕ x(τ), x(0) = 0, x(T_k) = p_{k+1} ⊖ p_k, x'(0) = v_k, x'(T_k) = v_{k+1}); the velocity
 * reported is x'(τ), one coordinate per degree of freedom (ConfigurationSpace velocity layout).
 * Knot velocities are v_k = c_k ṡ_k, c_k the direction of the chord p_{k-1} → p_{k+1} per unit of
 * path length (Euclidean norm of the tangent coordinates). The path speeds ṡ_k come from a
 * forward-backward pass (time-optimal on the polyline of knots, as in discretized time-optimal path
 * parameterization): at each knot ṡ² is at most the velocity bound (|c_k,i| ṡ ≤ v_max,i) and the
 * bound of the curvature term with half the acceleration budget; between knots the tangential
 * acceleration uses the other half. The acceleration of each cubic is linear in time and its
 * velocity quadratic, so their largest values over each piece are known exactly; pieces above a
 * limit are slowed down (their knot speeds lowered, then the pass rerun) and, as the last resort,
 * the whole segment is slowed uniformly, which scales velocities by λ and accelerations by λ². The
 * limits thus hold at every instant, not only at the samples.
 *
 * Limits: TimingLimits holds one velocity and one acceleration limit per velocity coordinate;
 * fromDevice() takes the URDF <limit velocity> of every joint that has one and a default for the
 * others (floating and planar roots, a held object's coordinates), and one acceleration limit for
 * all (the scenario's `timing`).
 */
#ifndef OMPL_MANIP_PLANNERS_TIME_PARAMETERIZATION_
#define OMPL_MANIP_PLANNERS_TIME_PARAMETERIZATION_

#include "ompl_manip/model/Device.h"
#include "ompl_manip/planners/ManipulationPath.h"

#include <ostream>
#include <vector>

namespace ompl_manip
{
    namespace planners
    {
        /** \brief Velocity and acceleration limits, one per velocity coordinate (all > 0, finite). */
        struct TimingLimits
        {
            Eigen::VectorXd velocity;
            Eigen::VectorXd acceleration;

            /** \brief URDF velocity limits where a joint has one, `defaultVelocity` elsewhere, `acceleration`
                for every coordinate. std::invalid_argument if a value is not positive and finite. */
            static TimingLimits fromDevice(const model::Device &device, double acceleration, double defaultVelocity);
            /** \brief std::invalid_argument (naming the coordinate and value) unless both have nv entries,
                all positive and finite. */
            void validate(int nv) const;
        };

        /** \brief One instant of a trajectory. */
        struct TrajectorySample
        {
            double time{0.0};
            Eigen::VectorXd q;  ///< configuration (nq)
            Eigen::VectorXd v;  ///< velocity (nv)
            int segment{-1};    ///< segment of the manipulation path
            int transition{-1};
        };

        class Trajectory
        {
        public:
            Trajectory() = default;

            double duration() const
            {
                return knots_.empty() ? 0.0 : knots_.back().time;
            }
            /** \brief The knots: the densified path's configurations with their times and velocities. */
            const std::vector<TrajectorySample> &knots() const
            {
                return knots_;
            }
            /** \brief Indices (into knots()) where the robot stops: the ends of every segment. */
            const std::vector<std::size_t> &stops() const
            {
                return stops_;
            }
            /** \brief The trajectory at time t (clamped to [0, duration()]). */
            TrajectorySample at(double t) const;
            /** \brief Samples at 0, period, 2 period, … and at every stop and the end (sorted, each time once).
                std::invalid_argument unless period > 0. */
            std::vector<TrajectorySample> sample(double period) const;
            /** \brief The largest ratios |v_i| / v_max,i and |a_i| / a_max,i over the whole trajectory (exact
                over each cubic piece); both ≤ 1 for a trajectory made by timeParameterize. */
            void peakRatios(double &velocity, double &acceleration) const;
            const TimingLimits &limits() const
            {
                return limits_;
            }

            /** \brief JSON: {"duration", "period", "velocity_limits", "acceleration_limits", "samples": [{"t",
                "segment", "transition", "q", "v"}]} with the transition's name. */
            void writeJson(std::ostream &out, double period, const graph::ConstraintGraph &graph) const;
            /** \brief CSV: time,segment,transition,q0…,v0… with a header. */
            void writeCsv(std::ostream &out, double period, const graph::ConstraintGraph &graph) const;

        private:
            friend Trajectory timeParameterize(const ManipulationPath &, const TimingLimits &, double);
            /** The cubic between knot k and k+1 at τ ∈ [0, T_k]: tangent x, velocity x', acceleration x''. */
            void piece(std::size_t k, double tau, Eigen::VectorXd *x, Eigen::VectorXd *dx, Eigen::VectorXd *ddx) const;

            const model::ConfigurationSpace *space_{nullptr};
            graph::GraphStateSpacePtr owner_;  // keeps space_ alive
            TimingLimits limits_;
            std::vector<TrajectorySample> knots_;
            std::vector<Eigen::VectorXd> deltas_;  // p_{k+1} ⊖ p_k
            std::vector<std::size_t> stops_;
        };

        /** \brief The trajectory of a path (see the file comment), knots densified at `step` (configuration
            distance). std::invalid_argument on limits of the wrong size or value, or a step that is not
            positive. */
        Trajectory timeParameterize(const ManipulationPath &path, const TimingLimits &limits, double step = 0.01);
    }  // namespace planners
}  // namespace ompl_manip

#endif
