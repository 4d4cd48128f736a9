// SPDX-License-Identifier: GPL-3.0-or-later
// Holds found from the data at several rates and step lengths (the noise and the rate are the
// detector's own estimates), and orientations counted on continuous rotation and on the
// paper's simulated log, against the simulator's known truth.
#include <gtest/gtest.h>

#include <cmath>

#include "tensorcal/procedure.h"

using namespace tensorcal;

namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<Sample> stream(ProcedureSimulator& sim, double rate_Hz) {
    std::vector<Sample> out;
    for (std::size_t i = 0; static_cast<double>(i) / rate_Hz <= sim.duration_s(); ++i)
        out.push_back(sim.sampleAt(static_cast<double>(i) / rate_Hz));
    return out;
}

Eigen::Vector3d directionOf(const Sample& s) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) sum += s.b_nT[static_cast<std::size_t>(i)];
    return sum.normalized();
}

// The oracle: greedy over every sample, brute force, a direction at least `deg` from all
// kept ones is new.
int distinctDirections(const std::vector<Sample>& samples, double deg) {
    std::vector<Eigen::Vector3d> kept;
    for (const Sample& s : samples) {
        const Eigen::Vector3d d = directionOf(s);
        bool is_new = true;
        for (const Eigen::Vector3d& k : kept) is_new = is_new && k.dot(d) < std::cos(deg * kDeg);
        if (is_new) kept.push_back(d);
    }
    return static_cast<int>(kept.size());
}

// The angle between successive field directions when the array turns by `step` about `axis`:
// the field sweeps a cone of half-angle alpha about the axis, chord 2 sin(alpha) sin(step/2).
double coneStep_deg(int axis, double step_deg) {
    const SimulationOptions o = paperScenario();
    const Eigen::Vector3d e =
        earthField_nT(o.F_nT, o.inclination_deg, o.declination_deg).normalized();
    const double sin_alpha = std::sqrt(1.0 - e(axis) * e(axis));
    return 2.0 * std::asin(sin_alpha * std::sin(0.5 * step_deg * kDeg)) / kDeg;
}

struct Case {
    double rate_Hz, hold_s, move_s, noise_nT;
};

}  // namespace

// The emulator steps (0.5 s) and the default plan's 2 s, at 10 to 200 Hz: every step
// of the plan is one hold at its own attitude, with the noise and rate the simulator used.
TEST(SegmentDetector, FindsEveryHoldAtSeveralRatesAndStepLengths) {
    const Case cases[] = {{10.0, 0.5, 0.5, 0.3}, {50.0, 0.5, 0.5, 0.3},  {200.0, 0.5, 0.5, 0.3},
                          {10.0, 2.0, 1.0, 0.3}, {100.0, 2.0, 1.0, 5.0}, {25.0, 1.0, 0.4, 0.0}};
    for (const Case& c : cases) {
        SCOPED_TRACE(testing::Message() << c.rate_Hz << " Hz, hold " << c.hold_s << " s, noise "
                                        << c.noise_nT << " nT");
        PlanOptions po;
        po.hold_s = c.hold_s;
        po.move_s = c.move_s;
        SimulationOptions so = paperScenario();
        so.noise_nT = c.noise_nT;
        ProcedureSimulator sim(so, turntablePlan(po));
        const std::vector<Sample> samples = stream(sim, c.rate_Hz);
        ProcedureTracker tracker;
        tracker.add(samples);
        EXPECT_NEAR(tracker.rate_Hz(), c.rate_Hz, 1e-6 * c.rate_Hz);
        // The window: 0.3 s of samples, at least 4.
        EXPECT_EQ(tracker.windowSamples(),
                  std::max(4, static_cast<int>(std::ceil(0.3 * c.rate_Hz - 1e-9))));
        if (c.noise_nT > 0.0) {  // the still windows' mean variance: within 10 %
            EXPECT_NEAR(tracker.noise_nT(), c.noise_nT, 0.10 * c.noise_nT);
        } else {
            EXPECT_DOUBLE_EQ(tracker.noise_nT(), SegmentOptions{}.noise_floor_nT);
        }
        const std::vector<StaticSegment> segs = tracker.segments();
        ASSERT_EQ(segs.size(), 72u);
        SimulationOptions quiet = so;  // the same array without noise: where it truly was
        quiet.noise_nT = 0.0;
        ProcedureSimulator truth(quiet, turntablePlan(po));
        for (std::size_t k = 0; k < segs.size(); ++k) {
            EXPECT_TRUE(segs[k].new_orientation) << k;
            const std::size_t mid = (segs[k].begin + segs[k].end) / 2;
            EXPECT_EQ(samples[mid].step, static_cast<int>(k)) << k;
            // The whole hold but at most one sample ...
            EXPECT_GE(segs[k].duration_s(), c.hold_s - 1.0 / c.rate_Hz - 1e-9) << k;
            // ... and nothing the noise could not hide: the braking's last samples at most, no
            // further than the detector's 5.1 sigma bound plus 3 sigma of their own noise.
            const Eigen::Vector3d held = truth.sampleAt(samples[mid].t_s).b_nT[0];
            for (const std::size_t i : {segs[k].begin, segs[k].end - 1})
                EXPECT_LE((truth.sampleAt(samples[i].t_s).b_nT[0] - held).norm(),
                          8.0 * c.noise_nT + 1e-6)
                    << k << " " << i;
        }
        ProcedureOptions options;
        const ProcedureAssessment a = assessProcedure(tracker, options);
        EXPECT_EQ(a.held, 72);
        EXPECT_TRUE(a.enough) << renderEnglish(a.verdict);
    }
}

