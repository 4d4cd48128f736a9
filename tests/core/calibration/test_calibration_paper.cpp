// SPDX-License-Identifier: GPL-3.0-or-later
// Paper model on the paper's simulation and the API's error handling.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

void expectTable1(const CalibrationResult& r, double p_tol, double q_tol) {
    const ArrayCorrection truth = paperTable1Correction();
    for (int s = 2; s < 4; ++s) {
        for (int k = 0; k < 3; ++k) {
            for (int j = 0; j < 3; ++j)
                EXPECT_NEAR(r.correction.sensors[s].P(k, j), truth.sensors[s].P(k, j), p_tol)
                    << "sensor " << s + 1 << " P(" << k << "," << j << ")";
            EXPECT_NEAR(r.correction.sensors[s].Q_nT(k), truth.sensors[s].Q_nT(k), q_tol)
                << "sensor " << s + 1 << " Q(" << k << ")";
        }
    }
    // References stay identity.
    for (int s = 0; s < 2; ++s) {
        EXPECT_TRUE(r.correction.sensors[s].P.isIdentity(0.0));
        EXPECT_TRUE(r.correction.sensors[s].Q_nT.isZero(0.0));
    }
}

// The reported noise is the simulated one, in the unit named: a component of the tensor is a
// difference of two readings over L, so sigma = sqrt(2) * 0.1 nT / 0.2 m = 0.707 nT/m.
TEST(CalibrationPaper, NoiseSigmaIsTheSensorNoiseInTensorUnits) {
    SimulationOptions so = paperScenario();
    so.noise_nT = 0.1;
    so.orientations = 1000;
    const CalibrationResult r = calibrate(testing::calibrationData(simulate(so)), {});
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_STREQ(noiseSigmaUnit(r), "nT/m");
    EXPECT_NEAR(r.noise_sigma, std::sqrt(2.0) * 0.1 / 0.2, 0.03);
    CalibrationResult scalar;
    scalar.model = ModelKind::Scalar;
    EXPECT_STREQ(noiseSigmaUnit(scalar), "nT");
    CalibrationResult i1 = r;
    i1.objective = Objective::I1;
    EXPECT_STREQ(noiseSigmaUnit(i1), "nT/m") << "uniform field: sds from the components";
    i1.invariant_constant = 100.0;
    EXPECT_STREQ(noiseSigmaUnit(i1), "(nT/m)^2");
}

// noise-free paper scenario, default pipeline, machine precision.
TEST(CalibrationPaper, DefaultPipelineReachesTable1) {
    const SimulationResult sim = simulate(paperScenario());
    CalibrationOptions o;
    const CalibrationResult r = calibrate(testing::calibrationData(sim), o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.samples, 360);
    // The paper's before range (measured independently: 1799-3295 nT/m).
    EXPECT_GE(r.ct_before.max, 1000.0);
    EXPECT_LE(r.ct_before.max, 3500.0);
    EXPECT_GE(r.ct_before.p50, 1000.0);
    EXPECT_LE(r.ct_after.max, 1e-6);
    expectTable1(r, 1e-8, 1e-4);
    EXPECT_EQ(r.objective, Objective::Components);
    EXPECT_EQ(r.pipeline_used, Pipeline::Linear);
    ASSERT_TRUE(r.pipeline_reason);
    EXPECT_EQ(r.pipeline_reason->code, MessageCode::CalReasonUniform);
    EXPECT_NE(englishPipelineReason(r).find("uniform"), std::string::npos);
    ASSERT_EQ(r.stages.size(), 3u);
    EXPECT_EQ(r.stages[0].stage, "linear");
    EXPECT_EQ(r.stages[1].stage, "levenberg-marquardt");
    EXPECT_EQ(r.stages[2].stage, "robust-refit");  // the Huber loss by default
    EXPECT_TRUE(r.identifiable) << englishVerdict(r);
    ASSERT_EQ(r.verdict.size(), 1u);
    EXPECT_EQ(r.verdict[0].code, MessageCode::CalAllDetermined);
    EXPECT_EQ(englishVerdict(r).rfind("all 24 parameters determined (rank 24 of 24, condition ", 0),
              0u)
        << englishVerdict(r);
    ASSERT_EQ(r.parameters.size(), 24u);
    EXPECT_EQ(r.parameters[1].name, "P3[0][1]");
    EXPECT_EQ(r.parameters[23].name, "Q4[2]");
    EXPECT_NEAR(r.parameters[23].value, 79.066059, 1e-4);
    ASSERT_EQ(r.before.size(), 360u);
    ASSERT_EQ(r.after.size(), 360u);
    EXPECT_GT(r.condition_number, 1.0);
    EXPECT_TRUE(std::isfinite(r.condition_number));
    EXPECT_EQ(r.rank, 24);  // the verdict's numbers, for other words than the verdict's
    EXPECT_FALSE(r.too_few_samples);
}

