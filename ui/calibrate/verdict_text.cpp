// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/verdict_text.h"

#include "text/message_text.h"

namespace tensorcal::ui {

QString calibrationVerdictText(const CalibrationResult& r) {
    return clausesText(r.verdict);
}

QString statusMessageText(const CalibrationResult& r) {
    return statusText(r.status);
}

QString pipelineReasonText(const CalibrationResult& r) {
    return r.pipeline_reason ? messageText(*r.pipeline_reason) : QString();
}

}  // namespace tensorcal::ui
