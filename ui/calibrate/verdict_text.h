// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A calibration's verdict, status and the reason for its pipeline in the interface language,
// from the result's messages (text/message_text.h).
#include <QString>

#include "tensorcal/calibration.h"

namespace tensorcal::ui {

QString calibrationVerdictText(const CalibrationResult& result);  // CalibrationResult::verdict
QString statusMessageText(const CalibrationResult& result);       // status
QString pipelineReasonText(const CalibrationResult& result);      // pipeline_reason

}  // namespace tensorcal::ui
