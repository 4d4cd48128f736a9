// SPDX-License-Identifier: GPL-3.0-or-later
// --balance cells: a long dwell at one attitude (a warm-up) must not
// outweigh the rotation. Simulated: 2000 random attitudes, then 20 000 samples at one attitude
// during which one sensor's offset drifts (unmodelled), checked against the simulator's truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "../random_draw.h"
#include "calibration/robust.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"
#include "tensorcal/site_gradient.h"

using namespace tensorcal;

namespace {

constexpr int kRotation = 2000, kDwell = 20000;

// 2000 uniformly random attitudes, then the first of them held for 20 000 samples.
std::vector<Eigen::Quaterniond> rotationThenDwell(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n01;
    std::vector<Eigen::Quaterniond> q;
    for (int i = 0; i < kRotation; ++i)
        q.push_back(Eigen::Quaterniond(n01(rng), n01(rng), n01(rng), n01(rng)).normalized());
    for (int i = 0; i < kDwell; ++i) q.push_back(q[0]);
    return q;
}

struct Scenario {
    CalibrationData data;
    ArrayCorrection truth;
};

// errors: Table 1 (paper model) or random (full model); 0.1 nT noise. The dwell's sensor
// `drift_sensor` sees an offset drift of drift_nT along (1, 1, 0) / sqrt 2 that grows linearly
// over the dwell (a warm-up): no model term describes it.
Scenario scenario(bool table1, std::uint64_t noise_seed, int drift_sensor, double drift_nT) {
    SimulationOptions so = paperScenario();
    if (!table1) {
        so.truth.clear();
        so.errors = randomErrors(4, RandomErrorRanges{}, 77);
    }
    so.attitudes = rotationThenDwell(5);
    so.orientations = int(so.attitudes.size());
    so.noise_nT = 0.1;
    so.seed = noise_seed;
    const SimulationResult sim = simulate(so);
    Scenario s{tensorcal::testing::calibrationData(sim), sim.truth};
    EXPECT_EQ(s.data.measured_nT.size(), std::size_t(kRotation + kDwell));
    const Eigen::Vector3d dir = Eigen::Vector3d(1, 1, 0).normalized();
    for (int i = 0; i < kDwell; ++i)
        s.data.measured_nT[std::size_t(kRotation + i)][drift_sensor] +=
            drift_nT * double(i) / kDwell * dir;
    return s;
}

// Largest |estimate - truth| / sd over the P and Q entries of `sensors` (the entries the model
// fixes, sd 0, left out), and the largest |Q error| (nT).
struct Errors {
    double worst_z = 0.0, worst_q_nT = 0.0;
};
Errors errors(const CalibrationResult& r, const ArrayCorrection& t, std::vector<int> sensors) {
    Errors e;
    for (int s : sensors) {
        const SensorCorrection& c = r.correction.sensors[std::size_t(s)];
        const SensorCorrection& sd = r.correction_sd.sensors[std::size_t(s)];
        const SensorCorrection& tr = t.sensors[std::size_t(s)];
        for (int k = 0; k < 3; ++k) {
            for (int j = 0; j < 3; ++j)
                if (sd.P(k, j) > 0.0)
                    e.worst_z = std::max(e.worst_z, std::abs(c.P(k, j) - tr.P(k, j)) / sd.P(k, j));
            e.worst_z = std::max(e.worst_z, std::abs(c.Q_nT(k) - tr.Q_nT(k)) / sd.Q_nT(k));
            e.worst_q_nT = std::max(e.worst_q_nT, std::abs(c.Q_nT(k) - tr.Q_nT(k)));
        }
    }
    return e;
}

CalibrationResult run(const CalibrationData& d, ModelKind model, Balance balance,
                      RobustLoss loss = CalibrationOptions{}.loss) {
    CalibrationOptions o;
    o.model = model;
    o.balance = balance;
    o.loss = loss;
    if (model == ModelKind::Full) o.field_nT = 55000.0;
    return calibrate(d, o);
}

}  // namespace

