// SPDX-License-Identifier: GPL-3.0-or-later
// Hand-derived forms of the paper objectives against the generic machinery: the analytic
// per-sample C_T cost against Ceres' automatic differentiation of InvariantChunkCost (with and
// without c), and the structured Gram matrix of the linear residuals against the generic
// block-by-block compression, at the identity and at random parameters off it.
#include <gtest/gtest.h>

#include <random>

#include "calibration/calibration_internal.h"
#include "core/random_draw.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

using detail::kSensorParams;

// Residuals and row-major Jacobians of `cost` at (x3, x4, c).
void evaluateCost(const ceres::CostFunction& cost, const double* x3, const double* x4,
                  const double* c, bool with_c, std::vector<double>* r,
                  std::vector<std::vector<double>>* jac) {
    const int n = cost.num_residuals();
    r->assign(n, 0.0);
    jac->assign(with_c ? 3 : 2, {});
    (*jac)[0].assign(n * kSensorParams, 0.0);
    (*jac)[1].assign(n * kSensorParams, 0.0);
    if (with_c) (*jac)[2].assign(n, 0.0);
    const double* params[3] = {x3, x4, c};
    double* jptr[3] = {(*jac)[0].data(), (*jac)[1].data(), with_c ? (*jac)[2].data() : nullptr};
    ASSERT_TRUE(cost.Evaluate(params, r->data(), jptr));
}

TEST(CtPerSampleAnalyticCost, MatchesAutomaticDifferentiation) {
    SimulationOptions so = paperScenario();
    so.noise_nT = 0.1;
    const detail::PaperData d = detail::makePaperData(testing::calibrationData(simulate(so)));
    const int begin = 5, end = 69;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> dev(0.0, 300.0);  // scaled units: nT
    for (bool with_c : {false, true}) {
        for (int trial = 0; trial < 4; ++trial) {
            double x3[kSensorParams] = {}, x4[kSensorParams] = {}, c = 0.0;
            if (trial > 0) {
                for (double& v : x3) v = dev(rng);
                for (double& v : x4) v = dev(rng);
                c = std::abs(dev(rng));
            }
            const detail::CtPerSampleAnalyticCost analytic(&d, begin, end, with_c);
            auto* functor = new detail::InvariantChunkCost{&d, begin, end, Objective::CT};
            std::unique_ptr<ceres::CostFunction> autodiff;
            if (with_c)
                autodiff.reset(
                    new ceres::AutoDiffCostFunction<detail::InvariantChunkCost, ceres::DYNAMIC, 12,
                                                    12, 1>(functor, end - begin));
            else
                autodiff.reset(
                    new ceres::AutoDiffCostFunction<detail::InvariantChunkCost, ceres::DYNAMIC, 12,
                                                    12>(functor, end - begin));
            std::vector<double> ra, rb;
            std::vector<std::vector<double>> ja, jb;
            evaluateCost(analytic, x3, x4, &c, with_c, &ra, &ja);
            evaluateCost(*autodiff, x3, x4, &c, with_c, &rb, &jb);
            ASSERT_EQ(ra.size(), std::size_t(end - begin));
            for (std::size_t i = 0; i < ra.size(); ++i)
                EXPECT_NEAR(ra[i], rb[i], 1e-9 * std::abs(rb[i]) + 1e-12) << "residual " << i;
            for (std::size_t b = 0; b < ja.size(); ++b) {
                double scale = 0.0;
                for (double v : jb[b]) scale = std::max(scale, std::abs(v));
                ASSERT_GT(scale, 0.0);
                for (std::size_t k = 0; k < ja[b].size(); ++k)
                    EXPECT_NEAR(ja[b][k], jb[b][k], 1e-12 * scale)
                        << "block " << b << " entry " << k << " with_c " << with_c;
            }
        }
    }
}

// Residuals only (no Jacobian requested), and a null Jacobian block, must work as Ceres asks.
TEST(CtPerSampleAnalyticCost, EvaluatesWithoutJacobians) {
    const detail::PaperData d =
        detail::makePaperData(testing::calibrationData(simulate(paperScenario())));
    const detail::CtPerSampleAnalyticCost cost(&d, 0, 10, false);
    double x3[kSensorParams] = {}, x4[kSensorParams] = {};
    const double* params[2] = {x3, x4};
    std::vector<double> r(10), j4(10 * kSensorParams, 0.0);
    ASSERT_TRUE(cost.Evaluate(params, r.data(), nullptr));
    double* partial[2] = {nullptr, j4.data()};
    std::vector<double> r2(10);
    ASSERT_TRUE(cost.Evaluate(params, r2.data(), partial));
    EXPECT_EQ(r, r2);
    // At the identity the columns are the raw differences (d13, d24) / L: C_T > 1000 nT/m here.
    for (double v : r) EXPECT_GT(v, 1000.0);
    double nonzero = 0.0;
    for (double v : j4) nonzero = std::max(nonzero, std::abs(v));
    EXPECT_GT(nonzero, 0.0);
}

// components and ct entries: the structured Gram route gives the R, Q^T r and sums of squares
// of the generic compression of the same Ceres problem.
TEST(PaperLinearGram, MatchesGenericCompression) {
    SimulationOptions so = paperScenario();
    so.noise_nT = 0.1;
    const detail::PaperData d = detail::makePaperData(testing::calibrationData(simulate(so)));
    std::mt19937_64 rng(11);
    std::normal_distribution<double> dev(0.0, 300.0);
    for (Objective objective : {Objective::Components, Objective::CT}) {
        for (int trial = 0; trial < 3; ++trial) {
            detail::PaperProblem prob(d, objective, false, true, CtResidual::Entries);
            ASSERT_TRUE(prob.linear);
            if (trial > 0)
                for (int k = 0; k < detail::kPaperParams; ++k) prob.x[k] = dev(rng);
            const detail::LinearCompression generic =
                detail::compressLinear(prob.problem, prob.blocks, prob.sizes);
            detail::LinearCompression fast;
            long rows = 0;
            const Eigen::MatrixXd gram =
                detail::paperLinearGram(d, objective == Objective::CT, prob.x, &rows);
            fast.rows = rows;
            ASSERT_TRUE(detail::compressFromGram(gram, &fast));
            EXPECT_EQ(rows, generic.rows);
            EXPECT_EQ(rows, long(d.samples.size()) * (objective == Objective::CT ? 7 : 6));
            ASSERT_STREQ(generic.method, "Gram");
            const double r_scale = generic.R.cwiseAbs().maxCoeff();
            EXPECT_LE((fast.R - generic.R).cwiseAbs().maxCoeff(), 1e-10 * r_scale);
            const double q_scale = generic.qtr0.cwiseAbs().maxCoeff();
            EXPECT_LE((fast.qtr0 - generic.qtr0).cwiseAbs().maxCoeff(), 1e-9 * q_scale);
            EXPECT_NEAR(fast.ssr_initial, generic.ssr_initial, 1e-12 * generic.ssr_initial);
            EXPECT_NEAR(fast.ssr_rest, generic.ssr_rest, 1e-6 * generic.ssr_initial);
        }
    }
}

}  // namespace
}  // namespace tensorcal
