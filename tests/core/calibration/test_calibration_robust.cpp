// SPDX-License-Identifier: GPL-3.0-or-later
// Robust fitting and held-out validation: spikes do not move the offsets, they are
// counted, and K-fold validation by attitude tells a well-posed fit from an overfitted one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "../random_draw.h"
#include "calibration/validation.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;

namespace {

bool hasMessage(const CalibrationResult& r, MessageCode code) {
    for (const Message& m : r.warnings)
        if (m.code == code) return true;
    return false;
}

// 2000 random attitudes, the paper's Table 1 errors, 0.1 nT noise.
SimulationResult table1Random(int orientations, double noise_nT, std::uint64_t seed = 11) {
    SimulationOptions so = paperScenario();
    so.schedule = AttitudeSchedule::Random;
    so.orientations = orientations;
    so.noise_nT = noise_nT;
    so.seed = seed;
    return simulate(so);
}

// 1 % of the samples get a 3000 nT spike on one component of one sensor (all four in turn).
std::set<int> addSpikes(CalibrationData& d) {
    std::set<int> spiked;
    for (int i = 17, k = 0; i < int(d.measured_nT.size()); i += 100, ++k) {
        d.measured_nT[std::size_t(i)][k % 4](k % 3) += 3000.0;
        spiked.insert(i);
    }
    return spiked;
}

}  // namespace

TEST(CalibrationRobust, SpikesDoNotMoveTheOffsetsAndAreCounted) {
    const SimulationResult sim = table1Random(2000, 0.1);
    const ArrayCorrection truth = relativeTruth(sim.truth);
    const CalibrationData clean = tensorcal::testing::calibrationData(sim);
    CalibrationData spiked = clean;
    const std::set<int> spikes = addSpikes(spiked);
    ASSERT_EQ(spikes.size(), 20u);

    const CalibrationResult rc = calibrate(clean, CalibrationOptions{});
    ASSERT_EQ(rc.outcome, CalibrationOutcome::Calibrated) << rc.status.message;
    const double clean_error = tensorcal::testing::offsetError(rc, truth);

    const CalibrationResult rs = calibrate(spiked, CalibrationOptions{});
    ASSERT_EQ(rs.outcome, CalibrationOutcome::Calibrated) << rs.status.message;
    const double robust_error = tensorcal::testing::offsetError(rs, truth);
    EXPECT_LT(robust_error, 3.0 * clean_error)
        << "clean " << clean_error << " nT, robust " << robust_error << " nT";

    // Least squares on the same data is what the issue measured: off by nT.
    CalibrationOptions ls;
    ls.loss = RobustLoss::None;
    const double ls_error = tensorcal::testing::offsetError(calibrate(spiked, ls), truth);
    EXPECT_GT(ls_error, 10.0 * robust_error) << "least squares " << ls_error << " nT";

    // Outliers: the spiked samples, counted to within 20 %.
    EXPECT_GE(double(rs.outliers.size()), 0.8 * spikes.size());
    EXPECT_LE(double(rs.outliers.size()), 1.2 * spikes.size());
    int found = 0;
    for (int i : rs.outliers) found += spikes.count(i) ? 1 : 0;
    EXPECT_GE(found, 16);
    EXPECT_TRUE(hasMessage(rs, MessageCode::CalOutliers));
    // The clean log has none to speak of (threshold: probability 1e-4 per sample and pair).
    EXPECT_LE(rc.outliers.size(), 3u);
}

TEST(CalibrationRobust, CauchyLossToo) {
    const SimulationResult sim = table1Random(2000, 0.1);
    CalibrationData spiked = tensorcal::testing::calibrationData(sim);
    addSpikes(spiked);
    CalibrationOptions o;
    o.loss = RobustLoss::Cauchy;
    const CalibrationResult r = calibrate(spiked, o);
    ASSERT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
    EXPECT_LT(tensorcal::testing::offsetError(r, relativeTruth(sim.truth)),
              0.1);  // clean error ~0.01 nT
}