// Paper model, default pipeline: a 2 nT warm-up drift of sensor 3 over the dwell. Unbalanced,
// the dwell's 20 000 samples hold the fit to their drifted mean: the offsets of sensor 3 land
// far outside their sds. Balanced, the dwell is one cell of ~100 and the truth stays within a
// few sd. Measured (2026-12-17): none worst 0.33 nT (~70 sd), cells 0.004 nT (< 2 sd).
TEST(CalibrationBalance, WarmUpDwellDoesNotPullTheFit) {
    const Scenario s = scenario(true, 3, 2, 2.0);
    const CalibrationResult none = run(s.data, ModelKind::Paper, Balance::None);
    const CalibrationResult cells = run(s.data, ModelKind::Paper, Balance::Cells);
    ASSERT_EQ(none.outcome, CalibrationOutcome::Calibrated) << none.status.message;
    ASSERT_EQ(cells.outcome, CalibrationOutcome::Calibrated) << cells.status.message;
    EXPECT_EQ(none.balance, Balance::None);
    EXPECT_EQ(cells.balance, Balance::Cells);
    EXPECT_GT(cells.balance_cells, 50);
    const Errors en = errors(none, s.truth, {2, 3}), ec = errors(cells, s.truth, {2, 3});
    std::printf("paper, %d cells: none worst %.3g nT (%.3g sd), cells worst %.3g nT (%.3g sd)\n",
                cells.balance_cells, en.worst_q_nT, en.worst_z, ec.worst_q_nT, ec.worst_z);
    EXPECT_GT(en.worst_q_nT, 0.1);
    EXPECT_GT(en.worst_z, 10.0);
    EXPECT_LT(ec.worst_z, 4.0);
    EXPECT_LT(ec.worst_q_nT, 0.1 * en.worst_q_nT);
}

// The full model (scalar fit of sensor 1, then the alignment of sensors 2-4): the same drift
// on sensor 2.
TEST(CalibrationBalance, FullModelWarmUpDwellDoesNotPullTheFit) {
    const Scenario s = scenario(false, 4, 1, 2.0);
    const ArrayCorrection t = tensorcal::testing::truthInSensor1Frame(s.truth);
    const CalibrationResult none = run(s.data, ModelKind::Full, Balance::None);
    const CalibrationResult cells = run(s.data, ModelKind::Full, Balance::Cells);
    ASSERT_EQ(none.outcome, CalibrationOutcome::Calibrated) << none.status.message;
    ASSERT_EQ(cells.outcome, CalibrationOutcome::Calibrated) << cells.status.message;
    const Errors en = errors(none, t, {1}), ec = errors(cells, t, {0, 1, 2, 3});
    std::printf("full: none worst %.3g nT (%.3g sd), cells worst %.3g nT (%.3g sd)\n",
                en.worst_q_nT, en.worst_z, ec.worst_q_nT, ec.worst_z);
    EXPECT_GT(en.worst_z, 10.0);
    EXPECT_LT(ec.worst_z, 4.0);
}

// The sds of a balanced fit stay honest: over 6 noise draws of the rotation-and-dwell log (no
// drift), the errors against the truth over their sds have an RMS near 1, pooled over the
// parameters. The plain weighted covariance sigma^2 (J^T W J)^-1 gave 4.5 here (measured, the
// paper model; the rotation's ~8 samples per cell weighted ~11 each count as ~90): the
// sandwich of covariance.h gives 1.04 (least squares), 1.06 (Huber); the full model 0.94.
void checkHonestSds(ModelKind model, RobustLoss loss) {
    double z2 = 0.0;
    int count = 0;
    for (int draw = 0; draw < 6; ++draw) {
        const Scenario s = scenario(model == ModelKind::Paper, 100 + draw, 2, 0.0);
        const CalibrationResult r = run(s.data, model, Balance::Cells, loss);
        ASSERT_EQ(r.outcome, CalibrationOutcome::Calibrated) << r.status.message;
        const ArrayCorrection t =
            model == ModelKind::Full ? tensorcal::testing::truthInSensor1Frame(s.truth) : s.truth;
        for (int sensor = model == ModelKind::Full ? 1 : 2; sensor < 4; ++sensor) {
            const SensorCorrection& c = r.correction.sensors[std::size_t(sensor)];
            const SensorCorrection& sd = r.correction_sd.sensors[std::size_t(sensor)];
            const SensorCorrection& tr = t.sensors[std::size_t(sensor)];
            for (int k = 0; k < 3; ++k) {
                for (int j = 0; j < 3; ++j) {
                    const double z = (c.P(k, j) - tr.P(k, j)) / sd.P(k, j);
                    z2 += z * z, ++count;
                }
                const double z = (c.Q_nT(k) - tr.Q_nT(k)) / sd.Q_nT(k);
                z2 += z * z, ++count;
            }
        }
    }
    const double rms = std::sqrt(z2 / count);
    std::printf("%s, %s: RMS of error / sd over %d entries %.2f\n", toString(model), toString(loss),
                count, rms);
    EXPECT_GT(rms, 0.7);
    EXPECT_LT(rms, 1.3);
}

TEST(CalibrationBalance, PaperSdsStayHonestLeastSquares) {
    checkHonestSds(ModelKind::Paper, RobustLoss::None);
}

TEST(CalibrationBalance, PaperSdsStayHonestHuber) {
    checkHonestSds(ModelKind::Paper, RobustLoss::Huber);
}

TEST(CalibrationBalance, FullSdsStayHonest) {
    checkHonestSds(ModelKind::Full, RobustLoss::Huber);
}

