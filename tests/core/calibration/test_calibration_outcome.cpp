// SPDX-License-Identifier: GPL-3.0-or-later
// One outcome per calibration: calibrated only when converged, structurally
// identifiable and better than before; noise-limited parameters are a warning, not a verdict.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "../random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;

namespace {

bool hasMessage(const CalibrationResult& r, MessageCode code) {
    for (const Message& m : r.warnings)
        if (m.code == code) return true;
    return false;
}

CalibrationData paperData() {
    return tensorcal::testing::calibrationData(simulate(paperScenario()));
}

}  // namespace

TEST(CalibrationOutcome, DefaultPipelineOnThePaperScenarioIsCalibrated) {
    const CalibrationResult r = calibrate(paperData(), CalibrationOptions{});
    EXPECT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
    EXPECT_TRUE(r.status.ok());
    EXPECT_LT(r.ct_after.max, 1e-6);
}

// The paper's eq. 8 with f = I1 stalls in a spurious minimum: never shown as a success.
TEST(CalibrationOutcome, I1DaLmIsNotConvergedOrMadeWorse) {
    CalibrationOptions o;
    o.objective = Objective::I1;
    o.pipeline = Pipeline::DALM;
    const CalibrationResult r = calibrate(paperData(), o);
    EXPECT_TRUE(r.outcome == CalibrationOutcome::NotConverged ||
                r.outcome == CalibrationOutcome::MadeWorse)
        << toString(r.outcome) << " C_T rms " << r.ct_before.rms << " -> " << r.ct_after.rms;
    EXPECT_FALSE(r.status.ok());
    // The file says the same.
    const CalibrationFile f = makeCalibrationFile(r, CalibrationProvenance{});
    const CalibrationFileResult back = parseCalibrationFile(calibrationFileText(f), "mem");
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    EXPECT_EQ(back.file.outcome, r.outcome);
}

TEST(CalibrationOutcome, ZOnlyRotationIsNotIdentifiable) {
    SimulationOptions so = paperScenario();
    so.schedule = AttitudeSchedule::ZOnly;
    so.noise_nT = 0.1;
    const CalibrationResult r = calibrate(tensorcal::testing::calibrationData(simulate(so)), {});
    EXPECT_EQ(r.outcome, CalibrationOutcome::NotIdentifiable);
}

// Each sample gives each pair 3 equations for its 12 parameters: 3 attitudes are too few.
TEST(CalibrationOutcome, TooFewSamplesIsNotIdentifiable) {
    SimulationOptions so = paperScenario();
    so.orientations = 3;
    so.schedule = AttitudeSchedule::Random;
    const CalibrationResult r = calibrate(tensorcal::testing::calibrationData(simulate(so)), {});
    EXPECT_EQ(r.outcome, CalibrationOutcome::NotIdentifiable);
}

// A correction that makes C_T larger is "made worse", whatever the solver says.
TEST(CalibrationOutcome, DecideOutcomeNamesMadeWorse) {
    CalibrationResult r;
    r.model = ModelKind::Paper;
    r.before.resize(2);
    r.ct_before.rms = r.ct_before.p50 = 10.0;
    r.ct_after.rms = r.ct_after.p50 = 46.0;
    EXPECT_EQ(decideOutcome(r), CalibrationOutcome::MadeWorse);
    r.ct_after.rms = r.ct_after.p50 = 1.0;
    EXPECT_EQ(decideOutcome(r), CalibrationOutcome::Calibrated);
    r.stages.push_back({});
    r.stages.back().converged = false;
    EXPECT_EQ(decideOutcome(r), CalibrationOutcome::NotConverged);
    r.identifiable = false;
    EXPECT_EQ(decideOutcome(r), CalibrationOutcome::NotIdentifiable);
    r.status = Status::error(StatusCode::Cancelled, "x");
    EXPECT_EQ(decideOutcome(r), CalibrationOutcome::Cancelled);
}

// Noise-limited is not "not identifiable": 24 static attitudes of a noisy sensor (the
// handheld survey instruments) spread over a quarter of the sphere give
// parameters with large sds, which are named in a warning, and the outcome is calibrated.
TEST(CalibrationOutcome, ImpreciseParametersAreAWarningNotAVerdict) {
    SimulationOptions so = paperScenario();
    so.geometry = singleGeometry();
    so.truth.clear();
    so.errors = randomErrors(1, RandomErrorRanges{}, 5);
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 24;
    so.noise_nT = 300.0;  // a cheap sensor (the ck-explorer board: ~200 nT)
    so.seed = 3;
    const SimulationResult sim = simulate(so);
    CalibrationData d = tensorcal::testing::calibrationData(sim);
    CalibrationOptions o;
    o.model = ModelKind::Scalar;
    o.field_nT = 55000.0;
    const CalibrationResult r = calibrate(d, o);
    EXPECT_EQ(r.outcome, CalibrationOutcome::Calibrated)
        << englishVerdict(r) << " / " << r.status.message;
    EXPECT_TRUE(r.identifiable);
    for (const Parameter& p : r.parameters) EXPECT_TRUE(std::isfinite(p.sd)) << p.name;
    EXPECT_TRUE(hasMessage(r, MessageCode::CalImprecise));
    EXPECT_LT(r.field_after.rms, r.field_before.rms);
}

// Scalar model without a field: F is the ellipsoid's geometric-mean radius, det P = 1. With
// offsets as large as the field a median |B| would inflate P several times.
TEST(CalibrationOutcome, ScalarFieldDefaultsToTheEllipsoidRadius) {
    SimulationOptions so = paperScenario();
    so.geometry = singleGeometry();
    so.truth.clear();
    SensorErrors e;
    e.offset_nT = Eigen::Vector3d(40000.0, -30000.0, 25000.0);  // |B0| ~ 56000 nT ~ F
    e.scale = Eigen::Vector3d(1.01, 0.99, 1.02);
    so.errors = {e};
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 500;
    so.noise_nT = 0.1;
    const SimulationResult sim = simulate(so);
    CalibrationOptions o;
    o.model = ModelKind::Scalar;
    const CalibrationResult r = calibrate(tensorcal::testing::calibrationData(sim), o);
    ASSERT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
    const Eigen::Matrix3d& P = r.correction.sensors[0].P;
    EXPECT_NEAR(P.determinant(), 1.0, 1e-6);
    EXPECT_TRUE(hasMessage(r, MessageCode::CalFieldFromEllipsoid));
    // The true P (inverse of the scale) has det 1 / (1.01 0.99 1.02): the fit keeps the shape
    // and moves only the overall gain to det 1.
    const double k = std::cbrt(1.0 / (1.01 * 0.99 * 1.02));
    EXPECT_NEAR(P(0, 0) * k, 1.0 / 1.01, 1e-5);
    EXPECT_NEAR(P(2, 2) * k, 1.0 / 1.02, 1e-5);
}
