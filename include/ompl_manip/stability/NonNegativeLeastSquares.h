/* ompl_manip — non-negative least squares (Lawson and Hanson's active-set method).
 *
 *     min ‖A x − b‖²  subject to  x ≥ 0        (A: m × n, any rank)
 *
 * The frictionless multi-contact stability criterion of the thesis (Sec. 2.3, Eq. 2.6) is this
 * problem with A = φ(q) (the contact wrenches, 6 × n) and b = −m G: its quadratic program
 * min ½ fᵀ H f + fᵀ g, f ≥ 0, with H = φᵀ φ and g = m φᵀ G, differs from ½ ‖φ f + m G‖² by a
 * constant (Eq. 2.5). No QP library suitable for this is packaged for Debian; for these sizes
 * (a few to a few dozen contact points) the active-set method is exact and fast.
 *
 * The method (Lawson & Hanson, "Solving Least Squares Problems", 1974, ch. 23): a passive set P
 * of free coordinates, the others held at 0. The dual w = Aᵀ(b − A x) is the negated gradient
 * of ½‖A x − b‖²; while some held coordinate has w_j > tolerance, the largest joins P, the least
 * squares problem on P's columns is solved, and if its solution leaves the orthant the step is
 * cut where the first coordinate reaches 0, which returns to the held set. At the end the KKT
 * conditions hold within the tolerance: x ≥ 0, w ≤ tolerance, w_i = 0 (to rounding) where
 * x_i > 0; the multipliers of the bound constraints are y = −w (thesis Eq. 2.7–2.8: y ≥ 0,
 * yᵀ x = 0). Each outer iteration adds a coordinate, each inner one removes at least one, so the
 * work is bounded: at most maxIterations outer iterations (default 3 n, as common
 * implementations use), and the result says whether they sufficed.
 *
 * One object per thread: solve() writes the object's workspace (no allocation once sized).
 */
#ifndef OMPL_MANIP_STABILITY_NON_NEGATIVE_LEAST_SQUARES_
#define OMPL_MANIP_STABILITY_NON_NEGATIVE_LEAST_SQUARES_

#include <Eigen/Core>
#include <Eigen/QR>

#include <vector>

namespace ompl_manip
{
    namespace stability
    {
        enum class NnlsStatus
        {
            Optimal,        ///< the KKT conditions hold within the tolerance
            MaxIterations,  ///< the outer iteration budget ran out (x is feasible, not proven optimal)
            InvalidInput    ///< sizes disagree, or A or b is not finite (x is zero)
        };
        const char *nnlsStatusName(NnlsStatus status);

        class NonNegativeLeastSquares
        {
        public:
            /** \brief tolerance ≤ 0: 10 ε ‖A‖₁ max(m, n) max(‖b‖∞, max|A_ij| ‖x‖₁) at each iteration (the
                dual's threshold: its rounding error); maxIterations 0: 3 n. */
            explicit NonNegativeLeastSquares(double tolerance = 0.0, unsigned int maxIterations = 0);

            /** \brief Solve for x (resized to n). */
            NnlsStatus solve(const Eigen::Ref<const Eigen::MatrixXd> &A, const Eigen::Ref<const Eigen::VectorXd> &b,
                             Eigen::VectorXd &x);

            /** \brief After solve(): the dual w = Aᵀ (b − A x) (the multipliers are −w). */
            const Eigen::VectorXd &dual() const
            {
                return w_;
            }
            /** \brief After solve(): whether coordinate i is free (in the passive set). */
            bool passive(int i) const
            {
                return passive_[static_cast<std::size_t>(i)] != 0;
            }
            /** \brief After solve(): outer iterations run, and the dual threshold used. */
            unsigned int iterations() const
            {
                return iterations_;
            }
            double tolerance() const
            {
                return usedTolerance_;
            }

        private:
            /** \brief z: the least-squares solution on the passive columns (0 elsewhere). */
            void solvePassive(const Eigen::Ref<const Eigen::MatrixXd> &A, const Eigen::Ref<const Eigen::VectorXd> &b);

            double tolerance_;
            unsigned int maxIterations_;
            double usedTolerance_{0.0};
            unsigned int iterations_{0};
            std::vector<char> passive_;
            std::vector<int> columns_;
            Eigen::VectorXd w_, z_, r_, zp_;
            Eigen::MatrixXd Ap_;
            Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_;
        };
    }  // namespace stability
}  // namespace ompl_manip

#endif
