// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A warning from core (calibration, LM, positioning) in the interface language. Each known
// English format is matched whole, its numbers and names captured and put into the translated
// sentence; the English composition is checked against core's text, so English shows core's
// words exactly and a warning of unknown wording (a newer core, a calibration file) is shown
// as it is.
#include <QString>
#include <string>

namespace tensorcal::ui {

QString warningText(const std::string& core_text);

}  // namespace tensorcal::ui
