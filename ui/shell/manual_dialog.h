// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Help > Manual: docs/gui.md and the other docs/ pages, compiled in as Qt resources (so they
// match this build and the installed program has them), rendered as Markdown with working
// links between the pages, and the keyboard shortcuts, read from the menus themselves so the
// list cannot go stale.
#include <QString>
#include <QUrl>

class QMenuBar;
class QWidget;

namespace tensorcal::ui {

// A heading's anchor as GitHub makes it ("Prepare data" -> "prepare-data"), which the pages'
// #links use.
QString headingAnchor(const QString& heading);
// Where the manual starts: qrc:/docs/gui.md.
QUrl manualUrl();
// "| Ctrl+S | Save session log |" rows of every menu action with a shortcut (Markdown).
QString shortcutTable(const QMenuBar* menus);
void showManual(QWidget* parent, const QMenuBar* menus);

}  // namespace tensorcal::ui
