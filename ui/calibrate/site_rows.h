// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The site terms as text, shared by the parameter table, the results and the PDF report so all
// print the same numbers: the site gradient G_lab (lab frame) with its sds, the site's own C_T
// beside the residual C_T after, and the temperature coefficients per sensor about T_ref.
#include <QString>
#include <QStringList>
#include <vector>

#include "calibrate/param_rows.h"
#include "tensorcal/calibration.h"

namespace tensorcal::ui {

bool hasSiteTerms(const CalibrationResult& result);

// Three rows (sensor -1, "row x" .. "row z"), cells "value ± sd" in nT/m.
std::vector<ParamRow> siteGradientRows(const CalibrationResult& result);
// Per estimated sensor: "dQ/dT (nT/°C)" (x, y, z), and with offset+scale "dP/dT row r (1/°C)".
std::vector<ParamRow> temperatureRows(const CalibrationResult& result);

// Sentences for people: the site's C_T beside the residual C_T after, and what ct_after is
// (siteGradientLines); T_ref and span of the temperature terms, or why they are not
// identifiable (temperatureLines); siteSummaryLines both.
QStringList siteGradientLines(const CalibrationResult& result);
QStringList temperatureLines(const CalibrationResult& result);
QStringList siteSummaryLines(const CalibrationResult& result);

}  // namespace tensorcal::ui
