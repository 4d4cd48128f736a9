// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/data_preparation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <utility>
#include <vector>

#include "tensorcal/calibration.h"
#include "tensorcal/log_io.h"
#include "tensorcal/procedure.h"

namespace tensorcal {
namespace {

bool parseSeconds(std::string_view text, double* out) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    if (text.empty()) return false;
    if (text.front() == '+') text.remove_prefix(1);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
    return ec == std::errc() && end == text.data() + text.size() && std::isfinite(*out);
}

// 'text' in quotes. Appended piecewise: GCC 12 warns (-Wrestrict, falsely) on
// "'" + std::string(...).
std::string quoted(std::string_view text) {
    std::string q;
    q.reserve(text.size() + 2);
    q += '\'';
    q.append(text);
    q += '\'';
    return q;
}

std::string rangeText(const TimeRange& r) {
    return formatNumber(r.t0_s) + ":" + formatNumber(r.t1_s);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

int firstMeasured(const Sample& s) {
    for (int i = 0; i < kMaxSensors; ++i)
        if (s.measured(i)) return i;
    return -1;
}

}  // namespace

const char* toString(ExclusionReason r) {
    switch (r) {
        case ExclusionReason::Operator:
            return "operator";
        case ExclusionReason::Moving:
            return "moving";
        case ExclusionReason::Outlier:
            return "outlier";
    }
    return "operator";
}

bool parseExclusionReason(std::string_view text, ExclusionReason* out) {
    for (ExclusionReason r :
         {ExclusionReason::Operator, ExclusionReason::Moving, ExclusionReason::Outlier})
        if (text == toString(r)) {
            *out = r;
            return true;
        }
    return false;
}

bool parseTimeRange(std::string_view text, TimeRange* out, std::string* why) {
    const std::size_t colon = text.find(':');
    TimeRange r;
    if (colon == std::string_view::npos || !parseSeconds(text.substr(0, colon), &r.t0_s) ||
        !parseSeconds(text.substr(colon + 1), &r.t1_s)) {
        if (why) *why = quoted(text).append(" is not T0:T1 (two times in seconds)");
        return false;
    }
    if (r.t0_s > r.t1_s) {
        if (why) *why = quoted(text).append(": T0 must not be after T1");
        return false;
    }
    *out = r;
    return true;
}

std::vector<char> sampleMask(const Dataset& log, const DataPreparation& prep) {
    std::vector<char> keep(log.samples.size(), 1);
    for (std::size_t i = 0; i < log.samples.size(); ++i) {
        const double t = log.samples[i].t_s;
        if (prep.window && !prep.window->contains(t)) keep[i] = 0;
        for (const Exclusion& e : prep.exclusions)
            if (e.range.contains(t)) keep[i] = 0;
    }
    return keep;
}

namespace {

// Each sample of `order` held by a range: kept 0, counted by the first range of the list that
// holds it. A sweep over the samples in time order with the started ranges in a heap by list
// index, so 20 000 ranges over a million rows cost (n + m) log, not n m.
void markExcluded(const Dataset& log, std::vector<std::size_t> order,
                  std::vector<ExcludedRange>* ranges, std::vector<char>* keep) {
    if (ranges->empty()) return;
    const auto t = [&log](std::size_t i) { return log.samples[i].t_s; };
    std::erase_if(order, [&](std::size_t i) { return std::isnan(t(i)); });
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return t(a) < t(b); });
    std::vector<std::size_t> by_start(ranges->size());
    std::iota(by_start.begin(), by_start.end(), std::size_t(0));
    std::sort(by_start.begin(), by_start.end(), [&](std::size_t a, std::size_t b) {
        return (*ranges)[a].range.t0_s < (*ranges)[b].range.t0_s;
    });
    std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> started;
    std::size_t next = 0;
    for (std::size_t i : order) {
        while (next < by_start.size() && (*ranges)[by_start[next]].range.t0_s <= t(i))
            started.push(by_start[next++]);
        // A range ended before t ends before every later sample too: drop it for good.
        while (!started.empty() && !((*ranges)[started.top()].range.t1_s >= t(i))) started.pop();
        if (started.empty()) continue;
        (*keep)[i] = 0;
        ++(*ranges)[started.top()].samples;
    }
}

}  // namespace

