// SPDX-License-Identifier: GPL-3.0-or-later
// The QR-compressed form of a linear least-squares problem: LM on it reaches the same solution
// and, with the constant added back, the same cost as LM on every row, and both equal the
// closed-form least-squares solution computed independently.
#include <gtest/gtest.h>

#include <random>

#include "calibration/linear_compression.h"

using namespace tensorcal::detail;

namespace {

// Rows [begin, end) of r = A x - b over two parameter blocks (sizes 3 and 2).
struct RowsCost : ceres::CostFunction {
    RowsCost(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int begin, int end)
        : A_(A), b_(b), begin_(begin), end_(end) {
        mutable_parameter_block_sizes()->push_back(3);
        mutable_parameter_block_sizes()->push_back(2);
        set_num_residuals(end - begin);
    }
    bool Evaluate(double const* const* x, double* r, double** J) const override {
        for (int i = begin_; i < end_; ++i) {
            double v = -b_[i];
            for (int j = 0; j < 3; ++j) v += A_(i, j) * x[0][j];
            for (int j = 0; j < 2; ++j) v += A_(i, 3 + j) * x[1][j];
            r[i - begin_] = v;
            if (J && J[0])
                for (int j = 0; j < 3; ++j) J[0][(i - begin_) * 3 + j] = A_(i, j);
            if (J && J[1])
                for (int j = 0; j < 2; ++j) J[1][(i - begin_) * 2 + j] = A_(i, 3 + j);
        }
        return true;
    }
    const Eigen::MatrixXd& A_;
    const Eigen::VectorXd& b_;
    int begin_, end_;
};

double solve(ceres::Problem& p) {
    ceres::Solver::Options o;
    o.function_tolerance = o.gradient_tolerance = o.parameter_tolerance = 1e-15;
    o.linear_solver_type = ceres::DENSE_QR;
    ceres::Solver::Summary s;
    ceres::Solve(o, &p, &s);
    return s.final_cost;
}

}  // namespace

// Column 4 scaled by `scale`: 1 keeps J well conditioned (the Gram path), 1e4 does not (QR).
void sameSolutionAndCost(double scale, const char* method) {
    const int m = 5000;  // more than two of the compressor's chunks
    std::mt19937 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    Eigen::MatrixXd A(m, 5);
    Eigen::VectorXd b(m);
    for (int i = 0; i < m; ++i) {
        for (int j = 0; j < 5; ++j) A(i, j) = g(rng) * (j == 4 ? scale : 1.0);
        b[i] = 3.0 * A(i, 0) - 2.0 * A(i, 3) + 0.5 * g(rng);
    }
    const Eigen::VectorXd exact = A.colPivHouseholderQr().solve(b);
    const double exact_cost = 0.5 * (A * exact - b).squaredNorm();

    double full[2][3] = {{0.3, -1.0, 2.0}, {0.7, 0.1}};
    ceres::Problem fp;
    for (int begin = 0; begin < m; begin += 333)
        fp.AddResidualBlock(new RowsCost(A, b, begin, std::min(m, begin + 333)), nullptr, full[0],
                            full[1]);
    double small[2][3] = {{0.3, -1.0, 2.0}, {0.7, 0.1}};  // the same start
    ceres::Problem src;
    for (int begin = 0; begin < m; begin += 333)
        src.AddResidualBlock(new RowsCost(A, b, begin, std::min(m, begin + 333)), nullptr, small[0],
                             small[1]);
    const LinearCompression c = compressLinear(src, {small[0], small[1]}, {3, 2});
    EXPECT_EQ(c.rows, m);
    EXPECT_STREQ(c.method, method);
    // The compressed problem at the start point has the full problem's cost (minus the rest).
    ceres::Problem cp;
    cp.AddResidualBlock(new CompressedLinearCost(c), nullptr, small[0], small[1]);
    double start_cost = 0.0;
    cp.Evaluate(ceres::Problem::EvaluateOptions(), &start_cost, nullptr, nullptr, nullptr);
    double full_start_cost = 0.0;
    fp.Evaluate(ceres::Problem::EvaluateOptions(), &full_start_cost, nullptr, nullptr, nullptr);
    EXPECT_NEAR(start_cost + 0.5 * c.ssr_rest, full_start_cost, 1e-9 * full_start_cost);
    EXPECT_NEAR(0.5 * c.ssr_initial, full_start_cost, 1e-12 * full_start_cost);

    const double full_cost = solve(fp);
    const double small_cost = solve(cp) + 0.5 * c.ssr_rest;
    EXPECT_NEAR(full_cost, exact_cost, 1e-10 * exact_cost);
    EXPECT_NEAR(small_cost, exact_cost, 1e-8 * exact_cost);  // ssr_rest: a difference (Gram)
    for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(small[0][j], exact[j], 1e-10 * (1 + std::abs(exact[j])));
    for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(small[1][j], exact[3 + j], 1e-10 * (1 + std::abs(exact[3 + j])));
    EXPECT_NEAR(exact[0], 3.0, 0.05);  // the data were made from these coefficients
    EXPECT_NEAR(exact[3], -2.0, 0.05);
}

TEST(LinearCompression, WellConditionedGoesByTheGramMatrix) {
    sameSolutionAndCost(1.0, "Gram");
}

TEST(LinearCompression, IllConditionedGoesByQr) {
    sameSolutionAndCost(1e4, "QR");
}

TEST(LinearCompression, RankDeficientGoesByQr) {
    // Two equal columns: the Gram matrix is singular, QR still compresses exactly.
    const int m = 300;
    Eigen::MatrixXd A(m, 5);
    Eigen::VectorXd b(m);
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int i = 0; i < m; ++i) {
        for (int j = 0; j < 4; ++j) A(i, j) = g(rng);
        A(i, 4) = A(i, 0);
        b[i] = g(rng);
    }
    double x[2][3] = {{0, 0, 0}, {0, 0}};
    ceres::Problem src;
    src.AddResidualBlock(new RowsCost(A, b, 0, m), nullptr, x[0], x[1]);
    const LinearCompression c = compressLinear(src, {x[0], x[1]}, {3, 2});
    EXPECT_STREQ(c.method, "QR");
    // |R dx + z|^2 + rest = |A dx - b|^2 for any dx (x0 = 0 here).
    const Eigen::VectorXd dx = (Eigen::VectorXd(5) << 0.3, -1, 2, 0.5, 0.1).finished();
    EXPECT_NEAR((c.R * dx + c.qtr0).squaredNorm() + c.ssr_rest, (A * dx - b).squaredNorm(),
                1e-9 * (A * dx - b).squaredNorm());
}

TEST(LinearCompression, NoRowsLeavesAZeroProblem) {
    double x[1][3] = {{1.0, 2.0, 3.0}};
    ceres::Problem p;
    p.AddParameterBlock(x[0], 3);
    const LinearCompression c = compressLinear(p, {x[0]}, {3});
    EXPECT_EQ(c.rows, 0);
    EXPECT_EQ(c.R.norm(), 0.0);
    EXPECT_EQ(c.ssr_rest, 0.0);
}
