// SPDX-License-Identifier: GPL-3.0-or-later
// The guided procedure: plan, real-time simulation, segment detection, counts, coverage,
// the quick calibration's verdict and the guide's step logic, against simulator truth.
#include <gtest/gtest.h>

#include <random>

#include "tensorcal/procedure.h"

using namespace tensorcal;

namespace {

std::vector<Sample> stream(ProcedureSimulator& sim, double rate_Hz, double until_s = -1.0) {
    std::vector<Sample> out;
    const double end = until_s < 0.0 ? sim.duration_s() : until_s;
    for (std::size_t i = 0; static_cast<double>(i) / rate_Hz <= end; ++i)
        out.push_back(sim.sampleAt(static_cast<double>(i) / rate_Hz));
    return out;
}

SimulationOptions paperNoisy(double noise_nT) {
    SimulationOptions o = paperScenario();
    o.noise_nT = noise_nT;
    return o;
}

}  // namespace

TEST(ProcedurePlan, DefaultPlanHasSixTiltsOfTwelveHeadings) {
    const ProcedurePlan plan = turntablePlan();
    ASSERT_EQ(plan.steps.size(), 72u);
    EXPECT_EQ(plan.totalSteps(), 72);
    EXPECT_EQ(plan.steps[13].tilt_axis, 0);
    EXPECT_DOUBLE_EQ(plan.steps[13].tilt_deg, 30.0);
    EXPECT_DOUBLE_EQ(plan.steps[13].heading_deg, 30.0);
    EXPECT_EQ(plan.steps[48].tilt_axis, 1);
    const std::string first = stepInstruction(plan, 0);
    EXPECT_NE(first.find("Step 1 of 72"), std::string::npos) << first;
    EXPECT_NE(first.find("tilt the vertical axis to 0\u00b0 about x"), std::string::npos) << first;
    EXPECT_NE(first.find("hold 2 s"), std::string::npos) << first;
    // Word for word as before steps were messages.
    EXPECT_EQ(first,
              "Step 1 of 72: tilt the vertical axis to 0\u00b0 about x, turn the table to 0\u00b0, "
              "hold 2 s.");
    EXPECT_EQ(stepInstruction(plan, 1), "Step 2 of 72: turn the table to 30\u00b0, hold 2 s.");
    const Message step = stepMessage(plan, 1);
    EXPECT_EQ(step.code, MessageCode::GuideStep);
    ASSERT_EQ(step.arg("action")->parts.size(), 1u);
    EXPECT_EQ(step.arg("action")->parts[0].code, MessageCode::GuideTurn);
    // Within a tilt only the table turns: no tilt instruction.
    EXPECT_EQ(stepInstruction(plan, 1).find("tilt"), std::string::npos);
    PlanOptions two;
    two.two_pass = true;
    const ProcedurePlan p2 = turntablePlan(two);
    EXPECT_EQ(p2.totalSteps(), 144);
    EXPECT_NE(stepInstruction(p2, 72).find("Pass B (sensors at 2 & 4), step 1 of 72"),
              std::string::npos);
    // The same as data, for the GUI's own words.
    const StepDescription d = describeStep(p2, 84);
    EXPECT_EQ(d.pass, 'B');
    EXPECT_EQ(d.number, 13);
    EXPECT_EQ(d.of, 72);
    EXPECT_TRUE(d.new_tilt);  // step 13 of a pass starts the 30 deg tilt
    EXPECT_DOUBLE_EQ(d.step.tilt_deg, 30.0);
    EXPECT_DOUBLE_EQ(d.hold_s, 2.0);
    EXPECT_FALSE(describeStep(p2, 85).new_tilt);
    EXPECT_DOUBLE_EQ(describeStep(p2, 85).step.heading_deg, 30.0);
    EXPECT_EQ(describeStep(plan, 5).pass, 0);
    EXPECT_EQ(describeStep(ProcedurePlan{}, 0).of, 0);
    PlanOptions bad;
    bad.heading_step_deg = 0.0;
    std::string why;
    EXPECT_FALSE(bad.isValid(&why));
    EXPECT_FALSE(why.empty());
}