// The paper's simulated log (360 orientations, 3 deg apart about x, y, then z, one sample
// each, no hold at all): no hold, and the orientations counted from the moving data.
TEST(SegmentDetector, PaperLogCountsItsOrientationsFromTheMovingData) {
    const SimulationResult paper = simulate(paperScenario());
    const std::vector<Sample>& samples = paper.log.samples;
    ASSERT_EQ(samples.size(), 360u);
    ProcedureTracker tracker;
    tracker.add(samples);
    EXPECT_TRUE(tracker.segments().empty());
    EXPECT_NEAR(tracker.rate_Hz(), 10.0, 1e-9);
    const ProcedureAssessment a = assessProcedure(tracker, ProcedureOptions{});
    EXPECT_EQ(a.held, 0);
    // Closed form: about x the field is 30 deg off the axis, so successive directions are
    // 1.52 deg apart and every other one is new (60); about y and z (2.6 and 3.0 deg) every
    // one is (120 each). The brute-force count agrees within the samples the window still
    // holds at the end (3) and the cones' crossings.
    EXPECT_NEAR(coneStep_deg(0, 3.0), 1.52, 0.01);
    EXPECT_GT(coneStep_deg(1, 3.0), 2.0);
    EXPECT_GT(coneStep_deg(2, 3.0), 2.0);
    const int oracle = distinctDirections(samples, 2.0);
    EXPECT_GE(oracle, 60 + 120 + 120 - 15);  // the three cones cross each other
    EXPECT_LE(oracle, 300);
    // The last samples are still in the detector's window (they might begin a hold).
    const auto decided = samples.size() - static_cast<std::size_t>(tracker.windowSamples() - 1);
    EXPECT_NEAR(a.swept, distinctDirections({samples.begin(), samples.begin() + decided}, 2.0), 1);
    EXPECT_EQ(a.orientations, a.swept);
    // Per axis, the schedule's own count: the orientations each turn reaches that its axis had
    // not reached before. About x every other step is new (1.52 deg < the 2 deg chord): 60,
    // the first orientation included; about y all 120; about z all 120 but the last samples
    // the window still holds. Where the turns cross an earlier one's cone the direction is
    // no new orientation (the total says so) but it is one for its axis. Where the turn
    // changes axis its first steps lie on both circles (the start is on all three): read as
    // the axis before (1 or 2 steps).
    const int held_back = tracker.windowSamples() - 1;
    EXPECT_NEAR(a.per_axis[0], 60, 1);
    EXPECT_NEAR(a.per_axis[1], 120, 1);
    EXPECT_NEAR(a.per_axis[2], 120 - held_back, 2);
    EXPECT_GE(a.per_axis[0] + a.per_axis[1] + a.per_axis[2], a.swept);
    // Rank 24 of 24, as the calibration of the whole log: enough, and said with its count.
    EXPECT_TRUE(a.identifiable);
    EXPECT_TRUE(a.enough) << renderEnglish(a.verdict);
    EXPECT_GT(a.coverage.fraction(), 0.2);
    EXPECT_LT(a.ct_after_max, 1e-6);  // noise-free: the linear fit is exact
    EXPECT_EQ(renderEnglish(a.verdict).rfind(
                  "Enough data: " + std::to_string(a.orientations) + " orientations", 0),
              0u)
        << renderEnglish(a.verdict);
}

