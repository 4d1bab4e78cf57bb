/* ompl_manip — constraints and constraint sets (thesis Def. 2.1, 2.2, Sec. 2.3.2).
 *
 * A Constraint is a function f, a row mask and a comparison per kept row. A
 * ConstraintSet holds constraints at priority levels together with their
 * right-hand sides b: the error of a constraint is e = mask(f(q) ⊖ b), the
 * difference taken in f's output group (so an SE(3) value is compared through
 * the logarithm, Eq. 4.1). A validation constraint has b = the neutral
 * element (zero, identity); a parametrization constraint takes b from a
 * configuration (rightHandSideFromConfiguration): b is the leaf parameter of
 * its foliation. Inequality rows (≤, ≥) are active only when violated: a
 * satisfied inequality row has zero error and a zero Jacobian row.
 */
#ifndef OMPL_MANIP_CONSTRAINTS_CONSTRAINT_
#define OMPL_MANIP_CONSTRAINTS_CONSTRAINT_

#include "ompl_manip/constraints/DifferentiableFunction.h"

#include <ompl/util/ClassForward.h>

#include <string>
#include <vector>

namespace ompl_manip
{
    namespace constraints
    {
        OMPL_CLASS_FORWARD(Constraint);
        using ConstraintConstPtr = std::shared_ptr<const Constraint>;
        OMPL_CLASS_FORWARD(ConstraintSet);

        enum class ComparisonType
        {
            Equal,          ///< f(q) ⊖ b = 0
            LessOrEqual,    ///< f(q) ⊖ b ≤ 0
            GreaterOrEqual  ///< f(q) ⊖ b ≥ 0
        };

        class Constraint
        {
        public:
            /** \param mask one flag per output velocity coordinate (empty: keep all rows)
                \param comparison the comparison of every kept row */
            explicit Constraint(DifferentiableFunctionConstPtr function, std::vector<bool> mask = {},
                                ComparisonType comparison = ComparisonType::Equal);
            /** \brief One comparison per kept row. */
            Constraint(DifferentiableFunctionConstPtr function, std::vector<bool> mask,
                       std::vector<ComparisonType> comparisons);

            const std::string &name() const
            {
                return function_->name();
            }
            const DifferentiableFunctionConstPtr &function() const
            {
                return function_;
            }
            const std::vector<bool> &mask() const
            {
                return mask_;
            }
            /** \brief Indices of the kept rows in the function's Jacobian. */
            const std::vector<int> &rows() const
            {
                return rows_;
            }
            /** \brief Number of kept rows (the size of the error). */
            int size() const
            {
                return static_cast<int>(rows_.size());
            }
            const std::vector<ComparisonType> &comparisons() const
            {
                return comparisons_;
            }
            bool hasInequality() const;

            /** \brief Default right-hand side given to a ConstraintSet that adds this constraint
                (the neutral element of the output group unless set). */
            const Eigen::VectorXd &defaultRightHandSide() const
            {
                return defaultRhs_;
            }
            void setDefaultRightHandSide(const Eigen::VectorXd &rhs);

            /** \brief e = mask(f(q) ⊖ rhs) with inactive inequality rows zeroed, and (if J is not null)
                its Jacobian (size() × nv). Scratch memory: vector/matrix slots 16-19 of the workspace. */
            void error(const Eigen::Ref<const Eigen::VectorXd> &q, const Eigen::Ref<const Eigen::VectorXd> &rhs,
                       FunctionWorkspace &workspace, Eigen::Ref<Eigen::VectorXd> e,
                       Eigen::Ref<Eigen::MatrixXd> *J) const;

            /** \brief A constant K_e with ‖J_e(q ⊕ s v) − J_e(q)‖_F ≤ K_e · s · speed for s ∈ [0, 1], J_e
                the Jacobian of the error f ⊖ rhs (the kept rows, before the inequality rows are
                zeroed) and `speed` the norm of v over the
                function's coordinates.
                For a vector-valued f it is the function's segment constant K_f. Where the error goes
                through a logarithm (SO(2), SO(3), the rotation of SE(3)) its Jacobian is D(e)·J_f with
                D = J_l⁻¹(e) on each SO(3) block: with N_c ≥ ‖J_c‖_F along the segment (the smaller of
                ‖J_c(q)‖_F + K_f speed and DifferentiableFunction::rotationJacobianNormBound) and
                θ_m = ‖e_c(q)‖ + N_c speed ≥ ‖e_c‖ along the segment,
                K_e = max_c g(θ_m) K_f + √(Σ_c (K_D(θ_m) g(θ_m) N_c ‖J_c(q)‖_F)²), ‖J_c(q)‖_F taken
                as the function's bound where it has one (the Jacobian is then not computed)
                (g, K_D: model::so3LeftJacobianInverseNormBound / ...Lipschitz), over the rotation
                components of which the mask keeps a row (the others are not part of the error). +∞
                where the segment may reach the cut locus θ = π (the logarithm, hence the error,
                jumps there); negative if the function's constant is unknown. Scratch: workspace
                slots 16-18. */
            double errorLipschitzOnSegment(const Eigen::Ref<const Eigen::VectorXd> &q,
                                           const Eigen::Ref<const Eigen::VectorXd> &v, double speed,
                                           const Eigen::Ref<const Eigen::VectorXd> &rhs,
                                           FunctionWorkspace &workspace) const;

