// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/field_text.h"

#include <QCoreApplication>
#include <cmath>

namespace tensorcal::ui {

QString fieldErrorName() {
    return QStringLiteral("| |B| - F |");
}

QString fieldErrorUnit() {
    return QStringLiteral("nT");
}

bool hasFieldSeries(const CalibrationResult& r) {
    return !r.field_error_before_nT.empty() || !r.field_error_after_nT.empty();
}

std::vector<double> fieldErrorColumn(const CalibrationResult& r, bool after) {
    std::vector<double> out = after ? r.field_error_after_nT : r.field_error_before_nT;
    for (double& v : out) v = std::abs(v);
    return out;
}

QString fieldSourceText(FieldSource source) {
    switch (source) {
        case FieldSource::Given:
            return QCoreApplication::translate("FieldText", "given (--field or the settings)");
        case FieldSource::Reference:
            return QCoreApplication::translate("FieldText",
                                               "the log's f_ref column (mean over the samples)");
        case FieldSource::Ellipsoid:
            return QCoreApplication::translate(
                "FieldText",
                "the fitted ellipsoid's geometric-mean radius (no field given: the absolute "
                "scale is not determined)");
        case FieldSource::Igrf:
            return QCoreApplication::translate("FieldText",
                                               "IGRF-14 at the place and date given (--igrf)");
    }
    return {};
}

QString fieldUsedText(const CalibrationResult& r) {
    if (!r.field) return {};
    if (const auto& q = r.field->igrf)
        return QCoreApplication::translate(
                   "FieldText",
                   "Total field F = %1 nT, source: IGRF-14 at %2 deg, %3 deg, %4 m "
                   "above the WGS84 ellipsoid on %5 (the main field only)")
            .arg(QString::number(r.field->F_nT, 'f', 1), QString::number(q->lat_deg, 'g', 8),
                 QString::number(q->lon_deg, 'g', 8), QString::number(q->alt_m, 'g', 8),
                 QString::fromStdString(igrfDateText(*q)));
    return QCoreApplication::translate("FieldText", "Total field F = %1 nT, source: %2")
        .arg(QString::number(r.field->F_nT, 'f', 1), fieldSourceText(r.field->source));
}

}  // namespace tensorcal::ui
