// SPDX-License-Identifier: GPL-3.0-or-later
// The ct objective's two residuals: 'entries' (7 squared tensor entries per sample)
// and the paper's literal 'per-sample' C_T,i. Same cost 0.5 sum C_T^2, different LM problems.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>

#include "calibration/calibration_internal.h"
#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

CalibrationData paperData(double noise_nT = 0.0) {
    SimulationOptions so = paperScenario();
    so.noise_nT = noise_nT;
    return testing::calibrationData(simulate(so));
}

CalibrationOptions ctOptions(Pipeline p, CtResidual residual) {
    CalibrationOptions o;
    o.pipeline = p;
    o.objective = Objective::CT;
    o.ct_residual = residual;
    // The least-squares residual forms and their stages: the robust refit that follows them
    // by default is test_calibration_robust_invariant's.
    o.loss = RobustLoss::None;
    return o;
}

// Largest |estimate - Table 1| over P3, P4 (q = false) or Q3, Q4 (q = true, nT).
double tableError(const CalibrationResult& r, bool q) {
    const ArrayCorrection truth = paperTable1Correction();
    double e = 0.0;
    for (int s = 2; s < 4; ++s) {
        const SensorCorrection &c = r.correction.sensors[s], &t = truth.sensors[s];
        e = std::max(
            e, q ? (c.Q_nT - t.Q_nT).cwiseAbs().maxCoeff() : (c.P - t.P).cwiseAbs().maxCoeff());
    }
    return e;
}

// Why the per-sample residual needs its own solver: every Jacobian row is a quadratic form in
// (B, 1) with |B| = F (10 monomials, 1 relation), so at most 9 of 24 singular values are non-zero
// in a noise-free uniform field, at any parameter value (here the identity and halfway).
TEST(CalibrationCtResidual, PerSampleJacobianHasRankNine) {
    const detail::PaperData d = detail::makePaperData(paperData());
    for (double t : {0.0, 0.5}) {
        detail::PaperProblem prob(d, Objective::CT, false, true, CtResidual::PerSample);
        const ArrayCorrection truth = paperTable1Correction();
        for (int s = 0; s < 2; ++s)
            for (int k = 0; k < 3; ++k) {
                for (int j = 0; j < 3; ++j)
                    prob.x[12 * s + 3 * k + j] =
                        t * (truth.sensors[2 + s].P(k, j) - (k == j)) * d.field_scale_nT;
                prob.x[12 * s + 9 + k] = t * truth.sensors[2 + s].Q_nT(k);
            }
        detail::RFactor rf(24);
        const detail::Evaluation ev = detail::evaluate(prob, &rf);
        ASSERT_EQ(ev.residuals, 360);
        Eigen::MatrixXd R = rf.R();
        for (int j = 0; j < 24; ++j) R.col(j) /= R.col(j).norm();  // column scaling as in LM
        const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(R).singularValues();
        EXPECT_GT(s(8), 1e-2 * s(0)) << "t = " << t;
        EXPECT_LT(s(9), 1e-10 * s(0)) << "t = " << t;
        // The entries form of the same cost has a full-rank Jacobian.
        detail::PaperProblem entries(d, Objective::CT, false, true, CtResidual::Entries);
        std::copy(prob.x, prob.x + 24, entries.x);
        detail::RFactor rfe(24);
        EXPECT_EQ(detail::evaluate(entries, &rfe).residuals, 7 * 360);
        Eigen::MatrixXd Re = rfe.R();
        for (int j = 0; j < 24; ++j) Re.col(j) /= Re.col(j).norm();
        const Eigen::VectorXd se = Eigen::JacobiSVD<Eigen::MatrixXd>(Re).singularValues();
        EXPECT_GT(se(23), 1e-6 * se(0)) << "t = " << t;
    }
}

