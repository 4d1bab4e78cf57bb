#include "ompl_manip/constraints/DifferentiableFunction.h"

#include <ompl/util/RandomNumbers.h>

#include <stdexcept>

namespace ompl_manip
{
    namespace constraints
    {
        model::DeviceData &FunctionWorkspace::kinematics(const model::Device &device,
                                                               const Eigen::Ref<const Eigen::VectorXd> &q)
        {
            if (device_ != &device || !data_)
            {
                data_ = std::make_unique<model::DeviceData>(device);
                device_ = &device;
                kinematicsValid_ = false;
            }
            if (!kinematicsValid_ || q_.size() != q.size() || q_ != q)
            {
                device.forwardKinematics(q, *data_);
                q_ = q;  // same size after the first call: no allocation
                kinematicsValid_ = true;
            }
            return *data_;
        }

        Eigen::MatrixXd &FunctionWorkspace::matrix(std::size_t slot, int rows, int cols)
        {
            if (slot >= matrices_.size())
                matrices_.resize(slot + 1);
            Eigen::MatrixXd &m = matrices_[slot];
            if (m.rows() != rows || m.cols() != cols)
                m.resize(rows, cols);
            return m;
        }

        DifferentiableFunction::DifferentiableFunction(std::string name, int nq, int nv,
                                                       model::ConfigurationSpace outputSpace)
          : name_(std::move(name)), nq_(nq), nv_(nv), outputSpace_(std::move(outputSpace))
        {
            if (nq <= 0 || nv <= 0 || outputSpace_.nq() == 0)
                throw std::invalid_argument("DifferentiableFunction '" + name_ + "': empty input or output");
        }

        bool DifferentiableFunction::hasFlatError() const
        {
            for (std::size_t i = 0; i < outputSpace_.components().size(); ++i)
            {
                const auto type = outputSpace_.components()[i].type;
                if (type != model::ComponentType::RealVector)
                    return false;
            }
            return true;
        }

        void DifferentiableFunction::setLipschitzConstant(double K, bool proven)
        {
            if (!(K >= 0.0) || !std::isfinite(K))
                throw std::invalid_argument("DifferentiableFunction '" + name_ +
                                            "': Lipschitz constant must be finite and non-negative, got " +
                                            std::to_string(K));
            userLipschitz_ = K;
            userLipschitzProven_ = proven;
        }

        Eigen::VectorXd DifferentiableFunction::value(const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            FunctionWorkspace ws;
            Eigen::VectorXd v(outputSize());
            compute(q, ws, v, nullptr);
            return v;
        }

        Eigen::MatrixXd DifferentiableFunction::jacobian(const Eigen::Ref<const Eigen::VectorXd> &q) const
        {
            FunctionWorkspace ws;
            Eigen::VectorXd v(outputSize());
            Eigen::MatrixXd J(outputDerivativeSize(), inputDerivativeSize());
            Eigen::Ref<Eigen::MatrixXd> Jref(J);
            compute(q, ws, v, &Jref);
            return J;
        }

        double estimateLipschitzConstant(const DifferentiableFunction &f, const model::ConfigurationSpace &space,
                                         unsigned int samples, double step, unsigned long seed)
        {
            ompl::RNG rng(seed);
            FunctionWorkspace ws;
            Eigen::VectorXd q(space.nq()), q2(space.nq()), v(f.outputSize()), delta(space.nv());
            Eigen::MatrixXd J1(f.outputDerivativeSize(), space.nv()), J2(f.outputDerivativeSize(), space.nv());
            Eigen::Ref<Eigen::MatrixXd> r1(J1), r2(J2);
            double K = 0.0;
            for (unsigned int i = 0; i < samples; ++i)
            {
                space.sampleUniform(rng, q);
                for (int k = 0; k < delta.size(); ++k)
                    delta[k] = rng.gaussian01();
                delta *= step / delta.norm();
                space.integrate(q, delta, q2);
                f.compute(q, ws, v, &r1);
                f.compute(q2, ws, v, &r2);
                K = std::max(K, (J2 - J1).norm() / step);
            }
            return 1.5 * K;
        }

        model::ConfigurationSpace vectorSpace(int m, const std::string &name)
        {
            model::ConfigurationSpace space;
            space.addRealVector(name, Eigen::VectorXd::Constant(m, -1e300), Eigen::VectorXd::Constant(m, 1e300));
            return space;
        }
        void DifferentiableFunction::velocityDependency(std::vector<bool> &mask) const
        {
            mask.assign(static_cast<std::size_t>(nv_), true);
        }

    }  // namespace constraints
}  // namespace ompl_manip
