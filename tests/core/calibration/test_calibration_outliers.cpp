// SPDX-License-Identifier: GPL-3.0-or-later
// The outlier test and the robust scale: a false-alarm rate controlled over the whole log
// (chi^2_p(1 - 0.01 / n)), a scale floored at the data's rounding, a start that one wild
// reading cannot pull, and a sample-count rule that counts equations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../random_draw.h"
#include "calibration/noise_floor.h"
#include "calibration/robust.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;

namespace {

SimulationResult table1(int orientations, double noise_nT, AttitudeSchedule schedule,
                        std::uint64_t seed = 11) {
    SimulationOptions so = paperScenario();
    so.schedule = schedule;
    so.orientations = orientations;
    so.noise_nT = noise_nT;
    so.seed = seed;
    return simulate(so);
}

}  // namespace

// Reference values: scipy.stats.chi2.isf(0.01 / n, p).
TEST(OutlierTest, ThresholdIsTheFamilyWiseChiSquareQuantile) {
    EXPECT_NEAR(detail::outlierThreshold(3, 360), 23.779121760349657, 1e-9);
    EXPECT_NEAR(detail::outlierThreshold(3, 1000000), 40.12999901768822, 1e-8);
    EXPECT_NEAR(detail::outlierThreshold(1, 360), 17.564137886838576, 1e-9);
    EXPECT_NEAR(detail::outlierThreshold(6, 6000), 37.12249752139143, 1e-8);
}

// At 4.8 sigma a sample of 360 (p = 3) is within the family-wise limit (4.876 sigma), at 5 it
// is out; on a million samples the limit moves to 6.33 sigma.
TEST(OutlierTest, BoundaryAtTheQuantile) {
    std::vector<double> e2(360, 1.0);
    e2[7] = 4.8 * 4.8;
    e2[9] = 5.0 * 5.0;
    const std::vector<int> out = detail::outlierSamples(e2, 1.0, 3);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], 9);
    std::vector<double> big(1000000, 1.0);
    big[5] = 6.2 * 6.2;
    big[6] = 6.4 * 6.4;
    const std::vector<int> out_big = detail::outlierSamples(big, 1.0, 3);
    ASSERT_EQ(out_big.size(), 1u);
    EXPECT_EQ(out_big[0], 6);
}

// Clean Gaussian logs raise no outlier warning, but for the 1 % the test allows: of 10 draws
// of 50 000 samples at most one may (P(>= 2) = 0.4 %).
TEST(OutlierTest, CleanGaussianLogsRaiseNoFalseAlarm) {
    int alarms = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const SimulationResult sim = table1(50000, 0.1, AttitudeSchedule::Random, seed);
        const CalibrationResult r =
            calibrate(tensorcal::testing::calibrationData(sim), CalibrationOptions{});
        ASSERT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
        alarms += r.outliers.empty() ? 0 : 1;
    }
    EXPECT_LE(alarms, 1);
}

TEST(NoiseFloor, QuantumIsTheLogsDecimalStep) {
    std::vector<Eigen::Vector3d> b = {{47450.1, 27395.4, 4793.6}, {-12.3, 0.5, 100.0}};
    EXPECT_DOUBLE_EQ(detail::readingQuantum_nT(b), 0.1);
    b.push_back({1.25, 0.0, 0.0});
    EXPECT_DOUBLE_EQ(detail::readingQuantum_nT(b), 0.01);
    b.push_back({1.0 / 3.0, 0.0, 0.0});  // full precision
    EXPECT_EQ(detail::readingQuantum_nT(b), 0.0);
    EXPECT_NEAR(detail::readingFloorSigma_nT(0.1, 55000.0), 0.1 / std::sqrt(12.0), 1e-15);
    EXPECT_GT(detail::readingFloorSigma_nT(0.0, 55000.0), 0.0);  // double rounding
}

// Noise-free data: the scale sits at the rounding floor, no sample is an outlier, and a fit
// that moves C_T by rounding only is calibrated, not "made worse".
TEST(NoiseFloor, NoiseFreeDataIsCalibratedWithoutOutliers) {
    const SimulationResult sim = table1(360, 0.0, AttitudeSchedule::PaperAxes);
    const CalibrationResult r =
        calibrate(tensorcal::testing::calibrationData(sim), CalibrationOptions{});
    EXPECT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
    EXPECT_TRUE(r.outliers.empty()) << r.outliers.size();

    SimulationOptions so = paperScenario();
    so.geometry = singleGeometry();
    so.truth.clear();
    so.errors.clear();  // ideal sensor: nothing to correct
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 1000;
    CalibrationOptions o;
    o.model = ModelKind::Scalar;
    o.field_nT = 55000.0;
    const CalibrationResult s = calibrate(tensorcal::testing::calibrationData(simulate(so)), o);
    EXPECT_EQ(s.outcome, CalibrationOutcome::Calibrated) << s.status.message;
    EXPECT_TRUE(s.outliers.empty()) << s.outliers.size();
}