// ...and Ceres' LM on it crawls: its damping radius collapses (the ~407 nT/m "stall" of the
// previous session, reproduced). The engine therefore runs the exact trust-region LM.
TEST(CalibrationCtResidual, CeresLmOnPerSampleStalls) {
    const detail::PaperData d = detail::makePaperData(paperData());
    CalibrationOptions o = ctOptions(Pipeline::LM, CtResidual::PerSample);
    detail::ProgressSink sink(o);
    detail::PaperProblem ceres_lm(d, Objective::CT, false, true, CtResidual::PerSample);
    const detail::LmOutcome stalled = detail::runLm(ceres_lm, o, sink);
    EXPECT_EQ(stalled.stage.iterations, 200);
    EXPECT_GT(std::sqrt(2.0 * stalled.stage.final_cost / 360.0), 100.0);  // RMS C_T, nT/m
}

// The paper's residual, LM from the identity, noise-free: the paper's figure is 0.15 nT/m, the
// method notes measured ~5e-3 (SciPy with finite differences); with exact derivatives and a
// proper trust region it reaches the floor the true parameters give (~1e-10 nT/m).
TEST(CalibrationCtResidual, PerSampleLmFromIdentityReachesTable1) {
    const CalibrationResult r =
        calibrate(paperData(), ctOptions(Pipeline::LM, CtResidual::PerSample));
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_TRUE(r.ct_residual.has_value());
    EXPECT_EQ(*r.ct_residual, CtResidual::PerSample);
    ASSERT_EQ(r.stages.size(), 1u);
    EXPECT_NE(r.stages[0].message.find("per-sample"), std::string::npos) << r.stages[0].message;
    EXPECT_NE(r.stages[0].message.find("trust-region"), std::string::npos);
    EXPECT_GE(r.ct_before.max, 1000.0);
    EXPECT_LE(r.ct_after.max, 0.15);
    EXPECT_LE(r.ct_after.max, 5e-3);
    EXPECT_LE(r.ct_after.max, 1e-8);
    EXPECT_LE(tableError(r, false), 1e-10);
    EXPECT_LE(tableError(r, true), 1e-6);
}

// On the literal residual: DA-LM over 3 seeds within the paper's 0.15 nT/m.
TEST(CalibrationCtResidual, PerSampleDaLmReachesPaperResultOverThreeSeeds) {
    const CalibrationData d = paperData();
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        CalibrationOptions o = ctOptions(Pipeline::DALM, CtResidual::PerSample);
        o.da.seed = seed;
        o.da.population = 30;
        o.da.iterations = 100;
        const CalibrationResult r = calibrate(d, o);
        ASSERT_TRUE(r.status.ok()) << "seed " << seed << ": " << r.status.message;
        ASSERT_EQ(r.stages.size(), 2u);
        EXPECT_EQ(r.stages[0].stage, "dragonfly");
        EXPECT_GT(r.stages[0].final_cost, 1.0) << "DA alone does not finish the job";
        EXPECT_NE(r.stages[1].message.find("per-sample"), std::string::npos);
        EXPECT_LE(r.ct_after.max, 0.15) << "seed " << seed;
        EXPECT_LE(tableError(r, true), 0.5) << "seed " << seed;
    }
}

