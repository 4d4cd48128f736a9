// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The parameter table as text rows, shared by the on-screen table and the PDF report so both
// print exactly the same numbers.
#include <QString>
#include <array>
#include <vector>

#include "tensorcal/calibration.h"

namespace tensorcal::ui {

struct ParamRow {
    int sensor = 0;  // 0-based
    QString term;    // "P row 1", "Q (nT)", "scale factor", ...
    std::array<QString, 3> cells;
};

// Sensors whose parameters the fit estimated (the others are references or identity).
std::vector<int> estimatedSensors(const CalibrationResult& result);

// P rows and Q with standard deviations ("1.005299 ± 2.1e-07"; "not determined").
std::vector<ParamRow> correctionRows(const CalibrationResult& result);
// Scale factors, non-orthogonality and misalignment (degrees), offsets (nT) from decompose(),
// each ± its first-order standard deviation (physicalSd) when the sds are known.
std::vector<ParamRow> physicalRows(const CalibrationResult& result);

// Standard deviations of decompose(correction), propagated to first order (central
// differences) from the sds of the 12 P and Q entries, taken as independent: results and
// files keep no correlations. NaN everywhere when an entry's sd is not determined.
PhysicalErrors physicalSd(const SensorCorrection& correction, const SensorCorrection& sd);

QString valueWithSd(double value, double sd, int decimals);
QString sensorName(int sensor);  // "Sensor 3"; "Site" for -1 (the site gradient rows)

}  // namespace tensorcal::ui
