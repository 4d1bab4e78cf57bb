/* ompl_manip — the library of differentiable functions on a model::Device.
 *
 * Frame functions take frame indices of the device (Device::frameIndex); a
 * frame index of -1 means the world. Values of transformations live in
 * R³ × SO(3) (translation, then quaternion x y z w); their Jacobians give the
 * relative linear velocity and the relative angular velocity, both expressed
 * in the reference frame A. The Lipschitz constant of each is the bound of
 * thesis Appendix A (Eq. A.4) over the joints between the two frames.
 */
#ifndef OMPL_MANIP_CONSTRAINTS_FUNCTIONS_
#define OMPL_MANIP_CONSTRAINTS_FUNCTIONS_

#include "ompl_manip/constraints/DifferentiableFunction.h"

#include <functional>

namespace ompl_manip
{
    namespace constraints
    {
        /** \brief Base of the functions computed from frames of a device. */
        class DeviceFunction : public DifferentiableFunction
        {
        public:
            DeviceFunction(std::string name, model::DeviceConstPtr device, model::ConfigurationSpace outputSpace);
            const model::DeviceConstPtr &device() const
            {
                return device_;
            }

        protected:
            /** \brief Mark the velocity coordinates of the joints that move a frame (-1: the world, none). */
            void markFrameDependency(int frame, std::vector<bool> &mask) const;
            /** \brief Appendix A bound for the joints that move frame b relative to frame a
                (-1: world), over the whole configuration space. */
            double frameLipschitzBound(int frameA, int frameB) const;
            /** \brief Appendix A bound, over the whole configuration space, of the Jacobian of the world
                position of a point `offset` metres (at most) from the origin of `link`: the bound of
                the link's frame with the chain length grown by the offset. */
            double pointLipschitzBound(int link, double offset) const;

        public:
            /** \brief The joints that move frame b relative to frame a (in one chain, not both),
                prepared once for frameSegmentBound. */
            struct FramePairChain
            {
                struct Joint
                {
                    int joint;
                    bool sideA;  ///< on frame a's chain (a rotation there turns the other points about it)
                };
                std::vector<Joint> joints;
                /** One velocity coordinate of the chain from frame a to frame b (a's side reversed, a
                    planar or free joint as translations then rotations about its moving origin). */
                struct Dof
                {
                    int iv;          ///< velocity index
                    bool rotation;   ///< a rotation about an axis through the child link's origin, else a translation
                    int centreLink;  ///< the link whose origin the rotation axis passes through
                };
                std::vector<Dof> dofs;  ///< in chain order, from frame a to frame b
                int frameB{-1};
                int nR{0}, nT{0}, nS{0};
                double boxBound{0.0};  ///< frameLipschitzBound(a, b)
            };
            FramePairChain framePairChain(int frameA, int frameB) const;
            /** \brief An upper bound, on the whole segment q → q ⊕ v, of the largest distance from a
                rotation centre of the chain (the child link origin of a revolute, continuous, planar or
                free joint) to frame b's origin: L(q) measured by FK, and along the segment
                L' ≤ (R_b + 2 R_a) L + T (R_b, R_a: rotation speeds on b's and a's side, ‖ω‖ for a free
                joint; T: translation speeds), so L ≤ (L(q) + T) e^{R_b + 2 R_a} (Grönwall). */
            double segmentDistanceBound(const FramePairChain &chain, const Eigen::Ref<const Eigen::VectorXd> &q,
                                        const Eigen::Ref<const Eigen::VectorXd> &v, FunctionWorkspace &ws) const;

        protected:
            /** \brief A constant K with ‖J(q ⊕ s v) − J(q)‖_F ≤ K s ‖v‖ on the segment, J the Jacobian of
                the pose of b in a. The smallest of three proven bounds: the box-wide one; Appendix A
                with L = segmentDistanceBound; and the directional one, Σ_k |v_k| B_k / ‖v‖, with B_k a
                bound of ‖∂J/∂q_k‖_F along the segment from the distances d_j of the chain's rotation
                centres to b's origin (at q, plus how far the segment can move them): for a rotation k,
                B_k² = Σ_{j ≤ k, rotation} d_k² + Σ_{j > k} (rotation: d_j² + 1, translation: 1) (the
                joints up to k see b's origin turn about k's axis; the deeper ones are turned as a
                whole), for a translation k, B_k² = the number of rotations before k. */
            double frameSegmentBound(const FramePairChain &chain, const Eigen::Ref<const Eigen::VectorXd> &q,
                                     const Eigen::Ref<const Eigen::VectorXd> &v, FunctionWorkspace &ws) const;
            model::DeviceConstPtr device_;
        };

