// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Calibration file, JSON v1: {"format": "tensorcal-calibration", "version": 1, ...}.
// Written from a CalibrationResult plus provenance; read back into a CalibrationFile whose
// `correction` is ready for applyCorrection(). See docs/formats.md "Calibration file".
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tensorcal/calibration.h"
#include "tensorcal/data_preparation.h"
#include "tensorcal/geometry.h"
#include "tensorcal/model.h"
#include "tensorcal/status.h"

namespace tensorcal {

inline constexpr int kCalibrationFileVersion = 1;

// Limits of what a calibration file may hold (docs/formats.md). A real file is a few kB, with
// a handful of warnings and stages; P is near the identity, Q well under 1e6 nT (the
// Earth's field is ~5e4 nT).
inline constexpr std::size_t kMaxCalibrationFileBytes = std::size_t(16) << 20;
inline constexpr std::size_t kMaxCalibrationWarnings = 1000;
inline constexpr std::size_t kMaxCalibrationStages = 1000;
inline constexpr double kMinCorrectionDet = 0.5, kMaxCorrectionDet = 2.0;  // det P
inline constexpr double kMaxCorrectionCondition = 10.0;                    // of P (2-norm)
inline constexpr double kMaxCorrectionOffset_nT = 1e6;                     // |Q|
inline constexpr double kMaxCorrectionEntry = 100.0;                       // |P_ij|
// A fit the data cannot determine: its undetermined directions may be anything, bounded only
// so that every reading the log reader accepts (|b| <= 1e9 nT) stays finite through it.
inline constexpr double kMaxUndeterminedEntry = 1e100;  // |P_ij| and |Q| (nT)

// Temperature coefficients (README "Limits"): a fluxgate's offset drifts well under 1 nT/degC
// and its scale ~1e-5/degC; beyond these no sensor drifts (P_temp = identity per degC would
// double the field every degree).
inline constexpr double kMaxTempOffsetDrift_nT_per_C = 1e3;  // |Q_temp|
inline constexpr double kMaxTempScaleDrift_per_C = 1e-2;     // |P_temp_ij|

// Who recorded the log, where, with what and when: the session log's metadata (keys
// operator, site, instrument, array_serials, notes, acquisition_start_utc,
// acquisition_end_utc, software_version), carried into the calibration file's "session".
struct SessionInfo {
    std::string operator_name, site, instrument, array_serials, notes;
    std::string acquisition_start_utc, acquisition_end_utc;  // ISO 8601 UTC, as logged
    std::string software_version;                            // of the software that logged it
    bool empty() const;
    bool operator==(const SessionInfo&) const = default;
};
// The log metadata keys, in the order the fields above are declared.
inline constexpr const char* kSessionKeys[] = {"operator",
                                               "site",
                                               "instrument",
                                               "array_serials",
                                               "notes",
                                               "acquisition_start_utc",
                                               "acquisition_end_utc",
                                               "software_version"};
SessionInfo sessionInfoOf(const Dataset& log);
// The field for kSessionKeys[k] (k in 0..7).
std::string& sessionField(SessionInfo& s, int k);
const std::string& sessionField(const SessionInfo& s, int k);

// Where a calibration came from. Empty strings are filled in by the writer:
// log_sha256 from log_path (when the file exists), software_version from versionString(),
// created_utc with the current time (ISO 8601, "2026-12-14T03:42:07Z").
struct CalibrationProvenance {
    std::string log_path;
    std::string log_sha256;
    std::string software_version;
    std::string created_utc;
    std::optional<std::uint64_t> seed;  // unset = CalibrationResult::seed
    ArrayGeometry geometry = crossGeometry();
    // What was excluded before calibrating (data_preparation.h); unset or trivial = nothing.
    std::optional<PreparationSummary> preparation;
    SessionInfo session;  // sessionInfoOf(the log); empty: no "session" in the file
};

// Everything a calibration file holds, as values.
struct CalibrationFile {
    int version = kCalibrationFileVersion;
    ArrayGeometry geometry = crossGeometry();
    ArrayCorrection correction;            // one per sensor of the geometry
    ArrayCorrection correction_sd;         // standard deviations of P and Q entries (NaN = unknown)
    std::vector<PhysicalErrors> physical;  // decompose() of each sensor's correction
    ModelKind model = ModelKind::Paper;
    Objective objective = Objective::Components;
    Pipeline pipeline = Pipeline::Linear;
    // Messages as data: the file stores each one's code, arguments and English text ("verdict",
    // "warnings" and "pipeline_reason" keep the text alone for older readers); a file with text
    // only reads as Generic messages.
    std::optional<Message> pipeline_reason;
    std::uint64_t seed = 0;
    bool identifiable = true;
    std::vector<Message> verdict;  // clauses, joinEnglish()
    std::vector<Message> warnings;
    // Optional on read: a file without it is calibrated when identifiable, else not identifiable.
    CalibrationOutcome outcome = CalibrationOutcome::Calibrated;
    std::vector<StageSummary> stages;  // what ran, in order (the solver summary)
    std::optional<double> invariant_constant;
    std::optional<CtResidual> ct_residual;    // objective ct: the residual LM ran
    ResidualStats ct_before, ct_after;        // nT/m
    ResidualStats field_before, field_after;  // nT
    std::optional<FieldUsed> field;           // scalar and full: "field": {"source", "F_nT"}
    double final_cost = 0.0, noise_sigma = 0.0, condition_number = 0.0;
    int samples = 0;
    // Site terms (site_model.h), when the calibration estimated them. With a site gradient,
    // ct_after is C_T of the measured tensor minus the modelled site gradient.
    std::optional<SiteGradient> site_gradient;
    std::optional<TemperatureTerms> temperature;
    // "fit": the robust loss, its MAD scale (fit residual unit) and the outlier count.
    RobustLoss loss = RobustLoss::None;
    double robust_scale = 0.0;
    int outliers = 0;
    // "fit": {"balance": "cells" | "none"}: the attitude balance of the fit's weights (absent in
    // older files: none).
    Balance balance = Balance::None;
    std::optional<ValidationSummary> validation;
    // "preparation": the time window, the excluded ranges and why, the skipped rows.
    std::optional<PreparationSummary> preparation;
    // Provenance.
    std::string log_path, log_sha256, software_version, created_utc;
    SessionInfo session;  // "session": {"operator", ...}; absent in older files (empty)
};

struct CalibrationFileResult {
    Status status;
    CalibrationFile file;
    std::string sha256;  // readCalibrationFile: of the bytes read (hex)
};

// Physical sanity of a correction, whoever made it (the writers and the reader share it):
// P and Q finite always. An identifiable correction also has |P entries| <=
// kMaxCorrectionEntry, |Q| <= kMaxCorrectionOffset_nT, P not singular, det P in
// [kMinCorrectionDet, kMaxCorrectionDet] and cond P <= kMaxCorrectionCondition. A fit the
// data cannot determine is still written, marked "identifiable": false: its undetermined
// directions may be anything (singular, det P negative, entries of 137), bounded only by
// kMaxUndeterminedEntry so every reading the log reader accepts stays finite. BadInput naming
// the sensor ("sensors[2].P: ...").
Status validateCorrection(const ArrayCorrection& correction, bool identifiable = true);

// Physical sanity of temperature terms, in validateCorrection's style: temp_ref_C within the
// log reader's temperatures (kMinLogTemp_C..kMaxLogTemp_C), and for every estimated sensor
// Q_temp and P_temp finite, |Q_temp| <= kMaxTempOffsetDrift_nT_per_C and |P_temp entries| <=
// kMaxTempScaleDrift_per_C. Terms marked not identifiable need only be finite (they are never
// applied). BadInput naming the sensor ("sensors[2].P_temp_per_C: ..."). The reader applies
// it, and so every writer (which parses its text back).
Status validateTemperatureTerms(const TemperatureTerms& terms);

// The file's content for a result (fills provenance defaults, decomposes each sensor).
CalibrationFile makeCalibrationFile(const CalibrationResult& result,
                                    const CalibrationProvenance& info);
// A file holding known corrections (e.g. simulator truth for `simulate --truth`).
CalibrationFile makeTruthCalibrationFile(const ArrayCorrection& truth,
                                         const CalibrationProvenance& info);

std::string calibrationFileText(const CalibrationFile& file);  // pretty JSON, '\n' at end

// Both write atomically (writeFileAtomically in log_io.h), and refuse (BadInput, nothing
// written) a correction validateCorrection() refuses and any text parseCalibrationFile()
// refuses: the reader's own rules, so every file written reads back. A
// log path that is not UTF-8 is kept losslessly: "path" shows it with U+FFFD for the bad
// bytes, "path_bytes" holds its bytes in hex (read back into log_path).
Status writeCalibrationFile(const std::string& path, const CalibrationResult& result,
                            const CalibrationProvenance& info);
Status writeCalibrationFile(const std::string& path, const CalibrationFile& file);

// Rejects other formats and unknown major versions, files over kMaxCalibrationFileBytes,
// more than kMaxCalibrationWarnings warnings or kMaxCalibrationStages stages, and
// corrections validateCorrection() refuses, with a clear message (BadInput); IoError when
// the file cannot be read. Regular files and pipes only (a pipe is read once).
CalibrationFileResult readCalibrationFile(const std::string& path);
CalibrationFileResult parseCalibrationFile(std::string_view text, const std::string& name);

// Current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
std::string utcNowIso8601();

}  // namespace tensorcal
