#include "ompl_manip/spaces/FoliatedStateSpace.h"

#include <ompl/util/Exception.h>

#include <cmath>
#include <cstring>

namespace ompl_manip
{
    namespace spaces
    {
        FoliatedStateSpace::FoliatedStateSpace(ConfigurationSpaceConstPtr space, constraints::ConstraintSet constraints,
                                               projection::ProjectorType projector,
                                               projection::ProjectorSettings projectorSettings,
                                               constraints::SolverSettings solverSettings)
          : ConfigurationStateSpace(std::move(space))
          , constraints_(std::move(constraints))
          , projectorType_(projector)
          , projectorSettings_(projectorSettings)
          , solverSettings_(solverSettings)
        {
            if (!constraints_.empty() && (constraints_.nq() != space_->nq() || constraints_.nv() != space_->nv()))
                throw ompl::Exception("FoliatedStateSpace: constraints '" + constraints_.describe() + "' take " +
                                      std::to_string(constraints_.nq()) + " coordinates, the space has " +
                                      std::to_string(space_->nq()));
            setName("Foliated" + getName());
            rebuildPool();
        }

        void FoliatedStateSpace::rebuildPool()
        {
            auto space = space_;
            auto set = constraints_;
            auto type = projectorType_;
            auto ps = projectorSettings_;
            auto ss = solverSettings_;
            projectors_ = std::make_shared<ProjectorPool>([=]() -> std::unique_ptr<projection::PathProjector> {
                switch (type)
                {
                    case projection::ProjectorType::Pointwise:
                        return std::make_unique<projection::PointwiseProjector>(space, set, ps, ss);
                    case projection::ProjectorType::Progressive:
                        return std::make_unique<projection::ProgressiveProjector>(space, set, ps, ss);
                    case projection::ProjectorType::Global:
                        return std::make_unique<projection::GlobalProjector>(space, set, ps, ss);
                    case projection::ProjectorType::RecursiveHermite:
                        return std::make_unique<projection::RecursiveHermiteProjector>(space, set, ps, ss);
                }
                return nullptr;
            });
        }

        void FoliatedStateSpace::setLeaf(const Eigen::Ref<const Eigen::VectorXd> &leaf)
        {
            constraints_.setLeaf(leaf);
            rebuildPool();
        }

        void FoliatedStateSpace::setLeafFromConfiguration(const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            constraints_.rightHandSideFromConfiguration(q);
            rebuildPool();
        }

        void FoliatedStateSpace::setProjectorType(projection::ProjectorType type)
        {
            projectorType_ = type;
            rebuildPool();
        }

        bool FoliatedStateSpace::project(Eigen::Ref<Eigen::VectorXd> q) const
        {
            auto p = projectors_->acquire();
            return p->solver().solve(q) == constraints::SolverStatus::Success;
        }

        bool FoliatedStateSpace::project(ompl::base::State *state) const
        {
            return project(configuration(state));
        }

        bool FoliatedStateSpace::isSatisfied(const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            auto p = projectors_->acquire();
            return p->solver().isSatisfied(q);
        }

        bool FoliatedStateSpace::isSatisfied(const ompl::base::State *state) const
        {
            return isSatisfied(configuration(state));
        }

        bool FoliatedStateSpace::projectPath(const Eigen::Ref<const Eigen::VectorXd> &from,
                                             const Eigen::Ref<const Eigen::VectorXd> &to,
                                             projection::PathProjection &result) const
        {
            auto p = projectors_->acquire();
            ++pathProjections_;
            const bool ok = p->project(from, to, result);
            if (!ok)
                ++pathProjectionFailures_;
            return ok;
        }

        bool FoliatedStateSpace::interpolateSegment(const Eigen::Ref<const Eigen::VectorXd> &a,
                                                    const Eigen::Ref<const Eigen::VectorXd> &b, double t,
                                                    Eigen::Ref<Eigen::VectorXd> out) const
        {
            if (t <= 0.0)
            {
                out = a;
                return true;
            }
            if (t >= 1.0)
            {
                out = b;
                return true;
            }
            auto p = projectors_->acquire();
            return p->interpolate(a, b, t, out);
        }

        void FoliatedStateSpace::interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                                             ompl::base::State *state) const
        {
            if (t <= 0.0)
            {
                copyState(state, from);
                return;
            }
            if (t >= 1.0)
            {
                copyState(state, to);
                return;
            }
            // Copies: `state` may be `from` or `to` (OMPL allows overlapping arguments).
            const Eigen::VectorXd qf = configuration(from), qt = configuration(to);
            const int graphState = from->as<StateType>()->graphState, leaf = from->as<StateType>()->leaf;
            projection::PathProjection path;
            const bool reached = projectPath(qf, qt, path) && space_->distance(path.points.back(), qt) < 1e-6;
            auto out = configuration(state);
            if (path.points.empty())
                out = qf;  // `from` is off the leaf: no motion
            else
            {
                auto p = projectors_->acquire();
                pointOnMotion(path.points, p->curve(path.points), reached, qf, qt, t, out);
            }
            auto *s = state->as<StateType>();
            s->graphState = graphState;
            s->leaf = leaf;
            s->transition = -1;
        }