// The scalar model's LM stage takes Ceres' loss: a spike in |B| is down-weighted too.
TEST(CalibrationRobust, ScalarModelSpikes) {
    SimulationOptions so = paperScenario();
    so.geometry = singleGeometry();
    so.truth.clear();
    so.errors = randomErrors(1, RandomErrorRanges{}, 4);
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 1000;
    so.noise_nT = 0.1;
    const SimulationResult sim = simulate(so);
    const CalibrationData clean = tensorcal::testing::calibrationData(sim);
    CalibrationData d = clean;
    for (int i = 5; i < 1000; i += 100) d.measured_nT[std::size_t(i)][0](1) += 3000.0;
    CalibrationOptions o;
    o.model = ModelKind::Scalar;
    o.field_nT = 55000.0;
    const CalibrationResult r = calibrate(d, o);
    ASSERT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
    EXPECT_EQ(r.outliers.size(), 10u);
    const CalibrationResult rc = calibrate(clean, o);
    o.loss = RobustLoss::None;
    const CalibrationResult ls = calibrate(d, o);
    // |B| fixes Q only up to the rotation the scalar model cannot see: compare the offsets
    // B0 = -P^-1 Q, which that rotation leaves alone.
    auto offset = [](const SensorCorrection& c) {
        return Eigen::Vector3d(-c.P.inverse() * c.Q_nT);
    };
    const Eigen::Vector3d b0 = offset(sim.truth.sensors[0]);
    const double clean_error = (offset(rc.correction.sensors[0]) - b0).norm();
    const double robust_error = (offset(r.correction.sensors[0]) - b0).norm();
    const double ls_error = (offset(ls.correction.sensors[0]) - b0).norm();
    EXPECT_LT(robust_error, 3.0 * clean_error)
        << "clean " << clean_error << " nT, robust " << robust_error << " nT";
    EXPECT_GT(ls_error, 5.0 * robust_error) << "least squares " << ls_error << " nT";
}

// Well-posed noisy data: the held-out residual is slightly above the in-sample one (the
// parameters' own error), 1.0 < ratio < 1.3, and no overfitting warning.
TEST(CalibrationValidation, WellPosedDataHeldOutMatchesInSample) {
    const CalibrationData d = tensorcal::testing::calibrationData(table1Random(2000, 0.1));
    const CalibrationResult r = calibrate(d, CalibrationOptions{});
    ASSERT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
    ASSERT_TRUE(r.validation);
    EXPECT_EQ(r.validation->folds, 5);
    EXPECT_GT(r.validation->cells, 50);
    const double ratio = r.validation->held_out_rms / r.validation->in_sample_rms;
    EXPECT_GT(ratio, 1.0);
    EXPECT_LT(ratio, 1.3);
    EXPECT_FALSE(hasMessage(r, MessageCode::CalOverfitting));
    // In-sample: the simulated noise in tensor units, sqrt(2) 0.1 nT / 0.2 m per component.
    EXPECT_NEAR(r.validation->in_sample_rms, std::sqrt(2.0) * 0.1 / 0.2, 0.05);
    // A fresh random attitude every sample: consecutive samples cannot resolve the noise, and
    // the fit's own residual is no floor, so the verdict says the floor is unknown.
    EXPECT_FALSE(r.validation->noise_floor > 0.0);
    EXPECT_EQ(noiseFloorMessage(*r.validation).code, MessageCode::CalNoiseFloorUnknown);
}

// The noise floor comes from the readings, not from the fit: the paper's schedule
// (3 deg per sample), Table 1 errors, 0.1 nT noise.
SimulationOptions paperNoisy() {
    SimulationOptions so = paperScenario();
    so.noise_nT = 0.1;
    return so;
}

TEST(CalibrationValidation, CleanNoisyDataIsAtTheNoiseFloor) {
    const CalibrationResult r = calibrate(
        tensorcal::testing::calibrationData(simulate(paperNoisy())), CalibrationOptions{});
    ASSERT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
    ASSERT_TRUE(r.validation);
    // A perfect correction leaves E[C_T^2] = 10 sigma^2 / L^2 (validation.h): 2.24 nT/m.
    EXPECT_NEAR(r.validation->noise_floor, std::sqrt(10.0) * 0.1 * std::sqrt(2.0) / 0.2, 0.2);
    EXPECT_EQ(noiseFloorMessage(*r.validation).code, MessageCode::CalNoiseFloor);
}

