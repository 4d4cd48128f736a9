// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// View > Language: English or 中文, switched at once (setLanguage() installs the translation
// and every widget re-renders its texts); the choice is remembered for the next start.
class QMenu;
class QWidget;

namespace tensorcal::ui {

void installLanguageMenu(QMenu* view_menu, QWidget* parent);

}  // namespace tensorcal::ui
