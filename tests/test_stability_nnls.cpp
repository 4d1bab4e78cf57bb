/* Tests of stability/NonNegativeLeastSquares.h: a hand-solved case, random instances (tall,
 * square and wide, so rank-deficient, matrices) against the KKT conditions recomputed here and
 * against a brute-force enumeration of the active sets solved by an SVD (not the solver's
 * decomposition); scale invariance; a zero right-hand side; invalid input; the iteration budget. */
#include <ompl_manip/stability/NonNegativeLeastSquares.h>

#include <ompl/util/RandomNumbers.h>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using ompl_manip::stability::NnlsStatus;
using ompl_manip::stability::NonNegativeLeastSquares;
using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

namespace
{
    double cost(const Mat &A, const Vec &b, const Vec &x)
    {
        return (A * x - b).squaredNorm();
    }

    /* The optimum over x ≥ 0 by enumeration: for every support S, the least-squares solution on
       S's columns (SVD, minimum norm); the best of those that are ≥ 0. An optimum exists whose
       support has independent columns (move along a null direction of the support until a
       coordinate reaches 0), and there the least-squares solution is unique: the minimum over
       the feasible supports is the optimum. */
    double enumerate(const Mat &A, const Vec &b)
    {
        const int n = static_cast<int>(A.cols());
        double best = b.squaredNorm();  // S = ∅
        for (unsigned mask = 1; mask < (1u << n); ++mask)
        {
            std::vector<int> cols;
            for (int i = 0; i < n; ++i)
                if (mask & (1u << i))
                    cols.push_back(i);
            Mat As(A.rows(), static_cast<Eigen::Index>(cols.size()));
            for (std::size_t k = 0; k < cols.size(); ++k)
                As.col(static_cast<Eigen::Index>(k)) = A.col(cols[k]);
            Eigen::JacobiSVD<Mat> svd(As, Eigen::ComputeThinU | Eigen::ComputeThinV);
            svd.setThreshold(1e-12);
            const Vec s = svd.solve(b);
            if (s.minCoeff() < -1e-12)
                continue;
            Vec x = Vec::Zero(n);
            for (std::size_t k = 0; k < cols.size(); ++k)
                x[cols[k]] = std::max(0.0, s[static_cast<Eigen::Index>(k)]);
            best = std::min(best, cost(A, b, x));
        }
        return best;
    }

    /* KKT of min ‖Ax − b‖², x ≥ 0, recomputed from A, b and x: x ≥ 0, w = Aᵀ(b − Ax) ≤ tol,
       |w_i| ≤ tol where x_i > 0. */
    ::testing::AssertionResult kkt(const Mat &A, const Vec &b, const Vec &x, double tol)
    {
        if (x.size() != A.cols())
            return ::testing::AssertionFailure() << "x has size " << x.size();
        const Vec w = A.transpose() * (b - A * x);
        for (Eigen::Index i = 0; i < x.size(); ++i)
        {
            if (!(x[i] >= 0.0))
                return ::testing::AssertionFailure() << "x[" << i << "] = " << x[i];
            if (w[i] > tol)
                return ::testing::AssertionFailure() << "dual w[" << i << "] = " << w[i] << " > " << tol;
            if (x[i] > 0.0 && std::abs(w[i]) > tol)
                return ::testing::AssertionFailure() << "x[" << i << "] = " << x[i] << " > 0 with w = " << w[i];
        }
        return ::testing::AssertionSuccess();
    }
}  // namespace

TEST(NonNegativeLeastSquares, HandSolved)
{
    // A = I: x = max(b, 0), w = min(b, 0).
    NonNegativeLeastSquares nnls;
    Vec x;
    const Vec b = Eigen::Vector3d(1.0, -2.0, 3.0);
    ASSERT_EQ(nnls.solve(Mat::Identity(3, 3), b, x), NnlsStatus::Optimal);
    EXPECT_NEAR((x - Vec(Eigen::Vector3d(1.0, 0.0, 3.0))).norm(), 0.0, 1e-15);
    EXPECT_NEAR((nnls.dual() - Vec(Eigen::Vector3d(0.0, -2.0, 0.0))).norm(), 0.0, 1e-15);
    EXPECT_TRUE(nnls.passive(0));
    EXPECT_FALSE(nnls.passive(1));
    // Two forces pushing up at x = 0 and x = 1 under a weight at x = 0.25 (rows: force, moment):
    // the lever rule gives 0.75 and 0.25 of it.
    Mat A(2, 2);
    A << 1.0, 1.0, 0.0, 1.0;
    const Vec w = Eigen::Vector2d(10.0, 2.5);
    ASSERT_EQ(nnls.solve(A, w, x), NnlsStatus::Optimal);
    EXPECT_NEAR(x[0], 7.5, 1e-12);
    EXPECT_NEAR(x[1], 2.5, 1e-12);
    // The weight outside the support (x = 1.5): the unconstrained solution has x[0] = -5; the best
    // non-negative one leans on the far contact alone: minimise (f − 10)² + (f − 15)², f = 12.5.
    ASSERT_EQ(nnls.solve(A, Eigen::Vector2d(10.0, 15.0), x), NnlsStatus::Optimal);
    EXPECT_NEAR(x[0], 0.0, 1e-15);
    EXPECT_NEAR(x[1], 12.5, 1e-12);
}

