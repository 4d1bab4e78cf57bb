#include "ompl_manip/spaces/FoliatedStateSpace.h"

#include "ompl_manip/util/Interrupt.h"

#include <ompl/util/Exception.h>

#include <algorithm>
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
            auto *s = state->as<StateType>();
            model::PathWalker walker(*space_);
            projection::PathProjection path;
            MotionPiece piece;
            // A piece of a recorded motion, or a motion whose curve joins its ends (the whole of that
            // curve): the point of that curve, recorded in the state.
            if (pieceCurve(from, to, piece, path) || ordinaryCurve(from, to, piece, path))
            {
                const double u = piece.begin + t * (piece.end - piece.begin);
                Eigen::VectorXd q(qf.size());
                auto p = projectors_->acquire();
                const bool evaluated = walker.pointAt(path.points, p->curve(path.points), u, q);
                configuration(state) = evaluated ? q : qf;
                s->graphState = graphState;
                s->leaf = leaf;
                s->transition = -1;
                if (evaluated)
                    recordMotion(state, piece.from, piece.to, -1, u);
                else
                    clearMotion(state);
                return;
            }
            // The motion does not join `to`: a point of the validated prefix from `from`, or `from` itself.
            auto out = configuration(state);
            if (path.points.empty())
                out = qf;  // `from` is off the leaf: no motion
            else
            {
                auto p = projectors_->acquire();
                pointOnMotion(path.points, p->curve(path.points), false, qf, qt, t, out);
            }
            s->graphState = graphState;
            s->leaf = leaf;
            s->transition = -1;
            clearMotion(state);
        }

        bool FoliatedStateSpace::canonicalOrder(const Eigen::Ref<const Eigen::VectorXd> &a,
                                                const Eigen::Ref<const Eigen::VectorXd> &b)
        {
            for (Eigen::Index i = 0; i < a.size() && i < b.size(); ++i)
                if (a[i] != b[i])
                    return a[i] < b[i];
            return true;
        }

        bool FoliatedStateSpace::motionCurve(const Eigen::Ref<const Eigen::VectorXd> &q1,
                                             const Eigen::Ref<const Eigen::VectorXd> &q2, projection::PathProjection &path,
                                             bool &reversed) const
        {
            const bool q1First = canonicalOrder(q1, q2);
            const auto &c1 = q1First ? q1 : q2;
            const auto &c2 = q1First ? q2 : q1;
            reversed = !q1First;
            projection::PathProjection fromFirst, fromSecond;
            if (projectPath(c1, c2, fromFirst) && space_->distance(fromFirst.points.back(), c2) < 1e-6)
            {
                path = std::move(fromFirst);
                return true;
            }
            if (projectPath(c2, c1, fromSecond) && space_->distance(fromSecond.points.back(), c1) < 1e-6)
            {
                std::reverse(fromSecond.points.begin(), fromSecond.points.end());
                fromSecond.points.front() = c1;
                path = std::move(fromSecond);
                return true;
            }
            reversed = false;
            path = std::move(q1First ? fromFirst : fromSecond);  // the validated prefix from q1
            return false;
        }

        bool FoliatedStateSpace::ordinaryCurve(const ompl::base::State *s1, const ompl::base::State *s2,
                                               MotionPiece &piece, projection::PathProjection &path) const
        {
            const auto q1 = configuration(s1);
            const auto q2 = configuration(s2);
            bool reversed = false;
            const bool joined = motionCurve(q1, q2, path, reversed);
            piece.from = reversed ? q2 : q1;
            piece.to = reversed ? q1 : q2;
            piece.transition = -1;
            piece.begin = reversed ? 1.0 : 0.0;
            piece.end = reversed ? 0.0 : 1.0;
            return joined;
        }

        bool FoliatedStateSpace::pointOnMotion(const std::vector<Eigen::VectorXd> &P, const model::PathWalker::Curve &curve,
                                               bool reached, const Eigen::Ref<const Eigen::VectorXd> &from,
                                               const Eigen::Ref<const Eigen::VectorXd> &to, double t,
                                               Eigen::Ref<Eigen::VectorXd> out) const
        {
            model::PathWalker walker(*space_);
            if (reached)
            {
                // On the certified path to `to`, at fraction t of its length (along the IP chords).
                if (walker.pointAt(P, curve, t, out))
                    return true;
                out = from;
                return false;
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
            return false;
        }

        bool FoliatedStateSpace::motionPiece(const ompl::base::State *s1, const ompl::base::State *s2,
                                             MotionPiece &piece) const
        {
            const int nq = space_->nq();
            const auto *a = s1->as<StateType>(), *b = s2->as<StateType>();
            // Where `other` lies on the motion recorded in `rec`: its own record of that motion, or an end of it.
            auto on = [&](const StateType *rec, const ompl::base::State *other, double &u) {
                const auto *o = other->as<StateType>();
                if (o->motionParameter >= 0.0 && o->motionTransition == rec->motionTransition &&
                    std::memcmp(o->motionEnds, rec->motionEnds, 2 * sizeof(double) * nq) == 0)
                {
                    u = o->motionParameter;
                    return true;
                }
                const auto q = configuration(other);
                for (int k = 0; k < 2; ++k)
                    if (space_->distance(q, ConstMap(rec->motionEnds + k * nq, nq)) <= 1e-9)
                    {
                        u = k;
                        return true;
                    }
                return false;
            };
            auto fill = [&](const StateType *rec) {
                piece.from = ConstMap(rec->motionEnds, nq);
                piece.to = ConstMap(rec->motionEnds + nq, nq);
                piece.transition = rec->motionTransition;
            };
            if (b->motionParameter >= 0.0 && on(b, s1, piece.begin))
            {
                piece.end = b->motionParameter;
                fill(b);
                return true;
            }
            if (a->motionParameter >= 0.0 && on(a, s2, piece.end))
            {
                piece.begin = a->motionParameter;
                fill(a);
                return true;
            }
            return false;
        }

        bool FoliatedStateSpace::onMotionCurve(const std::vector<Eigen::VectorXd> &P, const model::PathWalker::Curve &curve,
                                               double u, const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            model::PathWalker walker(*space_);
            Eigen::VectorXd x(q.size());
            return !P.empty() && walker.pointAt(P, curve, u, x) && space_->distance(x, q) <= 1e-5;
        }

        void FoliatedStateSpace::recordMotion(ompl::base::State *state, const Eigen::Ref<const Eigen::VectorXd> &from,
                                              const Eigen::Ref<const Eigen::VectorXd> &to, int transition, double u) const
        {
            auto *s = state->as<StateType>();
            const int nq = space_->nq();
            Map(s->motionEnds, nq) = from;
            Map(s->motionEnds + nq, nq) = to;
            s->motionTransition = transition;
            s->motionParameter = std::min(1.0, std::max(0.0, u));
        }

        void FoliatedStateSpace::clearMotion(ompl::base::State *state) const
        {
            state->as<StateType>()->motionParameter = -1.0;
            state->as<StateType>()->motionTransition = -1;
        }

        bool FoliatedStateSpace::pieceCurve(const ompl::base::State *s1, const ompl::base::State *s2, MotionPiece &piece,
                                            projection::PathProjection &path) const
        {
            bool reversed = false;
            if (!motionPiece(s1, s2, piece) || piece.transition != -1 ||
                !motionCurve(piece.from, piece.to, path, reversed) || reversed)
                return false;
            auto p = projectors_->acquire();
            const auto curve = p->curve(path.points);
            return onMotionCurve(path.points, curve, piece.begin, configuration(s1)) &&
                   onMotionCurve(path.points, curve, piece.end, configuration(s2));
        }

        void FoliatedStateSpace::copyState(ompl::base::State *destination, const ompl::base::State *source) const
        {
            ConfigurationStateSpace::copyState(destination, source);
            auto *d = destination->as<StateType>();
            const auto *src = source->as<StateType>();
            d->graphState = src->graphState;
            d->leaf = src->leaf;
            d->transition = src->transition;
            d->motionParameter = src->motionParameter;
            d->motionTransition = src->motionTransition;
            if (src->motionParameter >= 0.0 && d != src)
                std::memcpy(d->motionEnds, src->motionEnds, 2 * sizeof(double) * space_->nq());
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
            state->motionEnds = new double[2 * static_cast<std::size_t>(space_->nq())]();
            return state;
        }

        void FoliatedStateSpace::freeState(ompl::base::State *state) const
        {
            auto *s = static_cast<StateType *>(state);
            freeValues(s);
            delete[] s->motionEnds;
            delete s;
        }

        void FoliatedStateSpace::printState(const ompl::base::State *state, std::ostream &out) const
        {
            out << "Foliated state [" << configuration(state).transpose() << "] graph state "
                << state->as<StateType>()->graphState << " leaf " << state->as<StateType>()->leaf << " transition "
                << state->as<StateType>()->transition;
            if (state->as<StateType>()->motionParameter >= 0.0)
                out << " on the motion [" << ConstMap(state->as<StateType>()->motionEnds, space_->nq()).transpose()
                    << "] → [" << ConstMap(state->as<StateType>()->motionEnds + space_->nq(), space_->nq()).transpose()
                    << "] (transition " << state->as<StateType>()->motionTransition << ") at "
                    << state->as<StateType>()->motionParameter;
            out << std::endl;
        }

        void FoliatedStateSpace::printSettings(std::ostream &out) const
        {
            ConfigurationStateSpace::printSettings(out);
            out << "  constraints: " << constraints_.describe() << " (" << constraints_.rows() << " rows), projector "
                << projection::projectorTypeName(projectorType_) << std::endl;
        }

        unsigned int FoliatedStateSpace::getSerializationLength() const
        {
            return ConfigurationStateSpace::getSerializationLength() + 4 * sizeof(int) +
                   (1 + 2 * static_cast<unsigned int>(space_->nq())) * sizeof(double);
        }

        void FoliatedStateSpace::serialize(void *serialization, const ompl::base::State *state) const
        {
            ConfigurationStateSpace::serialize(serialization, state);
            auto *bytes = static_cast<char *>(serialization) + sizeof(double) * space_->nq();
            std::memcpy(bytes, &state->as<StateType>()->graphState, sizeof(int));
            std::memcpy(bytes + sizeof(int), &state->as<StateType>()->leaf, sizeof(int));
            std::memcpy(bytes + 2 * sizeof(int), &state->as<StateType>()->transition, sizeof(int));
            std::memcpy(bytes + 3 * sizeof(int), &state->as<StateType>()->motionTransition, sizeof(int));
            std::memcpy(bytes + 4 * sizeof(int), &state->as<StateType>()->motionParameter, sizeof(double));
            std::memcpy(bytes + 4 * sizeof(int) + sizeof(double), state->as<StateType>()->motionEnds,
                        2 * sizeof(double) * space_->nq());
        }

        void FoliatedStateSpace::deserialize(ompl::base::State *state, const void *serialization) const
        {
            ConfigurationStateSpace::deserialize(state, serialization);
            const auto *bytes = static_cast<const char *>(serialization) + sizeof(double) * space_->nq();
            std::memcpy(&state->as<StateType>()->graphState, bytes, sizeof(int));
            std::memcpy(&state->as<StateType>()->leaf, bytes + sizeof(int), sizeof(int));
            std::memcpy(&state->as<StateType>()->transition, bytes + 2 * sizeof(int), sizeof(int));
            std::memcpy(&state->as<StateType>()->motionTransition, bytes + 3 * sizeof(int), sizeof(int));
            std::memcpy(&state->as<StateType>()->motionParameter, bytes + 4 * sizeof(int), sizeof(double));
            std::memcpy(state->as<StateType>()->motionEnds, bytes + 4 * sizeof(int) + sizeof(double),
                        2 * sizeof(double) * space_->nq());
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
                                            const std::function<void(ompl::base::State *, double)> &label) const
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
                model::WalkOrder::Prefix, settings, util::interruptRequested);
            freeState(scratch);
            const bool ok = r.valid() && reached;
            const double u = ok ? 1.0 : walker.parameterOf(P, r.segment, r.t) * (r.length > 0.0 ? 1.0 : 0.0);
            if (lastValid)
            {
                copyState(lastValid, s1);
                configuration(lastValid) = r.lastValid;
                if (label)
                    label(lastValid, u);
            }
            if (fraction)
                *fraction = u;
            return ok;
        }

        bool FoliatedStateSpace::walkPiece(ompl::base::SpaceInformation *si, const std::vector<Eigen::VectorXd> &P,
                                           const model::PathWalker::Curve &curve, double begin, double end,
                                           const ompl::base::State *s1, const ompl::base::State *s2,
                                           ompl::base::State *lastValid, double *fraction,
                                           const std::function<void(ompl::base::State *, double)> &label) const
        {
            // On the samples of the whole motion's walk (a piece of a valid motion is valid when its ends
            // are), from s1's configuration to s2's. s1 is checked too, although OMPL lets a validator assume
            // it valid: then s1 → s2 and s2 → s1 check the same samples and are accepted or refused together
            // (OMPL's PathSimplifier checks s0 → s1 and may keep s1 → s0, s1 an interpolated state).
            model::PathWalker walker(*space_);
            model::WalkSettings settings;
            settings.step = si->getStateValidityCheckingResolution() * getMaximumExtent();
            ompl::base::State *scratch = allocState();
            copyState(scratch, s1);
            auto q = configuration(scratch);
            const auto r = walker.walkPart(
                P, curve, begin, end, configuration(s1), configuration(s2),
                [&](const Eigen::Ref<const Eigen::VectorXd> &c) {
                    q = c;
                    return si->isValid(scratch);
                },
                model::WalkOrder::Prefix, settings, util::interruptRequested, {}, true);
            freeState(scratch);
            const bool ok = r.valid();
            const double u = ok ? end : walker.parameterOf(P, r.segment, r.t);
            if (lastValid)
            {
                copyState(lastValid, s1);
                configuration(lastValid) = r.lastValid;
                if (label)
                    label(lastValid, u);
            }
            if (fraction)
                *fraction = ok ? 1.0
                               : (end != begin ? std::min(1.0, std::max(0.0, (u - begin) / (end - begin))) : 0.0);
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
                foliated_->clearMotion(state);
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
                foliated_->clearMotion(state);
                if (foliated_->project(state))
                    return;
            }
        }

        void FoliatedStateSampler::sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev)
        {
            for (unsigned int i = 0; i < attempts_; ++i)
            {
                ambient_.sampleGaussian(state, mean, stdDev);
                foliated_->clearMotion(state);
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
            const Eigen::VectorXd q1 = space_->configuration(s1), q2 = space_->configuration(s2);
            projection::PathProjection path;
            auto segments = [this](const std::vector<Eigen::VectorXd> &P) -> model::PathWalker::Curve {
                return [this, &P](std::size_t i, double t, Eigen::Ref<Eigen::VectorXd> out) {
                    return space_->interpolateSegment(P[i], P[i + 1], t, out);
                };
            };
            // A piece of a recorded motion, or a motion whose curve joins its ends (the whole of that curve,
            // the same for s2 → s1): walked on the samples of the whole curve's walk.
            FoliatedStateSpace::MotionPiece piece;
            if (space_->pieceCurve(s1, s2, piece, path) || space_->ordinaryCurve(s1, s2, piece, path))
                return space_->walkPiece(si_, path.points, segments(path.points), piece.begin, piece.end, s1, s2,
                                         lastValid, fraction, [&](ompl::base::State *st, double u) {
                                             space_->recordMotion(st, piece.from, piece.to, -1, u);
                                         });
            // Not joined: refused; the last valid state of the validated prefix from s1.
            if (path.points.empty())
                return false;
            return space_->walkMotion(si_, path.points, false, s1, lastValid, fraction, segments,
                                      [&](ompl::base::State *st, double) { space_->clearMotion(st); });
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
