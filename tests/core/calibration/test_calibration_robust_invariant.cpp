// SPDX-License-Identifier: GPL-3.0-or-later
// The ct objective's LM stage takes the robust loss too: with 1 % of the samples
// spiked by 3000 nT, --objective ct lands near the clean error, least squares does not, and the
// spikes are counted. i1 keeps least squares and says so (robust_invariant.h: not sound).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

SimulationResult table1Random(int orientations) {
    SimulationOptions so = paperScenario();
    so.schedule = AttitudeSchedule::Random;
    so.orientations = orientations;
    so.noise_nT = 0.1;
    so.seed = 41;
    return simulate(so);
}

std::set<int> addSpikes(CalibrationData& d) {
    std::set<int> spiked;
    for (int i = 11, k = 0; i < int(d.measured_nT.size()); i += 100, ++k) {
        d.measured_nT[std::size_t(i)][k % 4](k % 3) += 3000.0;
        spiked.insert(i);
    }
    return spiked;
}

CalibrationOptions invariantOptions(Objective obj, RobustLoss loss) {
    CalibrationOptions o;
    o.objective = obj;
    o.loss = loss;
    return o;
}

bool hasWarning(const CalibrationResult& r, MessageCode code) {
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [code](const Message& m) { return m.code == code; });
}

TEST(RobustInvariant, CtSpikesDoNotMoveTheOffsets) {
    const SimulationResult sim = table1Random(2000);
    const ArrayCorrection truth = relativeTruth(sim.truth);
    const CalibrationData clean = testing::calibrationData(sim);
    CalibrationData spiked = clean;
    const std::set<int> spikes = addSpikes(spiked);

    for (RobustLoss loss : {RobustLoss::Huber, RobustLoss::Cauchy}) {
        const CalibrationResult rc = calibrate(clean, invariantOptions(Objective::CT, loss));
        ASSERT_EQ(rc.outcome, CalibrationOutcome::Calibrated) << rc.status.message;
        const double clean_error = tensorcal::testing::offsetError(rc, truth);
        EXPECT_LE(rc.outliers.size(), 3u);
        const CalibrationResult rs = calibrate(spiked, invariantOptions(Objective::CT, loss));
        ASSERT_EQ(rs.outcome, CalibrationOutcome::Calibrated) << rs.status.message;
        const double robust_error = tensorcal::testing::offsetError(rs, truth);
        std::printf("ct %s: clean %.4g nT, spiked %.4g nT (%zu outliers)\n", toString(loss),
                    clean_error, robust_error, rs.outliers.size());
        EXPECT_LT(robust_error, 3.0 * clean_error);
        EXPECT_EQ(rs.loss, loss);
        EXPECT_FALSE(hasWarning(rs, MessageCode::CalRobustNotApplied));
        EXPECT_TRUE(hasWarning(rs, MessageCode::CalOutliers));
        int found = 0;
        for (int i : rs.outliers) found += spikes.count(i) ? 1 : 0;
        EXPECT_GE(found, 16);
        EXPECT_LE(double(rs.outliers.size()), 1.2 * spikes.size());
    }
    const CalibrationResult ls =
        calibrate(spiked, invariantOptions(Objective::CT, RobustLoss::None));
    const double ls_error = tensorcal::testing::offsetError(ls, truth);
    std::printf("ct least squares: %.4g nT\n", ls_error);
    EXPECT_GT(ls_error, 0.5);  // the clean error is ~0.005 nT
    EXPECT_TRUE(ls.outliers.empty());
}

// i1 with a loss asked for: least squares, the warning, and no outliers claimed.
TEST(RobustInvariant, I1KeepsLeastSquaresAndSaysSo) {
    const CalibrationData d = testing::calibrationData(table1Random(300));
    const CalibrationResult r = calibrate(d, invariantOptions(Objective::I1, RobustLoss::Huber));
    EXPECT_TRUE(hasWarning(r, MessageCode::CalRobustNotApplied));
    EXPECT_EQ(r.loss, RobustLoss::None);
    EXPECT_TRUE(r.outliers.empty());
}

}  // namespace
}  // namespace tensorcal