        void FoliatedStateSpace::pointOnMotion(const std::vector<Eigen::VectorXd> &P, const model::PathWalker::Curve &curve,
                                               bool reached, const Eigen::Ref<const Eigen::VectorXd> &from,
                                               const Eigen::Ref<const Eigen::VectorXd> &to, double t,
                                               Eigen::Ref<Eigen::VectorXd> out) const
        {
            model::PathWalker walker(*space_);
            if (reached)
            {
                // On the certified path to `to`, at fraction t of its length (along the IP chords).
                if (!walker.pointAt(P, curve, t, out))
                    out = from;
                return;
            }
            // The motion stops short of `to` (the projection refused the rest, or `to` is off the leaf):
            // move by the absolute length t · d(from, to) along what was certified, and stay at `from`
            // unless that brings the state at least half that length closer to `to`. A planner that
            // steps "toward" an unreachable target (RRTConnect's connect loop, which does not poll its
            // termination condition) therefore makes steps of at least a fixed length or none at all:
            // it stops after finitely many, and the rule depends on the arguments only.
            const double D = space_->distance(from, to), total = walker.chordLength(P);
            const double step = t * D;
            if (!(total > 0.0) || !(step > 0.0) || !walker.pointAt(P, curve, std::min(1.0, step / total), out) ||
                !(space_->distance(out, to) <= D - 0.5 * std::min(step, total)))
                out = from;
        }

        void FoliatedStateSpace::copyState(ompl::base::State *destination, const ompl::base::State *source) const
        {
            ConfigurationStateSpace::copyState(destination, source);
            destination->as<StateType>()->graphState = source->as<StateType>()->graphState;
            destination->as<StateType>()->leaf = source->as<StateType>()->leaf;
            destination->as<StateType>()->transition = source->as<StateType>()->transition;
        }

        bool FoliatedStateSpace::equalStates(const ompl::base::State *a, const ompl::base::State *b) const
        {
            return ConfigurationStateSpace::equalStates(a, b) &&
                   a->as<StateType>()->graphState == b->as<StateType>()->graphState &&
                   a->as<StateType>()->leaf == b->as<StateType>()->leaf;
        }

        ompl::base::StateSamplerPtr FoliatedStateSpace::allocDefaultStateSampler() const
        {
            return std::make_shared<FoliatedStateSampler>(this);
        }

        ompl::base::State *FoliatedStateSpace::allocState() const
        {
            auto *state = new StateType();
            allocValues(state);
            return state;
        }

        void FoliatedStateSpace::freeState(ompl::base::State *state) const
        {
            auto *s = static_cast<StateType *>(state);
            freeValues(s);
            delete s;
        }

        void FoliatedStateSpace::printState(const ompl::base::State *state, std::ostream &out) const
        {
            out << "Foliated state [" << configuration(state).transpose() << "] graph state "
                << state->as<StateType>()->graphState << " leaf " << state->as<StateType>()->leaf << " transition "
                << state->as<StateType>()->transition << std::endl;
        }

        void FoliatedStateSpace::printSettings(std::ostream &out) const
        {
            ConfigurationStateSpace::printSettings(out);
            out << "  constraints: " << constraints_.describe() << " (" << constraints_.rows() << " rows), projector "
                << projection::projectorTypeName(projectorType_) << std::endl;
        }

        unsigned int FoliatedStateSpace::getSerializationLength() const
        {
            return ConfigurationStateSpace::getSerializationLength() + 3 * sizeof(int);
        }

        void FoliatedStateSpace::serialize(void *serialization, const ompl::base::State *state) const
        {
            ConfigurationStateSpace::serialize(serialization, state);
            auto *bytes = static_cast<char *>(serialization) + sizeof(double) * space_->nq();
            std::memcpy(bytes, &state->as<StateType>()->graphState, sizeof(int));
            std::memcpy(bytes + sizeof(int), &state->as<StateType>()->leaf, sizeof(int));
            std::memcpy(bytes + 2 * sizeof(int), &state->as<StateType>()->transition, sizeof(int));
        }

        void FoliatedStateSpace::deserialize(ompl::base::State *state, const void *serialization) const
        {
            ConfigurationStateSpace::deserialize(state, serialization);
            const auto *bytes = static_cast<const char *>(serialization) + sizeof(double) * space_->nq();
            std::memcpy(&state->as<StateType>()->graphState, bytes, sizeof(int));
            std::memcpy(&state->as<StateType>()->leaf, bytes + sizeof(int), sizeof(int));
            std::memcpy(&state->as<StateType>()->transition, bytes + 2 * sizeof(int), sizeof(int));
        }

        void FoliatedStateSpace::installMotionValidator(const ompl::base::SpaceInformationPtr &si)
        {
            if (!dynamic_cast<FoliatedStateSpace *>(si->getStateSpace().get()))
                throw ompl::Exception("FoliatedStateSpace::installMotionValidator: the space information's state space is not a "
                                      "FoliatedStateSpace");
            si->setMotionValidator(std::make_shared<FoliatedMotionValidator>(si));
        }

