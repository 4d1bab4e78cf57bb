#include "ompl_manip/constraints/OmplConstraint.h"

#include <algorithm>
#include <cmath>

#include <ompl/util/Exception.h>

namespace ompl_manip
{
    namespace constraints
    {
        namespace
        {
            unsigned int checkedDimension(const std::shared_ptr<const model::ConfigurationSpace> &space,
                                          const ConstraintSet &constraints)
            {
                if (!space || !space->isVectorSpace())
                    throw ompl::Exception("OmplConstraint: OMPL's constrained spaces need a vector ambient space (R^n); "
                                          "use FoliatedStateSpace for Lie-group configuration spaces");
                if (constraints.nq() != space->nq())
                    throw ompl::Exception("OmplConstraint: constraints '" + constraints.describe() + "' take " +
                                          std::to_string(constraints.nq()) + " coordinates, the space has " +
                                          std::to_string(space->nq()));
                return static_cast<unsigned int>(space->nq());
            }
        }  // namespace

        OmplConstraint::OmplConstraint(std::shared_ptr<const model::ConfigurationSpace> space,
                                       ConstraintSet constraints, SolverSettings settings)
          : ompl::base::Constraint(checkedDimension(space, constraints), static_cast<unsigned int>(constraints.rows()),
                                   settings.tolerance)
          , space_(std::move(space))
          , constraints_(std::move(constraints))
          , settings_(settings)
          , solvers_([this]() { return std::make_unique<NewtonRaphsonSolver>(space_, constraints_, settings_); })
          , workspaces_([]() { return std::make_unique<FunctionWorkspace>(); })
        {
            setMaxIterations(settings.maxIterations);
        }

        void OmplConstraint::function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const
        {
            auto ws = workspaces_.acquire();
            constraints_.error(x, *ws, out, nullptr);
        }

        void OmplConstraint::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const
        {
            auto ws = workspaces_.acquire();
            Eigen::MatrixXd &e = ws->matrix(24, constraints_.rows(), 1);
            constraints_.error(x, *ws, e.col(0), &out);
        }

        bool OmplConstraint::project(Eigen::Ref<Eigen::VectorXd> x) const
        {
            auto solver = solvers_.acquire();
            // One convention with ContinuousProjectedStateSpace: every level within ε/√levels, so that the
            // stacked error OMPL's isSatisfied measures (‖f(x)‖ ≤ ε) holds after a successful projection.
            const unsigned int levels = std::max(1u, constraints_.levels());
            solver->settings().tolerance = getTolerance() / std::sqrt(static_cast<double>(levels));
            solver->settings().maxIterations = getMaxIterations();
            return solver->solve(x) == SolverStatus::Success;
        }

        OmplFunction::OmplFunction(std::shared_ptr<const ompl::base::Constraint> constraint, const std::string &name)
          : DifferentiableFunction(name, constraint ? static_cast<int>(constraint->getAmbientDimension()) : 0,
                                   constraint ? static_cast<int>(constraint->getAmbientDimension()) : 0,
                                   vectorSpace(constraint ? static_cast<int>(constraint->getCoDimension()) : 0))
          , constraint_(std::move(constraint))
        {
        }

        void OmplFunction::compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &,
                                   Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const
        {
            constraint_->function(q, value);
            if (jacobian)
                constraint_->jacobian(q, *jacobian);
        }
    }  // namespace constraints
}  // namespace ompl_manip