PreparedLog prepareLog(const Dataset& log, const DataPreparation& prep) {
    PreparedLog out;
    PreparationSummary& s = out.summary;
    s.window = prep.window;
    s.samples_total = static_cast<std::int64_t>(log.samples.size());
    for (const Exclusion& e : prep.exclusions) s.exclusions.push_back({e.range, e.reason, 0});
    out.keep.assign(log.samples.size(), 1);
    std::vector<std::size_t> in_window;
    for (std::size_t i = 0; i < log.samples.size(); ++i) {
        if (prep.window && !prep.window->contains(log.samples[i].t_s)) {
            out.keep[i] = 0;
            ++s.window_removed;
        } else if (!s.exclusions.empty()) {
            in_window.push_back(i);
        }
    }
    markExcluded(log, in_window, &s.exclusions, &out.keep);
    // A copy of everything but the samples, then the kept rows with their extra cells.
    out.log = log;
    out.log.samples.clear();
    for (auto& column : out.log.extra_values) column.clear();
    for (std::size_t i = 0; i < log.samples.size(); ++i) {
        if (!out.keep[i]) continue;
        out.log.samples.push_back(log.samples[i]);
        for (std::size_t c = 0; c < log.extra_values.size(); ++c)
            out.log.extra_values[c].push_back(
                i < log.extra_values[c].size() ? log.extra_values[c][i] : std::string());
    }
    s.samples_kept = static_cast<std::int64_t>(out.log.samples.size());
    return out;
}

PreparedLog prepareLog(Dataset&& log, const DataPreparation& prep) {
    if (prep.window || !prep.exclusions.empty()) return prepareLog(std::as_const(log), prep);
    PreparedLog out;
    out.summary.samples_total = out.summary.samples_kept =
        static_cast<std::int64_t>(log.samples.size());
    out.keep.assign(log.samples.size(), 1);
    out.log = std::move(log);
    return out;
}

MovingDetection detectMoving(const Dataset& log, const MovingOptions& options) {
    MovingDetection d;
    // Noise from consecutive differences of the same sensor, per component.
    std::vector<double> diffs;
    diffs.reserve(3 * log.samples.size());
    for (std::size_t i = 1; i < log.samples.size(); ++i) {
        const int a = firstMeasured(log.samples[i - 1]), b = firstMeasured(log.samples[i]);
        if (a < 0 || a != b) continue;
        const Eigen::Vector3d step = log.samples[i].b_nT[static_cast<std::size_t>(b)] -
                                     log.samples[i - 1].b_nT[static_cast<std::size_t>(a)];
        for (int k = 0; k < 3; ++k) diffs.push_back(std::abs(step(k)));
    }
    std::vector<double> field;
    field.reserve(log.samples.size());
    for (const Sample& s : log.samples)
        if (const int ref = firstMeasured(s); ref >= 0)
            field.push_back(s.b_nT[static_cast<std::size_t>(ref)].norm());
    d.noise_nT = 1.4826 * median(std::move(diffs)) / std::sqrt(2.0);
    d.still_nT = std::max(options.still_sigmas * std::sqrt(3.0) * d.noise_nT, options.min_still_nT);
    const double cap = options.max_still_fraction * median(std::move(field));
    if (cap > 0.0) d.still_nT = std::min(d.still_nT, std::max(cap, options.min_still_nT));

    // The guide's hold detector: windows of min_static_s whose variance the noise explains
    // and whose RMS spread is below still_nT.
    SegmentOptions so;
    so.still_nT = d.still_nT;
    so.min_hold_s = options.min_static_s;
    so.noise_nT = d.noise_nT;  // 0 (noise-free): the detector's own estimate and floor
    ProcedureTracker tracker(so);
    tracker.add(log.samples);
    const std::vector<StaticSegment> segments = tracker.segments();
    d.static_segments = static_cast<int>(segments.size());
    if (segments.empty()) return d;  // all moving, or no time to tell: exclude nothing
    std::vector<char> still(log.samples.size(), 0);
    for (const StaticSegment& seg : segments)
        for (std::size_t i = seg.begin; i < seg.end && i < still.size(); ++i) still[i] = 1;
    // The detector opens a hold a sample late after an instant jump (the jump is in its first
    // window); a neighbour that reads the hold's mean within the noise is held too.
    const double radius2 = 25.9 * std::max(d.noise_nT, 1e-3) * std::max(d.noise_nT, 1e-3);
    auto matches = [&](std::size_t i, const StaticSegment& seg) {
        const int ref = firstMeasured(log.samples[i]);
        if (ref < 0) return false;
        const Eigen::Vector3d& mean = seg.mean_nT[static_cast<std::size_t>(ref)];
        return mean.allFinite() &&
               (log.samples[i].b_nT[static_cast<std::size_t>(ref)] - mean).squaredNorm() <= radius2;
    };
    for (const StaticSegment& seg : segments) {
        for (std::size_t i = seg.begin; i > 0 && !still[i - 1] && matches(i - 1, seg); --i)
            still[i - 1] = 1;
        for (std::size_t i = seg.end; i < still.size() && !still[i] && matches(i, seg); ++i)
            still[i] = 1;
    }
    for (std::size_t i = 0; i < still.size();) {
        if (still[i]) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < still.size() && !still[j + 1]) ++j;
        d.moving.push_back({{log.samples[i].t_s, log.samples[j].t_s}, ExclusionReason::Moving});
        i = j + 1;
    }
    return d;
}