TEST(ProcedureSimulator, HoldsReproduceTheCoreSimulatorTurntable) {
    // The core simulator's turntable schedule visits the same 72 attitudes in the same order.
    SimulationOptions o = paperScenario();
    o.schedule = AttitudeSchedule::Turntable;
    o.orientations = 72;
    const SimulationResult truth = simulate(o);
    ProcedureSimulator sim(paperScenario(), turntablePlan());
    ASSERT_EQ(truth.log.samples.size(), 72u);
    const double period = sim.plan().hold_s + sim.plan().move_s;
    for (int k = 0; k < 72; ++k) {
        const Sample s = sim.sampleAt(k * period + 1.0);
        EXPECT_EQ(s.step, k);
        for (int i = 0; i < 4; ++i)
            EXPECT_LT((s.b_nT[i] - truth.log.samples[k].b_nT[i]).norm(), 1e-6) << k << " " << i;
    }
    // While moving there is no step, and the ideal sensor 1 still reads |B| = F.
    const Sample moving = sim.sampleAt(2.5);
    EXPECT_EQ(moving.step, -1);
    EXPECT_NEAR(moving.b_nT[0].norm(), 55000.0, 1e-6);
    // Table 1 correction maps sensor 3 onto sensor 1 in the uniform field.
    const ArrayCorrection c = paperTable1Correction();
    EXPECT_LT((c.sensors[2].apply(moving.b_nT[2]) - moving.b_nT[0]).norm(), 1e-6);
    EXPECT_DOUBLE_EQ(sim.duration_s(), 72 * 3.0 - 1.0);
}

TEST(ProcedureTracker, FindsEveryHoldOfThePlan) {
    ProcedureSimulator sim(paperNoisy(0.3), turntablePlan());
    const std::vector<Sample> samples = stream(sim, 100.0);
    ProcedureTracker tracker;
    tracker.add(samples);
    const std::vector<StaticSegment> segs = tracker.segments();
    ASSERT_EQ(segs.size(), 72u);
    std::array<int, 3> axes{};
    for (std::size_t k = 0; k < segs.size(); ++k) {
        EXPECT_TRUE(segs[k].new_orientation) << k;
        const std::size_t mid = (segs[k].begin + segs[k].end) / 2;
        EXPECT_EQ(samples[mid].step, static_cast<int>(k));
        // Held 2 s; the detector may take in a few samples of the braking.
        EXPECT_GT(segs[k].duration_s(), 1.9) << k;
        EXPECT_LT(segs[k].duration_s(), 2.3) << k;
        if (segs[k].axis >= 0) ++axes[static_cast<std::size_t>(segs[k].axis)];
        // Within a tilt only the table turns, about the array's z.
        if (k % 12 != 0) {
            EXPECT_EQ(segs[k].axis, 2) << k;
        }
    }
    EXPECT_EQ(segs[0].axis, -1);
    EXPECT_EQ(axes[0] + axes[1] + axes[2], 71);
    // 66 table turns about z; the 5 tilt changes (tilt and turn at once) go to any axis.
    EXPECT_GE(axes[2], 66);
    EXPECT_LE(axes[2], 71);
    // Chunking does not change the result.
    ProcedureTracker chunked;
    for (std::size_t i = 0; i < samples.size(); i += 7)
        chunked.add(std::span(samples).subspan(i, std::min<std::size_t>(7, samples.size() - i)));
    const auto segs2 = chunked.segments();
    ASSERT_EQ(segs2.size(), segs.size());
    for (std::size_t k = 0; k < segs.size(); ++k) {
        EXPECT_EQ(segs2[k].begin, segs[k].begin);
        EXPECT_EQ(segs2[k].end, segs[k].end);
    }
}

TEST(ProcedureTracker, RepeatedOrientationIsNotCountedTwice) {
    ProcedurePlan plan;
    plan.steps = {{0, 0.0, 0.0}, {0, 0.0, 90.0}, {0, 0.0, 0.0}};
    ProcedureSimulator sim(paperNoisy(0.0), plan);
    ProcedureTracker tracker;
    tracker.add(stream(sim, 50.0));
    const auto segs = tracker.segments();
    ASSERT_EQ(segs.size(), 3u);
    EXPECT_TRUE(segs[1].new_orientation);
    EXPECT_EQ(segs[1].axis, 2);
    EXPECT_FALSE(segs[2].new_orientation);
}

