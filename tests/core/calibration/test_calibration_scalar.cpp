// SPDX-License-Identifier: GPL-3.0-or-later
// Scalar and full models: simulated truth, and real single-sensor data.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

double stddev(const std::vector<double>& v) {
    double m = 0.0, s = 0.0;
    for (double x : v) m += x / double(v.size());
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / double(v.size()));
}

// Simulated single sensor with errors: the scalar model recovers offset, scale and
// non-orthogonality, i.e. P up to a rotation: P^T P and Q^T-related quantities match.
TEST(CalibrationScalar, SimulatedSensorMatchesTruthUpToRotation) {
    SimulationOptions so = paperScenario();
    so.geometry = singleGeometry();
    so.truth.clear();
    so.errors = randomErrors(1, RandomErrorRanges{}, 5);
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 500;
    so.noise_nT = 0.5;
    const SimulationResult sim = simulate(so);
    const CalibrationData d = testing::calibrationData(sim);
    CalibrationOptions o;
    o.model = ModelKind::Scalar;
    o.field_nT = 55000.0;
    const CalibrationResult r = calibrate(d, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.parameters.size(), 9u);
    EXPECT_NE(englishVerdict(r).find("rotation is not observable"), std::string::npos)
        << englishVerdict(r);
    const SensorCorrection& est = r.correction.sensors[0];
    const SensorCorrection& tru = sim.truth.sensors[0];
    EXPECT_EQ(est.P(1, 0), 0.0);  // upper triangular: the unobservable rotation is not invented
    // P^T P is rotation-free; the measured offset B0 = -P^-1 Q is too.
    const Eigen::Matrix3d g_est = est.P.transpose() * est.P, g_tru = tru.P.transpose() * tru.P;
    EXPECT_LT((g_est - g_tru).cwiseAbs().maxCoeff(), 1e-4);
    const Eigen::Vector3d b0_est = -est.P.inverse() * est.Q_nT;
    const Eigen::Vector3d b0_tru = -tru.P.inverse() * tru.Q_nT;
    EXPECT_LT((b0_est - b0_tru).cwiseAbs().maxCoeff(), 1.0);
    EXPECT_LT(r.field_after.rms, 0.7);  // noise 0.5 nT per component -> ~0.5 nT on |B|
    EXPECT_GT(r.field_before.rms, 100.0);
    // True inside 3 sd for the offsets, in the fit's frame. The fit's P is upper triangular:
    // the truth seen in that frame is R^T (P, Q) with P_tru = R U (QR, U's diagonal made
    // positive), so the fit's Q estimates R^T Q_tru. Each of the three is inside 3 sd with
    // probability 0.997 (this seed is one fixed draw).
    Eigen::HouseholderQR<Eigen::Matrix3d> qr(tru.P);
    Eigen::Matrix3d R = qr.householderQ();
    Eigen::Matrix3d U = R.transpose() * tru.P;
    for (int k = 0; k < 3; ++k)
        if (U(k, k) < 0.0) {
            U.row(k) *= -1.0;
            R.col(k) *= -1.0;
        }
    EXPECT_LT((U - est.P).cwiseAbs().maxCoeff(), 1e-4) << "the frames differ:\n" << U;
    const Eigen::Vector3d q_frame = R.transpose() * tru.Q_nT;
    for (int k = 0; k < 3; ++k) {
        const Parameter& q = r.parameters[6 + k];
        ASSERT_TRUE(std::isfinite(q.sd) && q.sd > 0.0) << q.name;
        EXPECT_LT(std::abs(q.value - q_frame(k)), 3.0 * q.sd)
            << q.name << " = " << q.value << " +- " << q.sd << ", true " << q_frame(k);
    }
}

TEST(CalibrationScalar, FullModelAlignsAllSensorsToOneFrame) {
    const SimulationResult sim = testing::simulateRandomDraw(400, 9);
    const CalibrationData d = testing::calibrationData(sim);
    CalibrationOptions o;
    o.model = ModelKind::Full;
    o.field_nT = 55000.0;
    const CalibrationResult r = calibrate(d, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.parameters.size(), 9u + 36u);
    EXPECT_LT(r.field_after.rms, 0.3);
    // All four sensors now agree: C_T falls to what the true corrections give (noise only:
    // 0.1 nT per reading -> ~0.7 nT/m per tensor entry, ~2.2 nT/m on C_T). A common rotation
    // of the array (sensor 1's frame) leaves C_T unchanged.
    EXPECT_GT(r.ct_before.rms, 1000.0);
    double sq = 0.0;
    for (const Invariants& i : invariantSeries(d.geometry, sim.truth, d.measured_nT))
        sq += i.CT_nT_m * i.CT_nT_m;
    const double rms_true = std::sqrt(sq / double(d.measured_nT.size()));
    EXPECT_NEAR(r.ct_after.rms, rms_true, 0.1 * rms_true);
    // Every corrected sensor reads the same total field F.
    const Readings c = applyCorrection(r.correction, d.measured_nT[3]);
    for (int s = 0; s < 4; ++s) EXPECT_NEAR(c[s].norm(), 55000.0, 2.0) << "sensor " << s + 1;
}

