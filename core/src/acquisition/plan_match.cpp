// SPDX-License-Identifier: GPL-3.0-or-later
// Which plan step each hold recorded: a step is ticked only when a hold's attitude matches it
// (procedure.h, matchPlan), never merely because a hold came next.
#include <algorithm>
#include <cmath>
#include <limits>

#include "tensorcal/procedure.h"

namespace tensorcal {
namespace {
constexpr double kDeg = M_PI / 180.0;

// The held mean field direction at the first measured sensor (sensor 1 in one pass and pass A).
Eigen::Vector3d heldDirection(const StaticSegment& s) {
    for (const Eigen::Vector3d& m : s.mean_nT)
        if (!std::isnan(m.x()) && m.norm() > 0.0) return m.normalized();
    return s.direction;
}

double angleBetween_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg;
}

double angleBetween_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return a.angularDistance(b) / kDeg;
}

struct Matcher {
    const ProcedurePlan& plan;
    int n = 0, total = 0;
    std::vector<Eigen::Quaterniond> attitude;  // per global step, array -> world
    bool field_known = false;
    Eigen::Vector3d field_world = Eigen::Vector3d::UnitX();  // the site field's direction

    explicit Matcher(const ProcedurePlan& p)
        : plan(p), n(static_cast<int>(p.steps.size())), total(p.totalSteps()) {
        for (int k = 0; k < total; ++k)
            attitude.push_back(stepAttitude(p.steps[static_cast<std::size_t>(k % n)]));
    }
    // The first hold fixes the site field: by its logged attitude, or as the pass's first step.
    void fixField(const StaticSegment& s, int first) {
        if (field_known) return;
        const Eigen::Quaterniond q = s.has_attitude ? s.attitude : attitude[first];
        field_world = q * heldDirection(s);
        field_known = true;
    }
    double angle_deg(const StaticSegment& s, int k) const {
        if (s.has_attitude) return angleBetween_deg(s.attitude, attitude[k]);
        const Eigen::Vector3d expected = attitude[k].conjugate() * field_world;
        return angleBetween_deg(heldDirection(s), expected);
    }
};
}  // namespace

PlanMatch matchPlan(const ProcedurePlan& plan, const std::vector<StaticSegment>& segments) {
    PlanMatch m;
    m.step_of_segment.assign(segments.size(), -1);
    Matcher match(plan);
    m.done.assign(static_cast<std::size_t>(match.total), 0);
    if (match.n == 0) return m;
    const double tol = plan.tolerance_deg;
    int last_a = -1, last_b = -1;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const StaticSegment& s = segments[i];
        if (!s.new_orientation) continue;
        const bool pass_b = plan.two_pass && s.pass == 'B';
        if (plan.two_pass ? s.pass == 0 : s.pass != 0) continue;  // not the rig's passes
        const int first = pass_b ? match.n : 0;
        match.fixField(s, first);
        int& last = pass_b ? last_b : last_a;
        // The plan's next step not yet recorded wins within the tolerance, else the nearest
        // step not yet recorded; a hold near recorded steps only repeats them.
        const int start = last < 0 ? first : last + 1;
        int next = -1;
        for (int j = 0; j < match.n && next < 0; ++j) {
            const int k = first + (start - first + j) % match.n;
            if (!m.done[static_cast<std::size_t>(k)]) next = k;
        }
        int chosen = next >= 0 && match.angle_deg(s, next) <= tol ? next : -1;
        const bool took_next = chosen >= 0;
        bool near_done = false;
        double best = std::numeric_limits<double>::infinity();
        for (int k = first; k < first + match.n && !took_next; ++k) {
            const double a = match.angle_deg(s, k);
            if (a > tol) continue;
            if (m.done[static_cast<std::size_t>(k)]) {
                near_done = true;
            } else if (a < best) {
                best = a;
                chosen = k;
            }
        }
        const bool is_last = i + 1 == segments.size();
        if (chosen >= 0) {
            m.done[static_cast<std::size_t>(chosen)] = 1;
            m.step_of_segment[i] = chosen;
            ++m.recorded;
            last = chosen;
            m.last = chosen;
        } else if (!near_done) {
            ++m.extra;
            if (is_last) m.current_extra = true;
        }
    }
    return m;
}

}  // namespace tensorcal
