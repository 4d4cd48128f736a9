// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/advice.h"

namespace tensorcal {

bool aboveNoiseFloor(const CalibrationResult& r) {
    return r.outcome == CalibrationOutcome::Calibrated && r.validation &&
           r.validation->folds >= 2 &&
           noiseFloorMessage(*r.validation).code == MessageCode::CalAboveNoiseFloor;
}

std::optional<Message> floorAdvice(const CalibrationResult& r, bool log_has_attitudes,
                                   bool log_has_temperatures) {
    if (!aboveNoiseFloor(r)) return std::nullopt;
    std::vector<Message> fixes;
    if (log_has_attitudes && !r.site_gradient)
        fixes.push_back(makeMessage(MessageCode::CalAdviceSiteGradient));
    if (log_has_temperatures && !r.temperature)
        fixes.push_back(makeMessage(MessageCode::CalAdviceTemperature));
    if (fixes.empty())
        fixes.push_back(makeMessage(log_has_attitudes || log_has_temperatures
                                        ? MessageCode::CalAdviceTermsInFit
                                        : MessageCode::CalAdviceNoSiteTerms));
    return makeMessage(MessageCode::CalAdviceAboveFloor,
                       {MessageArg::nested("advice", std::move(fixes))});
}

}  // namespace tensorcal