TEST(Coverage, CellsHaveEqualSolidAngle) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<Eigen::Vector3d> dirs(144000);
    for (auto& d : dirs) d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const CoverageMap map = coverageMap(dirs, 12, 6);
    ASSERT_EQ(map.counts.size(), 72u);
    for (int n : map.counts) EXPECT_NEAR(n, 2000, 200);  // ~4.5 sigma
    EXPECT_EQ(map.covered(), 72);
    EXPECT_EQ(CoverageMap::cellOf({0, 0, 1}, 12, 6), 5 * 12 + 6);  // top row, atan2(0, 0) = 0
    EXPECT_EQ(CoverageMap::cellOf({1, 0, 0}, 12, 6), 3 * 12 + 6);
    EXPECT_EQ(CoverageMap::cellOf({-1, -1e-9, -0.01}, 12, 6), 2 * 12 + 0);
    EXPECT_DOUBLE_EQ(coverageMap({}).fraction(), 0.0);
}

TEST(ProcedureAssessment, TableTurnsAloneAreNotEnoughTheFullPlanIs) {
    ProcedureSimulator sim(paperNoisy(0.3), turntablePlan());
    const std::vector<Sample> samples = stream(sim, 50.0);
    ProcedureTracker tracker;
    ProcedureOptions options;
    // The first tilt only, to the end of its 12th hold: turns about z, field directions on one
    // cone (the move to the next tilt turns about x, which the swept samples would see).
    const auto z_end = static_cast<std::size_t>((12 * 3.0 - 1.0) * 50.0);
    tracker.add(std::span(samples).first(z_end));
    const ProcedureAssessment z_only = assessProcedure(tracker, options);
    EXPECT_EQ(z_only.held, 12);
    EXPECT_EQ(z_only.orientations, z_only.held + z_only.swept);
    EXPECT_TRUE(z_only.calibrated);
    EXPECT_FALSE(z_only.identifiable);
    EXPECT_FALSE(z_only.enough);
    EXPECT_EQ(z_only.min_orientations, 12);
    EXPECT_NE(renderEnglish(z_only.verdict).find("not identifiable"), std::string::npos)
        << renderEnglish(z_only.verdict);
    EXPECT_EQ(z_only.verdict.code, MessageCode::GuideNotEnough);
    EXPECT_EQ(renderEnglish(z_only.verdict)
                  .rfind("Not enough data yet: the quick calibration is "
                         "not identifiable yet (turn about another axis)",
                         0),
              0u);

    tracker.add(std::span(samples).subspan(z_end));
    const ProcedureAssessment full = assessProcedure(tracker, options);
    EXPECT_EQ(full.held, 72);
    EXPECT_GT(full.swept, 0);  // the turns between the holds
    EXPECT_TRUE(full.identifiable) << renderEnglish(full.verdict);
    EXPECT_TRUE(full.enough) << renderEnglish(full.verdict);
    EXPECT_NE(renderEnglish(full.verdict).find("Enough data"), std::string::npos);
    // Paper Table 1 errors: C_T of order 1e3 nT/m raw (paper: 1000-2500), ~noise after.
    EXPECT_GT(full.ct_before_max, 1000.0);
    EXPECT_LT(full.ct_before_max, 5000.0);
    // On the holds: 0.3 nT noise averaged over a 2 s hold at 50 Hz, ~0.6 nT/m typical, max
    // below 2. With the swept samples (one noisy reading each, ~2 nT/m per gradient entry)
    // the max is that of several hundred single readings.
    const ProcedureAssessment held = assessProcedure(tracker.segments(), options);
    EXPECT_EQ(held.orientations, 72);
    EXPECT_LT(held.ct_after_max, 2.0);
    EXPECT_LT(full.ct_after_max, 20.0);
    EXPECT_GT(full.coverage.fraction(), options.min_coverage);
    EXPECT_GE(full.per_axis[2], 66);
}

