// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The total field of the scalar and full models, as the results view and the report show it:
// the F the fit used with its source, and the per-sample | |B| - F | series.
#include <QString>
#include <vector>

#include "tensorcal/calibration.h"

namespace tensorcal::ui {

// "| |B| - F |" and its unit: the quantity's name wherever it is plotted or tabled.
QString fieldErrorName();
QString fieldErrorUnit();  // "nT"

// True when the result has the per-sample series (a scalar or full fit, or a file of one).
bool hasFieldSeries(const CalibrationResult& r);
// | |B| - F | per sample, before or after correction.
std::vector<double> fieldErrorColumn(const CalibrationResult& r, bool after);

// "F = 44779.3 nT, the fitted ellipsoid's geometric-mean radius (no field given: the absolute
// scale is not determined)"; empty without a recorded field.
QString fieldUsedText(const CalibrationResult& r);
QString fieldSourceText(FieldSource source);

}  // namespace tensorcal::ui
