// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The calibration file's optional sections: the solver stages, held-out validation, the site
// gradient and the temperature terms. Readers throw calfile::Bad with the JSON path.
#include <vector>

#include "io/calibration_json.h"
#include "tensorcal/calibration_file.h"

namespace tensorcal::calfile {

json stagesJson(const std::vector<StageSummary>& stages);
std::vector<StageSummary> readStages(const json& j);

json validationJson(const std::optional<ValidationSummary>& v);
ValidationSummary readValidation(const json& v);

// Sensor i's temperature coefficients, added to its object `o` when the file has them.
void writeSensorTemperature(json& o, const CalibrationFile& f, std::size_t i);
// The top-level field (scalar fits' F), site-gradient and temperature keys.
void writeSiteAndTemperature(json& j, const CalibrationFile& f);
// Both, from the top level and the (already validated) `sensors` array.
void readSiteAndTemperature(const json& j, const json& sensors, CalibrationFile& f);

// "session": the log's session metadata (calibration_file_session.cpp), when not empty.
void writeSession(json& j, const CalibrationFile& f);
void readSession(const json& j, CalibrationFile& f);

}  // namespace tensorcal::calfile
