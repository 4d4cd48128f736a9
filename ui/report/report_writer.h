// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The calibration report PDF (QPdfWriter + QwtPlotRenderer): header with provenance, procedure,
// before/after invariant plots with statistics, the parameter table with uncertainties,
// identifiability and warnings, and the positioning check when there is one. Needs a
// QApplication (plots are widgets); the CLI creates one on the offscreen platform.
#include <QString>
#include <QStringList>
#include <functional>

#include "tensorcal/calibration.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/dataset.h"
#include "tensorcal/status.h"

class QPainter;
class QRectF;

namespace tensorcal::ui {

struct ReportInput {
    Dataset log;               // metadata (operator, site, serials) and the samples
    QString log_name;          // shown in the header (path or "live session")
    std::string log_sha256;    // fingerprint of the log
    CalibrationResult result;  // before/after series, parameters, verdict
    QString calibration_name;  // the calibration file, when the report comes from one
    // The file's own provenance (who computed it, when, from which log), when from a file.
    QString calibration_software, calibration_created_utc;
    std::string calibration_log_sha256;
    SessionInfo calibration_session;  // the file's "session": what the log does not say
    QString created_utc;              // empty = now
    // Optional positioning check: a drawing and its summary lines.
    std::function<void(QPainter&, const QRectF&)> positioning;
    QStringList positioning_lines;
    // What was excluded before calibrating (preparationMessages()); empty = nothing.
    std::vector<Message> preparation;
};

Status writeReportPdf(const QString& path, const ReportInput& input);

// A result rebuilt from a calibration file and the log it is applied to (for the CLI and
// for reports of a loaded file): correction, uncertainties and verdict from the file, the
// invariants before and after recomputed from the log.
CalibrationResult resultFromFile(const CalibrationFile& file, const Dataset& log);
// The calibration file's name and provenance into the report's header.
void setFileProvenance(ReportInput& input, const CalibrationFile& file, const QString& name);

}  // namespace tensorcal::ui
