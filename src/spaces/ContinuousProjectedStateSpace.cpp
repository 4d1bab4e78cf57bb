#include "ompl_manip/spaces/ContinuousProjectedStateSpace.h"

#include "ompl_manip/constraints/OmplConstraint.h"
#include "ompl_manip/spaces/ConfigurationStateSpace.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_manip
{
    namespace spaces
    {
        namespace ob = ompl::base;
        using ConstVectorMap = Eigen::Map<const Eigen::VectorXd>;

        namespace
        {
            /** \brief How many times a segment's parameter step may be halved when two consecutive
                samples of a certified segment are farther apart than lambda * delta. */
            constexpr unsigned int maxStepHalvings = 10;

            const Eigen::Map<Eigen::VectorXd> &vec(const ob::State *state)
            {
                return *state->as<ob::ConstrainedStateSpace::StateType>();
            }
        }  // namespace

        /** Per-thread scratch of the geodesic computation: one projector (solver included) and the
            vectors and state the walk fills. */
        struct ContinuousProjectedStateSpace::Workspace
        {
            Workspace(const ContinuousProjectedStateSpace *s, std::unique_ptr<projection::PathProjector> p)
              : space(s)
              , projector(std::move(p))
              , q(s->getAmbientDimension())
              , previous(s->getAmbientDimension())
              , emitted(s->getAmbientDimension())
              , pending(s->getAmbientDimension())
              , target(s->getAmbientDimension())
              , scratch(s->allocState())
            {
            }
            ~Workspace()
            {
                space->freeState(scratch);
            }
            Workspace(const Workspace &) = delete;
            Workspace &operator=(const Workspace &) = delete;

            const ContinuousProjectedStateSpace *space;
            std::unique_ptr<projection::PathProjector> projector;
            projection::PathProjection projection;
            std::vector<double> cumulative;
            Eigen::VectorXd q, previous, emitted, pending, target;
            ob::State *scratch;
        };

        // ------------------------------------------------------------------ sampler

        ContinuousProjectedStateSampler::ContinuousProjectedStateSampler(const ContinuousProjectedStateSpace *space,
                                                                         ob::StateSamplerPtr sampler)
          : ob::WrapperStateSampler(space, std::move(sampler)), cspace_(space)
        {
        }

        void ContinuousProjectedStateSampler::sampleUniform(ob::State *state)
        {
            for (unsigned int i = 0; i < cspace_->getSampleAttempts(); ++i)
            {
                ob::WrapperStateSampler::sampleUniform(state);
                if (cspace_->projectState(state))
                    return;
            }
        }

        void ContinuousProjectedStateSampler::sampleUniformNear(ob::State *state, const ob::State *near, double distance)
        {
            for (unsigned int i = 0; i < cspace_->getSampleAttempts(); ++i)
            {
                ob::WrapperStateSampler::sampleUniformNear(state, near, distance);
                if (cspace_->projectState(state))
                    return;
            }
        }

        void ContinuousProjectedStateSampler::sampleGaussian(ob::State *state, const ob::State *mean, double stdDev)
        {
            for (unsigned int i = 0; i < cspace_->getSampleAttempts(); ++i)
            {
                ob::WrapperStateSampler::sampleGaussian(state, mean, stdDev);
                if (cspace_->projectState(state))
                    return;
            }
        }

        // ------------------------------------------------------------------ space

        ContinuousProjectedStateSpace::ContinuousProjectedStateSpace(const ob::StateSpacePtr &ambientSpace,
                                                                     const ob::ConstraintPtr &constraint)
          : ob::ConstrainedStateSpace(ambientSpace, constraint)
        {
            setName("ContinuousProjected" + space_->getName());
            projectorSettings_.maxPointsPerUnitLength = 0.0;  // automatic: DEFAULT_POINTS_PER_DELTA / delta
            if (constraint_->getAmbientDimension() != n_)
                throw ompl::Exception("ContinuousProjectedStateSpace: the constraint takes " +
                                      std::to_string(constraint_->getAmbientDimension()) +
                                      " coordinates, the ambient space '" + space_->getName() + "' has " +
                                      std::to_string(n_));
            if (auto adapter = std::dynamic_pointer_cast<constraints::OmplConstraint>(constraint_))
            {
                // Our own constraints: keep their functions (and analytic Lipschitz bounds) and solver settings.
                constraintSet_ = adapter->constraints();
                solverSettings_ = adapter->settings();
            }
            else
            {
                auto function = std::make_shared<constraints::OmplFunction>(constraint_, "ompl constraint");
                constraintSet_.add(std::make_shared<constraints::Constraint>(function));
            }
            build();
        }

        ContinuousProjectedStateSpace::~ContinuousProjectedStateSpace()
        {
            pool_.reset();  // the workspaces free their states through this space
        }

        void ContinuousProjectedStateSpace::build()
        {
            auto cs = std::make_shared<model::ConfigurationSpace>();
            Eigen::VectorXd low, high;
            if (auto rv = std::dynamic_pointer_cast<ob::RealVectorStateSpace>(space_))
            {
                const ob::RealVectorBounds &b = rv->getBounds();
                low = ConstVectorMap(b.low.data(), static_cast<Eigen::Index>(b.low.size()));
                high = ConstVectorMap(b.high.data(), static_cast<Eigen::Index>(b.high.size()));
                if (low.size() != static_cast<Eigen::Index>(n_) || high.size() != static_cast<Eigen::Index>(n_))
                    throw ompl::Exception("ContinuousProjectedStateSpace: the bounds of '" + space_->getName() +
                                          "' do not have " + std::to_string(n_) + " coordinates");
                cs->addRealVector("ambient", low, high);
            }
            else if (auto c = std::dynamic_pointer_cast<ConfigurationStateSpace>(space_))
            {
                if (!c->configurationSpace().isVectorSpace())
                    throw ompl::Exception("ContinuousProjectedStateSpace: the ambient ConfigurationStateSpace '" +
                                          space_->getName() +
                                          "' has Lie-group components; OMPL's constrained spaces need R^n "
                                          "(use FoliatedStateSpace)");
                *cs = c->configurationSpace();
                low.resize(0);
                high.resize(0);
            }
            else
                throw ompl::Exception("ContinuousProjectedStateSpace: the ambient space '" + space_->getName() +
                                      "' must be a RealVectorStateSpace (or a vector ConfigurationStateSpace)");
            if (cs->nq() != static_cast<int>(n_) || constraintSet_.nq() != cs->nq())
                throw ompl::Exception("ContinuousProjectedStateSpace: the ambient space has " + std::to_string(cs->nq()) +
                                      " coordinates, the constraints '" + constraintSet_.describe() + "' take " +
                                      std::to_string(constraintSet_.nq()));
            configurationSpace_ = std::move(cs);
            boundsLow_ = low;
            boundsHigh_ = high;

            // K once for every projector of the pool (a sampled estimate is costly and must not differ
            // between threads).
            lipschitz_ = -1.0;
            if (projectorSettings_.lipschitz > 0.0)
                lipschitz_ = projectorSettings_.lipschitz;
            else
                lipschitz_ = makeProjector()->lipschitzConstant();
            resetPool();
        }

        std::unique_ptr<projection::PathProjector> ContinuousProjectedStateSpace::makeProjector() const
        {
            projection::ProjectorSettings settings = projectorSettings_;
            settings.maxPointsPerUnitLength = maxPointsPerUnitLength();
            if (lipschitz_ > 0.0)
                settings.lipschitz = lipschitz_;
            std::shared_ptr<const model::ConfigurationSpace> cs = configurationSpace_;
            switch (projectorType_)
            {
                case projection::ProjectorType::Pointwise:
                    return std::make_unique<projection::PointwiseProjector>(cs, constraintSet_, settings,
                                                                           solverSettings_);
                case projection::ProjectorType::Progressive:
                    return std::make_unique<projection::ProgressiveProjector>(cs, constraintSet_, settings,
                                                                             solverSettings_);
                case projection::ProjectorType::Global:
                    return std::make_unique<projection::GlobalProjector>(cs, constraintSet_, settings, solverSettings_);
                case projection::ProjectorType::RecursiveHermite:
                    return std::make_unique<projection::RecursiveHermiteProjector>(cs, constraintSet_, settings,
                                                                                  solverSettings_);
            }
            throw ompl::Exception("ContinuousProjectedStateSpace: unknown projector type");
        }

        void ContinuousProjectedStateSpace::resetPool()
        {
            pool_ = std::make_unique<util::WorkspacePool<Workspace>>(
                [this]() { return std::make_unique<Workspace>(this, makeProjector()); });
        }

        ContinuousProjectedStateSpace::WorkspaceHandle ContinuousProjectedStateSpace::acquire() const
        {
            WorkspaceHandle ws = pool_->acquire();
            constraints::SolverSettings &s = ws->projector->solver().settings();
            // Every level within ε/√levels: the stacked error (what OMPL's isSatisfied measures) is then within ε.
            const unsigned int levels = std::max(1u, constraintSet_.levels());
            s.tolerance = constraint_->getTolerance() / std::sqrt(static_cast<double>(levels));
            s.maxIterations = constraint_->getMaxIterations();
            ws->projector->settings().maxPointsPerUnitLength = maxPointsPerUnitLength();  // delta may have changed
            return ws;
        }

        double ContinuousProjectedStateSpace::maxPointsPerUnitLength() const
        {
            return projectorSettings_.maxPointsPerUnitLength > 0.0 ? projectorSettings_.maxPointsPerUnitLength :
                                                                     DEFAULT_POINTS_PER_DELTA / delta_;
        }

        void ContinuousProjectedStateSpace::setup()
        {
            ob::ConstrainedStateSpace::setup();
            if (auto rv = std::dynamic_pointer_cast<ob::RealVectorStateSpace>(space_))
            {
                const ob::RealVectorBounds &b = rv->getBounds();
                const Eigen::Index n = static_cast<Eigen::Index>(b.low.size());
                if (n != boundsLow_.size() || ConstVectorMap(b.low.data(), n) != boundsLow_ ||
                    ConstVectorMap(b.high.data(), n) != boundsHigh_)
                    build();
            }
        }

        void ContinuousProjectedStateSpace::clear()
        {
            ob::ConstrainedStateSpace::clear();
            resetStatistics();
        }

        void ContinuousProjectedStateSpace::resetStatistics()
        {
            geodesics_ = 0;
            refused_ = 0;
            largestStep_ = 0.0;
        }

        void ContinuousProjectedStateSpace::recordStep(double step) const
        {
            double current = largestStep_.load();
            while (step > current && !largestStep_.compare_exchange_weak(current, step))
            {
            }
        }

        void ContinuousProjectedStateSpace::setProjector(projection::ProjectorType type)
        {
            projectorType_ = type;
            resetPool();
        }

        void ContinuousProjectedStateSpace::setProjectorSettings(const projection::ProjectorSettings &settings)
        {
            const bool lipschitzChanged = settings.lipschitz != projectorSettings_.lipschitz;
            projectorSettings_ = settings;
            if (lipschitzChanged)
                build();
            else
                resetPool();
        }

        void ContinuousProjectedStateSpace::setSolverSettings(const constraints::SolverSettings &settings)
        {
            solverSettings_ = settings;
            resetPool();
        }

        void ContinuousProjectedStateSpace::setSampleAttempts(unsigned int attempts)
        {
            sampleAttempts_ = std::max(1u, attempts);
        }

        ob::StateSamplerPtr ContinuousProjectedStateSpace::allocDefaultStateSampler() const
        {
            return std::make_shared<ContinuousProjectedStateSampler>(this, space_->allocDefaultStateSampler());
        }

        ob::StateSamplerPtr ContinuousProjectedStateSpace::allocStateSampler() const
        {
            return std::make_shared<ContinuousProjectedStateSampler>(this, space_->allocStateSampler());
        }

        bool ContinuousProjectedStateSpace::project(Eigen::Ref<Eigen::VectorXd> x) const
        {
            if (x.size() != static_cast<Eigen::Index>(n_))
                return false;
            WorkspaceHandle ws = acquire();
            return ws->projector->solver().solve(x) == constraints::SolverStatus::Success &&
                   configurationSpace_->satisfiesBounds(x);
        }

        bool ContinuousProjectedStateSpace::projectState(ob::State *state) const
        {
            return project(*state->as<StateType>());
        }

        bool ContinuousProjectedStateSpace::truncateToLength(std::vector<Eigen::VectorXd> &points, double maxLength,
                                                             std::vector<double> &cumulative) const
        {
            cumulative.assign(1, 0.0);
            for (std::size_t i = 1; i < points.size(); ++i)
            {
                const double l = cumulative.back() + configurationSpace_->distance(points[i - 1], points[i]);
                if (l > maxLength)
                {
                    points.resize(i);
                    return false;
                }
                cumulative.push_back(l);
            }
            return true;
        }

        bool ContinuousProjectedStateSpace::discreteGeodesic(const ob::State *from, const ob::State *to,
                                                             bool interpolate, std::vector<ob::State *> *geodesic) const
        {
            ++geodesics_;
            if (geodesic != nullptr)
            {
                geodesic->clear();  // as ProjectedStateSpace: the caller owns (and frees) what it held
                geodesic->push_back(cloneState(from));
            }
            if (!interpolate && si_ == nullptr)
                throw ompl::Exception("ContinuousProjectedStateSpace::discreteGeodesic: no SpaceInformation to check "
                                      "validity with (use ConstrainedSpaceInformation or setSpaceInformation)");
            const auto &a = vec(from);
            const auto &b = vec(to);
            const model::ConfigurationSpace &cs = *configurationSpace_;
            const double distance = cs.distance(a, b);
            if (distance == 0.0)
            {
                if (geodesic != nullptr)
                    geodesic->push_back(cloneState(to));
                return true;
            }

            WorkspaceHandle ws = acquire();
            projection::PathProjector &projector = *ws->projector;
            std::vector<Eigen::VectorXd> &points = ws->projection.points;
            const bool certified = projector.project(a, b, ws->projection);
            if (points.empty())
            {
                // `from` does not satisfy the constraint: nothing to walk.
                ++refused_;
                return false;
            }
            const bool endsAtTo = certified && cs.distance(points.back(), b) <= std::numeric_limits<double>::epsilon();

            const double stepBound = lambda_ * delta_;
            const double maxLength = lambda_ * distance * (1.0 + 1e-9) + 1e-12;
            // The projected path is sampled into candidates (the IPs, and between two IPs farther than
            // delta apart the projections of the straight segment between them); a candidate becomes a
            // state of the geodesic (validity-checked, stored) when the next one would be more than
            // delta from the last state: states are about delta apart even where IPs are denser.
            Eigen::VectorXd &q = ws->q;                // the current candidate
            Eigen::VectorXd &previous = ws->previous;  // the candidate before it
            Eigen::VectorXd &emitted = ws->emitted;    // the last state of the geodesic
            Eigen::VectorXd &pending = ws->pending;    // the last candidate, not a state yet
            bool hasPending = false;
            previous = points.front();
            emitted = points.front();
            auto *scratch = ws->scratch->as<StateType>();
            double total = 0.0, largest = 0.0;
            enum class Stop
            {
                None,
                Invalid,
                Refused,
                TooLong
            } stop = Stop::None;
            auto emit = [&](const Eigen::VectorXd &x) {
                scratch->copy(x);
                if (!interpolate && !si_->isValid(scratch))
                    return false;
                if (geodesic != nullptr)
                    geodesic->push_back(cloneState(scratch));
                largest = std::max(largest, cs.distance(emitted, x));
                emitted = x;
                return true;
            };
            for (std::size_t i = 1; i < points.size() && stop == Stop::None; ++i)
            {
                const Eigen::VectorXd &A = points[i - 1];
                const Eigen::VectorXd &B = points[i];
                const double nominalDt = 1.0 / std::max(1.0, std::ceil(cs.distance(A, B) / delta_));
                const double minDt = nominalDt / static_cast<double>(1u << maxStepHalvings);
                double dt = nominalDt, t = 0.0;
                while (t < 1.0)
                {
                    const double tn = 1.0 - t <= dt * (1.0 + 1e-9) ? 1.0 : t + dt;
                    if (tn >= 1.0)
                        q = B;
                    else if (!projector.interpolate(A, B, tn, q))
                    {
                        // The certificate says this converges; numerically it did not: stop here.
                        stop = Stop::Refused;
                        break;
                    }
                    // Consecutive candidates at most delta apart (the projection stretches the chord
                    // a little): halve the parameter step; beyond lambda * delta after every halving the
                    // segment is not continuous after all (a safety net, the certificate makes it rare).
                    const double step = cs.distance(previous, q);
                    if (step > delta_ && dt > minDt)
                    {
                        dt *= 0.5;
                        continue;
                    }
                    if (step > stepBound)
                    {
                        stop = Stop::Refused;
                        break;
                    }
                    dt = std::min(nominalDt, 2.0 * dt);
                    total += step;
                    if (total > maxLength)
                    {
                        stop = Stop::TooLong;
                        break;
                    }
                    if (hasPending && cs.distance(emitted, q) > delta_)
                    {
                        hasPending = false;
                        if (!emit(pending))
                        {
                            stop = Stop::Invalid;
                            break;
                        }
                    }
                    pending = q;
                    hasPending = true;
                    previous = q;
                    t = tn;
                }
            }
            // The last candidate reached (`to` itself when nothing stopped the walk).
            if (stop != Stop::Invalid && hasPending && !emit(pending))
                stop = Stop::Invalid;
            if (!certified || stop == Stop::Refused)
                ++refused_;
            recordStep(largest);
            return endsAtTo && stop == Stop::None;
        }

        void ContinuousProjectedStateSpace::interpolate(const ob::State *from, const ob::State *to, double t,
                                                        ob::State *state) const
        {
            // As ompl::base::ConstrainedStateSpace: a state of the discrete geodesic from → to (the one
            // discreteGeodesic walks, and the motion validator checks), chosen by its length along it
            // (geodesicInterpolate), so that PathGeometric::interpolate() emits checked states only.
            if (t <= 0.0)
            {
                copyState(state, from);
                return;
            }
            std::vector<ob::State *> geodesic;
            const bool reached = discreteGeodesic(from, to, true, &geodesic);
            if (geodesic.size() < 2)
                copyState(state, from);
            else if (reached)
                copyState(state, geodesicInterpolate(geodesic, std::min(t, 1.0)));
            else
            {
                // The geodesic stops short of `to`: move by the length t · d(from, to) along it, and stay
                // at `from` unless that brings the state at least half that length closer to `to`. A
                // planner stepping toward an unreachable target (RRTConnect's connect loop, which does
                // not poll its termination condition) then makes steps of a fixed length or none
                // (RRTConnect stops when a step does not move), instead of ever shorter ones.
                const double D = distance(from, to), step = std::min(t, 1.0) * D;
                double length = 0.0;
                for (std::size_t i = 1; i < geodesic.size(); ++i)
                    length += distance(geodesic[i - 1], geodesic[i]);
                const ob::State *chosen = length > 0.0 ? geodesicInterpolate(geodesic, std::min(1.0, step / length)) : from;
                copyState(state, distance(chosen, to) <= D - 0.5 * std::min(step, length) ? chosen : from);
            }
            for (ob::State *s : geodesic)
                freeState(s);
        }

        void ContinuousProjectedStateSpace::printSettings(std::ostream &out) const
        {
            const char *source = projectorSettings_.lipschitz > 0.0            ? "set by the user" :
                                 constraintSet_.lipschitzConstant() > 0.0 ? "analytic" :
                                                                             "sampled estimate";
            out << "ContinuousProjectedStateSpace '" << getName() << "' (ambient dimension " << n_
                << ", manifold dimension " << k_ << "): projector " << projection::projectorTypeName(projectorType_)
                << ", Lipschitz constant " << lipschitz_ << " (" << source << "), at most "
                << maxPointsPerUnitLength() << " interpolation points per unit length, delta " << delta_ << ", lambda "
                << lambda_ << ", tolerance " << constraint_->getTolerance() << ", max iterations "
                << constraint_->getMaxIterations() << ", constraints " << constraintSet_.describe() << std::endl;
        }
    }  // namespace spaces
}  // namespace ompl_manip
