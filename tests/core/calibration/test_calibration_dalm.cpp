// SPDX-License-Identifier: GPL-3.0-or-later
// DA-LM on the paper scenario, thread independence, non-uniform
// field with the invariant constant estimated.
#include <gtest/gtest.h>

#include <cmath>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

CalibrationOptions daLm(std::uint64_t seed, int threads) {
    CalibrationOptions o;
    o.pipeline = Pipeline::DALM;
    o.objective = Objective::CT;
    o.da.seed = seed;
    o.da.population = 30;
    o.da.iterations = 100;
    o.threads = threads;
    return o;
}

// the paper's own result, max C_T <= 0.15 nT/m, over several seeds.
TEST(CalibrationDaLm, PaperScenarioCtReachesPaperResult) {
    const CalibrationData d = testing::calibrationData(simulate(paperScenario()));
    const ArrayCorrection truth = paperTable1Correction();
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const CalibrationResult r = calibrate(d, daLm(seed, 2));
        ASSERT_TRUE(r.status.ok()) << "seed " << seed << ": " << r.status.message;
        EXPECT_EQ(r.pipeline_used, Pipeline::DALM);
        EXPECT_EQ(r.seed, seed);
        ASSERT_EQ(r.stages.size(), 3u);  // DA, LM, and the default loss's robust refit
        EXPECT_EQ(r.stages[0].stage, "dragonfly");
        EXPECT_EQ(r.stages[2].stage, "robust-refit");
        EXPECT_EQ(r.stages[0].evaluations, 30 * 100);
        EXPECT_NE(r.stages[0].message.find("bounds"), std::string::npos);
        EXPECT_TRUE(std::isfinite(r.stages[0].final_cost));
        EXPECT_GE(r.ct_before.max, 1000.0);
        EXPECT_LE(r.ct_after.max, 0.15) << "seed " << seed;
        EXPECT_NEAR(r.correction.sensors[3].Q_nT(1), truth.sensors[3].Q_nT(1), 0.5);
    }
}

// same seed, same result on 1 or 2 threads (bit for bit).
TEST(CalibrationDaLm, SameSeedSameResultOnOneOrTwoThreads) {
    const CalibrationData d = testing::calibrationData(simulate(paperScenario()));
    const CalibrationResult one = calibrate(d, daLm(7, 1));
    const CalibrationResult two = calibrate(d, daLm(7, 2));
    ASSERT_TRUE(one.status.ok()) << one.status.message;
    ASSERT_TRUE(two.status.ok()) << two.status.message;
    ASSERT_EQ(one.parameters.size(), two.parameters.size());
    for (std::size_t j = 0; j < one.parameters.size(); ++j)
        EXPECT_EQ(one.parameters[j].value, two.parameters[j].value) << one.parameters[j].name;
    EXPECT_EQ(one.stages[0].final_cost, two.stages[0].final_cost);
    EXPECT_EQ(one.final_cost, two.final_cost);
    // A different seed explores differently (the DA stage is not a no-op).
    const CalibrationResult other = calibrate(d, daLm(8, 2));
    EXPECT_NE(one.stages[0].final_cost, other.stages[0].final_cost);
}

// Non-uniform background: the default picks DA-LM on C_T with c free and says why.
TEST(CalibrationDaLm, NonUniformDefaultEstimatesTheConstant) {
    SimulationOptions so = paperScenario();
    so.gradient_nT_m << 100, 80, -40, 80, -150, 60, -40, 60, 50;
    const CalibrationData d = testing::calibrationData(simulate(so));
    // The true constant: C_T of the symmetric traceless background.
    Eigen::Matrix3d g = so.gradient_nT_m;
    g = 0.5 * (g + g.transpose()).eval();
    g -= g.trace() / 3.0 * Eigen::Matrix3d::Identity();
    CalibrationOptions o;
    o.uniform_field = false;
    o.da.population = 30;
    o.da.iterations = 100;
    const CalibrationResult r = calibrate(d, o);
    ASSERT_NE(r.status.code, StatusCode::BadInput) << r.status.message;
    EXPECT_EQ(r.pipeline_used, Pipeline::DALM);
    EXPECT_EQ(r.objective, Objective::CT);
    EXPECT_NE(englishPipelineReason(r).find("non-uniform"), std::string::npos);
    ASSERT_TRUE(r.invariant_constant.has_value());
    ASSERT_EQ(r.parameters.size(), 25u);
    EXPECT_EQ(r.parameters.back().name, "c");
    // The residual about the constant falls far below the raw spread, whatever c it found.
    double spread_after = 0.0;
    for (const Invariants& inv : r.after)
        spread_after = std::max(spread_after, std::abs(inv.CT_nT_m - *r.invariant_constant));
    EXPECT_LT(spread_after, 0.01 * r.ct_before.max)
        << "c = " << *r.invariant_constant << ", true " << g.norm();
    // Either its c comes with an sd (the 25 parameters' covariance at the optimum) that holds
    // the truth, inside 3 sd (probability 0.997 for an honest sd; this seed is one fixed draw),
    // or it says it cannot tell: c undetermined (sd NaN) and the outcome not identifiable, so
    // a wrong c is never delivered as calibrated. (An sd above 0.3 alone accepted any c.)
    const Parameter& c = r.parameters.back();
    if (r.identifiable) {
        ASSERT_TRUE(std::isfinite(c.sd) && c.sd > 0.0) << c.sd;
        EXPECT_EQ(c.value, *r.invariant_constant);
        EXPECT_LT(std::abs(c.value - g.norm()), 3.0 * c.sd)
            << "c = " << c.value << " +- " << c.sd << ", true " << g.norm() << "; "
            << englishVerdict(r);
    } else {
        EXPECT_FALSE(c.determined) << c.value << " +- " << c.sd;
        EXPECT_FALSE(std::isfinite(c.sd)) << c.sd;
        EXPECT_EQ(r.outcome, CalibrationOutcome::NotIdentifiable) << toString(r.outcome);
        EXPECT_FALSE(r.status.ok());
    }
}

}  // namespace
}  // namespace tensorcal
