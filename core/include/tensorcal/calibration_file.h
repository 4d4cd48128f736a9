// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Calibration file, JSON v1: {"format": "tensorcal-calibration", "version": 1, ...}.
// Written from a CalibrationResult plus provenance; read back into a CalibrationFile whose
// `correction` is ready for applyCorrection(). See README "Calibration file".
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tensorcal/calibration.h"
#include "tensorcal/geometry.h"
#include "tensorcal/model.h"
#include "tensorcal/status.h"

namespace tensorcal {

inline constexpr int kCalibrationFileVersion = 1;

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
    double final_cost = 0.0, noise_sigma = 0.0, condition_number = 0.0;
    int samples = 0;
    // "fit": the robust loss, its MAD scale (fit residual unit) and the outlier count.
    RobustLoss loss = RobustLoss::None;
    double robust_scale = 0.0;
    int outliers = 0;
    std::optional<ValidationSummary> validation;
    // Provenance.
    std::string log_path, log_sha256, software_version, created_utc;
};

struct CalibrationFileResult {
    Status status;
    CalibrationFile file;
};

// The file's content for a result (fills provenance defaults, decomposes each sensor).
CalibrationFile makeCalibrationFile(const CalibrationResult& result,
                                    const CalibrationProvenance& info);
// A file holding known corrections (e.g. simulator truth for `simulate --truth`).
CalibrationFile makeTruthCalibrationFile(const ArrayCorrection& truth,
                                         const CalibrationProvenance& info);

std::string calibrationFileText(const CalibrationFile& file);  // pretty JSON, '\n' at end

// Both write atomically (writeFileAtomically in log_io.h).
Status writeCalibrationFile(const std::string& path, const CalibrationResult& result,
                            const CalibrationProvenance& info);
Status writeCalibrationFile(const std::string& path, const CalibrationFile& file);

// Rejects other formats and unknown major versions with a clear message (BadInput);
// IoError when the file cannot be read.
CalibrationFileResult readCalibrationFile(const std::string& path);
CalibrationFileResult parseCalibrationFile(std::string_view text, const std::string& name);

// Current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
std::string utcNowIso8601();

}  // namespace tensorcal
