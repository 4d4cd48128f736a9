// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Preparing data before calibrating: a time window, excluded time ranges (the operator's, the
// moving segments, the fit's outliers) and the sample mask they make. The calibration sees
// only the kept samples; the calibration file and the report record what was excluded and why.
// Times are the log's t (s). Ranges are closed: a sample with t0_s <= t <= t1_s is inside.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/message.h"

namespace tensorcal {

enum class ExclusionReason { Operator, Moving, Outlier };
const char* toString(ExclusionReason r);  // "operator", "moving", "outlier"
bool parseExclusionReason(std::string_view text, ExclusionReason* out);

struct TimeRange {
    double t0_s = 0.0, t1_s = 0.0;
    bool contains(double t_s) const { return t_s >= t0_s && t_s <= t1_s; }
    bool operator==(const TimeRange&) const = default;
};

struct Exclusion {
    TimeRange range;
    ExclusionReason reason = ExclusionReason::Operator;
    bool operator==(const Exclusion&) const = default;
};

struct DataPreparation {
    std::optional<TimeRange> window;  // set: only samples inside it are used
    std::vector<Exclusion> exclusions;
    bool empty() const { return !window && exclusions.empty(); }
    bool operator==(const DataPreparation&) const = default;
};

// "T0:T1" in seconds, both finite, T0 <= T1. False with `why` otherwise.
bool parseTimeRange(std::string_view text, TimeRange* out, std::string* why);

// One flag per sample of `log`: 1 kept (inside the window, in no exclusion), 0 excluded.
std::vector<char> sampleMask(const Dataset& log, const DataPreparation& prep);

// What the preparation did, as recorded in the calibration file ("preparation") and report.
struct ExcludedRange {
    TimeRange range;
    ExclusionReason reason = ExclusionReason::Operator;
    std::int64_t samples = 0;  // samples this range removed that the window and earlier kept
    bool operator==(const ExcludedRange&) const = default;
};
struct PreparationSummary {
    std::optional<TimeRange> window;
    std::int64_t window_removed = 0;  // samples outside the window
    std::vector<ExcludedRange> exclusions;
    std::int64_t samples_total = 0, samples_kept = 0;
    // Rows the log reader skipped (LogReadOptions::skip_bad_rows) and the first of their lines.
    std::int64_t skipped_rows = 0;
    std::vector<std::int64_t> skipped_lines;
    std::optional<double> moving_threshold_nT;  // when moving segments were detected
    // Nothing excluded, nothing skipped: the file then has "preparation": null.
    bool trivial() const {
        return !window && exclusions.empty() && skipped_rows == 0 && !moving_threshold_nT;
    }
    bool operator==(const PreparationSummary&) const = default;
};

struct PreparedLog {
    Dataset log;             // the kept samples (extra columns kept with their rows)
    std::vector<char> keep;  // the mask over the input's samples
    PreparationSummary summary;
};
PreparedLog prepareLog(const Dataset& log, const DataPreparation& prep);
// The same, taking the log: with no window and no exclusion its samples move into the result
// instead of being copied (a million rows are ~200 MB).
PreparedLog prepareLog(Dataset&& log, const DataPreparation& prep);

// Moving segments from the static-segment detector (ProcedureTracker, procedure.h). Its
// threshold comes from the noise: sigma = 1.4826 MAD / sqrt(2) of consecutive differences of
// the first measured sensor's components (robust to the few large steps of turning), and
// still_nT = max(still_sigmas * sqrt(3) * sigma, min_still_nT), at most max_still_fraction of
// the median |B| (in continuous rotation every difference is motion, so sigma says nothing:
// the cap, ~0.6 deg of turn, keeps turning from passing as still). A still run shorter than
// min_static_s is moving.
struct MovingOptions {
    double still_sigmas = 10.0;
    double min_still_nT = 1.0;  // quantisation floor: a noise-free simulation has sigma = 0
    double max_still_fraction = 0.01;
    double min_static_s = 1.0;
};
struct MovingDetection {
    double noise_nT = 0.0;  // sigma per component
    double still_nT = 0.0;  // the threshold used
    int static_segments = 0;
    // The moving stretches (no static segment found: none, nothing is excluded).
    std::vector<Exclusion> moving;
};
MovingDetection detectMoving(const Dataset& log, const MovingOptions& options = {});

// The time of each sample calibrationData(log) keeps, in its order (for mapping a result's
// outlier indices back to samples); empty for a two-pass log (its samples are pairs).
std::vector<double> calibrationSampleTimes(const Dataset& log);
// One point exclusion ("outlier") per outlier index into `times`.
std::vector<Exclusion> outlierExclusions(const std::vector<double>& times,
                                         const std::vector<int>& outliers);

// The session keeps its preparation in the log's metadata, so a saved session log carries
// it: `window=T0:T1` and `exclusions=T0:T1:reason;...` (shortest round-trip numbers).
inline constexpr const char* kWindowMetaKey = "window";
inline constexpr const char* kExclusionsMetaKey = "exclusions";
void setPreparationMetadata(Dataset& log, const DataPreparation& prep);
// False with `why` (naming the key) when a key is present but malformed.
bool preparationFromMetadata(const Dataset& log, DataPreparation* out, std::string* why);

// The summary in words: "used N of M samples: window ..., K ranges excluded (...)" and the
// skipped rows with their first lines. Empty for a trivial summary.
std::vector<Message> preparationMessages(const PreparationSummary& s);

}  // namespace tensorcal
