// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The report's parts that depend on what was calibrated: the title for a one-sensor
// magnetometer or the cross array, and the total field section of the scalar and full models
// (F and its source, | |B| - F | per sample, its distribution).
#include <QString>

#include "tensorcal/calibration.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/dataset.h"

class QPainter;
class QRectF;
class QwtPlot;

namespace tensorcal::ui {

class ReportLayout;

// A plot drawn into the report at print resolution.
void renderReportPlot(QwtPlot* plot, QPainter& p, const QRectF& r);

// "Three-axis magnetometer, one sensor" or "Cross-shaped ... array, 4 sensors, baseline 0.2 m".
QString reportSubtitle(const Dataset& log);
// Whether the report has tensor sections (C_T, I1): a gradient array, not the scalar model.
bool reportHasTensor(const CalibrationResult& r, const Dataset& log);
// The procedure paragraph of a fit without a tensor.
QString scalarProcedureText(const CalibrationResult& r, std::size_t log_samples);

// Heading, F with its source, the statistics, the per-sample plot and the distribution.
void fieldSection(ReportLayout& L, const CalibrationResult& r);

// resultFromFile's part for a file with a field: F and the per-sample |B| - F of its
// scalar-fitted sensor recomputed from the log's readings (f_ref per sample when that is the
// source and the log has it), and their statistics.
void fieldFromFile(CalibrationResult& r, const CalibrationFile& file, const CalibrationData& data);

}  // namespace tensorcal::ui