TEST(GuideState, FollowsTheOperatorThroughTheSteps) {
    const ProcedurePlan plan = turntablePlan();
    ProcedureSimulator sim(paperNoisy(0.3), plan);
    ProcedureTracker tracker;
    std::size_t i = 0;
    auto until = [&](double t_s) {
        std::vector<Sample> chunk;
        for (; static_cast<double>(i) / 100.0 <= t_s; ++i)
            chunk.push_back(sim.sampleAt(static_cast<double>(i) / 100.0));
        tracker.add(chunk);
        return guideState(plan, tracker);
    };
    GuideState g = until(0.2);  // still, but not for a window's 0.3 s yet
    EXPECT_EQ(g.step, 0);
    EXPECT_NE(renderEnglish(g.instruction).find("Step 1 of 72"), std::string::npos)
        << renderEnglish(g.instruction);
    g = until(1.5);  // counted, still holding
    EXPECT_EQ(g.step, 1);
    EXPECT_TRUE(g.holding);
    EXPECT_TRUE(g.hold_countdown);
    EXPECT_NE(renderEnglish(g.instruction).find("Hold still"), std::string::npos)
        << renderEnglish(g.instruction);
    EXPECT_NE(renderEnglish(g.instruction).find("Step 2 of 72"), std::string::npos)
        << renderEnglish(g.instruction);
    g = until(2.5);  // moving to step 2
    EXPECT_EQ(g.step, 1);
    EXPECT_FALSE(g.holding);
    EXPECT_FALSE(g.hold_countdown);
    EXPECT_EQ(renderEnglish(g.instruction).find("Hold still"), std::string::npos)
        << renderEnglish(g.instruction);
    g = until(3.0 * 36 + 1.5);  // holding step 37
    EXPECT_EQ(g.step, 37);
    g = until(sim.duration_s());
    EXPECT_EQ(g.step, 72);
    EXPECT_TRUE(g.finished);
    EXPECT_NE(renderEnglish(g.instruction).find("All 72 steps recorded"), std::string::npos);
}

TEST(GuideState, TwoPassRigPairsMatchedSteps) {
    PlanOptions po;
    po.two_pass = true;
    const ProcedurePlan plan = turntablePlan(po);
    ProcedureSimulator sim(paperNoisy(0.3), plan);
    const std::vector<Sample> samples = stream(sim, 50.0);
    ASSERT_EQ(samples.front().pass, 'A');
    EXPECT_TRUE(samples.front().measured(0) && samples.front().measured(2));
    EXPECT_FALSE(samples.front().measured(1));
    ProcedureTracker tracker;
    const std::size_t pass_a_end = static_cast<std::size_t>((72 * 3.0 - 0.5) * 50.0);
    tracker.add(std::span(samples).first(pass_a_end));
    GuideState g = guideState(plan, tracker);
    EXPECT_EQ(g.step, 72);
    EXPECT_TRUE(g.change_sensors);
    EXPECT_NE(renderEnglish(g.instruction).find("Move the sensors to positions 2 & 4"),
              std::string::npos)
        << renderEnglish(g.instruction);
    ProcedureOptions options;
    options.two_pass = true;
    ProcedureAssessment a = assessProcedure(tracker.segments(), options);
    EXPECT_EQ(a.pass_a, 72);
    EXPECT_EQ(a.orientations, 0);
    EXPECT_FALSE(a.enough);
    tracker.add(std::span(samples).subspan(pass_a_end));
    g = guideState(plan, tracker);
    EXPECT_TRUE(g.finished);
    a = assessProcedure(tracker.segments(), options);
    EXPECT_EQ(a.pass_b, 72);
    EXPECT_EQ(a.orientations, 72);
    EXPECT_TRUE(a.enough) << renderEnglish(a.verdict);
    EXPECT_LT(a.ct_after_max, 2.0);  // noise-limited, as in the one-pass case
}

