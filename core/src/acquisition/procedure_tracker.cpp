// SPDX-License-Identifier: GPL-3.0-or-later
// Static/moving segments, orientation counts, coverage and the "enough data" verdict.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tensorcal/procedure.h"

namespace tensorcal {
namespace {
constexpr double kDeg = M_PI / 180.0;

int firstMeasured(const Sample& s) {
    for (int i = 0; i < kMaxSensors; ++i)
        if (s.measured(i)) return i;
    return -1;
}

// A fraction as a whole percentage ("%.0f"; the text puts the " %").
MessageArg percent(const char* name, double fraction) {
    return MessageArg::fixed(name, 100.0 * fraction, "%", 0);
}
}  // namespace

bool SegmentOptions::isValid(std::string* why) const {
    if (!(still_nT > 0.0) || !(min_static_s >= 0.0) || !(same_orientation_deg >= 0.0)) {
        if (why) *why = "still_nT must be > 0, min_static_s and same_orientation_deg >= 0";
        return false;
    }
    return true;
}

ProcedureTracker::ProcedureTracker(SegmentOptions options) : options_(options) {}

void ProcedureTracker::reset() {
    done_.clear();
    count_ = 0;
    run_samples_ = 0;
    anchor_sensor_ = -1;
}

double ProcedureTracker::runSeconds() const {
    return run_samples_ == 0 ? 0.0 : run_t1_ - run_t0_;
}

void ProcedureTracker::add(std::span<const Sample> samples) {
    for (const Sample& s : samples) {
        const int ref = firstMeasured(s);
        if (ref < 0) {  // nothing measured: cannot be still or moving, only counted
            ++count_;
            continue;
        }
        const Eigen::Vector3d& b = s.b_nT[static_cast<std::size_t>(ref)];
        // A change of the measured sensor set (the next pass) also ends a run.
        if (run_samples_ > 0 && (ref != anchor_sensor_ || (b - anchor_).norm() > options_.still_nT))
            closeRun();
        if (run_samples_ == 0) {
            run_begin_ = count_;
            run_t0_ = s.t_s;
            anchor_ = b;
            anchor_sensor_ = ref;
            sum_.fill(Eigen::Vector3d::Zero());
            n_.fill(0);
        }
        for (int i = 0; i < kMaxSensors; ++i) {
            if (!s.measured(i)) continue;
            sum_[static_cast<std::size_t>(i)] += s.b_nT[static_cast<std::size_t>(i)];
            ++n_[static_cast<std::size_t>(i)];
        }
        run_t1_ = s.t_s;
        ++run_samples_;
        ++count_;
    }
}

void ProcedureTracker::closeRun() {
    if (run_samples_ > 0 && runSeconds() >= options_.min_static_s) {
        StaticSegment s = makeSegment();
        classify(s, done_);
        done_.push_back(s);
    }
    run_samples_ = 0;
}

StaticSegment ProcedureTracker::makeSegment() const {
    StaticSegment s;
    s.begin = run_begin_;
    s.end = run_begin_ + run_samples_;
    s.t_begin_s = run_t0_;
    s.t_end_s = run_t1_;
    Eigen::Vector3d sum_dir = Eigen::Vector3d::Zero();
    bool measured[kMaxSensors] = {};
    for (int i = 0; i < kMaxSensors; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (n_[k] == 0) {
            s.mean_nT[k].setConstant(kNotMeasured);
            continue;
        }
        measured[i] = true;
        s.mean_nT[k] = sum_[k] / static_cast<double>(n_[k]);
        sum_dir += s.mean_nT[k];
    }
    if (measured[0] && measured[2] && !measured[1] && !measured[3]) s.pass = 'A';
    if (measured[1] && measured[3] && !measured[0] && !measured[2]) s.pass = 'B';
    if (sum_dir.norm() > 0.0) s.direction = sum_dir.normalized();
    return s;
}

void ProcedureTracker::classify(StaticSegment& s, const std::vector<StaticSegment>& before) const {
    const double same = std::cos(options_.same_orientation_deg * kDeg);
    const StaticSegment* previous = nullptr;
    for (const StaticSegment& b : before) {
        if (b.pass != s.pass || !b.new_orientation) continue;
        if (b.direction.dot(s.direction) >= same) s.new_orientation = false;
        previous = &b;
    }
    if (!s.new_orientation || !previous) return;
    // A turn about array axis k leaves the field's k component unchanged: the axis is the
    // one along which the direction changed least.
    const Eigen::Vector3d change = s.direction - previous->direction;
    if (change.norm() < 1e-9) return;
    change.cwiseAbs().minCoeff(&s.axis);
}

std::vector<StaticSegment> ProcedureTracker::segments() const {
    std::vector<StaticSegment> out = done_;
    if (run_samples_ > 0 && runSeconds() >= options_.min_static_s) {
        StaticSegment s = makeSegment();
        classify(s, done_);
        out.push_back(s);
    }
    return out;
}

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
                                    const ProcedureOptions& options) {
    ProcedureAssessment a;
    a.data.geometry = options.geometry;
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
    a.coverage = coverageMap(directions);
    const int sensors = std::min(options.geometry.sensorCount(), kMaxSensors);
    if (options.two_pass) {
        a.pass_a = static_cast<int>(pass_a.size());
        a.pass_b = static_cast<int>(pass_b.size());
        // Steps are matched in order: the k-th orientation of pass B repeats pass A's k-th.
        const std::size_t pairs = std::min(pass_a.size(), pass_b.size());
        for (std::size_t k = 0; k < pairs; ++k) {
            Readings r = pass_a[k]->mean_nT;
            r[1] = pass_b[k]->mean_nT[1];
            r[3] = pass_b[k]->mean_nT[3];
            a.data.measured_nT.push_back(r);
        }
    } else {
        for (const StaticSegment* s : pass_a) {
            bool complete = true;
            for (int i = 0; i < sensors; ++i)
                complete = complete && !std::isnan(s->mean_nT[static_cast<std::size_t>(i)].x());
            if (complete) a.data.measured_nT.push_back(s->mean_nT);
        }
        a.pass_a = static_cast<int>(pass_a.size());
    }
    a.orientations = static_cast<int>(a.data.measured_nT.size());

    a.min_orientations = options.min_orientations;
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
    } else {
        missing.push_back(makeMessage(MessageCode::GuideQuickNeeds,
                                      {MessageArg::count("n", kQuickCalibrationOrientations)}));
    }
    if (a.orientations < options.min_orientations)
        missing.push_back(makeMessage(MessageCode::GuideOrientationsNeeded,
                                      {MessageArg::count("min", options.min_orientations),
                                       MessageArg::count("n", a.orientations)}));
    if (a.coverage.fraction() < options.min_coverage)
        missing.push_back(makeMessage(
            MessageCode::GuideCoverageNeeded,
            {percent("coverage", a.coverage.fraction()), percent("min", options.min_coverage)}));
    a.enough = missing.empty();
    if (a.enough)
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

