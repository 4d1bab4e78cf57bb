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
            auto *s = state->as<StateType>();
            const auto *f = from->as<StateType>();
            s->graphState = f->graphState;
            s->leaf = f->leaf;
            auto out = configuration(state);
            projection::PathProjection path;
            projectPath(configuration(from), configuration(to), path);
            if (path.points.empty())
            {
                // `from` is off the leaf: nothing to follow; fall back to the projected straight point.
                space_->interpolate(configuration(from), configuration(to), t, out);
                project(out);
                return;
            }
            // Arc-length parameter along the chain of IPs (of the validated prefix on failure).
            const auto &P = path.points;
            double total = 0.0;
            for (std::size_t i = 1; i < P.size(); ++i)
                total += space_->distance(P[i - 1], P[i]);
            if (P.size() == 1 || total <= 0.0 || t <= 0.0)
            {
                out = P.front();
                return;
            }
            double target = std::min(t, 1.0) * total, acc = 0.0;
            for (std::size_t i = 1; i < P.size(); ++i)
            {
                const double d = space_->distance(P[i - 1], P[i]);
                if (acc + d >= target || i + 1 == P.size())
                {
                    const double local = d > 0.0 ? std::min(1.0, (target - acc) / d) : 1.0;
                    if (!interpolateSegment(P[i - 1], P[i], local, out))
                        out = P[i - 1];
                    return;
                }
                acc += d;
            }
            out = P.back();
        }

        void FoliatedStateSpace::copyState(ompl::base::State *destination, const ompl::base::State *source) const
        {
            ConfigurationStateSpace::copyState(destination, source);
            destination->as<StateType>()->graphState = source->as<StateType>()->graphState;
            destination->as<StateType>()->leaf = source->as<StateType>()->leaf;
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
                << state->as<StateType>()->graphState << " leaf " << state->as<StateType>()->leaf << std::endl;
        }

        void FoliatedStateSpace::printSettings(std::ostream &out) const
        {
            ConfigurationStateSpace::printSettings(out);
            out << "  constraints: " << constraints_.describe() << " (" << constraints_.rows() << " rows), projector "
                << projection::projectorTypeName(projectorType_) << std::endl;
        }

        unsigned int FoliatedStateSpace::getSerializationLength() const
        {
            return ConfigurationStateSpace::getSerializationLength() + 2 * sizeof(int);
        }

        void FoliatedStateSpace::serialize(void *serialization, const ompl::base::State *state) const
        {
            ConfigurationStateSpace::serialize(serialization, state);
            auto *bytes = static_cast<char *>(serialization) + sizeof(double) * space_->nq();
            std::memcpy(bytes, &state->as<StateType>()->graphState, sizeof(int));
            std::memcpy(bytes + sizeof(int), &state->as<StateType>()->leaf, sizeof(int));
        }

        void FoliatedStateSpace::deserialize(ompl::base::State *state, const void *serialization) const
        {
            ConfigurationStateSpace::deserialize(state, serialization);
            const auto *bytes = static_cast<const char *>(serialization) + sizeof(double) * space_->nq();
            std::memcpy(&state->as<StateType>()->graphState, bytes, sizeof(int));
            std::memcpy(&state->as<StateType>()->leaf, bytes + sizeof(int), sizeof(int));
        }

        void FoliatedStateSpace::installMotionValidator(const ompl::base::SpaceInformationPtr &si)
        {
            if (!dynamic_cast<FoliatedStateSpace *>(si->getStateSpace().get()))
                throw ompl::Exception("FoliatedStateSpace::installMotionValidator: the space information's state space is not a "
                                      "FoliatedStateSpace");
            si->setMotionValidator(std::make_shared<FoliatedMotionValidator>(si));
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
            projection::PathProjection path;
            const bool reached = space_->projectPath(space_->configuration(s1), space_->configuration(s2), path);
            const auto &P = path.points;
            const double resolution = si_->getStateValidityCheckingResolution() * space_->getMaximumExtent();
            ompl::base::State *scratch = space_->allocState();
            space_->copyState(scratch, s1);
            auto q = space_->configuration(scratch);
            double total = 0.0;
            for (std::size_t i = 1; i < P.size(); ++i)
                total += space_->configurationSpace().distance(P[i - 1], P[i]);
            double acc = 0.0, lastGood = 0.0;
            bool valid = !P.empty();
            for (std::size_t i = 1; valid && i < P.size(); ++i)
            {
                const double d = space_->configurationSpace().distance(P[i - 1], P[i]);
                const int steps = std::max(1, static_cast<int>(std::ceil(d / resolution)));
                for (int k = 1; k <= steps; ++k)
                {
                    const double t = static_cast<double>(k) / steps;
                    if (!space_->interpolateSegment(P[i - 1], P[i], t, q) || !si_->isValid(scratch))
                    {
                        valid = false;
                        break;
                    }
                    lastGood = acc + t * d;
                    if (lastValid)
                        space_->copyState(lastValid, scratch);
                }
                acc += d;
            }
            space_->freeState(scratch);
            // A motion is valid only if the projection reached s2 itself (not another point of the leaf).
            const bool ok = valid && reached &&
                            space_->configurationSpace().distance(P.back(), space_->configuration(s2)) < 1e-6;
            if (fraction)
            {
                const double straight = space_->distance(s1, s2);
                *fraction = ok ? 1.0 : (total > 0.0 && straight > 0.0 ? std::min(1.0, lastGood / total) : 0.0);
            }
            return ok;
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
