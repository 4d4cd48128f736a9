// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/guide_text.h"

#include "text/message_text.h"

namespace tensorcal::ui {

QString guideStepText(const ProcedurePlan& plan, int index) {
    return messageText(stepMessage(plan, index));
}

QString guideInstructionText(const ProcedurePlan&, const GuideState& g) {
    return messageText(g.instruction);
}

QString guideVerdictText(const ProcedureAssessment& a) {
    return messageText(a.verdict);
}

}  // namespace tensorcal::ui