// Every solver of the paper model takes the balance: LM and DA-LM on C_T, LM on the
// components. The same drift as above: unbalanced, the ct fit is pulled as the closed form is;
// balanced, each stays within a few sd of the truth.
TEST(CalibrationBalance, EverySolverTakesTheBalance) {
    const Scenario s = scenario(true, 3, 2, 2.0);
    struct Case {
        Pipeline pipeline;
        Objective objective;
    };
    for (const Case c :
         {Case{Pipeline::LM, Objective::CT}, Case{Pipeline::LM, Objective::Components},
          Case{Pipeline::DALM, Objective::CT}}) {
        CalibrationOptions o;
        o.pipeline = c.pipeline;
        o.objective = c.objective;
        o.da.population = 20;
        o.da.iterations = 50;
        o.balance = Balance::None;
        const CalibrationResult none = calibrate(s.data, o);
        o.balance = Balance::Cells;
        const CalibrationResult cells = calibrate(s.data, o);
        ASSERT_EQ(cells.outcome, CalibrationOutcome::Calibrated) << cells.status.message;
        EXPECT_EQ(cells.balance, Balance::Cells);
        const Errors en = errors(none, s.truth, {2, 3}), ec = errors(cells, s.truth, {2, 3});
        std::printf("%s %s: none worst %.3g nT (%.3g sd), cells worst %.3g nT (%.3g sd)\n",
                    toString(c.pipeline), toString(c.objective), en.worst_q_nT, en.worst_z,
                    ec.worst_q_nT, ec.worst_z);
        EXPECT_GT(en.worst_z, 10.0);
        EXPECT_LT(ec.worst_z, 4.0);
        EXPECT_LT(ec.worst_q_nT, 0.1 * en.worst_q_nT);
    }
}

// Refused only where the balanced fit has no honest sds: the non-uniform paper fit.
TEST(CalibrationBalance, RefusesWhatItCannotWeigh) {
    CalibrationOptions o;
    o.balance = Balance::Cells;
    std::string why;
    EXPECT_TRUE(o.isValid(&why)) << why;
    o.pipeline = Pipeline::DALM;
    EXPECT_TRUE(o.isValid(&why)) << why;
    o.pipeline = Pipeline::Default;
    o.objective = Objective::I1;
    EXPECT_TRUE(o.isValid(&why)) << why;
    o.objective.reset();
    o.uniform_field = false;
    EXPECT_FALSE(o.isValid(&why));
    EXPECT_NE(why.find("balance 'cells'"), std::string::npos) << why;
    o.uniform_field = true;
    o.model = ModelKind::Scalar;
    EXPECT_TRUE(o.isValid(nullptr));
    Balance b = Balance::None;
    EXPECT_TRUE(parseBalance("cells", &b));
    EXPECT_EQ(b, Balance::Cells);
    EXPECT_FALSE(parseBalance("cell", &b));
    EXPECT_STREQ(toString(Balance::None), "none");
    // The site terms' fit is not weighted: refused by code, with the samples untouched.
    SiteData site;
    site.base = scenario(true, 3, 2, 0.0).data;
    SiteFitOptions so;
    so.site_gradient = true;
    CalibrationOptions co;
    co.balance = Balance::Cells;
    const CalibrationResult r = calibrateSite(site, co, so);
    EXPECT_EQ(r.status.code, StatusCode::BadInput);
    ASSERT_TRUE(r.status.detail.has_value());
    EXPECT_EQ(r.status.detail->code, MessageCode::SiteNoBalance);
}

// The weighted median of the MAD (a selection) against its definition on a sorted copy: the
// smallest e2 at which the weight at or below reaches half the total.
TEST(CalibrationBalance, WeightedMedianMatchesItsDefinition) {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n : {1, 2, 3, 10, 1001}) {
        std::vector<double> e2(static_cast<std::size_t>(n)), w(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) {
            e2[std::size_t(i)] = std::floor(20.0 * u(rng));  // ties too
            w[std::size_t(i)] = i % 7 == 0 ? 50.0 * u(rng) : u(rng);
        }
        std::vector<std::pair<double, double>> sorted;
        double total = 0.0;
        for (int i = 0; i < n; ++i) sorted.push_back({e2[std::size_t(i)], w[std::size_t(i)]});
        for (double v : w) total += v;
        std::sort(sorted.begin(), sorted.end());
        double below = 0.0, want = sorted.back().first;
        for (const auto& [value, weight] : sorted)
            if ((below += weight) >= 0.5 * total) {
                want = value;
                break;
            }
        EXPECT_DOUBLE_EQ(detail::madScale(e2, 1, &w), std::sqrt(want / detail::chi2Median(1))) << n;
    }
    // Equal weights: the plain median's scale.
    const std::vector<double> e2 = {4.0, 1.0, 9.0}, ones(3, 1.0);
    EXPECT_DOUBLE_EQ(detail::madScale(e2, 1, &ones), detail::madScale(e2, 1));
}
