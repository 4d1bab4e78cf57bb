/* ompl_manip — interoperability with ompl::base::Constraint.
 *
 * OmplConstraint: a ConstraintSet on a vector configuration space (R^n, so
 * that OMPL's ambient space is the configuration) as an
 * ompl::base::Constraint: function() is the stacked error, jacobian() its
 * Jacobian, project() runs our NewtonRaphsonSolver with OMPL's tolerance and
 * iteration limit (setTolerance / setMaxIterations act on it). Usable with
 * ProjectedStateSpace, AtlasStateSpace, TangentBundleStateSpace and our
 * ContinuousProjectedStateSpace.
 *
 * OmplFunction: any ompl::base::Constraint as a DifferentiableFunction, so
 * constraints written for OMPL run through our solver and projectors.
 */
#ifndef OMPL_MANIP_CONSTRAINTS_OMPL_CONSTRAINT_
#define OMPL_MANIP_CONSTRAINTS_OMPL_CONSTRAINT_

#include "ompl_manip/constraints/NewtonRaphsonSolver.h"
#include "ompl_manip/util/WorkspacePool.h"

#include <ompl/base/Constraint.h>

namespace ompl_manip
{
    namespace constraints
    {
        OMPL_CLASS_FORWARD(OmplConstraint);

        class OmplConstraint : public ompl::base::Constraint
        {
        public:
            /** \param space a vector space (every component a RealVector) of dimension n
                \param constraints equality constraints; their rows are OMPL's co-dimension */
            OmplConstraint(std::shared_ptr<const model::ConfigurationSpace> space, ConstraintSet constraints,
                           SolverSettings settings = SolverSettings());

            void function(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> out) const override;
            void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> out) const override;
            /** \brief Our Newton-Raphson solver, with getTolerance() and getMaxIterations(). */
            bool project(Eigen::Ref<Eigen::VectorXd> x) const override;

            const ConstraintSet &constraints() const
            {
                return constraints_;
            }
            /** \brief The solver settings used by project() (tolerance and iterations from OMPL). */
            const SolverSettings &settings() const
            {
                return settings_;
            }

        private:
            std::shared_ptr<const model::ConfigurationSpace> space_;
            ConstraintSet constraints_;
            SolverSettings settings_;
            util::WorkspacePool<NewtonRaphsonSolver> solvers_;
            util::WorkspacePool<FunctionWorkspace> workspaces_;
        };

        /** \brief An ompl::base::Constraint seen as a function R^n → R^k (Lipschitz constant unknown
            unless set with setLipschitzConstant). */
        class OmplFunction : public DifferentiableFunction
        {
        public:
            explicit OmplFunction(std::shared_ptr<const ompl::base::Constraint> constraint,
                                  const std::string &name = "ompl constraint");
            void compute(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                         Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::MatrixXd> *jacobian) const override;

        private:
            std::shared_ptr<const ompl::base::Constraint> constraint_;
        };
    }  // namespace constraints
}  // namespace ompl_manip

#endif