// One cell of 1e8 nT among the paper's 360 orientations: flagged, and the rest of the fit as
// good as on clean data (offsets within 0.5 nT; clean error ~0.05 nT at 0.1 nT noise).
TEST(RobustStart, OneWildCellDoesNotCollapseTheFit) {
    const SimulationResult sim = table1(360, 0.1, AttitudeSchedule::PaperAxes);
    const ArrayCorrection truth = relativeTruth(sim.truth);
    CalibrationData d = tensorcal::testing::calibrationData(sim);
    d.measured_nT[123][2](1) = 1e8;
    const CalibrationResult r = calibrate(d, CalibrationOptions{});
    ASSERT_EQ(r.outcome, CalibrationOutcome::Calibrated)
        << r.status.message << englishVerdict(r) << " sigma " << r.robust_scale;
    EXPECT_LT(tensorcal::testing::offsetError(r, truth), 0.5);
    ASSERT_FALSE(r.outliers.empty());
    EXPECT_NE(std::find(r.outliers.begin(), r.outliers.end(), 123), r.outliers.end());
    EXPECT_LE(r.outliers.size(), 2u);

    CalibrationOptions ct;
    ct.objective = Objective::CT;
    ct.pipeline = Pipeline::LM;
    const CalibrationResult rc = calibrate(d, ct);
    ASSERT_EQ(rc.outcome, CalibrationOutcome::Calibrated) << rc.status.message;
    EXPECT_LT(tensorcal::testing::offsetError(rc, truth), 0.5);
    EXPECT_NE(std::find(rc.outliers.begin(), rc.outliers.end(), 123), rc.outliers.end());
}

// The robust ct stage reaches the same Huber minimum as its least-squares start on clean data
// (Huber is the identity near the truth) and rejects spikes: offsets as good as on clean data.
TEST(RobustStart, CtHuberRefitMatchesTruthWithSpikes) {
    const SimulationResult sim = tensorcal::testing::simulateRandomDraw(2000, 5);
    const ArrayCorrection truth = relativeTruth(sim.truth);
    CalibrationData d = tensorcal::testing::calibrationData(sim);
    for (int i = 17, k = 0; i < 2000; i += 100, ++k)
        d.measured_nT[std::size_t(i)][k % 4](k % 3) += 3000.0;
    CalibrationOptions o;
    o.objective = Objective::CT;
    o.pipeline = Pipeline::LM;
    const CalibrationResult r = calibrate(d, o);
    ASSERT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
    EXPECT_LT(tensorcal::testing::offsetError(r, truth), 0.1);
    EXPECT_EQ(r.outliers.size(), 20u);
    ASSERT_FALSE(r.stages.empty());
    EXPECT_EQ(r.stages.back().stage, "robust-refit");
    EXPECT_TRUE(r.stages.back().converged);
}

// Each sample gives each pair 3 equations for its 12 parameters: 4 attitudes can determine
// the components fit (the rule asked for 24 before); a per-sample C_T still needs one
// sample per parameter.
TEST(SampleCount, CountsEquationsNotSamples) {
    const SimulationResult sim = table1(12, 0.1, AttitudeSchedule::Random, 3);
    const CalibrationData d = tensorcal::testing::calibrationData(sim);
    const CalibrationResult r = calibrate(d, CalibrationOptions{});
    EXPECT_FALSE(r.too_few_samples.has_value());
    EXPECT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
    CalibrationData three = d;
    three.measured_nT.resize(3);
    const CalibrationResult r3 = calibrate(three, CalibrationOptions{});
    ASSERT_TRUE(r3.too_few_samples.has_value());
    EXPECT_EQ(r3.too_few_samples->needed, 4);
    CalibrationOptions per_sample;
    per_sample.objective = Objective::CT;
    per_sample.pipeline = Pipeline::LM;
    per_sample.ct_residual = CtResidual::PerSample;
    const CalibrationResult rp = calibrate(d, per_sample);
    ASSERT_TRUE(rp.too_few_samples.has_value());
    EXPECT_EQ(rp.too_few_samples->needed, 24);
}
