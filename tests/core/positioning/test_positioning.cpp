// SPDX-License-Identifier: GPL-3.0-or-later
// Positioning against simulator truth and closed forms: the paper's Table 2 geometry
// (2 A m^2 at (1.25, 1.285, -0.75) m, moment +z) with the paper's Table 1 array errors.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "tensorcal/positioning.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;

namespace {

LocateInput table2Input(int samples, double noise_nT, std::uint64_t seed, ArrayCorrection* truth) {
    const SimulationResult sim = simulatePaperTable2(samples, noise_nT, seed);
    if (truth) *truth = sim.truth;
    LocateInput in;
    EXPECT_TRUE(makeLocateInput(sim.log, nullptr, &in).ok());
    return in;
}

LocateInput withoutBackground(LocateInput in) {
    in.background_nT.clear();
    return in;
}

// d^n B / dx_axis^n at x by central differences with step h (independent of the array).
Eigen::Vector3d derivative(const DipoleTarget& t, const Eigen::Vector3d& x, int axis, int n,
                           double h) {
    auto B = [&](double s) { return dipoleField_nT(t, x + s * Eigen::Vector3d::Unit(axis)); };
    if (n == 1) return (B(h) - B(-h)) / (2 * h);
    if (n == 2) return (B(h) - 2 * B(0) + B(-h)) / (h * h);
    return (B(2 * h) - 2 * B(h) + 2 * B(-h) - B(-2 * h)) / (2 * h * h * h);  // n == 3
}

Eigen::Matrix3d exactTensor(const DipoleTarget& t, const Eigen::Vector3d& x) {
    Eigen::Matrix3d G;
    for (int j = 0; j < 3; ++j) G.col(j) = derivative(t, x, j, 1, 1e-4);
    return G;
}

}  // namespace

TEST(Positioning, EulerIsExactOnAnExactTensor) {
    const DipoleTarget t = paperTable2Target();
    const Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
    const EulerEstimate e = eulerLocate(exactTensor(t, x0), dipoleField_nT(t, x0), x0, 0.2);
    ASSERT_TRUE(e.ok);
    EXPECT_LT((e.position_m - t.position_m).norm(), 1e-6);
    EXPECT_LT((e.moment_Am2 - t.moment_Am2).norm(), 1e-5);
    // Not in the dead zone: moment +z is 67 degrees from the line of sight.
    EXPECT_LT(e.condition_number, 30.0);
}

TEST(Positioning, NormalizedSourceStrengthIsTheDipoleClosedForm) {
    const DipoleTarget t = paperTable2Target();
    const double r = t.position_m.norm();
    const double expected = 3.0 * 100.0 * t.moment_Am2.norm() / std::pow(r, 4);  // mu0/4pi = 100
    EXPECT_NEAR(normalizedSourceStrength(exactTensor(t, Eigen::Vector3d::Zero())), expected,
                1e-6 * expected);
}

