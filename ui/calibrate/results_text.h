// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Plain words for a result: the outcome (a fit that is not identifiable is never a success),
// statistics and the solver summary. Shared by the window and the PDF report.
#include <QString>
#include <QStringList>

#include "tensorcal/calibration.h"

namespace tensorcal::ui {

// Core's CalibrationOutcome for display (Success = calibrated).
enum class Outcome { Success, NotIdentifiable, NotConverged, MadeWorse, Cancelled, Failed };

Outcome outcomeOf(const CalibrationResult& result);
QString outcomeTitle(Outcome outcome);       // "Calibrated", "Not identifiable", ...
QString outcomeColour(Outcome outcome);      // CSS colour for the banner
QString outcomeShortTitle(Outcome outcome);  // a table cell's: "Not converged", "Made worse"
QString verdictText(const CalibrationResult& result);  // the verdict sentence(s), translated
// The banner's title and colour: calibrated above the noise floor (aboveNoiseFloor, advice.h)
// is amber, "Calibrated, above the noise floor"; green only at the floor (or floor unknown).
QString resultTitle(const CalibrationResult& result);
QString resultColour(const CalibrationResult& result);
// What to do about a fit above its floor, from what the log has; empty otherwise.
QString floorAdviceText(const CalibrationResult& result, bool log_has_attitudes,
                        bool log_has_temperatures);
QStringList warningLines(const CalibrationResult& result);

// "max 2.31e+03  RMS 1.78e+03  p95 ..." with the unit.
QString statsLine(const ResidualStats& stats, const QString& unit);
// Statistics of |values|.
ResidualStats statsOf(const std::vector<double>& values);

// A measured duration as people read it: "2.41 s" from 1 s, "37 ms", "4.2 ms", "under 0.1 ms";
// never a rounded zero ("0.00 s" read as if nothing had run). Empty when not measured (<= 0).
QString durationText(double seconds);

// One line per stage plus the pipeline, objective, model and diagnostics.
QStringList solverSummaryLines(const CalibrationResult& result);
QStringList solverDetailLines(const CalibrationResult& result);  // the stages' own texts

QString modelName(ModelKind kind);
QString pipelineName(Pipeline pipeline);
QString objectiveName(Objective objective);
// The objective as a result posed it: "C_T" rather than "C_T - c" when c was not estimated
// (a uniform field, c = 0).
QString objectiveName(const CalibrationResult& result);
// A solver stage for people: the core's ids ("linear", "dragonfly", "levenberg-marquardt",
// "covariance") translated, any other id as it is.
QString stageName(const std::string& stage);
QString ctResidualName(CtResidual residual);  // "tensor entries", "per-sample C_T, the paper's"
QString lossName(RobustLoss loss);            // "none", "Huber", "Cauchy"
// The objective with the residual LM ran when it is ct: "C_T - c (residual: tensor entries)".
QString objectiveWithResidual(const CalibrationResult& result);
// "Model ...; objective ...; pipeline ..." in one line, for the parameter and compare views.
QString fitDescription(const CalibrationResult& result);

}  // namespace tensorcal::ui
