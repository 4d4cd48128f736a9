// SPDX-License-Identifier: GPL-3.0-or-later
// decideOutcome's rules at their boundaries, on hand-made results (no solver): "made worse"
// needs the RMS and the median both worse, each by more than 1e-9 relative plus 1e-9
// absolute; the tensor's C_T counts only with invariants, | |B| - F | only for the scalar
// and full models; the order is failure/cancel, not identifiable, made worse, not converged.
#include <gtest/gtest.h>

#include "calibration/calibration_internal.h"
#include "tensorcal/calibration.h"

using namespace tensorcal;

namespace {

ResidualStats stats(double rms, double p50) {
    ResidualStats s;
    s.rms = rms;
    s.p50 = p50;
    return s;
}

// A paper-model result with invariants and C_T rms / median before and after.
CalibrationResult tensorResult(ResidualStats before, ResidualStats after) {
    CalibrationResult r;
    r.model = ModelKind::Paper;
    r.before.resize(2);
    r.after.resize(2);
    r.ct_before = before;
    r.ct_after = after;
    return r;
}

// A scalar-model result (no invariants) with | |B| - F | before and after.
CalibrationResult fieldResult(ResidualStats before, ResidualStats after,
                              ModelKind model = ModelKind::Scalar) {
    CalibrationResult r;
    r.model = model;
    r.field_before = before;
    r.field_after = after;
    return r;
}

CalibrationOutcome outcomeOf(CalibrationResult r) {
    return decideOutcome(r);
}

}  // namespace

// Worse needs both statistics worse: a robust fit may leave one honest outlier (RMS up, median
// down), and a fit may move the median up a little while the RMS falls.
TEST(OutcomeRules, WorseNeedsTheRmsAndTheMedianBothWorse) {
    EXPECT_EQ(outcomeOf(tensorResult(stats(10, 10), stats(20, 5))), CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(tensorResult(stats(10, 10), stats(5, 20))), CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(tensorResult(stats(10, 10), stats(20, 20))), CalibrationOutcome::MadeWorse);
    EXPECT_EQ(outcomeOf(fieldResult(stats(10, 10), stats(20, 5))), CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(fieldResult(stats(10, 10), stats(5, 20))), CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(fieldResult(stats(10, 10), stats(20, 20))), CalibrationOutcome::MadeWorse);
}

// The absolute margin, 1e-9 (nT/m or nT): noise-free data going from 0 to 5e-10 is rounding;
// 0 to 2e-9 is worse (the margin is not 1e-8 or more), and 0 to 1e-9 exactly is not (strict).
TEST(OutcomeRules, AbsoluteMarginIsOneNanoUnit) {
    const ResidualStats zero = stats(0, 0);
    EXPECT_EQ(outcomeOf(tensorResult(zero, stats(5e-10, 5e-10))), CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(tensorResult(zero, stats(1e-9, 1e-9))), CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(tensorResult(zero, stats(2e-9, 2e-9))), CalibrationOutcome::MadeWorse);
    EXPECT_EQ(outcomeOf(tensorResult(zero, stats(2e-9, 5e-10))), CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(fieldResult(zero, stats(5e-10, 5e-10))), CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(fieldResult(zero, stats(2e-9, 2e-9))), CalibrationOutcome::MadeWorse);
    // The margin is rounding, not a tolerance: 1e-7 worse on small values is worse.
    EXPECT_EQ(outcomeOf(tensorResult(stats(1e-6, 1e-6), stats(1.1e-6, 1.1e-6))),
              CalibrationOutcome::MadeWorse);
}

// The relative margin, 1e-9: at 1000 it allows 1e-6 (+ 1e-9); 5e-7 more is not worse, 2e-6
// more is. Without the relative term 5e-7 would be worse; with a larger one 2e-6 would not.
TEST(OutcomeRules, RelativeMarginIsOnePartInAThousandMillion) {
    const ResidualStats k = stats(1000, 1000);
    EXPECT_EQ(outcomeOf(tensorResult(k, stats(1000 + 5e-7, 1000 + 5e-7))),
              CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(tensorResult(k, stats(1000 + 2e-6, 1000 + 2e-6))),
              CalibrationOutcome::MadeWorse);
    EXPECT_EQ(outcomeOf(fieldResult(k, stats(1000 + 5e-7, 1000 + 5e-7))),
              CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(fieldResult(k, stats(1000 + 2e-6, 1000 + 2e-6))),
              CalibrationOutcome::MadeWorse);
    // Equal is never worse.
    EXPECT_EQ(outcomeOf(tensorResult(k, k)), CalibrationOutcome::Calibrated);
}