        bool FoliatedStateSpace::walkMotion(ompl::base::SpaceInformation *si, const std::vector<Eigen::VectorXd> &P,
                                            bool reached, const ompl::base::State *s1, ompl::base::State *lastValid,
                                            double *fraction,
                                            const std::function<model::PathWalker::Curve(const std::vector<Eigen::VectorXd> &)>
                                                &makeCurve,
                                            const std::function<void(ompl::base::State *)> &label) const
        {
            // The one walker (model::PathWalker): samples at most the validity-checking resolution apart
            // in configuration-space distance, each checked in order; the longest valid prefix.
            model::PathWalker walker(*space_);
            model::WalkSettings settings;
            settings.step = si->getStateValidityCheckingResolution() * getMaximumExtent();
            ompl::base::State *scratch = allocState();
            copyState(scratch, s1);
            auto q = configuration(scratch);
            const auto curve = makeCurve(P);
            const auto r = walker.walk(
                P, curve,
                [&](const Eigen::Ref<const Eigen::VectorXd> &c) {
                    q = c;
                    return si->isValid(scratch);
                },
                model::WalkOrder::Prefix, settings);
            freeState(scratch);
            const bool ok = r.valid() && reached;
            if (lastValid)
            {
                copyState(lastValid, s1);
                configuration(lastValid) = r.lastValid;
                if (label)
                    label(lastValid);
            }
            if (fraction)
                *fraction = ok ? 1.0 : walker.parameterOf(P, r.segment, r.t) * (r.length > 0.0 ? 1.0 : 0.0);
            return ok;
        }

        // ------------------------------------------------------------------ sampler
        FoliatedStateSampler::FoliatedStateSampler(const FoliatedStateSpace *space)
          : ompl::base::StateSampler(space), foliated_(space), ambient_(space)
        {
        }

        void FoliatedStateSampler::sampleUniform(ompl::base::State *state)
        {
            for (unsigned int i = 0; i < attempts_; ++i)
            {
                ambient_.sampleUniform(state);
                if (foliated_->project(state))
                    return;
            }
        }

        void FoliatedStateSampler::sampleUniformNear(ompl::base::State *state, const ompl::base::State *near,
                                                     double distance)
        {
            for (unsigned int i = 0; i < attempts_; ++i)
            {
                ambient_.sampleUniformNear(state, near, distance);
                if (foliated_->project(state))
                    return;
            }
        }

        void FoliatedStateSampler::sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev)
        {
            for (unsigned int i = 0; i < attempts_; ++i)
            {
                ambient_.sampleGaussian(state, mean, stdDev);
                if (foliated_->project(state))
                    return;
            }
        }

        // ------------------------------------------------------------------ motion validator
        FoliatedMotionValidator::FoliatedMotionValidator(const ompl::base::SpaceInformationPtr &si)
          : FoliatedMotionValidator(si.get())
        {
        }

        FoliatedMotionValidator::FoliatedMotionValidator(ompl::base::SpaceInformation *si)
          : ompl::base::MotionValidator(si), space_(dynamic_cast<const FoliatedStateSpace *>(si->getStateSpace().get()))
        {
            if (!space_)
                throw ompl::Exception("FoliatedMotionValidator: the state space is not a FoliatedStateSpace");
        }

        bool FoliatedMotionValidator::walk(const ompl::base::State *s1, const ompl::base::State *s2,
                                           ompl::base::State *lastValid, double *fraction) const
        {
            if (fraction)
                *fraction = 0.0;
            const auto q2 = space_->configuration(s2);
            projection::PathProjection path;
            const bool reached = space_->projectPath(space_->configuration(s1), q2, path) &&
                                 space_->configurationSpace().distance(path.points.back(), q2) < 1e-6;
            if (path.points.empty())
                return false;
            return space_->walkMotion(si_, path.points, reached, s1, lastValid, fraction,
                                      [this](const std::vector<Eigen::VectorXd> &P) {
                                          return [this, &P](std::size_t i, double t, Eigen::Ref<Eigen::VectorXd> out) {
                                              return space_->interpolateSegment(P[i], P[i + 1], t, out);
                                          };
                                      });
        }

        bool FoliatedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
        {
            const bool ok = walk(s1, s2, nullptr, nullptr);
            if (ok)
                ++valid_;
            else
                ++invalid_;
            return ok;
        }

        bool FoliatedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                                  std::pair<ompl::base::State *, double> &lastValid) const
        {
            double fraction = 0.0;
            const bool ok = walk(s1, s2, lastValid.first, &fraction);
            lastValid.second = fraction;
            if (!ok && lastValid.first && fraction <= 0.0)
                space_->copyState(lastValid.first, s1);
            if (ok)
                ++valid_;
            else
                ++invalid_;
            return ok;
        }
    }  // namespace spaces
}  // namespace ompl_manip
