// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `apply --format xyz`: the corrected log as Geosoft XYZ, with the calibration's provenance.
#include <string>

#include "tensorcal/calibration_file.h"
#include "tensorcal/dataset.h"

namespace tensorcal::cli {

// Writes `corrected` to `out`; returns the exit code (messages on stderr).
int writeXyzOutput(const std::string& out, const Dataset& corrected, const CalibrationFile& cal,
                   const std::string& log_path);

}  // namespace tensorcal::cli