// Side by side: the same cost and minimiser, but 'entries' (full-rank Gauss-Newton model) gets
// there in a handful of iterations, the paper's residual in ~100. With noise both stop at the
// same cost (the same least-squares minimum); noise-free both reach the ~1e-10 nT/m floor.
TEST(CalibrationCtResidual, EntriesAndPerSampleSideBySide) {
    for (double noise : {0.0, 0.1}) {
        const CalibrationData d = paperData(noise);
        const CalibrationResult e = calibrate(d, ctOptions(Pipeline::LM, CtResidual::Entries));
        const CalibrationResult p = calibrate(d, ctOptions(Pipeline::LM, CtResidual::PerSample));
        ASSERT_TRUE(e.status.ok()) << e.status.message;
        ASSERT_TRUE(p.status.ok()) << p.status.message;
        std::printf(
            "noise %.1f nT: entries max C_T %.3e cost %.6e (%d it) | per-sample max C_T "
            "%.3e cost %.6e (%d it)\n",
            noise, e.ct_after.max, e.final_cost, e.stages[0].iterations, p.ct_after.max,
            p.final_cost, p.stages[0].iterations);
        EXPECT_EQ(*e.ct_residual, CtResidual::Entries);
        EXPECT_NE(e.stages[0].message.find("entries"), std::string::npos);
        EXPECT_LT(10 * e.stages[0].iterations, p.stages[0].iterations);
        if (noise == 0.0) {
            EXPECT_LE(e.ct_after.max, 1e-9);
            EXPECT_LE(p.ct_after.max, 1e-8);
        } else {
            EXPECT_GT(e.final_cost, 1.0);  // noise floor: 0.1 nT on a 0.2 m baseline
            EXPECT_NEAR(p.final_cost, e.final_cost, 1e-9 * e.final_cost);
            EXPECT_NEAR(p.ct_after.max, e.ct_after.max, 1e-6 * e.ct_after.max);
        }
    }
}

// With c free the residual is per sample whatever was asked; the file says which ran.
TEST(CalibrationCtResidual, ResultAndFileNameTheResidual) {
    CalibrationData d = paperData();
    CalibrationOptions o = ctOptions(Pipeline::LM, CtResidual::PerSample);
    CalibrationFile f = makeCalibrationFile(calibrate(d, o), {});
    ASSERT_TRUE(f.ct_residual.has_value());
    EXPECT_EQ(*f.ct_residual, CtResidual::PerSample);
    const std::string text = calibrationFileText(f);
    EXPECT_NE(text.find("\"ct_residual\": \"per-sample\""), std::string::npos);
    const CalibrationFileResult back = parseCalibrationFile(text, "mem");
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    ASSERT_TRUE(back.file.ct_residual.has_value());
    EXPECT_EQ(*back.file.ct_residual, CtResidual::PerSample);

    o.ct_residual = CtResidual::Entries;
    f = makeCalibrationFile(calibrate(d, o), {});
    EXPECT_NE(calibrationFileText(f).find("\"ct_residual\": \"entries\""), std::string::npos);

    o = {};  // default pipeline: components, no ct residual
    EXPECT_NE(
        calibrationFileText(makeCalibrationFile(calibrate(d, o), {})).find("\"ct_residual\": null"),
        std::string::npos);

    SimulationOptions so = paperScenario();
    so.gradient_nT_m << 100, 80, -40, 80, -150, 60, -40, 60, 50;
    d = testing::calibrationData(simulate(so));
    o = ctOptions(Pipeline::LM, CtResidual::Entries);
    o.uniform_field = false;
    o.lm.max_iterations = 20;
    const CalibrationResult nu = calibrate(d, o);
    ASSERT_TRUE(nu.ct_residual.has_value()) << nu.status.message;
    EXPECT_EQ(*nu.ct_residual, CtResidual::PerSample);
    EXPECT_NE(nu.stages.back().message.find("c estimated"), std::string::npos);

    EXPECT_STREQ(toString(CtResidual::PerSample), "per-sample");
    CtResidual parsed = CtResidual::PerSample;
    EXPECT_TRUE(parseCtResidual("entries", &parsed));
    EXPECT_EQ(parsed, CtResidual::Entries);
    EXPECT_FALSE(parseCtResidual("sample", &parsed));
}

// Cancelling from the progress callback stops the trust-region LM too.
TEST(CalibrationCtResidual, PerSampleLmCancels) {
    CalibrationOptions o = ctOptions(Pipeline::LM, CtResidual::PerSample);
    int calls = 0;
    o.progress = [&](const Progress&) { return ++calls < 5; };
    EXPECT_EQ(calibrate(paperData(), o).status.code, StatusCode::Cancelled);
    EXPECT_EQ(calls, 5);
}

}  // namespace
}  // namespace tensorcal