GuideState guideState(const ProcedurePlan& plan, const ProcedureTracker& tracker) {
    GuideState g;
    const int n = static_cast<int>(plan.steps.size());
    int count_a = 0, count_b = 0;
    bool current_new = false;
    const std::vector<StaticSegment> segs = tracker.segments();
    for (const StaticSegment& s : segs) {
        if (!s.new_orientation) continue;
        if (plan.two_pass ? s.pass == 'A' : s.pass == 0) ++count_a;
        if (plan.two_pass && s.pass == 'B') ++count_b;
    }
    if (!segs.empty() && segs.back().end == tracker.sampleCount())
        current_new = segs.back().new_orientation;
    g.step = std::min(count_a, n) + (plan.two_pass ? std::min(count_b, n) : 0);
    g.held_s = tracker.runSeconds();
    g.holding = current_new;
    g.hold_countdown = g.holding && g.held_s < plan.hold_s;
    g.change_sensors = plan.two_pass && count_a >= n && count_b == 0 && !g.holding;
    g.finished = g.step >= plan.totalSteps();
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
    if (g.hold_countdown)  // "Hold still: 1.2 of 3 s. " leads
        next = makeMessage(MessageCode::GuideHoldStill,
                           {MessageArg::fixed("held", g.held_s, "s", 1),
                            MessageArg::fixed("hold", plan.hold_s, "s", 0),
                            MessageArg::nested("next", {std::move(next)})});
    g.instruction = std::move(next);
    return g;
}

}  // namespace tensorcal