TEST(NonNegativeLeastSquares, RandomInstancesMatchKktAndEnumeration)
{
    ompl::RNG rng;
    rng.setLocalSeed(23);
    NonNegativeLeastSquares nnls;
    int checked = 0, activeBounds = 0;
    for (int m : {2, 3, 6})
        for (int n = 1; n <= 9; ++n)
            for (int trial = 0; trial < 20; ++trial)
            {
                Mat A(m, n);
                Vec b(m);
                for (int i = 0; i < m; ++i)
                {
                    b[i] = rng.uniformReal(-3.0, 3.0);
                    for (int j = 0; j < n; ++j)
                        A(i, j) = rng.uniformReal(-1.0, 1.0);
                }
                // Some instances with repeated columns (dependent contacts: two points, one wrench).
                if (trial % 5 == 0 && n >= 2)
                    A.col(n - 1) = A.col(0);
                Vec x;
                ASSERT_EQ(nnls.solve(A, b, x), NnlsStatus::Optimal) << "m " << m << " n " << n << " trial " << trial;
                const double scale = A.cwiseAbs().maxCoeff() * b.cwiseAbs().maxCoeff() * n;
                EXPECT_TRUE(kkt(A, b, x, 1e-10 * std::max(1.0, scale))) << "m " << m << " n " << n << " trial " << trial;
                const double best = enumerate(A, b);
                EXPECT_NEAR(cost(A, b, x), best, 1e-10 * std::max(1.0, best)) << "m " << m << " n " << n;
                // The dual is the one reported.
                EXPECT_LE((nnls.dual() - A.transpose() * (b - A * x)).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, scale));
                for (int i = 0; i < n; ++i)
                    activeBounds += x[i] == 0.0 ? 1 : 0;
                ++checked;
            }
    EXPECT_EQ(checked, 3 * 9 * 20);
    EXPECT_GT(activeBounds, 100);  // the bounds matter in these instances
}

TEST(NonNegativeLeastSquares, ScaleInvariance)
{
    ompl::RNG rng;
    rng.setLocalSeed(5);
    Mat A(6, 8);
    Vec b(6);
    for (int i = 0; i < 6; ++i)
    {
        b[i] = rng.uniformReal(-1.0, 1.0);
        for (int j = 0; j < 8; ++j)
            A(i, j) = rng.uniformReal(-1.0, 1.0);
    }
    NonNegativeLeastSquares nnls;
    Vec x, xs;
    ASSERT_EQ(nnls.solve(A, b, x), NnlsStatus::Optimal);
    // x(sA, tb) = (t / s) x(A, b): the solver's tolerance follows the scales.
    for (double s : {1e-3, 1e3})
        for (double t : {1e-4, 1e4})
        {
            ASSERT_EQ(nnls.solve(s * A, t * b, xs), NnlsStatus::Optimal) << s << " " << t;
            EXPECT_LE((xs * s / t - x).norm(), 1e-9 * std::max(1.0, x.norm())) << s << " " << t;
        }
}

TEST(NonNegativeLeastSquares, EdgeCases)
{
    NonNegativeLeastSquares nnls;
    Vec x;
    // b = 0: x = 0 at once.
    ASSERT_EQ(nnls.solve(Mat::Ones(3, 4), Vec::Zero(3), x), NnlsStatus::Optimal);
    EXPECT_EQ(x, Vec::Zero(4));
    EXPECT_EQ(nnls.iterations(), 0u);
    // No column.
    ASSERT_EQ(nnls.solve(Mat(3, 0), Vec::Ones(3), x), NnlsStatus::Optimal);
    EXPECT_EQ(x.size(), 0);
    // Invalid input: sizes, NaN, infinity; x is zero.
    EXPECT_EQ(nnls.solve(Mat::Ones(3, 2), Vec::Ones(2), x), NnlsStatus::InvalidInput);
    EXPECT_EQ(x, Vec::Zero(2));
    Mat A = Mat::Identity(2, 2);
    A(0, 1) = std::nan("");
    EXPECT_EQ(nnls.solve(A, Vec::Ones(2), x), NnlsStatus::InvalidInput);
    EXPECT_EQ(nnls.solve(Mat::Identity(2, 2), Vec::Constant(2, std::numeric_limits<double>::infinity()), x),
              NnlsStatus::InvalidInput);
    // The budget: A = I, b > 0 needs one outer iteration per coordinate.
    NonNegativeLeastSquares short1(0.0, 1);
    EXPECT_EQ(short1.solve(Mat::Identity(3, 3), Vec::Ones(3), x), NnlsStatus::MaxIterations);
    EXPECT_EQ(short1.iterations(), 1u);
    EXPECT_GE(x.minCoeff(), 0.0);  // feasible
    NonNegativeLeastSquares enough(0.0, 3);
    EXPECT_EQ(enough.solve(Mat::Identity(3, 3), Vec::Ones(3), x), NnlsStatus::Optimal);
    EXPECT_EQ(x, Vec::Ones(3));
}