// A turntable turning without ever stopping (30 deg/s at 100 Hz, noisy): no hold, every
// orientation swept, and the guide's verdict reached.
TEST(SegmentDetector, ContinuousRotationIsCountedAndEnough) {
    SimulationOptions so = paperScenario();
    so.orientations = 3600;  // 0.3 deg steps
    so.sample_rate_Hz = 100.0;
    so.noise_nT = 0.3;
    const SimulationResult sim = simulate(so);
    ProcedureTracker tracker;
    for (std::size_t i = 0; i < sim.log.samples.size(); i += 37)  // as a stream arrives
        tracker.add(std::span(sim.log.samples)
                        .subspan(i, std::min<std::size_t>(37, sim.log.samples.size() - i)));
    EXPECT_TRUE(tracker.segments().empty());
    EXPECT_TRUE(tracker.moving());
    const ProcedureAssessment a = assessProcedure(tracker, ProcedureOptions{});
    const auto& all = sim.log.samples;
    const auto decided = all.size() - static_cast<std::size_t>(tracker.windowSamples() - 1);
    EXPECT_NEAR(a.swept, distinctDirections({all.begin(), all.begin() + decided}, 2.0), 1);
    EXPECT_GT(a.swept, 300);
    EXPECT_TRUE(a.enough) << renderEnglish(a.verdict);
    // One noisy sample per orientation: C_T after is at the single-sample noise floor,
    // 0.3 nT over 0.2 m is ~2 nT/m per gradient entry; far below the ~1e3 before.
    EXPECT_GT(a.ct_before_max, 1000.0);
    EXPECT_LT(a.ct_after_max, 20.0);
}

// Turning about z only, never stopping: swept orientations, but the verdict says what is
// missing, and the counts are said once ("3 of 12 orientations recorded").
TEST(SegmentDetector, CountsAreWordedOnce) {
    SimulationOptions so = paperScenario();
    so.schedule = AttitudeSchedule::ZOnly;
    so.orientations = 360;
    const SimulationResult z = simulate(so);
    ProcedureTracker tracker;
    tracker.add(std::span(z.log.samples).first(10));
    ProcedureAssessment a = assessProcedure(tracker, ProcedureOptions{});
    ASSERT_GT(a.orientations, 0);
    ASSERT_LT(a.orientations, kQuickCalibrationOrientations);
    const std::string few = renderEnglish(a.verdict);
    EXPECT_EQ(few.rfind("Not enough data yet: " + std::to_string(a.orientations) +
                            " of 12 orientations recorded; coverage ",
                        0),
              0u)
        << few;
    EXPECT_EQ(few.find("at least"), std::string::npos) << few;
    tracker.add(std::span(z.log.samples).subspan(10));
    a = assessProcedure(tracker, ProcedureOptions{});
    EXPECT_GT(a.orientations, 100);
    EXPECT_FALSE(a.identifiable);
    EXPECT_EQ(a.verdict.code, MessageCode::GuideNotEnough);
    EXPECT_EQ(renderEnglish(a.verdict).find("orientations recorded"), std::string::npos)
        << renderEnglish(a.verdict);
    EXPECT_NE(renderEnglish(a.verdict).find("not identifiable"), std::string::npos);
}

TEST(SegmentDetector, OptionsAreChecked) {
    std::string why;
    EXPECT_TRUE(SegmentOptions{}.isValid(&why));
    SegmentOptions bad;
    bad.min_hold_samples = 1;
    EXPECT_FALSE(bad.isValid(&why));
    EXPECT_FALSE(why.empty());
    // A known noise replaces the estimate.
    SegmentOptions known;
    known.noise_nT = 1.5;
    EXPECT_DOUBLE_EQ(ProcedureTracker(known).noise_nT(), 1.5);
}
