// SPDX-License-Identifier: GPL-3.0-or-later
// Error model: physical errors -> correction -> decompose() round trip, and closed forms.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "tensorcal/model.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

TEST(Model, DecomposeInvertsSensorErrors) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const SensorErrors e = randomErrors(1, RandomErrorRanges{}, seed)[0];
        const PhysicalErrors p = decompose(e.correction());
        EXPECT_LT((p.scale - e.scale).cwiseAbs().maxCoeff(), 1e-12) << seed;
        EXPECT_LT((p.nonorthogonality_deg - e.nonorthogonality_deg).cwiseAbs().maxCoeff(), 1e-9)
            << seed;
        EXPECT_LT((p.misalignment_deg - e.misalignment_deg).cwiseAbs().maxCoeff(), 1e-9) << seed;
        EXPECT_LT((p.offset_nT - e.offset_nT).cwiseAbs().maxCoeff(), 1e-9) << seed;
    }
}

TEST(Model, CorrectionUndoesTheMeasurement) {
    SensorErrors e;
    e.scale = {1.01, 0.99, 1.02};
    e.nonorthogonality_deg = {0.5, -0.3, 0.2};
    e.misalignment_deg = {0.1, 0.2, -0.4};
    e.offset_nT = {120, -80, 33};
    const Eigen::Vector3d B(47450.1, 27395.4, 4793.6);
    const Eigen::Vector3d Bm = e.measurementMatrix() * B + e.offset_nT;
    EXPECT_LT((e.correction().apply(Bm) - B).norm(), 1e-8);
}

TEST(Model, PureScaleAndOffsetClosedForm) {
    SensorErrors e;
    e.scale = {2.0, 4.0, 0.5};
    e.offset_nT = {10, 20, 30};
    const SensorCorrection c = e.correction();
    EXPECT_TRUE(c.P.isApprox(Eigen::Vector3d(0.5, 0.25, 2.0).asDiagonal().toDenseMatrix()));
    EXPECT_TRUE(c.Q_nT.isApprox(Eigen::Vector3d(-5, -5, -60)));
}

TEST(Model, ParseAndPrintModels) {
    ModelKind k;
    for (const char* n : {"paper", "full", "scalar"}) {
        ASSERT_TRUE(parseModel(n, &k));
        EXPECT_STREQ(toString(k), n);
    }
    EXPECT_FALSE(parseModel("Paper", &k));
}

}  // namespace
}  // namespace tensorcal
