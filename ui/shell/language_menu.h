// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// View > Language: stores the choice in QSettings ("ui/language"); the GUI main loads the
// translation at start-up, so the change takes effect on restart (the menu says so).
class QMenu;
class QWidget;

namespace tensorcal::ui {

void installLanguageMenu(QMenu* view_menu, QWidget* parent);

}  // namespace tensorcal::ui
