// SPDX-License-Identifier: GPL-3.0-or-later
// Full model: the standard deviations of sensors 2-4 include the uncertainty of the reference
// sensor 1 (scalar-calibrated first, the others aligned to it), checked against the simulator.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <cstdio>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

// The full model reports sensor 1 upper triangular (its own x axis and x-y plane), so its true
// frame is R^T with P1_true = R U (U upper triangular, positive diagonal): the true corrections
// of sensors 2-4 in that frame are R^T P and R^T Q.
ArrayCorrection truthInSensor1Frame(const ArrayCorrection& truth) {
    const Eigen::HouseholderQR<Eigen::Matrix3d> qr(truth.sensors[0].P);
    Eigen::Matrix3d R = qr.householderQ();
    const Eigen::Matrix3d U = qr.matrixQR().triangularView<Eigen::Upper>();
    for (int k = 0; k < 3; ++k)
        if (U(k, k) < 0) R.col(k) = -R.col(k);
    ArrayCorrection out = truth;
    for (auto& s : out.sensors) {
        s.P = R.transpose() * s.P;
        s.Q_nT = R.transpose() * s.Q_nT;
    }
    return out;
}

// Over 100 random draws (errors +-2 %, +-1 deg, +-500 nT; noise 0.1 nT; 400 random attitudes),
// the true P and Q of sensors 2-4 lie within 3 reported sd in >= 95 % of the draws, entry by
// entry (measured: worst entry 98/100). With the old sds (the alignment's alone) the worst
// entries, P2[0][2] and P4[0][2], were inside in 94/100: the test failed.
TEST(CalibrationFullSd, SensorsTwoToFourCoverTheTruth) {
    constexpr int kDraws = 100;
    std::vector<int> inside(36, 0);
    for (int draw = 0; draw < kDraws; ++draw) {
        const SimulationResult sim = testing::simulateRandomDraw(400, 500 + draw, 900 + draw);
        const CalibrationData d = testing::calibrationData(sim);
        CalibrationOptions o;
        o.model = ModelKind::Full;
        o.field_nT = 55000.0;
        const CalibrationResult r = calibrate(d, o);
        ASSERT_TRUE(r.status.ok()) << "draw " << draw << ": " << r.status.message;
        const ArrayCorrection t = truthInSensor1Frame(sim.truth);
        ASSERT_LT((r.correction.sensors[0].P - t.sensors[0].P).cwiseAbs().maxCoeff(), 1e-4);
        for (int s = 1; s < 4; ++s)
            for (int k = 0; k < 3; ++k) {
                for (int j = 0; j < 3; ++j) {
                    const double sd = r.correction_sd.sensors[s].P(k, j);
                    ASSERT_TRUE(std::isfinite(sd) && sd > 0.0);
                    if (std::abs(r.correction.sensors[s].P(k, j) - t.sensors[s].P(k, j)) <=
                        3.0 * sd)
                        ++inside[12 * (s - 1) + 3 * k + j];
                }
                const double sd = r.correction_sd.sensors[s].Q_nT(k);
                ASSERT_TRUE(std::isfinite(sd) && sd > 0.0);
                if (std::abs(r.correction.sensors[s].Q_nT(k) - t.sensors[s].Q_nT(k)) <= 3.0 * sd)
                    ++inside[12 * (s - 1) + 9 + k];
            }
    }
    int worst = kDraws;
    for (int j = 0; j < 36; ++j) worst = std::min(worst, inside[j]);
    std::printf("worst entry inside 3 sd: %d / %d draws\n", worst, kDraws);
    for (int j = 0; j < 36; ++j)
        EXPECT_GE(inside[j], 0.95 * kDraws)
            << "sensor " << 2 + j / 12 << " entry " << j % 12 << ": " << inside[j] << "/" << kDraws;
}

}  // namespace
}  // namespace tensorcal