// An operator who only turns the array about its x axis, holding every 30 deg through a full
// turn: of the default plan, only the four x tilts at heading 0 (x 0, 30, 60, 90 deg) are
// these attitudes (the simulator's truth); the other eight holds are off the plan. The plan
// directions nearest to the off-plan holds are 5.1 deg away for the paper scenario's field
// (worked out from stepAttitude and earthField_nT by hand), beyond the 3 deg tolerance.
TEST(GuideState, TurnsAboutXOnlyTickOnlyTheXSteps) {
    ProcedurePlan x_only;
    for (int k = 0; k < 12; ++k) x_only.steps.push_back({0, 30.0 * k, 0.0});
    ProcedureSimulator sim(paperNoisy(0.3), x_only);
    ProcedureTracker tracker;
    tracker.add(stream(sim, 100.0));
    ASSERT_EQ(tracker.segments().size(), 12u);
    const ProcedurePlan plan = turntablePlan();
    const GuideState g = guideState(plan, tracker);
    std::vector<int> ticked;
    for (int k = 0; k < plan.totalSteps(); ++k)
        if (g.done[static_cast<std::size_t>(k)]) ticked.push_back(k);
    EXPECT_EQ(ticked, (std::vector<int>{0, 12, 24, 36}));
    EXPECT_EQ(g.recorded, 4);
    EXPECT_EQ(g.extra, 8);
    EXPECT_FALSE(g.finished);
    // Next: the first step after the latest one matched (x 90 deg, heading 0) not recorded.
    EXPECT_EQ(g.step, 37);
    EXPECT_EQ(renderEnglish(g.instruction).find("All 72"), std::string::npos);
}

// The same turns logged with attitudes: the logged attitude decides, so a plan whose site
// field differs from the first hold's guess still ticks the right steps.
TEST(GuideState, LoggedAttitudesMatchTheStepsAttitudes) {
    ProcedurePlan x_only;
    for (int k = 0; k < 4; ++k) x_only.steps.push_back({0, 30.0 * k, 0.0});
    ProcedureSimulator sim(paperNoisy(0.3), x_only);
    std::vector<Sample> samples = stream(sim, 100.0);
    // Start the log at the second attitude: by direction alone the first hold would be taken
    // as step 1; the logged attitudes say it is x 30 deg.
    samples.erase(samples.begin(), samples.begin() + 300);
    for (Sample& s : samples) {
        const Eigen::Quaterniond q = sim.attitudeAt(s.t_s);
        s.q = {q.w(), q.x(), q.y(), q.z()};
    }
    ProcedureTracker tracker;
    tracker.add(samples);
    ASSERT_EQ(tracker.segments().size(), 3u);
    EXPECT_TRUE(tracker.segments()[0].has_attitude);
    const GuideState g = guideState(turntablePlan(), tracker);
    std::vector<int> ticked;
    for (int k = 0; k < 72; ++k)
        if (g.done[static_cast<std::size_t>(k)]) ticked.push_back(k);
    EXPECT_EQ(ticked, (std::vector<int>{12, 24, 36}));
    EXPECT_EQ(g.extra, 0);
}

// A plan file states its tolerance; a hold 4 deg off a step matches at 5 deg, not at 3 (the
// table 4 deg past 30 deg turns the field 4 sin(85 deg) = 3.98 deg: the paper scenario's
// field is 85 deg from the turn's axis, z).
TEST(GuideState, TheToleranceIsThePlans) {
    ProcedurePlan off;
    off.steps = {{0, 0.0, 0.0}, {0, 0.0, 34.0}};
    ProcedureSimulator sim(paperNoisy(0.3), off);
    ProcedureTracker tracker;
    tracker.add(stream(sim, 100.0));
    ProcedurePlan plan;
    plan.steps = {{0, 0.0, 0.0}, {0, 0.0, 30.0}};
    EXPECT_EQ(guideState(plan, tracker).recorded, 1);
    EXPECT_EQ(guideState(plan, tracker).extra, 1);
    ASSERT_TRUE(parsePlan("tolerance_deg 5\nstep x 0 0\nstep x 0 30\n", "p", &plan).ok());
    EXPECT_DOUBLE_EQ(plan.tolerance_deg, 5.0);
    EXPECT_EQ(guideState(plan, tracker).recorded, 2);
    EXPECT_TRUE(guideState(plan, tracker).finished);
}
