// SPDX-License-Identifier: GPL-3.0-or-later
// Simulator against closed forms (method notes sections 1, 7, 8).
#include <gtest/gtest.h>

#include <cmath>

#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

TEST(Simulation, EarthFieldOfThePaperScenario) {
    // Notes section 1: F 55000, I -5 deg, D 60 deg -> (47450.1, 27395.4, 4793.6) nT.
    const Eigen::Vector3d B = earthField_nT(55000, -5, 60);
    EXPECT_NEAR(B.x(), 47450.1, 0.05);
    EXPECT_NEAR(B.y(), 27395.4, 0.05);
    EXPECT_NEAR(B.z(), 4793.6, 0.05);
    EXPECT_NEAR(B.norm(), 55000.0, 1e-9);
}

TEST(Simulation, DipoleOnAxisClosedForm) {
    // On the moment's axis: B = (mu0 / 4 pi) 2 m / r^3 = 1e-7 * 2 * 2 / 1 T = 400 nT.
    const DipoleTarget t{{0, 0, 0}, {0, 0, 2}};
    const Eigen::Vector3d B = dipoleField_nT(t, {0, 0, 1});
    EXPECT_NEAR(B.z(), 400.0, 1e-9);
    EXPECT_NEAR(B.head<2>().norm(), 0.0, 1e-12);
    // Broadside: -m / r^3 -> -200 nT.
    EXPECT_NEAR(dipoleField_nT(t, {1, 0, 0}).z(), -200.0, 1e-9);
}

TEST(Simulation, PaperScenarioShapeAndTruth) {
    const SimulationResult sim = simulate(paperScenario());
    ASSERT_EQ(sim.log.samples.size(), 360u);
    ASSERT_EQ(sim.true_nT.size(), 360u);
    // Sensors 1 and 2 are ideal: they read the true field; every reading has |B| = F.
    for (std::size_t i = 0; i < 360; i += 37) {
        EXPECT_LT((sim.log.samples[i].b_nT[0] - sim.true_nT[i][0]).norm(), 1e-9);
        EXPECT_NEAR(sim.true_nT[i][2].norm(), 55000.0, 1e-6);
        // The truth correction maps sensor 3's reading back to the true field.
        EXPECT_LT(
            (sim.truth.sensors[2].apply(sim.log.samples[i].b_nT[2]) - sim.true_nT[i][2]).norm(),
            1e-8);
    }
}

TEST(Simulation, NoiseHasTheRequestedSigmaAndSeedsRepeat) {
    SimulationOptions so = paperScenario();
    so.truth.clear();
    so.noise_nT = 2.0;
    so.seed = 11;
    const SimulationResult a = simulate(so), b = simulate(so);
    double sq = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < a.log.samples.size(); ++i)
        for (int s = 0; s < 4; ++s) {
            sq += (a.log.samples[i].b_nT[s] - a.true_nT[i][s]).squaredNorm();
            n += 3;
        }
    EXPECT_NEAR(std::sqrt(sq / n), 2.0, 0.1);  // 4320 draws: sd of the estimate ~0.02
    EXPECT_EQ(a.log.samples[5].b_nT[3], b.log.samples[5].b_nT[3]);
}

TEST(Simulation, RelativeTruthIsIdentityForIdealReferences) {
    const ArrayCorrection t = paperTable1Correction();
    const ArrayCorrection rel = relativeTruth(t);
    EXPECT_TRUE(rel.sensors[2].P.isApprox(t.sensors[2].P, 1e-15));
    EXPECT_TRUE(rel.sensors[3].Q_nT.isApprox(t.sensors[3].Q_nT, 1e-15));
}

}  // namespace
}  // namespace tensorcal
