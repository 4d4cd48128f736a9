// SPDX-License-Identifier: GPL-3.0-or-later
// The guide's second rotation at another temperature, against the simulator's
// truth: an operator follows the turntable plan at 20 degC, then repeats it at 30 degC while
// the offsets of sensors 3 and 4 drift by 1-3 nT/degC. The guide offers the repeat after the
// first rotation, counts the repeat's steps afresh and reports the span against the site fit's
// threshold; the temperature term fitted on both rotations recovers the drift. One rotation
// that spans 0.5 degC is reported too small by the guide and not identifiable by the fit.
#include <gtest/gtest.h>

#include "tensorcal/procedure.h"
#include "tensorcal/site_gradient.h"

using namespace tensorcal;

namespace {

constexpr double kRate_Hz = 10.0;

SimulationOptions driftScenario() {
    SimulationOptions o = paperScenario();
    o.noise_nT = 0.1;
    o.seed = 21;
    o.temp_drift_nT_per_C = {
        Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {1.3, -2.1, 2.8}, {-1.7, 2.4, -1.1}};
    return o;
}

ProcedurePlan shortPlan() {
    PlanOptions p;
    p.tilts_x_deg = {0.0, 45.0, 90.0};
    p.tilts_y_deg = {45.0};
    p.heading_step_deg = 60.0;  // 4 tilts x 6 headings = 24 steps
    p.hold_s = 1.0;
    p.move_s = 0.5;
    return turntablePlan(p);
}

// One rotation of the plan from t0_s on; temp(t) the array's temperature at time t within it.
template <class Temp>
void rotate(ProcedureSimulator& sim, double t0_s, Temp temp, double ref_C,
            std::vector<Sample>* out) {
    for (std::size_t i = 0; double(i) / kRate_Hz <= sim.duration_s(); ++i) {
        const double t = double(i) / kRate_Hz;
        sim.setTemperature(temp(t), ref_C);
        Sample s = sim.sampleAt(t);
        s.t_s += t0_s;
        out->push_back(s);
    }
}

Dataset logOf(const ProcedureSimulator& sim, std::vector<Sample> samples) {
    Dataset log;
    log.geometry = sim.geometry();
    log.has_step = true;
    log.has_temp = true;
    log.append(samples);
    return log;
}

CalibrationResult fitTemperature(const Dataset& log) {
    SiteFitOptions site;
    site.temperature = TemperatureModel::Offset;
    site.attitude = AttitudeSource::None;
    SiteData data;
    const Status st = siteData(log, "guided.csv", site, &data);
    EXPECT_TRUE(st.ok()) << st.message;
    return calibrateSite(data, CalibrationOptions{}, site);
}

}  // namespace