TEST(CalibrationPaper, LinearAloneAndLmFromIdentityAgree) {
    const CalibrationData d = testing::calibrationData(simulate(paperScenario()));
    CalibrationOptions o;
    o.pipeline = Pipeline::Linear;
    const CalibrationResult lin = calibrate(d, o);
    ASSERT_TRUE(lin.status.ok()) << lin.status.message;
    ASSERT_EQ(lin.stages.size(), 2u);  // closed form, then its robust refit
    expectTable1(lin, 1e-8, 1e-4);
    o.pipeline = Pipeline::LM;
    o.lm.analytic = true;
    const CalibrationResult lm = calibrate(d, o);
    ASSERT_TRUE(lm.status.ok()) << lm.status.message;
    expectTable1(lm, 1e-8, 1e-4);
    EXPECT_LE(lm.ct_after.max, 1e-6);
}

// C_T from the identity with scaled parameters converges (method notes section 4). The default
// 'entries' residual; the paper's per-sample one is in test_calibration_ct_residual.cpp.
TEST(CalibrationPaper, LmOnCtFromIdentityConverges) {
    const CalibrationData d = testing::calibrationData(simulate(paperScenario()));
    CalibrationOptions o;
    o.pipeline = Pipeline::LM;
    o.objective = Objective::CT;
    const CalibrationResult r = calibrate(d, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.objective, Objective::CT);
    EXPECT_LE(r.ct_after.max, 0.15);
    expectTable1(r, 1e-5, 0.5);
}

// The paper's own residual, I1 of the measured tensor, from the identity: the method notes
// measured a stall at max C_T ~3.7e3 nT/m (spurious minima). The engine runs it, warns, and
// does not pretend: the result stays far from the truth.
TEST(CalibrationPaper, I1ObjectiveRunsAndWarnsAboutItsSpuriousMinima) {
    const CalibrationData d = testing::calibrationData(simulate(paperScenario()));
    CalibrationOptions o;
    o.pipeline = Pipeline::LM;
    o.objective = Objective::I1;
    o.lm.max_iterations = 50;
    const CalibrationResult r = calibrate(d, o);
    ASSERT_NE(r.status.code, StatusCode::BadInput) << r.status.message;
    EXPECT_EQ(r.objective, Objective::I1);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_EQ(r.warnings[0].code, MessageCode::CalI1SpuriousMinima);
    EXPECT_NE(renderEnglish(r.warnings[0]).find("spurious minima"), std::string::npos);
    EXPECT_LT(r.final_cost, r.stages.back().initial_cost);  // I1 itself does fall...
    EXPECT_GT(r.ct_after.max, 100.0);                       // ...but the tensor does not vanish
}

// rotation about z only leaves the z columns of P3 and P4 inseparable from Q.
TEST(CalibrationPaper, RotationAboutOneAxisIsNotIdentifiable) {
    SimulationOptions so = paperScenario();
    so.schedule = AttitudeSchedule::ZOnly;
    so.orientations = 120;
    so.noise_nT = 0.1;
    const CalibrationResult r =
        calibrate(testing::calibrationData(simulate(so)), CalibrationOptions{});
    EXPECT_EQ(r.status.code, StatusCode::NotIdentifiable) << r.status.message;
    EXPECT_FALSE(r.identifiable);
    const std::string verdict = englishVerdict(r);
    EXPECT_NE(verdict.find("z column of P3"), std::string::npos) << verdict;
    EXPECT_NE(verdict.find("z column of P4"), std::string::npos) << verdict;
    // Clauses as data: one per sensor's z column, then the rank, which follows directly.
    ASSERT_EQ(r.verdict.size(), 3u) << verdict;
    EXPECT_EQ(r.verdict[0].code, MessageCode::CalColumnInseparable);
    EXPECT_EQ(r.verdict[0].arg("axis")->text, "z");
    EXPECT_EQ(r.verdict[0].arg("sensor")->text, "3");
    EXPECT_EQ(r.verdict[2].code, MessageCode::CalRank);
    EXPECT_NE(verdict.find("only?); the z column of P4"), std::string::npos) << verdict;
    EXPECT_NE(verdict.find("only?) (rank "), std::string::npos) << verdict;
    ASSERT_TRUE(r.status.detail);
    EXPECT_EQ(r.status.detail->code, MessageCode::CalNotIdentifiable);
    EXPECT_EQ(r.status.message, "not identifiable: " + verdict);
    int undetermined = 0;
    for (const Parameter& p : r.parameters) {
        if (p.determined) continue;
        ++undetermined;
        EXPECT_TRUE(std::isnan(p.sd)) << p.name;
        const bool z_col = p.name[0] == 'P' && p.name.substr(5, 3) == "[2]";
        EXPECT_TRUE(z_col || p.name[0] == 'Q') << p.name;
    }
    EXPECT_EQ(undetermined, 12);  // 3 z-column entries + 3 offsets, per sensor
    EXPECT_EQ(r.rank, 18);        // 3 null directions per sensor: P's z column with Q
    std::vector<std::string> names;
    std::vector<bool> determined;
    for (const Parameter& p : r.parameters) {
        names.push_back(p.name);
        determined.push_back(p.determined);
    }
    const std::vector<UndeterminedGroup> groups = undeterminedGroups(names, determined);
    ASSERT_EQ(groups.size(), 2u);
    EXPECT_EQ(groups[0].sensor, "3");
    EXPECT_EQ(groups[0].column, 2);
    EXPECT_EQ(groups[0].names.size(), 6u);
    EXPECT_EQ(groups[1].sensor, "4");
    // The x and y columns are still found.
    const ArrayCorrection truth = paperTable1Correction();
    EXPECT_NEAR(r.correction.sensors[2].P(0, 0), truth.sensors[2].P(0, 0), 1e-4);
}

