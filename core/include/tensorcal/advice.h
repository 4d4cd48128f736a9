// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What to do about a calibration that ran but sits above its noise floor: the likely cause
// and the fix the log allows, as one message both the GUI and the CLI render.
#include <optional>

#include "tensorcal/calibration.h"

namespace tensorcal {

// Calibrated, and its held-out quantity above 1.5 times the noise floor (noiseFloorMessage
// says CalAboveNoiseFloor). A fit whose floor is unknown is not above it.
bool aboveNoiseFloor(const CalibrationResult& result);

// For a result aboveNoiseFloor(): the site gradient when the log has attitudes and the fit
// did not estimate it, the temperature term when the log has temperatures and the fit has
// none; else what is left to look at. Empty for any other result.
std::optional<Message> floorAdvice(const CalibrationResult& result, bool log_has_attitudes,
                                   bool log_has_temperatures);

}  // namespace tensorcal