        private:
            void init();

            DifferentiableFunctionConstPtr function_;
            std::vector<bool> mask_;
            std::vector<int> rows_;
            std::vector<ComparisonType> comparisons_;
            Eigen::VectorXd defaultRhs_;
        };

        /** \brief Constraints at priority levels (0 first) with their right-hand sides. Copying a set is
            cheap (shared constraints, copied right-hand sides): a copy is another leaf. */
        class ConstraintSet
        {
        public:
            ConstraintSet() = default;
            /** \brief Add a constraint at a priority level; returns its index in the set. */
            std::size_t add(ConstraintConstPtr constraint, unsigned int level = 0);

            std::size_t size() const
            {
                return entries_.size();
            }
            bool empty() const
            {
                return entries_.empty();
            }
            unsigned int levels() const
            {
                return static_cast<unsigned int>(levelRows_.size());
            }
            const ConstraintConstPtr &constraint(std::size_t i) const
            {
                return entries_.at(i).constraint;
            }
            unsigned int level(std::size_t i) const
            {
                return entries_.at(i).level;
            }
            /** \brief Rows of the error at one level, and in all. */
            int rows(unsigned int level) const
            {
                return levelRows_.at(level);
            }
            int rows() const
            {
                return totalRows_;
            }
            /** \brief Input sizes (every constraint has the same). */
            int nq() const
            {
                return nq_;
            }
            int nv() const
            {
                return nv_;
            }

            const Eigen::VectorXd &rightHandSide(std::size_t i) const
            {
                return entries_.at(i).rhs;
            }
            void setRightHandSide(std::size_t i, const Eigen::VectorXd &rhs);
            /** \brief b_i = f_i(q) for every constraint: the leaf through q. */
            void rightHandSideFromConfiguration(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace);
            void rightHandSideFromConfiguration(const Eigen::Ref<const Eigen::VectorXd> &q);
            /** \brief All right-hand sides, concatenated (the leaf parameter), and back. */
            Eigen::VectorXd leaf() const;
            void setLeaf(const Eigen::Ref<const Eigen::VectorXd> &leaf);
            int leafSize() const;

            /** \brief Error of one level (rows(level) values) and optionally its Jacobian. */
            void error(unsigned int level, const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                       Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> *J) const;
            /** \brief Error of every level, stacked (rows() values). */
            void error(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                       Eigen::Ref<Eigen::VectorXd> e, Eigen::Ref<Eigen::MatrixXd> *J) const;
            /** \brief ‖e‖ ≤ tolerance at every level. */
            bool isSatisfied(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace,
                             double tolerance) const;

            /** \brief Lipschitz constant of the stacked Jacobian: √(Σ Kᵢ²) (negative if one is unknown). */
            double lipschitzConstant() const;
            /** \brief Whether every function's constant is a proven bound of its Jacobian
                (DifferentiableFunction::lipschitzIsBound; the logarithm of rotation-valued errors is
                composed in by Constraint::errorLipschitzOnSegment); true for an empty set. */
            bool lipschitzIsBound() const;
            /** \brief Whether every function has a constant (proven or not): jacobianChangeBound is
                then defined. */
            bool lipschitzIsKnown() const;
            /** \brief A bound of ‖J(q ⊕ s v) − J(q)‖_F for every s ∈ [0, 1], J the stacked error
                Jacobian of every level: √(Σᵢ (Kᵢ ‖v‖ᵢ)²) with Kᵢ = errorLipschitzOnSegment and ‖v‖ᵢ the
                norm over constraint i's coordinates. +∞ if nothing can be certified on the segment,
                negative if a constant is unknown. */
            double jacobianChangeBound(const Eigen::Ref<const Eigen::VectorXd> &q,
                                       const Eigen::Ref<const Eigen::VectorXd> &v, FunctionWorkspace &workspace) const;
            /** \brief The leaf piece (DifferentiableFunction::leafPiece) of every piecewise function at q, in
                order: with leaf(), what identifies the leaf through q. */
            std::vector<int> leafPieces(const Eigen::Ref<const Eigen::VectorXd> &q, FunctionWorkspace &workspace) const;
            /** \brief Whether some function is piecewise-defined (DifferentiableFunction::isPiecewise). */
            bool hasPiecewiseFunction() const;
            /** \brief Whether every piecewise function is on the same piece at a and at b. */
            bool samePieces(const Eigen::Ref<const Eigen::VectorXd> &a, const Eigen::Ref<const Eigen::VectorXd> &b,
                            FunctionWorkspace &workspace) const;

            /** \brief Per velocity coordinate (nv), whether some constraint depends on it
                (DifferentiableFunction::velocityDependency); all true for an empty set. */
            std::vector<bool> velocityDependency() const;

            /** \brief "name1, name2 | name3" (levels separated by |). */
            std::string describe() const;

        private:
            struct Entry
            {
                ConstraintConstPtr constraint;
                unsigned int level;
                Eigen::VectorXd rhs;
                Eigen::VectorXd dependency;  ///< 1 on the velocity coordinates the function depends on, else 0
            };
            std::vector<Entry> entries_;
            std::vector<int> levelRows_;
            int totalRows_{0};
            int nq_{0}, nv_{0};
        };
    }  // namespace constraints
}  // namespace ompl_manip

#endif
