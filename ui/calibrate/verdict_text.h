// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A calibration's verdict and the reason for its pipeline in the interface language, composed
// from the result's structured fields. Each sentence is also built from the English sources and
// compared with core's: only when they match is the translation shown, so a result whose text
// came from elsewhere (a calibration file, a newer core) keeps core's words.
#include <QString>

#include "tensorcal/calibration.h"

namespace tensorcal::ui {

QString calibrationVerdictText(const CalibrationResult& result);  // CalibrationResult::verdict
QString statusMessageText(const CalibrationResult& result);       // status.message
QString pipelineReasonText(const CalibrationResult& result);      // pipeline_reason

}  // namespace tensorcal::ui
