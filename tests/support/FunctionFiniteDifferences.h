/* ompl_manip tests — the Jacobian of a vector-valued DifferentiableFunction by central finite
 * differences through ConfigurationSpace::integrate (the reference the analytic Jacobians of the
 * stability criteria are tested against). */
#ifndef OMPL_MANIP_TESTS_SUPPORT_FUNCTION_FINITE_DIFFERENCES_
#define OMPL_MANIP_TESTS_SUPPORT_FUNCTION_FINITE_DIFFERENCES_

#include <ompl_manip/constraints/DifferentiableFunction.h>

namespace ompl_manip_tests
{
    inline Eigen::MatrixXd finiteDifferences(const ompl_manip::constraints::DifferentiableFunction &f,
                                             const ompl_manip::model::ConfigurationSpace &space,
                                             const Eigen::VectorXd &q, double h = 1e-6)
    {
        Eigen::MatrixXd J(f.outputSize(), space.nv());
        Eigen::VectorXd qp(q.size()), qm(q.size());
        for (int k = 0; k < space.nv(); ++k)
        {
            Eigen::VectorXd v = Eigen::VectorXd::Zero(space.nv());
            v[k] = h;
            space.integrate(q, v, qp);
            space.integrate(q, -v, qm);
            J.col(k) = (f.value(qp) - f.value(qm)) / (2.0 * h);
        }
        return J;
    }
}  // namespace ompl_manip_tests

#endif
