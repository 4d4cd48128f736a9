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