        /** \brief A function of the pose of frame B relative to frame A (-1: the world). */
        class FramePairFunction : public DeviceFunction
        {
        public:
            FramePairFunction(const std::string &name, model::DeviceConstPtr device, int frameA, int frameB,
                              model::ConfigurationSpace outputSpace);
            int frameA() const
            {
                return frameA_;
            }
            int frameB() const
            {
                return frameB_;
            }
            /** \brief The joints supporting either frame. */
            void velocityDependency(std::vector<bool> &mask) const override;
            /** \brief √(n_R + 3 n_S): the relative angular velocity has a unit column per rotation
                (its axis, in frame A) and I₃ per free joint, at every configuration. */
            double rotationJacobianNormBound() const override;

        protected:
            /** \brief Appendix A over the joints between the two frames. */
            double analyticLipschitzConstant() const override;
            /** \brief Appendix A with the distances at q (frameSegmentBound). */
            double analyticSegmentLipschitzConstant(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                   const Eigen::Ref<const Eigen::VectorXd> &v,
                                                   FunctionWorkspace &ws) const override;
            int frameA_, frameB_;
            FramePairChain chain_;
        };

        /** \brief Pose of frame B in frame A: value (p, q) ∈ R³ × SO(3). */
        class RelativeTransformation : public FramePairFunction
        {
        public:
            RelativeTransformation(const std::string &name, model::DeviceConstPtr device, int frameA, int frameB);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;
        };

        /** \brief Position of frame B's origin in frame A: value in R³. */
        class RelativePosition : public FramePairFunction
        {
        public:
            RelativePosition(const std::string &name, model::DeviceConstPtr device, int frameA, int frameB);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;
        };

        /** \brief Orientation of frame B in frame A: value in SO(3). */
        class RelativeOrientation : public FramePairFunction
        {
        public:
            RelativeOrientation(const std::string &name, model::DeviceConstPtr device, int frameA, int frameB);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;
        };

        /** \brief Centre of mass of the whole device in the world: value in R³. */
        class CenterOfMass : public DeviceFunction
        {
        public:
            CenterOfMass(const std::string &name, model::DeviceConstPtr device);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;

        protected:
            double analyticLipschitzConstant() const override;
        };

        /** \brief The value of one joint, in the joint's own group (R, SO(2), R² × SO(2), R³ × SO(3)).
            Locking it (constraint value = its current value) keeps the joint still. */
        class LockedJoint : public DeviceFunction
        {
        public:
            LockedJoint(const std::string &name, model::DeviceConstPtr device, int joint);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;
            int joint() const
            {
                return joint_;
            }
            void velocityDependency(std::vector<bool> &mask) const override;

        protected:
            double analyticLipschitzConstant() const override
            {
                return 0.0;  // the Jacobian is constant
            }

        private:
            int joint_;
        };

        /** \brief Several functions of the same input, values concatenated (output spaces multiplied). */
        class FunctionStack : public DifferentiableFunction
        {
        public:
            FunctionStack(const std::string &name, std::vector<DifferentiableFunctionConstPtr> functions);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;
            const std::vector<DifferentiableFunctionConstPtr> &functions() const
            {
                return functions_;
            }
            /** \brief The union of the stacked functions' dependencies. */
            void velocityDependency(std::vector<bool> &mask) const override;

        protected:
            /** \brief √(Σ Kᵢ²), unknown if one is unknown. */
            double analyticLipschitzConstant() const override;
            bool analyticLipschitzIsBound() const override;
            /** \brief √(Σ Kᵢ²) of the stacked functions' segment constants. */
            double analyticSegmentLipschitzConstant(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                   const Eigen::Ref<const Eigen::VectorXd> &v,
                                                   FunctionWorkspace &ws) const override;

        private:
            std::vector<DifferentiableFunctionConstPtr> functions_;
        };

        /** \brief A function of a vector input (nq = nv = n) into R^m given by two callables, for
            problems stated by equations (circles, spheres, OMPL constraints). */
        class VectorFunction : public DifferentiableFunction
        {
        public:
            using Value = std::function<void(const Eigen::Ref<const Eigen::VectorXd> &, Eigen::Ref<Eigen::VectorXd>)>;
            using Jacobian = std::function<void(const Eigen::Ref<const Eigen::VectorXd> &, Eigen::Ref<Eigen::MatrixXd>)>;
            /** \param lipschitz a known Lipschitz constant of the Jacobian, or a negative value if unknown */
            VectorFunction(const std::string &name, int n, int m, Value value, Jacobian jacobian, double lipschitz = -1.0);
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;

        protected:
            double analyticLipschitzConstant() const override
            {
                return lipschitz_;
            }

        private:
            Value value_;
            Jacobian jacobian_;
            double lipschitz_;
        };

        /** \brief The Appendix A bound (Eq. A.4) for a chain with nR rotations, nT translations and
            nS spherical joints whose joint centres (and the frame origin) are at most L apart:
            √((nR² + 6 nR nS + 4 nS²) L² + 6 nT nR + 6 nT nS + nR(nR−1)/2 + nR nS). The thesis prints
            4 nS(nS−1) L²; that misses the non-zero SO(3) × SO(3) diagonal blocks of the Hessian. */
        double appendixABound(int nR, int nT, int nS, double L);
    }  // namespace constraints
}  // namespace ompl_manip

#endif
