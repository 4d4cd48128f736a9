// SPDX-License-Identifier: GPL-3.0-or-later
#include "session/session_details.h"

#include <QSettings>

namespace tensorcal::ui {
namespace {
// Instrument names may hold '/' or spaces: the settings group is their hex UTF-8.
QString groupFor(const QString& instrument) {
    return "instruments/" + QString::fromLatin1(instrument.trimmed().toUtf8().toHex());
}
}  // namespace

bool SessionDetails::empty() const {
    return operator_name.trimmed().isEmpty() && site.trimmed().isEmpty() &&
           instrument.trimmed().isEmpty() && array_serials.trimmed().isEmpty() &&
           notes.trimmed().isEmpty();
}

std::vector<std::pair<std::string, std::string>> SessionDetails::metadata() const {
    std::vector<std::pair<std::string, std::string>> out;
    auto add = [&](const char* key, const QString& value) {
        // The log keeps one value per line: a multi-line note becomes one line.
        const QString line = value.simplified();
        if (!line.isEmpty()) out.emplace_back(key, line.toStdString());
    };
    add("operator", operator_name);
    add("site", site);
    add("instrument", instrument);
    add("array_serials", array_serials);
    add("notes", notes);
    return out;
}

QString SessionDetails::summary() const {
    QStringList parts;
    for (const QString& v : {operator_name, site, instrument})
        if (!v.trimmed().isEmpty()) parts << v.trimmed();
    return parts.join(QStringLiteral(" \u00b7 "));
}

SessionDetails rememberedDetails(const QString& instrument) {
    QSettings s;
    s.beginGroup(groupFor(instrument));
    SessionDetails d;
    d.instrument = instrument.trimmed();
    d.operator_name = s.value("operator").toString();
    d.site = s.value("site").toString();
    d.array_serials = s.value("array_serials").toString();
    return d;  // notes are the session's own: never remembered
}

SessionDetails lastDetails() {
    const QString instrument = QSettings().value("session/last_instrument").toString();
    if (instrument.isEmpty()) {
        SessionDetails d;
        d.operator_name = QSettings().value("session/last_operator").toString();
        return d;
    }
    return rememberedDetails(instrument);
}

QStringList rememberedInstruments() {
    return QSettings().value("session/instruments").toStringList();
}

void rememberDetails(const SessionDetails& d) {
    QSettings s;
    s.setValue("session/last_operator", d.operator_name.trimmed());
    const QString instrument = d.instrument.trimmed();
    s.setValue("session/last_instrument", instrument);
    if (instrument.isEmpty()) return;
    QStringList known = s.value("session/instruments").toStringList();
    known.removeAll(instrument);
    known.prepend(instrument);
    s.setValue("session/instruments", known.mid(0, 20));
    s.beginGroup(groupFor(instrument));
    s.setValue("operator", d.operator_name.trimmed());
    s.setValue("site", d.site.trimmed());
    s.setValue("array_serials", d.array_serials.trimmed());
    s.remove("notes");  // older versions kept them: a new session must not inherit them
}

}  // namespace tensorcal::ui
