// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/site_rows.h"

#include <QCoreApplication>
#include <cmath>

namespace tensorcal::ui {
namespace {
QString tr(const char* text) {
    return QCoreApplication::translate("SiteRows", text);
}

// Scale coefficients are ~1e-6 per degC: scientific notation keeps their digits.
QString scientificWithSd(double value, double sd) {
    const QString v = QString::number(value, 'e', 3);
    if (std::isnan(sd)) return v + QString::fromUtf8(" ± ") + tr("n/d");
    return v + QString::fromUtf8(" ± ") + QString::number(sd, 'e', 1);
}
}  // namespace

bool hasSiteTerms(const CalibrationResult& r) {
    return r.site_gradient.has_value() || r.temperature.has_value();
}

std::vector<ParamRow> siteGradientRows(const CalibrationResult& r) {
    std::vector<ParamRow> rows;
    if (!r.site_gradient) return rows;
    const SiteGradient& g = *r.site_gradient;
    const char* names[3] = {QT_TRANSLATE_NOOP("SiteRows", "G_lab row x (nT/m)"),
                            QT_TRANSLATE_NOOP("SiteRows", "G_lab row y (nT/m)"),
                            QT_TRANSLATE_NOOP("SiteRows", "G_lab row z (nT/m)")};
    for (int k = 0; k < 3; ++k) {
        ParamRow row{-1, tr(names[k]), {}};
        for (int j = 0; j < 3; ++j)
            row.cells[std::size_t(j)] = valueWithSd(g.G_lab_nT_m(k, j), g.sd_nT_m(k, j), 3);
        rows.push_back(row);
    }
    return rows;
}

std::vector<ParamRow> temperatureRows(const CalibrationResult& r) {
    std::vector<ParamRow> rows;
    if (!r.temperature) return rows;
    const TemperatureTerms& t = *r.temperature;
    for (std::size_t s = 0; s < t.Q_temp_nT_per_C.size(); ++s) {
        // Sensors the fit calibrates (the references have no terms).
        const bool calibrated =
            s < r.correction.sensors.size() && !(r.correction.sensors[s].P.isIdentity(0.0) &&
                                                 r.correction.sensors[s].Q_nT.isZero(0.0));
        const bool estimated = s < t.estimated.size() && t.estimated[s];
        if (!estimated && !calibrated) continue;
        ParamRow q{int(s), tr("dQ/dT (nT/°C)"), {}};
        for (int k = 0; k < 3; ++k)
            q.cells[std::size_t(k)] =
                estimated ? valueWithSd(t.Q_temp_nT_per_C[s](k), t.Q_temp_sd_nT_per_C[s](k), 4)
                          : tr("not identifiable");
        rows.push_back(q);
        if (!t.scale) continue;
        for (int k = 0; k < 3; ++k) {
            ParamRow p{int(s), tr("dP/dT row %1 (1/°C)").arg(k + 1), {}};
            for (int j = 0; j < 3; ++j)
                p.cells[std::size_t(j)] = estimated ? scientificWithSd(t.P_temp_per_C[s](k, j),
                                                                       t.P_temp_sd_per_C[s](k, j))
                                                    : tr("not identifiable");
            rows.push_back(p);
        }
    }
    return rows;
}

QStringList siteGradientLines(const CalibrationResult& r) {
    QStringList out;
    if (!r.site_gradient) return out;
    out << tr("Site gradient (lab frame): C_T %1 nT/m, the site's own; residual C_T after "
              "correction: %2 nT/m RMS.")
               .arg(QString::number(r.site_gradient->ct_nT_m, 'g', 4),
                    QString::number(r.ct_after.rms, 'g', 4));
    out << tr("C_T after is of the measured tensor minus the modelled site gradient.");
    return out;
}

QStringList temperatureLines(const CalibrationResult& r) {
    QStringList out;
    if (!r.temperature) return out;
    const TemperatureTerms& t = *r.temperature;
    const QString model = t.scale ? tr("offset and scale") : tr("offset");
    if (t.identifiable)
        out << tr("Temperature terms (%1) about T_ref = %2 °C, the log's mean; the samples span "
                  "%3 °C.")
                   .arg(model, QString::number(t.ref_C, 'f', 2), QString::number(t.span_C, 'f', 2));
    else
        out << tr("Temperature terms (%1) not identifiable: the samples span only %2 °C.")
                   .arg(model, QString::number(t.span_C, 'f', 2));
    return out;
}

QStringList siteSummaryLines(const CalibrationResult& r) {
    return siteGradientLines(r) + temperatureLines(r);
}

}  // namespace tensorcal::ui