std::vector<double> calibrationSampleTimes(const Dataset& log) {
    std::vector<double> times;
    const bool any_complete = std::any_of(log.samples.begin(), log.samples.end(),
                                          [&log](const Sample& s) { return log.allMeasured(s); });
    if (!any_complete && log.has_step) return times;  // two-pass: calibrationData pairs steps
    for (const Sample& s : log.samples)
        if (log.allMeasured(s)) times.push_back(s.t_s);
    return times;
}

std::vector<Exclusion> outlierExclusions(const std::vector<double>& times,
                                         const std::vector<int>& outliers) {
    std::vector<Exclusion> out;
    for (int i : outliers)
        if (i >= 0 && static_cast<std::size_t>(i) < times.size()) {
            const double t = times[static_cast<std::size_t>(i)];
            out.push_back({{t, t}, ExclusionReason::Outlier});
        }
    return out;
}

void setPreparationMetadata(Dataset& log, const DataPreparation& prep) {
    log.setMeta(kWindowMetaKey, prep.window ? rangeText(*prep.window) : std::string());
    std::string text;
    for (const Exclusion& e : prep.exclusions) {
        if (!text.empty()) text += ';';
        text += rangeText(e.range) + ":" + toString(e.reason);
    }
    log.setMeta(kExclusionsMetaKey, text);
}

bool preparationFromMetadata(const Dataset& log, DataPreparation* out, std::string* why) {
    DataPreparation p;
    if (const std::string* w = log.meta(kWindowMetaKey); w && !w->empty()) {
        TimeRange r;
        if (!parseTimeRange(*w, &r, why)) {
            if (why)
                *why = std::string("metadata ").append(kWindowMetaKey).append(": ").append(*why);
            return false;
        }
        p.window = r;
    }
    if (const std::string* x = log.meta(kExclusionsMetaKey); x && !x->empty()) {
        std::string_view rest = *x;
        while (!rest.empty()) {
            const std::size_t semi = rest.find(';');
            const std::string_view item = rest.substr(0, semi);
            rest = semi == std::string_view::npos ? std::string_view() : rest.substr(semi + 1);
            const std::size_t last = item.rfind(':');
            Exclusion e;
            std::string sub_why;
            if (last == std::string_view::npos ||
                !parseExclusionReason(item.substr(last + 1), &e.reason) ||
                !parseTimeRange(item.substr(0, last), &e.range, &sub_why)) {
                if (why)
                    *why = std::string("metadata ")
                               .append(kExclusionsMetaKey)
                               .append(": ")
                               .append(quoted(item))
                               .append(
                                   " is not T0:T1:REASON (REASON operator, moving or "
                                   "outlier)");
                return false;
            }
            p.exclusions.push_back(e);
        }
    }
    *out = p;
    return true;
}

std::vector<Message> preparationMessages(const PreparationSummary& s) {
    std::vector<Message> out;
    if (s.trivial()) return out;
    out.push_back(makeMessage(
        MessageCode::PrepSamplesUsed,
        {MessageArg::count("kept", s.samples_kept), MessageArg::count("n", s.samples_total)}));
    if (s.window)
        out.push_back(
            makeMessage(MessageCode::PrepWindow, {MessageArg::num("t0", s.window->t0_s, "s", 6),
                                                  MessageArg::num("t1", s.window->t1_s, "s", 6),
                                                  MessageArg::count("n", s.window_removed)}));
    if (s.moving_threshold_nT)
        out.push_back(makeMessage(MessageCode::PrepMovingThreshold,
                                  {MessageArg::num("still", *s.moving_threshold_nT, "nT", 3)}));
    std::int64_t outlier_ranges = 0, outlier_samples = 0;
    for (const ExcludedRange& e : s.exclusions) {
        if (e.reason == ExclusionReason::Outlier) {
            ++outlier_ranges;
            outlier_samples += e.samples;
            continue;
        }
        out.push_back(makeMessage(
            e.reason == ExclusionReason::Moving ? MessageCode::PrepExcludedMoving
                                                : MessageCode::PrepExcludedOperator,
            {MessageArg::num("t0", e.range.t0_s, "s", 6),
             MessageArg::num("t1", e.range.t1_s, "s", 6), MessageArg::count("n", e.samples)}));
    }
    if (outlier_ranges > 0)
        out.push_back(makeMessage(MessageCode::PrepExcludedOutliers,
                                  {MessageArg::count("n", outlier_samples)}));
    if (s.skipped_rows > 0) {
        std::string lines;
        for (std::int64_t l : s.skipped_lines) {
            if (!lines.empty()) lines += ", ";
            lines += std::to_string(l);
        }
        if (static_cast<std::int64_t>(s.skipped_lines.size()) < s.skipped_rows) lines += ", ...";
        out.push_back(
            makeMessage(MessageCode::PrepRowsSkipped,
                        {MessageArg::count("n", s.skipped_rows), MessageArg::str("lines", lines)}));
    }
    return out;
}

}  // namespace tensorcal
