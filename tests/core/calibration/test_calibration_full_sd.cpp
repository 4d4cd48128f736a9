// SPDX-License-Identifier: GPL-3.0-or-later
// Full model: the standard deviations of sensors 2-4 include the uncertainty of the reference
// sensor 1 (scalar-calibrated first, the others aligned to it), checked against the simulator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

// Over 100 random draws (errors +-2 %, +-1 deg, +-500 nT; noise 0.1 nT; 400 random attitudes),
// the true P and Q of sensors 2-4 lie within 3 reported sd in >= 95 % of the draws, entry by
// entry, and the errors over their sds have an RMS near 1: pooled over the 36 entries within
// 0.75-1.25, no entry above 1.35 (an sd too small by a third). With the old sds (the
// alignment's alone) the worst entries, P2[0][2] and P4[0][2], were inside in 94/100.
// Measured (2026-12-17): least squares worst entry 98/100, RMS pooled 0.86, entries 0.58-1.15;
// Huber (the default) 96/100, 0.91, 0.62-1.19.
void checkCoverage(RobustLoss loss) {
    constexpr int kDraws = 100;
    std::vector<int> inside(36, 0);
    std::vector<double> z2(36, 0.0);
    auto count = [&](int j, double estimate, double truth, double sd) {
        ASSERT_TRUE(std::isfinite(sd) && sd > 0.0);
        const double z = (estimate - truth) / sd;
        z2[std::size_t(j)] += z * z;
        if (std::abs(z) <= 3.0) ++inside[std::size_t(j)];
    };
    for (int draw = 0; draw < kDraws; ++draw) {
        const SimulationResult sim = testing::simulateRandomDraw(400, 500 + draw, 900 + draw);
        const CalibrationData d = testing::calibrationData(sim);
        CalibrationOptions o;
        o.model = ModelKind::Full;
        o.field_nT = 55000.0;
        o.loss = loss;
        const CalibrationResult r = calibrate(d, o);
        ASSERT_TRUE(r.status.ok()) << "draw " << draw << ": " << r.status.message;
        const ArrayCorrection t = testing::truthInSensor1Frame(sim.truth);
        ASSERT_LT((r.correction.sensors[0].P - t.sensors[0].P).cwiseAbs().maxCoeff(), 1e-4);
        for (int s = 1; s < 4; ++s) {
            const SensorCorrection& c = r.correction.sensors[s];
            const SensorCorrection& sd = r.correction_sd.sensors[s];
            for (int k = 0; k < 3; ++k) {
                for (int j = 0; j < 3; ++j)
                    count(12 * (s - 1) + 3 * k + j, c.P(k, j), t.sensors[s].P(k, j), sd.P(k, j));
                count(12 * (s - 1) + 9 + k, c.Q_nT(k), t.sensors[s].Q_nT(k), sd.Q_nT(k));
            }
        }
    }
    int worst = kDraws;
    double pooled = 0.0, rms_max = 0.0, rms_min = 1e9;
    for (int j = 0; j < 36; ++j) {
        worst = std::min(worst, inside[std::size_t(j)]);
        const double rms = std::sqrt(z2[std::size_t(j)] / kDraws);
        rms_max = std::max(rms_max, rms);
        rms_min = std::min(rms_min, rms);
        pooled += z2[std::size_t(j)];
    }
    pooled = std::sqrt(pooled / (36.0 * kDraws));
    std::printf(
        "%s: worst entry inside 3 sd %d / %d draws; RMS of error / sd pooled %.2f, "
        "entries %.2f-%.2f\n",
        toString(loss), worst, kDraws, pooled, rms_min, rms_max);
    for (int j = 0; j < 36; ++j)
        EXPECT_GE(inside[std::size_t(j)], 0.95 * kDraws)
            << "sensor " << 2 + j / 12 << " entry " << j % 12 << ": " << inside[std::size_t(j)]
            << "/" << kDraws;
    EXPECT_GT(pooled, 0.75);
    EXPECT_LT(pooled, 1.25);
    EXPECT_LT(rms_max, 1.35);
}

TEST(CalibrationFullSd, SensorsTwoToFourCoverTheTruthLeastSquares) {
    checkCoverage(RobustLoss::None);
}

TEST(CalibrationFullSd, SensorsTwoToFourCoverTheTruthHuber) {
    checkCoverage(RobustLoss::Huber);
}

}  // namespace
}  // namespace tensorcal
