// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A calibration file exported for other programs: a C header for firmware that applies the
// correction on the device, a CSV with one row per sensor, and a compact JSON of the
// corrections. Each carries the calibration's provenance. See docs/formats.md "Exports".
#include <string>

#include "tensorcal/calibration_file.h"
#include "tensorcal/status.h"

namespace tensorcal {

enum class CalibrationExportFormat { CHeader, Csv, Json };

// Names as the CLI takes them: "c-header", "csv", "json".
const char* toString(CalibrationExportFormat format);
bool parseCalibrationExportFormat(const std::string& text, CalibrationExportFormat* out);

// Where the exported calibration comes from (the file itself, not the log it was fitted to).
struct CalibrationExportSource {
    std::string calibration_path;
    std::string calibration_sha256;
    std::string exported_utc;  // empty: now
};

struct CalibrationExportText {
    Status status;
    std::string text;
};

// The file's own outcome ("outcome"); a file older than that key is not_identifiable when
// marked so, else calibrated. Only Calibrated is a usable calibration.
CalibrationOutcome exportedOutcome(const CalibrationFile& file);

// One line on the fit's outcome, e.g. "calibrated; C_T RMS 2.1e+03 -> 1.4e-10 nT/m", or
// "NOT converged (...)" / "MADE WORSE (...)" so no consumer mistakes it for a success.
std::string calibrationOutcome(const CalibrationFile& file);

// C99 header: tensorcal_sensor_count, tensorcal_identifiable, tensorcal_calibrated,
// tensorcal_outcome, tensorcal_P[N][3][3], tensorcal_Q[N][3] (nT) in sensor id order, float
// twins tensorcal_P_f, tensorcal_Q_f, and the temperature terms tensorcal_temp_ref_C,
// tensorcal_Q_temp[N][3] (nT per degC), tensorcal_P_temp[N][3][3] (per degC), zero where
// absent: corrected = (P + P_temp dT) measured + Q + Q_temp dT, dT = T - T_ref. Doubles are
// written so that they read back bit-identical.
CalibrationExportText calibrationCHeader(const CalibrationFile& file,
                                         const CalibrationExportSource& source);
// One row per sensor: id, P (row-major), Q, their standard deviations (empty = unknown), the
// physical errors, the temperature terms (zeros where absent) and the outcome.
CalibrationExportText calibrationCsv(const CalibrationFile& file);
// {"format": "tensorcal-correction", "version": 1, "provenance": {...}, "temperature_terms":
// {...} or null, "sensors": [...]} (each with Q_temp_nT_per_C and P_temp_per_C when present).
CalibrationExportText calibrationCorrectionJson(const CalibrationFile& file,
                                                const CalibrationExportSource& source);

CalibrationExportText exportCalibration(const CalibrationFile& file, CalibrationExportFormat format,
                                        const CalibrationExportSource& source);

}  // namespace tensorcal
