// SPDX-License-Identifier: GPL-3.0-or-later
// The full model's alignment of sensors 2-4 is reweighted with the robust loss:
// spikes of 3000 nT on 1 % of the samples leave it within 3x the clean error, and the spiked
// samples are counted as outliers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

// Largest error of sensors 2-4 against the truth, in nT at the field (P entries times F).
double alignmentError_nT(const CalibrationResult& r, const ArrayCorrection& t) {
    double e = 0.0;
    for (int s = 1; s < 4; ++s) {
        e = std::max(e,
                     55000.0 * (r.correction.sensors[s].P - t.sensors[s].P).cwiseAbs().maxCoeff());
        e = std::max(e, (r.correction.sensors[s].Q_nT - t.sensors[s].Q_nT).cwiseAbs().maxCoeff());
    }
    return e;
}

// 1 % of the samples: 3000 nT on one component of sensors 2-4 in turn.
std::set<int> addSpikes(CalibrationData& d) {
    std::set<int> spiked;
    for (int i = 23, k = 0; i < int(d.measured_nT.size()); i += 100, ++k) {
        d.measured_nT[std::size_t(i)][1 + k % 3](k % 3) += 3000.0;
        spiked.insert(i);
    }
    return spiked;
}

CalibrationOptions fullOptions(RobustLoss loss) {
    CalibrationOptions o;
    o.model = ModelKind::Full;
    o.field_nT = 55000.0;
    o.loss = loss;
    o.validation_folds = 0;
    return o;
}

TEST(CalibrationFullRobust, SpikesDoNotMoveTheAlignment) {
    const SimulationResult sim = testing::simulateRandomDraw(2000, 31, 32);
    const ArrayCorrection truth = testing::truthInSensor1Frame(sim.truth);
    const CalibrationData clean = testing::calibrationData(sim);
    CalibrationData spiked = clean;
    const std::set<int> spikes = addSpikes(spiked);
    ASSERT_EQ(spikes.size(), 20u);

    const CalibrationResult rc = calibrate(clean, fullOptions(RobustLoss::Huber));
    ASSERT_EQ(rc.outcome, CalibrationOutcome::Calibrated) << rc.status.message;
    const double clean_error = alignmentError_nT(rc, truth);
    EXPECT_LE(rc.outliers.size(), 3u);

    for (RobustLoss loss : {RobustLoss::Huber, RobustLoss::Cauchy}) {
        const CalibrationResult rs = calibrate(spiked, fullOptions(loss));
        ASSERT_EQ(rs.outcome, CalibrationOutcome::Calibrated) << rs.status.message;
        const double robust_error = alignmentError_nT(rs, truth);
        std::printf("%s: clean %.4g nT, spiked %.4g nT, %zu outliers\n", toString(loss),
                    clean_error, robust_error, rs.outliers.size());
        EXPECT_LT(robust_error, 3.0 * clean_error)
            << toString(loss) << ": clean " << clean_error << " nT, robust " << robust_error;
        EXPECT_GE(double(rs.outliers.size()), 0.8 * spikes.size()) << toString(loss);
        EXPECT_LE(double(rs.outliers.size()), 1.2 * spikes.size()) << toString(loss);
        int found = 0;
        for (int i : rs.outliers) found += spikes.count(i) ? 1 : 0;
        EXPECT_GE(found, 16) << toString(loss);
        EXPECT_TRUE(std::any_of(rs.warnings.begin(), rs.warnings.end(), [](const Message& m) {
            return m.code == MessageCode::CalOutliers;
        }));
    }

    // Least squares on the same data: the closed form is pulled by the spikes.
    const CalibrationResult ls = calibrate(spiked, fullOptions(RobustLoss::None));
    std::printf("least squares: %.4g nT\n", alignmentError_nT(ls, truth));
    EXPECT_GT(alignmentError_nT(ls, truth), 10.0 * clean_error)
        << "least squares " << alignmentError_nT(ls, truth) << " nT";
    EXPECT_TRUE(ls.outliers.empty());
}

}  // namespace
}  // namespace tensorcal
