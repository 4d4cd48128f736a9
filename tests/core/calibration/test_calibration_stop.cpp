// SPDX-License-Identifier: GPL-3.0-or-later
// Why an iterative stage stopped, coded (StageSummary::stop): the operator reads plain words
// rendered from the code, while the solver library's own text stays in the stage's message.
// Ceres' LM and the exact trust-region LM on the paper's scenario, converged and at their
// iteration limit, and the stop in the calibration file.
#include <gtest/gtest.h>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

CalibrationData paperData() {
    SimulationOptions so = paperScenario();
    so.noise_nT = 0.1;
    return testing::calibrationData(simulate(so));
}

CalibrationOptions lmOptions(CtResidual residual, int max_iterations) {
    CalibrationOptions o;
    o.pipeline = Pipeline::LM;
    o.objective = Objective::CT;
    o.ct_residual = residual;
    o.loss = RobustLoss::None;
    o.lm.max_iterations = max_iterations;
    return o;
}

const StageSummary* lmStage(const CalibrationResult& r) {
    for (const StageSummary& s : r.stages)
        if (s.stage == "levenberg-marquardt") return &s;
    return nullptr;
}

bool isToleranceStop(MessageCode c) {
    return c == MessageCode::CalStopCostSettled || c == MessageCode::CalStopStepsSmall ||
           c == MessageCode::CalStopGradientSmall;
}

TEST(CalibrationStop, CeresLmNamesTheToleranceItMet) {
    const CalibrationResult r = calibrate(paperData(), lmOptions(CtResidual::Entries, 200));
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const StageSummary* lm = lmStage(r);
    ASSERT_TRUE(lm && lm->stop);
    EXPECT_TRUE(lm->converged);
    EXPECT_TRUE(isToleranceStop(lm->stop->code)) << renderEnglish(*lm->stop);
    // The words are the operator's; Ceres' own sentence is only the stage's detail.
    const std::string words = renderEnglish(*lm->stop);
    EXPECT_EQ(words.rfind("stopped: ", 0), 0u) << words;
    EXPECT_EQ(words.find("step_norm"), std::string::npos) << words;
    EXPECT_NE(lm->message.find("tolerance reached"), std::string::npos) << lm->message;
}

TEST(CalibrationStop, IterationLimitIsSaidAndCarriedIntoTheVerdict) {
    for (CtResidual residual : {CtResidual::Entries, CtResidual::PerSample}) {
        const CalibrationResult r = calibrate(paperData(), lmOptions(residual, 1));
        const StageSummary* lm = lmStage(r);
        ASSERT_TRUE(lm && lm->stop) << toString(residual);
        EXPECT_FALSE(lm->converged);
        EXPECT_EQ(lm->stop->code, MessageCode::CalStopIterationLimit) << renderEnglish(*lm->stop);
        EXPECT_EQ(renderEnglish(*lm->stop), "stopped at the iteration limit (1) before converging");
        // The not-converged warning gives the same coded reason, not the library's text.
        bool said = false;
        for (const Message& w : r.warnings)
            if (w.code == MessageCode::CalNotConverged)
                said = renderEnglish(w).find("stopped at the iteration limit (1)") !=
                       std::string::npos;
        EXPECT_TRUE(said) << toString(residual);
    }
}

TEST(CalibrationStop, TrustRegionLmSaysWhyItStopped) {
    const CalibrationResult r = calibrate(paperData(), lmOptions(CtResidual::PerSample, 400));
    const StageSummary* lm = lmStage(r);
    ASSERT_TRUE(lm && lm->stop);
    // From the closed-form start on 0.1 nT noise the minimum is reached well inside 400
    // iterations, so the stage converges, and by one of the two tests MINPACK's LM makes at
    // a minimum with a non-zero residual: the cost settled (ftol) or the steps shrank (xtol).
    // "step bound vanished" needs the bound to reach 0 before it falls under xtol |x| (|x| is
    // not 0 here), and "no better step" is not convergence.
    EXPECT_TRUE(lm->converged) << lm->message;
    const MessageCode c = lm->stop->code;
    EXPECT_TRUE(c == MessageCode::CalStopCostSettled || c == MessageCode::CalStopStepsSmall)
        << renderEnglish(*lm->stop) << " / " << lm->message;
    // The tolerance it names is the one it was given.
    const CalibrationOptions o = lmOptions(CtResidual::PerSample, 400);
    const double given =
        c == MessageCode::CalStopCostSettled ? o.lm.function_tolerance : o.lm.parameter_tolerance;
    ASSERT_NE(lm->stop->arg("tolerance"), nullptr);
    EXPECT_EQ(lm->stop->arg("tolerance")->number, given);
}

TEST(CalibrationStop, CalibrationFileKeepsTheStop) {
    const CalibrationResult r = calibrate(paperData(), lmOptions(CtResidual::Entries, 200));
    const CalibrationFileResult f =
        parseCalibrationFile(calibrationFileText(makeCalibrationFile(r, {})), "c.json");
    ASSERT_TRUE(f.status.ok()) << f.status.message;
    ASSERT_EQ(f.file.stages.size(), r.stages.size());
    int stops = 0;
    for (std::size_t k = 0; k < r.stages.size(); ++k) {
        ASSERT_EQ(f.file.stages[k].stop.has_value(), r.stages[k].stop.has_value()) << k;
        if (!r.stages[k].stop) continue;
        EXPECT_EQ(f.file.stages[k].stop->code, r.stages[k].stop->code) << k;
        EXPECT_EQ(renderEnglish(*f.file.stages[k].stop), renderEnglish(*r.stages[k].stop)) << k;
        ++stops;
    }
    EXPECT_GE(stops, 1);
}

}  // namespace
}  // namespace tensorcal
