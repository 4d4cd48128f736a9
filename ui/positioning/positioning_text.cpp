// SPDX-License-Identifier: GPL-3.0-or-later
#include "positioning/positioning_text.h"

#include <QCoreApplication>
#include <cstring>

#include "text/message_text.h"

namespace tensorcal::ui {
namespace {

constexpr const char* kContext = "PositioningRows";

struct Name {
    const char* id;
    const char* source;  // English, as core labels the row or its part
};

// Rows without a stage.
const Name kRows[] = {
    {"method", QT_TRANSLATE_NOOP("PositioningRows", "Method")},
    {"true_position", QT_TRANSLATE_NOOP("PositioningRows", "True position (m)")},
    {"true_moment", QT_TRANSLATE_NOOP("PositioningRows", "True moment (A m^2)")},
};
// "<stage>.<quantity>" rows: core's label is "<stage label>: <quantity label>".
const Name kStages[] = {
    {"before", QT_TRANSLATE_NOOP("PositioningRows", "Before correction")},
    {"after", QT_TRANSLATE_NOOP("PositioningRows", "After correction")},
    {"uncorrected", QT_TRANSLATE_NOOP("PositioningRows", "Uncorrected")},
};
const Name kQuantities[] = {
    {"status", QT_TRANSLATE_NOOP("PositioningRows", "status")},
    {"position", QT_TRANSLATE_NOOP("PositioningRows", "position (m)")},
    {"position_sd", QT_TRANSLATE_NOOP("PositioningRows", "position sd (m)")},
    {"distance", QT_TRANSLATE_NOOP("PositioningRows", "distance (m)")},
    {"distance_error", QT_TRANSLATE_NOOP("PositioningRows", "distance error (m)")},
    {"moment", QT_TRANSLATE_NOOP("PositioningRows", "moment (A m^2)")},
    {"moment_norm", QT_TRANSLATE_NOOP("PositioningRows", "|moment| (A m^2)")},
    {"residual_rms", QT_TRANSLATE_NOOP("PositioningRows", "fit residual rms (nT)")},
    {"warnings", QT_TRANSLATE_NOOP("PositioningRows", "warnings")},
};

template <std::size_t N>
const char* find(const Name (&names)[N], const std::string& id) {
    for (const Name& n : names)
        if (id == n.id) return n.source;
    return nullptr;
}

QString text(const char* source) {
    return QCoreApplication::translate(kContext, source);
}

// The label for an id, translated; empty for an unknown id.
QString labelFor(const std::string& id) {
    if (const char* row = find(kRows, id)) return text(row);
    const std::size_t dot = id.find('.');
    if (dot == std::string::npos) return {};
    const char* stage = find(kStages, id.substr(0, dot));
    const char* quantity = find(kQuantities, id.substr(dot + 1));
    if (!stage || !quantity) return {};
    return text(QT_TRANSLATE_NOOP("PositioningRows", "%1: %2")).arg(text(stage), text(quantity));
}

[[maybe_unused]] const char* const kMethods[] = {QT_TRANSLATE_NOOP("PositioningRows", "euler"),
                                                 QT_TRANSLATE_NOOP("PositioningRows", "fit"),
                                                 QT_TRANSLATE_NOOP("PositioningRows", "star")};

// Core's describe(): the method's id, then what was done with the background.
QString methodFor(const LocateResult& r) {
    QString m = text(toString(r.method));
    if (r.background_fitted)
        m += text(QT_TRANSLATE_NOOP("PositioningRows", ", uniform background fitted"));
    if (r.background_subtracted)
        m += text(QT_TRANSLATE_NOOP("PositioningRows", ", background log subtracted"));
    return m;
}

}  // namespace

QString positioningRowLabel(const SummaryRow& row) {
    const QString label = labelFor(row.id);
    return label.isEmpty() ? QString::fromStdString(row.label) : label;
}

QString positioningRowValue(const SummaryRow& row, const PositioningSummary& summary) {
    if (row.id == "method") return methodFor(summary.corrected);
    // "<stage>.status": "after" is the corrected run, "before" and "uncorrected" the raw one.
    if (row.id.ends_with(".status"))
        return statusText(row.id.starts_with("after.") ? summary.corrected.status
                                                       : summary.uncorrected.status);
    return QString::fromStdString(row.value);
}

}  // namespace tensorcal::ui
