// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What CalibrationPanel::exportWithDialog writes (its menu actions and its file dialogs).

namespace tensorcal::ui {

enum ExportKind { kJson, kCsv, kReport, kPlot };

}  // namespace tensorcal::ui
