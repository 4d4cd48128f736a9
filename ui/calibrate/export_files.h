// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What leaves the application as files: calibration JSON (core writer), the corrected log
// (core writeLog or writeGeosoftXyz after applyCorrection) and plots (QwtPlotRenderer). All written
// atomically.
#include <QSizeF>
#include <QString>

#include "tensorcal/calibration.h"
#include "tensorcal/data_preparation.h"
#include "tensorcal/dataset.h"
#include "tensorcal/status.h"

class QwtPlot;

namespace tensorcal::ui {

// SHA-256 of the log file when `source` names one, else of the dataset written as a log.
std::string logFingerprint(const Dataset& log, const QString& source);

// `preparation`: what the calibration excluded (window, ranges, skipped rows), when known.
Status exportCalibrationJson(const QString& path, const CalibrationResult& result,
                             const Dataset& log, const QString& source,
                             const PreparationSummary* preparation = nullptr);

// The log with every measured reading corrected; metadata records what was applied.
Dataset correctedDataset(const Dataset& log, const ArrayCorrection& correction);
Status exportCorrectedCsv(const QString& path, const Dataset& log,
                          const ArrayCorrection& correction);
// The same as Geosoft XYZ (core writeGeosoftXyz): time, corrected fields, tensor, C_T.
// `source` names the log (its SHA-256 goes into the provenance lines).
Status exportCorrectedXyz(const QString& path, const Dataset& log,
                          const ArrayCorrection& correction, const QString& source);

// Format from the suffix: png, svg or pdf. size_mm is the document size.
Status exportPlot(QwtPlot* plot, const QString& path, QSizeF size_mm = QSizeF(240, 150));

}  // namespace tensorcal::ui