// A 15 -> 35 degC warm-up with 1-3 nT/degC offset drift, fitted without its temperature term:
// held out ~150 nT/m. The in-sample residual is as large, so a floor taken from the fit would
// read "at the noise floor"; the readings' own noise puts it ~65x above.
TEST(CalibrationValidation, WarmUpWithoutTemperatureTermIsNotAtTheFloor) {
    SimulationOptions so = paperNoisy();
    so.temp_start_C = 15.0;
    so.temp_end_C = 35.0;
    so.temp_drift_nT_per_C = {
        {1.0, -2.0, 1.5}, {2.0, 1.0, -1.0}, {-3.0, 1.0, 2.0}, {1.5, 2.5, -1.0}};
    const CalibrationResult r =
        calibrate(tensorcal::testing::calibrationData(simulate(so)), CalibrationOptions{});
    ASSERT_TRUE(r.validation) << r.status.message;
    EXPECT_GT(r.validation->held_out_quantity_rms, 50.0);
    EXPECT_NEAR(r.validation->noise_floor, std::sqrt(10.0) * 0.1 * std::sqrt(2.0) / 0.2, 0.2);
    const Message m = noiseFloorMessage(*r.validation);
    EXPECT_EQ(m.code, MessageCode::CalAboveNoiseFloor);
    EXPECT_TRUE(hasMessage(r, MessageCode::CalAboveNoiseFloor));
}

// Random attitudes held for 5 samples each: the differences inside the holds give the noise
// (the jumps between holds are trimmed), so the floor is known again.
TEST(CalibrationValidation, DwellsResolveTheNoise) {
    SimulationOptions so = paperScenario();
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 400;
    so.samples_per_orientation = 5;
    so.noise_nT = 0.1;
    so.seed = 11;
    const CalibrationData d = tensorcal::testing::calibrationData(simulate(so));
    for (int s = 0; s < 4; ++s) EXPECT_NEAR(detail::readingNoise(d, s), 0.1, 0.01) << s;
    const CalibrationResult r = calibrate(d, CalibrationOptions{});
    ASSERT_TRUE(r.validation) << r.status.message;
    EXPECT_EQ(noiseFloorMessage(*r.validation).code, MessageCode::CalNoiseFloor);
}

// Too fast for the sample rate (9 deg per sample): every order of difference still sees the
// rotation, so the noise is unknown rather than overstated.
TEST(CalibrationValidation, FastRotationLeavesTheNoiseUnknown) {
    SimulationOptions so = paperNoisy();
    so.orientations = 120;
    const CalibrationData d = tensorcal::testing::calibrationData(simulate(so));
    for (int s = 0; s < 4; ++s) EXPECT_TRUE(std::isnan(detail::readingNoise(d, s))) << s;
    so.orientations = 3600;  // 0.3 deg per sample
    const CalibrationData slow = tensorcal::testing::calibrationData(simulate(so));
    for (int s = 0; s < 4; ++s) EXPECT_NEAR(detail::readingNoise(slow, s), 0.1, 0.01) << s;
}

// 12 random attitudes, 2 samples each, 2 nT noise, 9 scalar parameters: the fit follows the
// noise, and held-out samples show it (expected ratio ~1.5 for 9 parameters on 24 samples).
TEST(CalibrationValidation, FewAttitudesOverfit) {
    SimulationOptions so = paperScenario();
    so.geometry = singleGeometry();
    so.truth.clear();
    so.errors = randomErrors(1, RandomErrorRanges{}, 8);
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 12;
    so.samples_per_orientation = 2;
    so.noise_nT = 2.0;
    so.seed = 21;
    const CalibrationData d = tensorcal::testing::calibrationData(simulate(so));
    ASSERT_EQ(d.measured_nT.size(), 24u);
    CalibrationOptions o;
    o.model = ModelKind::Scalar;
    o.field_nT = 55000.0;
    o.loss = RobustLoss::None;  // 24 samples: nothing to down-weight
    const CalibrationResult r = calibrate(d, o);
    ASSERT_TRUE(r.validation) << r.status.message;
    EXPECT_LE(r.validation->cells, 12);  // the two samples of an attitude share a cell
    const double ratio = r.validation->held_out_rms / r.validation->in_sample_rms;
    EXPECT_GT(ratio, 1.3) << "held out " << r.validation->held_out_rms << " in sample "
                          << r.validation->in_sample_rms;
    EXPECT_TRUE(hasMessage(r, MessageCode::CalOverfitting));
}

TEST(CalibrationValidation, FoldsOff) {
    CalibrationOptions o;
    o.validation_folds = 0;
    const CalibrationResult r =
        calibrate(tensorcal::testing::calibrationData(table1Random(300, 0.1)), o);
    EXPECT_FALSE(r.validation);
    o.validation_folds = 1;
    EXPECT_FALSE(o.isValid(nullptr));
}
