// SPDX-License-Identifier: GPL-3.0-or-later
// The message catalogue: TENSORCAL_MESSAGE(Code, "id", Severity, "English with {placeholders}").
// Ids are stored in files: add codes, never reuse an id for another meaning. Keep each
// concern's codes in its own section (fewer merge conflicts, easier to find).

// --- calibration ---------------------------------------------------------------------------
TENSORCAL_MESSAGE(CalTooFewSamples, "cal_too_few_samples", Severity::Error,
                  "{n} {n|sample|samples}: at least {min} needed")

// --- positioning ---------------------------------------------------------------------------

// --- acquisition and the guided procedure --------------------------------------------------

// --- files and input -----------------------------------------------------------------------

// --- exports (calibration export, Geosoft XYZ) ---------------------------------------------
TENSORCAL_MESSAGE(ExportNotIdentifiable, "export_not_identifiable", Severity::Warning,
                  "{file} is marked not identifiable: the data did not determine this "
                  "calibration; the export says so")
TENSORCAL_MESSAGE(ExportMadeWorse, "export_made_worse", Severity::Warning,
                  "{file}: this calibration made C_T worse (RMS {before} -> {after} nT/m)")
TENSORCAL_MESSAGE(XyzNoTensorRows, "xyz_no_tensor_rows", Severity::Warning,
                  "no row of {file} has every sensor measured: the tensor and C_T columns are "
                  "all dummies (*)")
