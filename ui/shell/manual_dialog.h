// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Help > Manual: the README's usage section (compiled in, so it matches this build) and the
// keyboard shortcuts, read from the menus themselves so the list cannot go stale.
#include <QString>

class QMenuBar;
class QWidget;

namespace tensorcal::ui {

// The text between <!-- usage --> and <!-- /usage --> of a README (Markdown); empty if absent.
QString usageSection(const QString& readme);
// "| Ctrl+S | Save session log |" rows of every menu action with a shortcut (Markdown).
QString shortcutTable(const QMenuBar* menus);
void showManual(QWidget* parent, const QMenuBar* menus);

}  // namespace tensorcal::ui
