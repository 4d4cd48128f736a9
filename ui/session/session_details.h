// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Who ran the session, where, with what: entered once per instrument and remembered (the
// same operator runs the same array many times a week), written as log metadata so the
// calibration file and the report carry them.
#include <QString>
#include <QStringList>
#include <string>
#include <utility>
#include <vector>

namespace tensorcal::ui {

struct SessionDetails {
    QString operator_name, site, instrument, array_serials, notes;

    bool empty() const;
    // The log metadata keys: operator, site, instrument, array_serials, notes (non-empty ones).
    std::vector<std::pair<std::string, std::string>> metadata() const;
    // One line for the status bar: "A. Li · Lab 3 · TC-7", empty when nothing is entered.
    QString summary() const;
};

// QSettings: the details last used with each instrument, and the instrument used last.
SessionDetails rememberedDetails(const QString& instrument);
SessionDetails lastDetails();
QStringList rememberedInstruments();
void rememberDetails(const SessionDetails& details);

}  // namespace tensorcal::ui
