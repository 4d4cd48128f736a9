// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The positioning summary's rows (core's summaryRows) in the interface language. Rows are
// named by core's stable id; an id this table does not know (a newer core) keeps core's English
// label. The method row's value is composed from the result's fields; a status row's value is
// the stage's status message (text/message_text.h).
#include <QString>

#include "tensorcal/positioning.h"

namespace tensorcal::ui {

QString positioningRowLabel(const SummaryRow& row);
QString positioningRowValue(const SummaryRow& row, const PositioningSummary& summary);

}  // namespace tensorcal::ui
