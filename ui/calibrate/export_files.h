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
#include "tensorcal/site_model.h"
#include "tensorcal/status.h"

class QwtPlot;

namespace tensorcal::ui {

// SHA-256 of the log file when `source` names one, else of the dataset written as a log.
std::string logFingerprint(const Dataset& log, const QString& source);

// `preparation`: what the calibration excluded (window, ranges, skipped rows), when known.
Status exportCalibrationJson(const QString& path, const CalibrationResult& result,
                             const Dataset& log, const QString& source,
                             const PreparationSummary* preparation = nullptr);

// The temperature terms a correction should apply: null when there are none or the data could
// not identify them (then P and Q hold at every temperature, as tensorcal-cli apply does).
const TemperatureTerms* usableTemperature(const std::optional<TemperatureTerms>& terms);

// The log with every measured reading corrected; metadata records what was applied. With
// `terms`, each sensor is corrected at its own temperature (Sample::temperature(), T_ref when
// the row has none), exactly as tensorcal-cli apply does.
Dataset correctedDataset(const Dataset& log, const ArrayCorrection& correction,
                         const TemperatureTerms* terms = nullptr);
Status exportCorrectedCsv(const QString& path, const Dataset& log,
                          const ArrayCorrection& correction,
                          const TemperatureTerms* terms = nullptr);
// The same as Geosoft XYZ (core writeGeosoftXyz): time, corrected fields, tensor, C_T.
// `source` names the log (its SHA-256 goes into the provenance lines).
Status exportCorrectedXyz(const QString& path, const Dataset& log,
                          const ArrayCorrection& correction, const QString& source,
                          const TemperatureTerms* terms = nullptr);

// Format from the suffix: png, svg or pdf. size_mm is the document size.
Status exportPlot(QwtPlot* plot, const QString& path, QSizeF size_mm = QSizeF(240, 150));

}  // namespace tensorcal::ui
