// SPDX-License-Identifier: GPL-3.0-or-later
// The total field F a scalar fit used and its per-sample |B| - F series, against a closed
// form: a sphere of radius F0 read through a known upper-triangular P and offset Q.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"

namespace tensorcal {
namespace {

constexpr double kF0_nT = 50000.0;

// Known truth: upper-triangular P (the scalar model's gauge, so P itself is recoverable).
Eigen::Matrix3d trueP() {
    Eigen::Matrix3d P;
    P << 1.02, 0.01, -0.02, 0.0, 0.97, 0.015, 0.0, 0.0, 1.01;
    return P;
}
const Eigen::Vector3d kTrueQ_nT(300.0, -150.0, 80.0);

// Field directions on a Fibonacci spiral (deterministic, covering the sphere); the sensor
// reads b = P^-1 (F0 u - Q) so that P b + Q has length F0 exactly.
CalibrationData sphereData(int n) {
    CalibrationData d;
    d.geometry = singleGeometry();
    const Eigen::Matrix3d Pinv = trueP().inverse();
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n, rho = std::sqrt(1.0 - z * z);
        const Eigen::Vector3d u(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
        Readings r;
        for (auto& x : r) x.setZero();
        r[0] = Pinv * (kF0_nT * u - kTrueQ_nT);
        d.measured_nT.push_back(r);
    }
    return d;
}

CalibrationOptions scalarOptions() {
    CalibrationOptions o;
    o.model = ModelKind::Scalar;
    o.loss = RobustLoss::None;  // noise-free: no MAD scale to estimate
    o.validation_folds = 0;
    return o;
}

// Before: |b_i| - F per sample, worked out here from the readings; after: 0.
void expectSeries(const CalibrationResult& r, const CalibrationData& d, double F_nT) {
    ASSERT_EQ(r.field_error_before_nT.size(), d.measured_nT.size());
    ASSERT_EQ(r.field_error_after_nT.size(), d.measured_nT.size());
    double largest_before = 0.0;
    for (std::size_t i = 0; i < d.measured_nT.size(); ++i) {
        const double expected = d.measured_nT[i][0].norm() - F_nT;
        EXPECT_NEAR(r.field_error_before_nT[i], expected, 1e-6) << "sample " << i;
        EXPECT_NEAR(r.field_error_after_nT[i], 0.0, 1e-5) << "sample " << i;
        largest_before = std::max(largest_before, std::abs(expected));
    }
    EXPECT_GT(largest_before, 500.0);  // the distortion is visible before correction
    EXPECT_NEAR(r.field_before.max, largest_before, 1e-6);
}

TEST(CalibrationField, GivenFieldIsRecordedAndTheSeriesMatchTheClosedForm) {
    const CalibrationData d = sphereData(400);
    CalibrationOptions o = scalarOptions();
    o.field_nT = kF0_nT;
    const CalibrationResult r = calibrate(d, o);
    ASSERT_EQ(r.parameters.size(), 9u) << r.status.message;
    ASSERT_TRUE(r.field.has_value());
    EXPECT_EQ(r.field->source, FieldSource::Given);
    EXPECT_DOUBLE_EQ(r.field->F_nT, kF0_nT);
    EXPECT_LT((r.correction.sensors[0].P - trueP()).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((r.correction.sensors[0].Q_nT - kTrueQ_nT).cwiseAbs().maxCoeff(), 1e-4);
    expectSeries(r, d, kF0_nT);
}

TEST(CalibrationField, ReferenceColumnIsTheSource) {
    CalibrationData d = sphereData(300);
    d.f_ref_nT.assign(d.measured_nT.size(), kF0_nT);
    const CalibrationResult r = calibrate(d, scalarOptions());
    ASSERT_TRUE(r.field.has_value()) << r.status.message;
    EXPECT_EQ(r.field->source, FieldSource::Reference);
    EXPECT_NEAR(r.field->F_nT, kF0_nT, 1e-9);
    expectSeries(r, d, kF0_nT);
}

// No F known: the fit scales P to det P = 1, so F = F0 / cbrt(det P_true) and P = P_true / k.
TEST(CalibrationField, EllipsoidRadiusIsFZeroOverTheCubeRootOfDetP) {
    const CalibrationData d = sphereData(300);
    const CalibrationResult r = calibrate(d, scalarOptions());
    ASSERT_TRUE(r.field.has_value()) << r.status.message;
    EXPECT_EQ(r.field->source, FieldSource::Ellipsoid);
    const double k = std::cbrt(trueP().determinant());
    EXPECT_NEAR(r.field->F_nT, kF0_nT / k, 1e-5);
    EXPECT_LT((r.correction.sensors[0].P - trueP() / k).cwiseAbs().maxCoeff(), 1e-8);
    expectSeries(r, d, kF0_nT / k);
}

// --igrf: F is IGRF-14's |B| at the place and date (igrfField, tested against NOAA in
// test_igrf), and |P b + Q| = F scales: P = P_true F / F0, Q = Q_true F / F0.
TEST(CalibrationField, IgrfFieldIsTheModelsTotalAndScalesTheFit) {
    const CalibrationData d = sphereData(300);
    CalibrationOptions o = scalarOptions();
    IgrfQuery q;
    q.lat_deg = -33.87;
    q.lon_deg = 151.21;
    q.alt_m = 30.0;
    q.year = 2027;
    q.month = 7;
    q.day = 1;
    o.field_igrf = q;
    const double F = igrfField(q).total_nT;
    ASSERT_GT(F, 50000.0);  // Sydney: about 57 000 nT
    const CalibrationResult r = calibrate(d, o);
    ASSERT_TRUE(r.field.has_value()) << r.status.message;
    EXPECT_EQ(r.field->source, FieldSource::Igrf);
    EXPECT_DOUBLE_EQ(r.field->F_nT, F);
    ASSERT_TRUE(r.field->igrf.has_value());
    EXPECT_EQ(*r.field->igrf, q);
    EXPECT_EQ(r.outcome, CalibrationOutcome::Calibrated);
    EXPECT_LT((r.correction.sensors[0].P - trueP() * (F / kF0_nT)).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((r.correction.sensors[0].Q_nT - kTrueQ_nT * (F / kF0_nT)).cwiseAbs().maxCoeff(),
              1e-4);
}

TEST(CalibrationField, IgrfOutsideTheModelOrWithAGivenFieldFails) {
    const CalibrationData d = sphereData(300);
    CalibrationOptions o = scalarOptions();
    IgrfQuery q;
    q.year = 2031;
    o.field_igrf = q;
    CalibrationResult r = calibrate(d, o);
    EXPECT_EQ(r.outcome, CalibrationOutcome::Failed);
    EXPECT_EQ(r.status.code, StatusCode::BadInput);
    ASSERT_TRUE(r.status.detail.has_value());
    EXPECT_EQ(r.status.detail->code, MessageCode::GeomagDateOutOfRange);
    EXPECT_TRUE(r.parameters.empty());
    o.field_igrf->year = 2026;
    o.field_nT = 50000.0;
    r = calibrate(d, o);
    EXPECT_EQ(r.status.code, StatusCode::BadInput);
    EXPECT_NE(r.status.message.find("field_nT or field_igrf"), std::string::npos)
        << r.status.message;
}

TEST(CalibrationField, FullModelHasTheReferenceSensorsSeries) {
    const SimulationResult sim = testing::simulateRandomDraw(300, 9);
    const CalibrationData d = testing::calibrationData(sim);
    CalibrationOptions o;
    o.model = ModelKind::Full;
    o.field_nT = 55000.0;
    const CalibrationResult r = calibrate(d, o);
    ASSERT_TRUE(r.field.has_value()) << r.status.message;
    EXPECT_EQ(r.field->source, FieldSource::Given);
    ASSERT_EQ(r.field_error_after_nT.size(), d.measured_nT.size());
    for (std::size_t i = 0; i < d.measured_nT.size(); i += 37)
        EXPECT_NEAR(r.field_error_before_nT[i], d.measured_nT[i][0].norm() - 55000.0, 1e-6);
    EXPECT_DOUBLE_EQ(residualStats(r.field_error_after_nT).rms, r.field_after.rms);
}

TEST(CalibrationField, SourceNamesParseBack) {
    for (FieldSource s :
         {FieldSource::Given, FieldSource::Reference, FieldSource::Ellipsoid, FieldSource::Igrf}) {
        FieldSource back = FieldSource::Given;
        EXPECT_TRUE(parseFieldSource(toString(s), &back));
        EXPECT_EQ(back, s);
    }
    FieldSource out;
    EXPECT_FALSE(parseFieldSource("median", &out));
}

}  // namespace
}  // namespace tensorcal