std::vector<Eigen::Vector3d> readCkExplorer(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header ax,ay,az,mx,my,mz
    std::vector<Eigen::Vector3d> out;
    while (std::getline(in, line)) {
        std::stringstream row(line);
        std::string cell;
        double v[6];
        for (double& x : v) {
            std::getline(row, cell, ',');
            x = std::stod(cell);
        }
        out.emplace_back(v[3] * 1e5, v[4] * 1e5, v[5] * 1e5);  // gauss -> nT (SOURCE.txt)
    }
    return out;
}

// real hand-rotated magnetometer (tests/data/ck-explorer, see SOURCE.txt).
TEST(CalibrationScalar, RealSensorResidualIsTheSensorNoise) {
    const auto b =
        readCkExplorer(std::string(TENSORCAL_TEST_DATA) + "/ck-explorer/acc_mag_log_first4000.csv");
    ASSERT_EQ(b.size(), 4000u);
    // Noise estimated independently of any model: the second difference of consecutive
    // samples, x[i-1] - 2 x[i] + x[i+1], removes the slow hand rotation and has variance
    // 6 sigma^2 for white noise. (The first difference gives a similar value, ~1.1x, which
    // shows the rotation contributes little between samples.) On |B| the noise is ~sigma.
    double var = 0.0;
    for (int k = 0; k < 3; ++k) {
        std::vector<double> d2;
        for (std::size_t i = 1; i + 1 < b.size(); ++i)
            d2.push_back(b[i - 1][k] - 2 * b[i][k] + b[i + 1][k]);
        const double s = stddev(d2) / std::sqrt(6.0);
        var += s * s / 3.0;
    }
    const double sigma_nT = std::sqrt(var);
    EXPECT_GT(sigma_nT, 50.0);  // a noisy low-cost sensor: ~200 nT
    CalibrationData d;
    d.geometry = singleGeometry();
    for (const auto& v : b) {
        Readings r;
        for (auto& x : r) x.setZero();
        r[0] = v;
        d.measured_nT.push_back(r);
    }
    CalibrationOptions o;
    o.model = ModelKind::Scalar;  // no site field: F = the ellipsoid radius, scale undetermined
    const CalibrationResult r = calibrate(d, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_EQ(r.warnings[0].code, MessageCode::CalFieldFromEllipsoid);
    EXPECT_NE(renderEnglish(r.warnings[0]).find("absolute scale"), std::string::npos);
    std::vector<double> before, after;
    for (const auto& v : b) {
        before.push_back(v.norm());
        after.push_back(r.correction.sensors[0].apply(v).norm());
    }
    // The spread of |B| falls: the raw readings carry a hard-iron offset of ~40 % of |B|.
    EXPECT_LT(stddev(after), 0.1 * stddev(before))
        << "before " << stddev(before) << " after " << stddev(after);
    // The residual against the noise: it cannot beat the white noise (>= 0.7 sigma), and it
    // stays within 4 sigma. Measured: 654 nT rms for sigma 212 nT (ratio 3.1). The excess is
    // what differencing cannot see: slow drift and the hand-held board's surroundings
    // (the field is not exactly constant), which no 9-parameter ellipsoid absorbs.
    EXPECT_LT(r.field_after.rms, 4.0 * sigma_nT) << "sigma " << sigma_nT;
    EXPECT_GT(r.field_after.rms, 0.7 * sigma_nT) << "sigma " << sigma_nT;
}

TEST(CalibrationScalar, BadInputs) {
    CalibrationData d;
    d.geometry = singleGeometry();
    Readings r;
    for (auto& x : r) x.setZero();
    r[0] = {1, 2, 3};
    d.measured_nT.assign(5, r);
    CalibrationOptions o;
    o.model = ModelKind::Scalar;
    EXPECT_EQ(calibrate(d, o).status.code, StatusCode::NotIdentifiable);
    o.sensor = 3;
    EXPECT_EQ(calibrate(d, o).status.code, StatusCode::BadInput);
    o.sensor = 0;
    o.objective = Objective::CT;
    EXPECT_EQ(calibrate(d, o).status.code, StatusCode::BadInput);
    o.objective.reset();
    d.f_ref_nT = {1.0};
    EXPECT_EQ(calibrate(d, o).status.code, StatusCode::BadInput);
}

}  // namespace
}  // namespace tensorcal
