// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Live language switching. installTranslator() sends QEvent::LanguageChange to every widget;
// a widget's texts set inside retranslate() are set again then, so each panel keeps its
// texts in one function instead of a restart. Texts made from data (a coded Message, a
// result) are re-rendered from that data by the same function, never parsed back.
#include <QObject>
#include <QString>
#include <functional>

class QWidget;

namespace tensorcal::ui {

// Runs `retranslate` now and on every language change `widget` receives (while it lives).
void onLanguageChange(QWidget* widget, std::function<void()> retranslate);

// The interface language: loads resources' tensorcal_<code>.qm (and Qt's own texts for the
// standard dialogs), replaces the translator installed before, and remembers the choice in
// QSettings "ui/language" when `remember`. Every widget re-renders at once. False when `code`
// has no translation (the previous language stays).
bool setLanguage(const QString& code, bool remember = true);
QString currentLanguage();  // "en" or "zh_CN": the one installed last (or the remembered one)
QString savedLanguage();    // QSettings "ui/language", else the system's

}  // namespace tensorcal::ui
