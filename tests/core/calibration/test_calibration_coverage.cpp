// SPDX-License-Identifier: GPL-3.0-or-later
// 100 random error draws on all four sensors, noise 0.1 nT, random attitudes.
// The paper model can only recover sensors 3 and 4 relative to 1 and 2 (relativeTruth()).
#include <gtest/gtest.h>

#include <cmath>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

double rmsCt(const CalibrationData& d, const ArrayCorrection& c) {
    double sq = 0.0;
    const auto inv = invariantSeries(d.geometry, c, d.measured_nT);
    for (const Invariants& i : inv) sq += i.CT_nT_m * i.CT_nT_m;
    return std::sqrt(sq / double(inv.size()));
}

TEST(CalibrationCoverage, HundredRandomDrawsCoverTheTruth) {
    constexpr int kDraws = 100;
    std::vector<int> inside(24, 0);
    int rms_ok = 0;
    double worst_rms_ratio = 1.0;
    for (int draw = 0; draw < kDraws; ++draw) {
        const SimulationResult sim = testing::simulateRandomDraw(200, 1000 + draw, 77 + draw);
        const CalibrationData d = testing::calibrationData(sim);
        const CalibrationResult r = calibrate(d, CalibrationOptions{});
        ASSERT_TRUE(r.status.ok()) << "draw " << draw << ": " << r.status.message;
        ASSERT_EQ(r.parameters.size(), 24u);
        const ArrayCorrection rel = relativeTruth(sim.truth);
        for (int j = 0; j < 24; ++j) {
            const Parameter& p = r.parameters[j];
            const SensorCorrection& t = rel.sensors[p.sensor];
            const int local = j % 12;
            const double truth = local < 9 ? t.P(local / 3, local % 3) : t.Q_nT(local - 9);
            ASSERT_TRUE(p.determined && std::isfinite(p.sd) && p.sd > 0.0) << p.name;
            if (std::abs(p.value - truth) <= 3.0 * p.sd) ++inside[j];
        }
        // Noise-limited: the fitted parameters give about the C_T of the true ones.
        const double rms_true = rmsCt(d, rel);
        const double ratio = r.ct_after.rms / rms_true;
        worst_rms_ratio =
            std::abs(ratio - 1.0) > std::abs(worst_rms_ratio - 1.0) ? ratio : worst_rms_ratio;
        if (std::abs(ratio - 1.0) <= 0.10) ++rms_ok;
        // Noise of a tensor entry: two readings of 0.1 nT over 0.2 m -> ~0.71 nT/m.
        EXPECT_GT(rms_true, 0.5);
        EXPECT_LT(rms_true, 3.0);
    }
    for (int j = 0; j < 24; ++j)
        EXPECT_GE(inside[j], 95) << "parameter " << j << " inside 3 sd in " << inside[j] << "/100";
    EXPECT_EQ(rms_ok, kDraws) << "worst RMS C_T ratio after/true: " << worst_rms_ratio;
}

}  // namespace
}  // namespace tensorcal