// Fewer samples than the equations need is refused before solving: each sample gives each
// pair 3 equations for its 12 parameters, so 3 samples are too few and 4 the least.
TEST(CalibrationPaper, TooFewSamplesIsNotIdentifiable) {
    SimulationOptions so = paperScenario();
    so.orientations = 3;
    const CalibrationResult r =
        calibrate(testing::calibrationData(simulate(so)), CalibrationOptions{});
    EXPECT_EQ(r.status.code, StatusCode::NotIdentifiable);
    EXPECT_FALSE(r.identifiable);
    EXPECT_NE(r.status.message.find("24 parameters"), std::string::npos) << r.status.message;
    EXPECT_TRUE(r.stages.empty());
    ASSERT_TRUE(r.too_few_samples);
    EXPECT_EQ(r.too_few_samples->samples, 3);
    EXPECT_EQ(r.too_few_samples->parameters, 24);
    EXPECT_EQ(r.too_few_samples->needed, 4);
}

TEST(CalibrationPaper, BadDataAndOptionsAreReportedNotThrown) {
    CalibrationData empty;
    EXPECT_EQ(calibrate(empty, {}).status.code, StatusCode::BadInput);

    CalibrationData d = testing::calibrationData(simulate(paperScenario()));
    d.measured_nT[7][2].y() = std::nan("");
    const CalibrationResult nan_r = calibrate(d, {});
    EXPECT_EQ(nan_r.status.code, StatusCode::BadInput);
    EXPECT_NE(nan_r.status.message.find("sample 8"), std::string::npos) << nan_r.status.message;

    CalibrationData single = testing::calibrationData(simulate(paperScenario()));
    single.geometry = singleGeometry();
    EXPECT_EQ(calibrate(single, {}).status.code, StatusCode::BadInput);

    const CalibrationData ok = testing::calibrationData(simulate(paperScenario()));
    CalibrationOptions o;
    o.da.population = 0;
    EXPECT_EQ(calibrate(ok, o).status.code, StatusCode::BadInput);
    o = {};
    o.lm.function_tolerance = std::nan("");
    EXPECT_EQ(calibrate(ok, o).status.code, StatusCode::BadInput);
    o = {};
    o.uniform_field = false;
    o.objective = Objective::Components;
    EXPECT_EQ(calibrate(ok, o).status.code, StatusCode::BadInput);
    o = {};
    o.pipeline = Pipeline::Linear;
    o.objective = Objective::CT;
    EXPECT_EQ(calibrate(ok, o).status.code, StatusCode::BadInput);
}

TEST(CalibrationPaper, CancelFlagStopsTheSolver) {
    const CalibrationData d = testing::calibrationData(simulate(paperScenario()));
    std::atomic<bool> cancel{true};
    CalibrationOptions o;
    o.pipeline = Pipeline::DALM;
    o.cancel = &cancel;
    EXPECT_EQ(calibrate(d, o).status.code, StatusCode::Cancelled);
    // A progress callback returning false cancels too, and progress is monotone.
    double last = -1.0;
    bool monotone = true;
    int calls = 0;
    o.cancel = nullptr;
    o.progress = [&](const Progress& p) {
        monotone = monotone && p.fraction >= last;
        last = p.fraction;
        return ++calls < 20;
    };
    EXPECT_EQ(calibrate(d, o).status.code, StatusCode::Cancelled);
    EXPECT_EQ(calls, 20);
    EXPECT_TRUE(monotone);
}

}  // namespace
}  // namespace tensorcal
