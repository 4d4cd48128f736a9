// SPDX-License-Identifier: GPL-3.0-or-later
// Tensor and invariants against closed forms (paper eq. 3-6, Pedersen & Rasmussen 1990).
#include <gtest/gtest.h>

#include <cmath>

#include "tensorcal/simulation.h"
#include "tensorcal/tensor.h"

namespace tensorcal {
namespace {

TEST(Tensor, LinearFieldGivesItsGradientWithSymmetricCompletion) {
    // B(x) = B0 + G x with G symmetric traceless: the cross measures columns x and y exactly.
    Eigen::Matrix3d G;
    G << 10, 4, -3, 4, -6, 2, -3, 2, -4;
    const Eigen::Vector3d B0(20000, 5000, -40000);
    const ArrayGeometry g = crossGeometry(0.2);
    Readings r;
    for (int i = 0; i < 4; ++i) r[i] = B0 + G * g.positions_m[i];
    const Eigen::Matrix3d T = gradientTensor(g, r);
    EXPECT_LT((T - G).cwiseAbs().maxCoeff(), 1e-9);
    const Invariants inv = invariants(T);
    EXPECT_NEAR(inv.I0, 0.0, 1e-9);
    // C_T = Frobenius norm; for symmetric traceless tensors C_T = sqrt(-2 I1).
    EXPECT_NEAR(inv.CT_nT_m, G.norm(), 1e-9);
    EXPECT_NEAR(inv.CT_nT_m, std::sqrt(-2.0 * inv.I1), 1e-9);
    // I1 by hand: 10*-6 + -6*-4 + -4*10 - 4^2 - 2^2 - (-3)^2 = -60 + 24 - 40 - 16 - 4 - 9 = -105.
    EXPECT_NEAR(inv.I1, -105.0, 1e-9);
    // I2 = det G by cofactors: 10(24-4) - 4(-16+6) + (-3)(8-18) = 200 + 40 + 30 = 270.
    EXPECT_NEAR(inv.I2, 270.0, 1e-7);
}

TEST(Tensor, InvariantsDoNotDependOnAttitude) {
    SimulationOptions so = paperScenario();
    so.truth.clear();
    so.gradient_nT_m << 100, 80, -40, 80, -150, 60, -40, 60, 50;
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 50;
    const SimulationResult sim = simulate(so);
    const auto inv =
        invariantSeries(sim.log.geometry, ArrayCorrection::identity(4), completeReadings(sim.log));
    ASSERT_EQ(inv.size(), 50u);
    for (const Invariants& i : inv) {
        EXPECT_NEAR(i.CT_nT_m, inv[0].CT_nT_m, 1e-6);
        EXPECT_NEAR(i.I1, inv[0].I1, 1e-3);
        EXPECT_NEAR(i.I2, inv[0].I2, 1e-1);
    }
}

TEST(Tensor, PaperScenarioBeforeCorrectionMatchesTheNotes) {
    // Method notes section 7 (measured independently with NumPy): 1799-3295 nT/m before.
    const SimulationResult sim = simulate(paperScenario());
    const auto inv =
        invariantSeries(sim.log.geometry, ArrayCorrection::identity(4), completeReadings(sim.log));
    double lo = 1e300, hi = 0.0;
    for (const Invariants& i : inv) {
        lo = std::min(lo, i.CT_nT_m);
        hi = std::max(hi, i.CT_nT_m);
    }
    EXPECT_NEAR(lo, 1799.0, 1.0);
    EXPECT_NEAR(hi, 3295.0, 1.0);
    // With the true correction the tensor vanishes (~1e-10 nT/m).
    const auto after = invariantSeries(sim.log.geometry, sim.truth, completeReadings(sim.log));
    for (const Invariants& i : after) EXPECT_LT(i.CT_nT_m, 1e-8);
}

TEST(Tensor, CentreFieldIsTheMeanOfTheSensors) {
    const ArrayGeometry g = crossGeometry(0.2);
    Readings r;
    r[0] = {1, 2, 3};
    r[1] = {3, 2, 1};
    r[2] = {5, 6, 7};
    r[3] = {7, 6, 5};
    EXPECT_TRUE(centreField(g, r).isApprox(Eigen::Vector3d(4, 4, 4)));
}

}  // namespace
}  // namespace tensorcal
