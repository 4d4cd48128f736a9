// SPDX-License-Identifier: GPL-3.0-or-later
// Orientation counts, coverage, the "enough data" verdict and where the operator is in the
// plan (the segments themselves: segment_detector.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tensorcal/procedure.h"

namespace tensorcal {
namespace {
// A fraction as a whole percentage ("%.0f"; the text puts the " %").
MessageArg percent(const char* name, double fraction) {
    return MessageArg::fixed(name, 100.0 * fraction, "%", 0);
}
}  // namespace

int CoverageMap::cellOf(const Eigen::Vector3d& d, int columns, int rows) {
    const double az = std::atan2(d.y(), d.x());  // -pi .. pi
    const double z = std::clamp(d.z() / std::max(d.norm(), 1e-300), -1.0, 1.0);
    const int c = std::clamp(static_cast<int>(std::floor((az + M_PI) / (2.0 * M_PI) * columns)), 0,
                             columns - 1);
    const int r = std::clamp(static_cast<int>(std::floor((z + 1.0) / 2.0 * rows)), 0, rows - 1);
    return r * columns + c;
}

int CoverageMap::covered() const {
    return static_cast<int>(
        std::count_if(counts.begin(), counts.end(), [](int n) { return n > 0; }));
}

double CoverageMap::fraction() const {
    return counts.empty() ? 0.0
                          : static_cast<double>(covered()) / static_cast<double>(counts.size());
}

CoverageMap coverageMap(std::span<const Eigen::Vector3d> directions, int columns, int rows) {
    CoverageMap map;
    map.columns = std::max(1, columns);
    map.rows = std::max(1, rows);
    map.counts.assign(static_cast<std::size_t>(map.columns * map.rows), 0);
    for (const Eigen::Vector3d& d : directions) {
        if (!(d.norm() > 0.0)) continue;
        ++map.counts[static_cast<std::size_t>(CoverageMap::cellOf(d, map.columns, map.rows))];
    }
    return map;
}

ProcedureAssessment assessProcedure(const std::vector<StaticSegment>& segments,
                                    const ProcedureOptions& options,
                                    std::span<const SweptSample> swept) {
    ProcedureAssessment a;
    a.data.geometry = options.geometry;
    const int sensors = std::min(options.geometry.sensorCount(), kMaxSensors);
    auto complete = [&](const Readings& r) {
        for (int i = 0; i < sensors; ++i)
            if (std::isnan(r[static_cast<std::size_t>(i)].x())) return false;
        return true;
    };
    std::vector<const StaticSegment*> pass_a, pass_b;
    std::vector<Eigen::Vector3d> directions;
    for (const StaticSegment& s : segments) {
        if (!s.new_orientation) continue;
        if (s.axis >= 0) ++a.per_axis[static_cast<std::size_t>(s.axis)];
        directions.push_back(s.direction);
        if (options.two_pass) {
            if (s.pass == 'A') pass_a.push_back(&s);
            if (s.pass == 'B') pass_b.push_back(&s);
        } else if (s.pass == 0) {
            pass_a.push_back(&s);
        }
    }
    if (options.two_pass) {
        a.pass_a = static_cast<int>(pass_a.size());
        a.pass_b = static_cast<int>(pass_b.size());
        // Steps are matched in order: the k-th orientation of pass B repeats pass A's k-th.
        // Swept samples cannot be paired so: a two-pass rig counts its holds only.
        const std::size_t pairs = std::min(pass_a.size(), pass_b.size());
        for (std::size_t k = 0; k < pairs; ++k) {
            Readings r = pass_a[k]->mean_nT;
            r[1] = pass_b[k]->mean_nT[1];
            r[3] = pass_b[k]->mean_nT[3];
            a.data.measured_nT.push_back(r);
        }
        a.held = static_cast<int>(a.data.measured_nT.size());
    } else {
        for (const StaticSegment* s : pass_a)
            if (complete(s->mean_nT)) a.data.measured_nT.push_back(s->mean_nT);
        a.pass_a = static_cast<int>(pass_a.size());
        a.held = static_cast<int>(a.data.measured_nT.size());
        for (const SweptSample& w : swept) {
            if (w.pass != 0 || !complete(w.b_nT)) continue;
            if (w.axis >= 0) ++a.per_axis[static_cast<std::size_t>(w.axis)];
            if (!w.new_orientation) continue;  // new for its axis only (turns crossing)
            directions.push_back(w.direction);
            a.data.measured_nT.push_back(w.b_nT);
            ++a.swept;
        }
    }
    a.coverage = coverageMap(directions);
    a.orientations = static_cast<int>(a.data.measured_nT.size());

    // One minimum, said once: the quick calibration's own is the floor of the options'.
    a.min_orientations = std::max(options.min_orientations, kQuickCalibrationOrientations);
    a.min_coverage = options.min_coverage;
    std::vector<Message> missing;
    if (a.orientations >= kQuickCalibrationOrientations && options.geometry.hasTensor()) {
        CalibrationOptions co;
        co.model = ModelKind::Paper;
        co.objective = Objective::Components;
        co.pipeline = Pipeline::Linear;
        co.uniform_field = true;
        co.threads = 1;
        const CalibrationResult r = calibrate(a.data, co);
        a.calibrated = true;
        a.identifiable = r.status.ok() && r.identifiable;
        a.condition_number = r.condition_number;
        a.ct_before_max = r.ct_before.max;
        a.ct_after_max = r.ct_after.max;
        if (!a.identifiable) missing.push_back(makeMessage(MessageCode::GuideQuickNotIdentifiable));
    }
    if (a.orientations < a.min_orientations)
        missing.push_back(makeMessage(MessageCode::GuideOrientationsNeeded,
                                      {MessageArg::count("n", a.orientations),
                                       MessageArg::count("min", a.min_orientations)}));
    if (a.coverage.fraction() < options.min_coverage)
        missing.push_back(makeMessage(
            MessageCode::GuideCoverageNeeded,
            {percent("coverage", a.coverage.fraction()), percent("min", options.min_coverage)}));
    a.enough = missing.empty();
    if (a.enough && !options.geometry.hasTensor())  // no quick calibration: nothing to quote
        a.verdict = makeMessage(
            MessageCode::GuideEnoughOneSensor,
            {MessageArg::count("n", a.orientations), percent("coverage", a.coverage.fraction())});
    else if (a.enough)
        a.verdict = makeMessage(
            MessageCode::GuideEnough,
            {MessageArg::count("n", a.orientations), percent("coverage", a.coverage.fraction()),
             MessageArg::fixed("ct_before", a.ct_before_max, "nT/m", 0),
             MessageArg::fixed("ct_after", a.ct_after_max, "nT/m", 2)});
    else
        a.verdict = makeMessage(MessageCode::GuideNotEnough,
                                {MessageArg::nested("missing", std::move(missing))});
    return a;
}

ProcedureAssessment assessProcedure(const ProcedureTracker& tracker,
                                    const ProcedureOptions& options) {
    const std::vector<SweptSample> swept = tracker.swept();
    return assessProcedure(tracker.segments(), options, swept);
}

namespace {
// The segments of a repeated rotation: those from first_sample on, each new when its field
// direction is not within same_orientation_deg of an earlier one of the same rotation and pass.
std::vector<StaticSegment> rotationSegments(std::vector<StaticSegment> all,
                                            std::size_t first_sample, double same_deg) {
    const double cos_same = std::cos(same_deg * M_PI / 180.0);
    std::vector<StaticSegment> mine;
    for (StaticSegment& s : all) {
        if (s.begin < first_sample) continue;
        s.new_orientation = true;
        for (const StaticSegment& m : mine)
            if (m.pass == s.pass && m.direction.dot(s.direction) > cos_same) {
                s.new_orientation = false;
                break;
            }
        mine.push_back(s);
    }
    return mine;
}

void temperatureNote(const ProcedureTracker& tracker, const GuideRotation& rot, GuideState* g) {
    g->has_temperature = std::isfinite(tracker.tempLow_C()) && std::isfinite(tracker.tempHigh_C());
    if (!g->has_temperature) return;
    g->temp_low_C = tracker.tempLow_C();
    g->temp_high_C = tracker.tempHigh_C();
    g->temp_span_C = g->temp_high_C - g->temp_low_C;
    // The site fit's own test (site_gradient.cpp): span >= min_temp_span_C.
    g->temp_span_enough = g->temp_span_C >= rot.min_temp_span_C;
    g->temperature = makeMessage(
        g->temp_span_enough ? MessageCode::GuideTempSpan : MessageCode::GuideTempSpanTooSmall,
        {MessageArg::num("span_C", g->temp_span_C, "degC"),
         MessageArg::num("low_C", g->temp_low_C, "degC"),
         MessageArg::num("high_C", g->temp_high_C, "degC"),
         MessageArg::num("min_C", rot.min_temp_span_C, "degC")});
}
}  // namespace

GuideState guideState(const ProcedurePlan& plan, const ProcedureTracker& tracker,
                      const GuideRotation& rotation) {
    GuideState g;
    g.rotation = std::max(1, rotation.rotation);
    temperatureNote(tracker, rotation, &g);
    const int n = static_cast<int>(plan.steps.size());
    const std::vector<StaticSegment> segs =
        g.rotation > 1 ? rotationSegments(tracker.segments(), rotation.first_sample,
                                          tracker.options().same_orientation_deg)
                       : tracker.segments();
    // A step counts only when a hold matched its attitude (matchPlan), not for coming next.
    const PlanMatch match = matchPlan(plan, segs);
    g.done = match.done;
    g.recorded = match.recorded;
    g.extra = match.extra;
    int count_a = 0, count_b = 0;
    for (int k = 0; k < plan.totalSteps(); ++k)
        if (match.done[static_cast<std::size_t>(k)]) ++(k < n ? count_a : count_b);
    // The next step: the first not recorded after the latest matched, else the first.
    g.step = plan.totalSteps();
    for (int j = 0; j < plan.totalSteps() && g.step == plan.totalSteps(); ++j) {
        const int k = (match.last + 1 + j) % plan.totalSteps();
        if (!match.done[static_cast<std::size_t>(k)]) g.step = k;
    }
    const bool current = !segs.empty() && segs.back().end == tracker.sampleCount();
    g.held_s = tracker.runSeconds();
    g.holding = current && segs.back().new_orientation && match.step_of_segment.back() >= 0;
    g.off_plan = current && match.current_extra;
    g.hold_countdown = g.holding && g.held_s < plan.hold_s;
    g.change_sensors = plan.two_pass && count_a >= n && count_b == 0 && !g.holding;
    g.finished = g.recorded >= plan.totalSteps();
    g.offer_repeat = g.finished && g.rotation == 1 && g.has_temperature && n > 0;
    if (n == 0) {
        g.instruction = makeMessage(MessageCode::GuideNoSteps);
        return g;
    }
    Message next;
    if (g.finished) {
        next =
            makeMessage(MessageCode::GuideAllRecorded, {MessageArg::count("n", plan.totalSteps())});
    } else {
        next = makeMessage(MessageCode::GuideNext,
                           {MessageArg::nested("step", {stepMessage(plan, g.step)})});
        if (g.change_sensors)
            next = makeMessage(MessageCode::GuideChangeSensors,
                               {MessageArg::nested("next", {std::move(next)})});
    }
    if (g.off_plan)  // the operator holds an attitude the plan does not have
        next = makeMessage(MessageCode::GuideOffPlan,
                           {MessageArg::num("tolerance", plan.tolerance_deg, "deg", 6),
                            MessageArg::nested("next", {std::move(next)})});
    if (g.hold_countdown)  // "Hold still: 1.2 of 3 s. " leads
        next = makeMessage(MessageCode::GuideHoldStill,
                           {MessageArg::fixed("held", g.held_s, "s", 1),
                            MessageArg::fixed("hold", plan.hold_s, "s", 0),
                            MessageArg::nested("next", {std::move(next)})});
    if (g.rotation > 1)  // "Rotation 2 (at another temperature): ..."
        next = makeMessage(MessageCode::GuideRotationRepeat,
                           {MessageArg::count("rotation", g.rotation),
                            MessageArg::nested("next", {std::move(next)})});
    g.instruction = std::move(next);
    return g;
}

}  // namespace tensorcal