TEST(GuideTemperature, SecondRotationAtAnotherTemperatureRecoversTheDrift) {
    const SimulationOptions o = driftScenario();
    const ProcedurePlan plan = shortPlan();
    ProcedureSimulator sim(o, plan);
    const double ref_C = 25.0;
    std::vector<Sample> first, second;
    rotate(
        sim, 0.0, [](double) { return 20.0; }, ref_C, &first);

    ProcedureTracker tracker;
    tracker.add(first);
    GuideState g = guideState(plan, tracker);
    EXPECT_TRUE(g.finished);
    EXPECT_EQ(g.rotation, 1);
    EXPECT_TRUE(g.offer_repeat);  // the rotation is done and the log has temperatures
    ASSERT_TRUE(g.has_temperature);
    EXPECT_DOUBLE_EQ(g.temp_span_C, 0.0);
    EXPECT_FALSE(g.temp_span_enough);
    EXPECT_EQ(g.temperature.code, MessageCode::GuideTempSpanTooSmall);
    EXPECT_NE(renderEnglish(g.temperature).find("Repeat the rotation at another temperature"),
              std::string::npos)
        << renderEnglish(g.temperature);

    // The operator repeats the rotation at 30 degC: the guide starts again at step 1.
    GuideRotation repeat;
    repeat.rotation = 2;
    repeat.first_sample = tracker.sampleCount();
    g = guideState(plan, tracker, repeat);
    EXPECT_EQ(g.step, 0);
    EXPECT_FALSE(g.finished);
    EXPECT_FALSE(g.offer_repeat);
    const std::string text = renderEnglish(g.instruction);
    EXPECT_NE(text.find("Rotation 2, at another temperature: Next: Step 1 of 24"),
              std::string::npos)
        << text;
    rotate(
        sim, first.back().t_s + 60.0, [](double) { return 30.0; }, ref_C, &second);
    const std::size_t half = second.size() / 2;
    tracker.add(std::span(second).first(half));
    g = guideState(plan, tracker, repeat);
    EXPECT_GT(g.step, 5);
    EXPECT_LT(g.step, 20);
    tracker.add(std::span(second).subspan(half));
    g = guideState(plan, tracker, repeat);
    EXPECT_TRUE(g.finished);
    EXPECT_EQ(g.step, plan.totalSteps());
    EXPECT_DOUBLE_EQ(g.temp_span_C, 10.0);
    EXPECT_TRUE(g.temp_span_enough);
    EXPECT_EQ(g.temperature.code, MessageCode::GuideTempSpan);

    // Both rotations in one log: the temperature term recovers the drift (truth: -P D).
    std::vector<Sample> all = first;
    all.insert(all.end(), second.begin(), second.end());
    const CalibrationResult r = fitTemperature(logOf(sim, all));
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_TRUE(r.temperature && r.temperature->identifiable);
    EXPECT_NEAR(r.temperature->ref_C, 25.0, 0.1);
    for (int s = 2; s < 4; ++s) {
        const auto u = std::size_t(s);
        const Eigen::Vector3d truth = -sim.truth().sensors[u].P * o.temp_drift_nT_per_C[u];
        const Eigen::Vector3d err = r.temperature->Q_temp_nT_per_C[u] - truth;
        EXPECT_LT(err.cwiseAbs().maxCoeff(), 0.05)
            << "sensor " << s + 1 << ": " << r.temperature->Q_temp_nT_per_C[u].transpose() << " vs "
            << truth.transpose();
    }
    // Without the term, the same log's offsets are biased by the drift: the test can fail.
    SiteFitOptions none;
    SiteData plain;
    ASSERT_TRUE(siteData(logOf(sim, all), "guided.csv", none, &plain).ok());
    const CalibrationResult without = calibrate(plain.base, CalibrationOptions{});
    EXPECT_GT(without.ct_after.rms, 3.0 * r.ct_after.rms);
}

TEST(GuideTemperature, HalfADegreeInOneRotationIsTooLittle) {
    const SimulationOptions o = driftScenario();
    const ProcedurePlan plan = shortPlan();
    ProcedureSimulator sim(o, plan);
    const double duration = sim.duration_s();
    std::vector<Sample> samples;
    rotate(
        sim, 0.0, [duration](double t) { return 25.0 + 0.5 * t / duration; }, 25.25, &samples);
    ProcedureTracker tracker;
    tracker.add(samples);
    const GuideState g = guideState(plan, tracker);
    EXPECT_TRUE(g.finished);
    EXPECT_TRUE(g.offer_repeat);
    EXPECT_NEAR(g.temp_span_C, 0.5, 0.01);
    EXPECT_FALSE(g.temp_span_enough);
    EXPECT_EQ(g.temperature.code, MessageCode::GuideTempSpanTooSmall);

    const CalibrationResult r = fitTemperature(logOf(sim, samples));
    EXPECT_EQ(r.status.code, StatusCode::NotIdentifiable);
    ASSERT_TRUE(r.temperature);
    EXPECT_FALSE(r.temperature->identifiable);
    EXPECT_NEAR(r.temperature->span_C, 0.5, 0.01);
}

TEST(GuideTemperature, NoTemperatureNoOffer) {
    const ProcedurePlan plan = shortPlan();
    ProcedureSimulator sim(driftScenario(), plan);
    std::vector<Sample> samples;
    for (std::size_t i = 0; double(i) / kRate_Hz <= sim.duration_s(); ++i)
        samples.push_back(sim.sampleAt(double(i) / kRate_Hz));
    ProcedureTracker tracker;
    tracker.add(samples);
    const GuideState g = guideState(plan, tracker);
    EXPECT_TRUE(g.finished);
    EXPECT_FALSE(g.has_temperature);
    EXPECT_FALSE(g.offer_repeat);  // a repeat could not tell the drift without temperatures
}