// | |B| - F | decides for the scalar and full models, not for the paper model (it fits no
// total field); C_T decides only where there are invariants.
TEST(OutcomeRules, FieldBranchForScalarAndFullOnly) {
    const ResidualStats good = stats(1, 1), bad = stats(50, 50);
    EXPECT_EQ(outcomeOf(fieldResult(bad, good, ModelKind::Scalar)), CalibrationOutcome::Calibrated);
    EXPECT_EQ(outcomeOf(fieldResult(good, bad, ModelKind::Scalar)), CalibrationOutcome::MadeWorse);
    EXPECT_EQ(outcomeOf(fieldResult(good, bad, ModelKind::Full)), CalibrationOutcome::MadeWorse);
    EXPECT_EQ(outcomeOf(fieldResult(good, bad, ModelKind::Paper)), CalibrationOutcome::Calibrated);
    // The full model with invariants: either quantity worse is made worse.
    CalibrationResult full = tensorResult(good, good);
    full.model = ModelKind::Full;
    full.field_before = good;
    full.field_after = bad;
    EXPECT_EQ(outcomeOf(full), CalibrationOutcome::MadeWorse);
    full.field_after = good;
    EXPECT_EQ(outcomeOf(full), CalibrationOutcome::Calibrated);
    full.ct_after = bad;
    EXPECT_EQ(outcomeOf(full), CalibrationOutcome::MadeWorse);
    // A scalar result carries no invariants: stale C_T numbers do not count.
    CalibrationResult scalar = fieldResult(bad, good);
    scalar.ct_before = good;
    scalar.ct_after = bad;
    EXPECT_EQ(outcomeOf(scalar), CalibrationOutcome::Calibrated);
}

// Made worse outranks not converged (a stalled fit that also raised the residual is named for
// the harm); not identifiable and failures outrank both.
TEST(OutcomeRules, OrderOfTheVerdicts) {
    CalibrationResult r = tensorResult(stats(1, 1), stats(50, 50));
    r.stages.push_back({});
    r.stages.back().converged = false;
    EXPECT_EQ(outcomeOf(r), CalibrationOutcome::MadeWorse);
    r.status = Status::error(StatusCode::NotConverged, "stalled");
    EXPECT_EQ(outcomeOf(r), CalibrationOutcome::MadeWorse);
    r.ct_after = stats(0.5, 0.5);
    EXPECT_EQ(outcomeOf(r), CalibrationOutcome::NotConverged);
    r.stages.back().converged = true;
    EXPECT_EQ(outcomeOf(r), CalibrationOutcome::NotConverged) << "the status alone";
    r.status = Status::success();
    EXPECT_EQ(outcomeOf(r), CalibrationOutcome::Calibrated);
    // Field worse and a stage not converged: made worse, too.
    CalibrationResult f = fieldResult(stats(1, 1), stats(50, 50));
    f.stages.push_back({});
    f.stages.back().converged = false;
    EXPECT_EQ(outcomeOf(f), CalibrationOutcome::MadeWorse);
    r.ct_after = stats(50, 50);
    r.identifiable = false;
    EXPECT_EQ(outcomeOf(r), CalibrationOutcome::NotIdentifiable);
    r.status = Status::error(StatusCode::NotIdentifiable, "rank");
    r.identifiable = true;
    EXPECT_EQ(outcomeOf(r), CalibrationOutcome::NotIdentifiable);
    r.status = Status::error(StatusCode::BadInput, "x");
    EXPECT_EQ(outcomeOf(r), CalibrationOutcome::Failed);
    r.status = Status::error(StatusCode::IoError, "x");
    EXPECT_EQ(outcomeOf(r), CalibrationOutcome::Failed);
    r.status = Status::error(StatusCode::Cancelled, "x");
    EXPECT_EQ(outcomeOf(r), CalibrationOutcome::Cancelled);
}

// finishOutcome names the quantity that got worse, and a made-worse fit is never "ok".
TEST(OutcomeRules, FinishOutcomeNamesTheQuantity) {
    CalibrationResult t = tensorResult(stats(1, 1), stats(50, 50));
    detail::finishOutcome(t);
    EXPECT_EQ(t.outcome, CalibrationOutcome::MadeWorse);
    EXPECT_FALSE(t.status.ok());
    ASSERT_FALSE(t.warnings.empty());
    EXPECT_EQ(t.warnings.back().code, MessageCode::CalMadeWorse);
    ASSERT_NE(t.warnings.back().arg("quantity"), nullptr);
    EXPECT_EQ(t.warnings.back().arg("quantity")->text, "C_T");
    ASSERT_NE(t.warnings.back().arg("after"), nullptr);
    EXPECT_EQ(t.warnings.back().arg("after")->number, 50.0);

    CalibrationResult f = fieldResult(stats(2, 2), stats(30, 30));
    detail::finishOutcome(f);
    EXPECT_EQ(f.outcome, CalibrationOutcome::MadeWorse);
    ASSERT_FALSE(f.warnings.empty());
    ASSERT_NE(f.warnings.back().arg("quantity"), nullptr);
    EXPECT_EQ(f.warnings.back().arg("quantity")->text, "| |B| - F |");
    EXPECT_EQ(f.warnings.back().arg("before")->number, 2.0);
    EXPECT_EQ(f.warnings.back().arg("unit")->text, "nT");

    CalibrationResult ok = tensorResult(stats(50, 50), stats(1, 1));
    detail::finishOutcome(ok);
    EXPECT_EQ(ok.outcome, CalibrationOutcome::Calibrated);
    EXPECT_TRUE(ok.status.ok());
    EXPECT_TRUE(ok.warnings.empty());
}
