/* ompl_manip — differentiable functions of a configuration (thesis Sec. 2.1.2).
 *
 * A function f maps a configuration q (nq coordinates, nv velocities) to a
 * value in an output Lie group (R^m, SO(3), R³ × SO(3), SO(2), …), described
 * by a model::ConfigurationSpace so that values can be compared with
 * ConfigurationSpace::difference. Its Jacobian is outputNv × nv: the output
 * velocity (spatial for rotations, as everywhere in ompl_manip) per input
 * velocity.
 *
 * Functions are descriptions, safe to share between threads; what an
 * evaluation scribbles on (forward kinematics, frame Jacobians) lives in a
 * FunctionWorkspace owned by the caller (a solver, one per thread).
 */
#ifndef OMPL_MANIP_CONSTRAINTS_DIFFERENTIABLE_FUNCTION_
#define OMPL_MANIP_CONSTRAINTS_DIFFERENTIABLE_FUNCTION_

#include "ompl_manip/model/ConfigurationSpace.h"
#include "ompl_manip/model/Device.h"

#include <ompl/util/ClassForward.h>

#include <Eigen/Core>

#include <deque>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_manip
{
    namespace constraints
    {
        OMPL_CLASS_FORWARD(DifferentiableFunction);
        using DifferentiableFunctionConstPtr = std::shared_ptr<const DifferentiableFunction>;

        /** \brief Scratch memory of function evaluations: kinematics of a device at the last q
            (computed once for all functions of a stack evaluated at the same q) and scratch
            matrices sized on first use. Not thread safe: one per solver / thread. */
        class FunctionWorkspace
        {
        public:
            /** \brief Forward kinematics of `device` at q, recomputed only when q or the device change. */
            model::DeviceData &kinematics(const model::Device &device, const Eigen::Ref<const Eigen::VectorXd> &q);
            /** \brief A scratch matrix of the given size (allocated on first use only). The reference
                stays valid when other slots are requested later (callers hold several at once). */
            Eigen::MatrixXd &matrix(std::size_t slot, int rows, int cols);
            /** \brief Forget the cached kinematics (after the device or q changed behind our back). */
            void invalidate()
            {
                kinematicsValid_ = false;
            }
            /** \brief A scratch object of type T in `slot` (default-constructed on first use, kept
                afterwards): the working memory of a solver a function runs (the stability
                criterion's non-negative least squares). Throws std::logic_error if the slot already
                holds an object of another type (two functions disagreeing on the slot). */
            template <class T>
            T &object(std::size_t slot)
            {
                if (slot >= objects_.size())
                    objects_.resize(slot + 1);
                std::unique_ptr<ObjectBase> &o = objects_[slot];
                if (!o)
                    o = std::make_unique<Object<T>>();
                auto *typed = dynamic_cast<Object<T> *>(o.get());
                if (typed == nullptr)
                    throw std::logic_error("FunctionWorkspace::object: slot " + std::to_string(slot) +
                                           " holds an object of another type");
                return typed->value;
            }

        private:
            struct ObjectBase
            {
                virtual ~ObjectBase() = default;
            };
            template <class T>
            struct Object : ObjectBase
            {
                T value;
            };
            std::vector<std::unique_ptr<ObjectBase>> objects_;
            const model::Device *device_{nullptr};
            std::unique_ptr<model::DeviceData> data_;
            Eigen::VectorXd q_;
            bool kinematicsValid_{false};
            std::deque<Eigen::MatrixXd> matrices_;  // a deque: growing it keeps references to slots valid
        };

        class DifferentiableFunction
        {
        public:
            /** \param name for diagnostics
                \param nq, nv sizes of the input configuration and velocity
                \param outputSpace the Lie group of the values */
            DifferentiableFunction(std::string name, int nq, int nv, model::ConfigurationSpace outputSpace);
            virtual ~DifferentiableFunction() = default;

            const std::string &name() const
            {
                return name_;
            }
            int inputSize() const
            {
                return nq_;
            }
            int inputDerivativeSize() const
            {
                return nv_;
            }
            const model::ConfigurationSpace &outputSpace() const
            {
                return outputSpace_;
            }
            /** \brief Size of a value (outputSpace().nq()). */
            int outputSize() const
            {
                return outputSpace_.nq();
            }
            /** \brief Rows of the Jacobian (outputSpace().nv()). */
            int outputDerivativeSize() const
            {
                return outputSpace_.nv();
            }

            /** \brief The value and (if jacobian is not null) the outputNv × nv Jacobian at q. */
            virtual void compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                                 Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const = 0;

            /** \brief A Lipschitz constant K of the Jacobian (‖J(q1) − J(q2)‖_F ≤ K ‖q1 ⊖ q2‖₂), used by
                the continuous projectors (Lemma 2.1): the user's value if set, else the function's
                own bound (Appendix A for frame functions), else a negative value meaning "unknown"
                (a projector then estimates it once with estimateLipschitzConstant). */
            double lipschitzConstant() const
            {
                return userLipschitz_ >= 0.0 ? userLipschitz_ : analyticLipschitzConstant();  // 0 is a valid value
            }
            /** \brief Set K. `proven`: the value is a bound (the caller's guarantee); false marks an
                estimate, which the continuous projectors then only use together with their
                a-posteriori Jacobian check (PathProjector). */
            void setLipschitzConstant(double K, bool proven = true);
            /** \brief Whether lipschitzConstant() (and segmentLipschitzConstant) is a proven bound of the
                function's Jacobian J_f: the user's word if set, else analyticLipschitzIsBound(). For
                SO(2)/SO(3)/SE(3) values the error a solver uses is a logarithm with Jacobian D(e)·J_f;
                Constraint::errorLipschitzOnSegment composes the two (the function's bound covers J_f). */
            bool lipschitzIsBound() const
            {
                if (userLipschitz_ >= 0.0)
                    return userLipschitzProven_;
                return analyticLipschitzConstant() >= 0.0 && analyticLipschitzIsBound();
            }
            /** \brief A Lipschitz constant of J_f on the segment q → q ⊕ v of the configuration space:
                ‖J_f(q ⊕ s v) − J_f(q ⊕ s' v)‖_F ≤ K ‖(s − s') v‖₂ for s, s' ∈ [0, 1] (norm over the
                coordinates the function depends on). The user's constant if set; else the function's
                own bound at the configurations involved (frame functions: Appendix A with the distances
                of the joint centres at q and how far the segment can move them, much tighter than the
                box-wide constant); else lipschitzConstant(). May be +∞ (nothing certifiable) and is
                negative only when lipschitzConstant() is unknown. */
            double segmentLipschitzConstant(const Eigen::Ref<const Eigen::VectorXd> &q,
                                            const Eigen::Ref<const Eigen::VectorXd> &v, FunctionWorkspace &ws) const
            {
                if (userLipschitz_ >= 0.0)
                    return userLipschitz_;
                return analyticSegmentLipschitzConstant(q, v, ws);
            }
            /** \brief A bound, valid at every configuration, of the Frobenius norm of the Jacobian rows
                of the output's rotation components (SO(2), SO(3), the rotations of Planar and SE(3)):
                how fast the rotation can turn per unit of ‖v‖. +∞ if unknown (the default). */
            virtual double rotationJacobianNormBound() const
            {
                return std::numeric_limits<double>::infinity();
            }
            /** \brief The output space is a product of vector spaces (the error's Jacobian is J_f). */
            bool hasFlatError() const;
            /** \brief Which smooth piece of a piecewise-defined function q lies in (the placement
                function: closest pair and clamp region); the Lipschitz constants hold on each piece, not
                across two. 0 for a smooth function. */
            virtual int piece(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &ws) const
            {
                (void)q;
                (void)ws;
                return 0;
            }
            /** \brief Which discrete part of the function's level sets q lies on, for functions used as
                a foliation's parametrization: two configurations with the same value but different
                leaf pieces are on different leaves. A placement parametrization gives coordinates in
                the frame of the closest support polygon, so a foot at the same spot of the floor and of
                a step has the same value on both; its leaf piece is the closest pair. Constant along
                any continuous motion on a leaf. 0 by default. */
            virtual int leafPiece(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &ws) const
            {
                (void)q;
                (void)ws;
                return 0;
            }
            /** \brief The function restricted to one leaf piece (leafPiece), as a function of its own with
                the same output: a placement parametrization on the one pair of polygons, so that a
                projection onto a leaf given by a configuration on that piece stays on it wherever
                Newton-Raphson starts. nullptr if the function cannot be restricted (the default). */
            virtual std::shared_ptr<const DifferentiableFunction> restrictedToLeafPiece(int piece) const
            {
                (void)piece;
                return nullptr;
            }
            /** \brief Whether `other` has the same leaf pieces as this function (restrictedToLeafPiece with the
                same piece then means the same pair of polygons): an object's placement, pre-placement
                and parametrization. False by default. */
            virtual bool sharesLeafPiecesWith(const DifferentiableFunction &other) const
            {
                (void)other;
                return false;
            }
            /** \brief Whether piece() can differ between two configurations. */
            virtual bool isPiecewise() const
            {
                return false;
            }
            /** \brief Whether the function is zero on a set with interior (a region, not a manifold: the
                frictionless stability criterion is zero wherever the robot can stand). Its Jacobian is
                zero inside and jumps at the boundary, where Lemma 2.1's continuity certificate does not
                hold; so the graph's path projections do not project onto a region but check it at
                every IP and at every point a validating walk samples (PathProjector::setRegions,
                validatingCurve), the way collisions are checked.
                Single configurations (targets, goals) are still projected onto it. */
            virtual bool isRegion() const
            {
                return false;
            }

            /** \brief Mark (set to true) in `mask` (size nv) the velocity coordinates the value and the
                Jacobian may depend on. The default marks all of them; functions of a few joints mark
                only those, which lets the continuous projectors measure Lemma 2.1's step over the
                coordinates the constraint sees (a motion of the arm alone does not move the placement
                of an object it does not hold). */
            virtual void velocityDependency(std::vector<bool> &mask) const;

            /** \brief Convenience forms (allocate; not for hot paths). */
            Eigen::VectorXd value(const Eigen::Ref<const Eigen::VectorXd> &q) const;
            Eigen::MatrixXd jacobian(const Eigen::Ref<const Eigen::VectorXd> &q) const;

        protected:
            /** \brief The function's own K (Appendix A); a negative value means "estimate by sampling". */
            virtual double analyticLipschitzConstant() const
            {
                return -1.0;
            }
            /** \brief Whether analyticLipschitzConstant() is a proof (true) or a heuristic (false). */
            virtual bool analyticLipschitzIsBound() const
            {
                return true;
            }
            /** \brief The function's own constant on the segment q → q ⊕ v (see
                segmentLipschitzConstant); the default is analyticLipschitzConstant(). */
            virtual double analyticSegmentLipschitzConstant(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                           const Eigen::Ref<const Eigen::VectorXd> &v,
                                                           FunctionWorkspace &ws) const
            {
                (void)q;
                (void)v;
                (void)ws;
                return analyticLipschitzConstant();
            }
        private:
            std::string name_;
            int nq_, nv_;
            model::ConfigurationSpace outputSpace_;
            double userLipschitz_{-1.0};
            bool userLipschitzProven_{true};
        };

        /** \brief Sampled estimate of the Jacobian's Lipschitz constant: the largest
            ‖J(q ⊕ δ) − J(q)‖_F / ‖δ‖ over `samples` random q in `space` and small random δ (‖δ‖ ≈ step),
            times a safety factor of 1.5. An estimate, not a bound. */
        double estimateLipschitzConstant(const DifferentiableFunction &f, const model::ConfigurationSpace &space,
                                         unsigned int samples = 200, double step = 1e-2, unsigned long seed = 1);

        /** \brief Output space R^m (one RealVector component with wide bounds). */
        model::ConfigurationSpace vectorSpace(int m, const std::string &name = "value");
    }  // namespace constraints
}  // namespace ompl_manip

#endif