// The closed form on the array: its error is the finite-difference truncation predicted to
// leading order by dx = G^-1 (3 dB + dG r) with dG_j = (L^2/24) B''' and dB = (L^2/16)(Bxx+Byy).
TEST(Positioning, ClosedFormErrorIsThePredictedTruncationError) {
    ArrayCorrection truth;
    const LocateInput in = table2Input(5, 0.0, 1, &truth);
    LocateOptions o;
    o.method = LocateMethod::Euler;
    o.correction = truth;
    const LocateResult r = locate(in, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const DipoleTarget t = paperTable2Target();
    const Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
    const double L = 0.2, h = 0.01;
    Eigen::Matrix3d dG = Eigen::Matrix3d::Zero();
    for (int j = 0; j < 2; ++j) dG.col(j) = (L * L / 24.0) * derivative(t, x0, j, 3, h);
    dG(0, 2) = dG(2, 0);
    dG(1, 2) = dG(2, 1);
    dG(2, 2) = -dG(0, 0) - dG(1, 1);
    dG = 0.5 * (dG + dG.transpose());
    const Eigen::Vector3d dB =
        (L * L / 16.0) * (derivative(t, x0, 0, 2, h) + derivative(t, x0, 1, 2, h));
    const Eigen::Matrix3d G = exactTensor(t, x0);
    const Eigen::Vector3d predicted = G.inverse() * (3.0 * dB + dG * (x0 - t.position_m));
    const Eigen::Vector3d actual = r.position_m - t.position_m;
    std::printf("closed form error %.4f m, predicted %.4f m, bound 2.3 (L/r)^2 r = %.4f m\n",
                actual.norm(), predicted.norm(), r.euler->fd_error_m);
    EXPECT_LT((actual - predicted).norm(), 0.25 * predicted.norm());
    EXPECT_LT(actual.norm(), r.euler->fd_error_m);
    EXPECT_GT(actual.norm(), 1e-3);  // the truncation is real: not an exact answer
    EXPECT_LT((r.moment_Am2 - t.moment_Am2).norm(), 0.1);
}

TEST(Positioning, FitNoiseFreeWithTrueCalibrationIsWithinOneCentimetre) {
    ArrayCorrection truth;
    const LocateInput in = table2Input(5, 0.0, 1, &truth);
    LocateOptions o;
    o.correction = truth;
    const LocateResult r = locate(in, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const DipoleTarget t = paperTable2Target();
    EXPECT_LT((r.position_m - t.position_m).norm(), 0.01);
    EXPECT_LT((r.moment_Am2 - t.moment_Am2).norm(), 0.01);
    EXPECT_NEAR(r.distance_m, t.position_m.norm(), 0.01);
    EXPECT_TRUE(r.background_subtracted);
    EXPECT_FALSE(r.background_fitted);
}

// A gradiometer needs no background log when it fits the uniform background too, but then
// the sensor errors on 3 and 4 (hundreds of nT) are read as gradient.
TEST(Positioning, NoBackgroundLogNeedsTheCalibration) {
    ArrayCorrection truth;
    const LocateInput in = withoutBackground(table2Input(5, 0.0, 1, &truth));
    const DipoleTarget t = paperTable2Target();
    LocateOptions o;
    const LocateResult raw = locate(in, o);
    o.correction = truth;
    const LocateResult fixed = locate(in, o);
    ASSERT_TRUE(raw.status.ok()) << raw.status.message;
    ASSERT_TRUE(fixed.status.ok()) << fixed.status.message;
    EXPECT_TRUE(fixed.background_fitted);
    const double e_raw = (raw.position_m - t.position_m).norm();
    const double e_fixed = (fixed.position_m - t.position_m).norm();
    std::printf("no background: uncorrected error %.3f m, corrected %.2e m\n", e_raw, e_fixed);
    EXPECT_GT(e_raw, 0.5);
    EXPECT_LT(e_fixed, 0.02);
    EXPECT_GT(e_raw, 10.0 * e_fixed);
    ASSERT_TRUE(fixed.background_nT.has_value());
    const Eigen::Vector3d earth = earthField_nT(55000.0, -5.0, 60.0);
    EXPECT_LT((*fixed.background_nT - earth).norm(), 0.01);
    bool warned = false;
    for (const Message& w : raw.warnings) warned = warned || w.code == MessageCode::PosUncorrected;
    EXPECT_TRUE(warned);
}

// With a background log the static sensor errors cancel to first order (only the ~0.5 %
// scale and cross-axis terms act on the target's few-tens-of-nT field).
TEST(Positioning, BackgroundSubtractionCancelsMostOfTheError) {
    const LocateInput in = table2Input(5, 0.0, 1, nullptr);
    const DipoleTarget t = paperTable2Target();
    const LocateResult with_bg = locate(in, LocateOptions{});
    const LocateResult no_bg = locate(withoutBackground(in), LocateOptions{});
    ASSERT_TRUE(with_bg.status.ok() && no_bg.status.ok());
    const double e_with = (with_bg.position_m - t.position_m).norm();
    const double e_without = (no_bg.position_m - t.position_m).norm();
    std::printf("uncorrected: with background %.3f m, without %.3f m\n", e_with, e_without);
    EXPECT_LT(e_with, 0.2 * e_without);
}

// 0.05 nT noise: the true position falls inside the 95 % ellipsoid (chi-square, 3 dof) at
// that rate. 300 draws: binomial sd 1.3 %, the window is about 3 sd.
TEST(Positioning, UncertaintyEllipsoidCoversTheTruthAtTheStatedRate) {
    const DipoleTarget t = paperTable2Target();
    const double chi2_95 = 7.8147;
    const int draws = 300;
    int inside = 0;
    double sd_sum = 0.0;
    for (int k = 0; k < draws; ++k) {
        ArrayCorrection truth;
        const LocateInput in = table2Input(8, 0.05, 1000 + k, &truth);
        LocateOptions o;
        o.correction = truth;
        o.restarts = 2;
        const LocateResult r = locate(in, o);
        ASSERT_TRUE(r.status.ok()) << r.status.message;
        const Eigen::Vector3d d = r.position_m - t.position_m;
        const double m2 = d.dot(r.position_cov_m2.ldlt().solve(d));
        inside += m2 <= chi2_95;
        sd_sum += r.position_sd_m.norm();
    }
    const double rate = double(inside) / draws;
    std::printf("95%% ellipsoid coverage %.3f over %d draws, mean |sd| %.4f m\n", rate, draws,
                sd_sum / draws);
    EXPECT_GT(rate, 0.91);
    EXPECT_LT(rate, 0.99);
    EXPECT_GT(sd_sum / draws, 1e-4);  // a real uncertainty, not a degenerate zero
}

TEST(Positioning, EllipsoidAxesFromCovariance) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d sd(0.5, 0.2, 0.1);
    const Eigen::Matrix3d cov = R * sd.cwiseAbs2().asDiagonal() * R.transpose();
    const Ellipsoid e = ellipsoidFromCovariance(Eigen::Vector3d(1, 2, 3), cov);
    EXPECT_NEAR(e.semi_axes_m(0), 0.5, 1e-12);
    EXPECT_NEAR(e.semi_axes_m(1), 0.2, 1e-12);
    EXPECT_NEAR(e.semi_axes_m(2), 0.1, 1e-12);
    EXPECT_NEAR(std::abs(e.axes.col(0).dot(R.col(0))), 1.0, 1e-12);
    const Ellipse2D xy =
        projectedEllipse(Eigen::Vector3d(0.3, 0.1, 1).cwiseAbs2().asDiagonal(), 0, 1);
    EXPECT_NEAR(xy.major_m, 0.3, 1e-12);
    EXPECT_NEAR(xy.minor_m, 0.1, 1e-12);
    EXPECT_NEAR(std::abs(std::sin(xy.angle_rad)), 0.0, 1e-12);
}

TEST(Positioning, SegmentsSplitOneLog) {
    const SimulationResult sim = simulatePaperTable2(7, 0.0, 3);
    LocateInput in;
    ASSERT_TRUE(makeLocateInput(sim.log, nullptr, &in).ok());
    EXPECT_EQ(in.target_nT.size(), 7u * 1u);
    EXPECT_EQ(in.background_nT.size(), 7u);
    Dataset only_bg = sim.log;
    only_bg.segment_names = {"background"};
    EXPECT_EQ(makeLocateInput(only_bg, nullptr, &in).code, StatusCode::BadInput);
}

TEST(Positioning, BadInputIsReportedNotCrashed) {
    LocateInput empty;
    EXPECT_EQ(locate(empty, {}).status.code, StatusCode::BadInput);
    LocateInput in = withoutBackground(table2Input(3, 0.0, 1, nullptr));
    LocateOptions o;
    o.method = LocateMethod::Euler;
    EXPECT_EQ(locate(in, o).status.code, StatusCode::NotIdentifiable);
    o.method = LocateMethod::Star;
    EXPECT_EQ(locate(in, o).status.code, StatusCode::NotIdentifiable);
    o.method = LocateMethod::Fit;
    o.noise_nT = -1.0;
    EXPECT_EQ(locate(in, o).status.code, StatusCode::BadInput);
    LocateInput single = in;
    single.geometry = singleGeometry();
    EXPECT_EQ(locate(single, {}).status.code, StatusCode::BadInput);
}

TEST(Positioning, StarBracketsTheRange) {
    ArrayCorrection truth;
    const LocateInput in = table2Input(3, 0.0, 1, &truth);
    LocateOptions o;
    o.method = LocateMethod::Star;
    o.correction = truth;
    const LocateResult r = locate(in, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_TRUE(r.range_bracket_m.has_value());
    const double dist = paperTable2Target().position_m.norm();
    EXPECT_LT(r.range_bracket_m->first, dist);
    EXPECT_GT(r.range_bracket_m->second, dist);
    EXPECT_FALSE(r.warnings.empty());
}

TEST(Positioning, SummaryComparesBeforeAndAfter) {
    ArrayCorrection truth;
    const LocateInput in = withoutBackground(table2Input(5, 0.0, 1, &truth));
    LocateOptions o;
    o.correction = truth;
    const PositioningSummary s = summarizePositioning(in, o, paperTable2Target());
    EXPECT_GT(s.errorUncorrected_m(), 0.5);
    EXPECT_LT(s.errorCorrected_m(), 0.02);
    const auto rows = summaryRows(s);
    auto find = [&](const std::string& label) {
        for (const SummaryRow& r : rows)
            if (r.label == label) return r.value;
        return std::string("missing: ") + label;
    };
    EXPECT_EQ(find("True position (m)"), "(1.2500, 1.2850, -0.7500)");
    EXPECT_EQ(find("After correction: position (m)"), "(1.2500, 1.2850, -0.7500)");
    EXPECT_EQ(find("After correction: distance error (m)"), "0.0000");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", s.errorUncorrected_m());
    EXPECT_EQ(find("Before correction: distance error (m)"), buf);
    // Views name rows by id (the GUI translates them): every row has one, none repeats.
    std::set<std::string> ids;
    for (const SummaryRow& r : rows) EXPECT_TRUE(ids.insert(r.id).second) << r.id;
    EXPECT_TRUE(ids.count("true_position") && ids.count("after.distance_error") &&
                ids.count("before.position"));
}

// Moment perpendicular to the line of sight: G is singular (condition ~1e10), the closed form
// says so, and the fit to all twelve components still finds the target.
TEST(Positioning, DeadZoneIsFlaggedAndTheFitStillLocates) {
    SimulationOptions o = paperTable2Simulation(3, 0.0, 1);
    const Eigen::Vector3d r = o.target->position_m;
    o.target->moment_Am2 = 2.0 * r.cross(Eigen::Vector3d::UnitZ()).normalized();
    SimulationOptions bg = o;
    bg.target.reset();
    const SimulationResult with = simulate(o), without = simulate(bg);
    LocateInput in;
    in.target_nT = completeReadings(with.log);
    in.background_nT = completeReadings(without.log);
    LocateOptions opt;
    opt.correction = with.truth;
    opt.method = LocateMethod::Euler;
    const LocateResult euler = locate(in, opt);
    bool dead_zone = false;
    for (const Message& w : euler.warnings) {
        if (w.code != MessageCode::PosDeadZone) continue;
        dead_zone = true;  // and its English keeps the old words and number
        EXPECT_NE(renderEnglish(w).find("dead zone"), std::string::npos);
        if (euler.euler) {
            EXPECT_EQ(w.arg("condition")->number, euler.euler->condition_number);
        }
    }
    EXPECT_TRUE(dead_zone);
    opt.method = LocateMethod::Fit;
    const LocateResult fit = locate(in, opt);
    ASSERT_TRUE(fit.status.ok()) << fit.status.message;
    EXPECT_LT((fit.position_m - r).norm(), 0.01);
    EXPECT_LT((fit.moment_Am2 - o.target->moment_Am2).norm(), 0.01);
}

// Without a background log the planar array barely tells z from -z: at 0.05 nT the mirror
// minimum fits within the noise, and the result says so.
TEST(Positioning, NoBackgroundWithNoiseWarnsOfTheMirrorAmbiguity) {
    ArrayCorrection truth;
    const LocateInput in = withoutBackground(table2Input(8, 0.05, 500, &truth));
    LocateOptions o;
    o.correction = truth;
    const LocateResult r = locate(in, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    bool mirror = false;
    for (const Message& w : r.warnings)
        mirror =
            mirror || (w.code == MessageCode::PosZAmbiguous &&
                       renderEnglish(w).rfind("z sign ambiguous: the mirror position", 0) == 0);
    EXPECT_TRUE(mirror);
    // Either minimum is near the truth or its mirror image.
    Eigen::Vector3d image = paperTable2Target().position_m;
    image.z() = -image.z();
    const double e = std::min((r.position_m - paperTable2Target().position_m).norm(),
                              (r.position_m - image).norm());
    EXPECT_LT(e, 0.5);
}

// A log in which the array rotates (the paper's 360 orientations, with the Table 2 magnet) is
// refused with its reason, where the dipole fit would explain the turning Earth field as a
// target; the static Table 2 log (background, then the magnet) is located.
TEST(Positioning, RotatingArrayIsRefused) {
    SimulationOptions so = paperScenario();
    so.target = paperTable2Target();
    so.noise_nT = 0.05;
    const SimulationResult sim = simulate(so);
    LocateInput in;
    ASSERT_TRUE(makeLocateInput(sim.log, nullptr, &in).ok());
    LocateOptions o;
    o.correction = sim.truth;
    const LocateResult r = locate(in, o);
    EXPECT_EQ(r.status.code, StatusCode::NotIdentifiable);
    ASSERT_TRUE(r.status.detail.has_value());
    EXPECT_EQ(r.status.detail->code, MessageCode::PosArrayMoves);
    EXPECT_NE(r.status.message.find("the array moves in the target data"), std::string::npos)
        << r.status.message;

    ArrayCorrection truth;
    const LocateInput still = table2Input(200, 0.05, 4, &truth);
    o.correction = truth;
    const LocateResult ok = locate(still, o);
    EXPECT_TRUE(ok.status.ok()) << ok.status.message;
    EXPECT_LT((ok.position_m - paperTable2Target().position_m).norm(), 0.05);
}
