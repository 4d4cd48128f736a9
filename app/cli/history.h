// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The instrument register from other commands (`calibrate --register`).
#include <string>

#include "tensorcal/dataset.h"

namespace tensorcal::cli {

// Adds a calibration file just written to the register at `db` (empty: the default path),
// with the log's session metadata (instrument, array_serials, operator, site,
// acquisition_start_utc) filling what the file does not say. Prints what it did; returns
// kOk or kBadInput.
int registerCalibration(const std::string& cal_path, const Dataset& log, const std::string& db);

}  // namespace tensorcal::cli
