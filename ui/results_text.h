#pragma once
// Plain words for a result: the outcome (a fit that is not identifiable is never a success),
// statistics and the solver summary. Shared by the window and the PDF report.
#include <QString>
#include <QStringList>

#include "tensorcal/calibration.h"

namespace tensorcal::ui {

enum class Outcome { Success, NotIdentifiable, NotConverged, Cancelled, Failed };

Outcome outcomeOf(const CalibrationResult& result);
QString outcomeTitle(Outcome outcome);                 // "Calibrated", "Not identifiable", ...
QString outcomeColour(Outcome outcome);                // CSS colour for the banner
QString verdictText(const CalibrationResult& result);  // the verdict sentence(s)
QStringList warningLines(const CalibrationResult& result);

// "max 2.31e+03  RMS 1.78e+03  p95 ..." with the unit.
QString statsLine(const ResidualStats& stats, const QString& unit);
// Statistics of |values|.
ResidualStats statsOf(const std::vector<double>& values);

// One line per stage plus the pipeline, objective, model and diagnostics.
QStringList solverSummaryLines(const CalibrationResult& result);

QString modelName(ModelKind kind);
QString pipelineName(Pipeline pipeline);
QString objectiveName(Objective objective);

}  // namespace tensorcal::ui
