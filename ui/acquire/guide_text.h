// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The guided procedure's sentences in the interface language: core's messages (procedure.h)
// through text/message_text.h.
#include <QString>

#include "tensorcal/procedure.h"

namespace tensorcal::ui {

QString guideStepText(const ProcedurePlan& plan, int index);  // stepInstruction()
QString guideInstructionText(const ProcedurePlan& plan, const GuideState& state);  // .instruction
QString guideVerdictText(const ProcedureAssessment& assessment);                   // .verdict

}  // namespace tensorcal::ui
