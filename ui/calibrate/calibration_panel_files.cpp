// SPDX-License-Identifier: GPL-3.0-or-later
// The Calibrate panel's files: exports (calibration, corrected log, report, plot) and loading a
// calibration.
#include "calibrate/calibration_panel.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "calibrate/calib_apply_view.h"
#include "calibrate/calib_convergence_plot.h"
#include "calibrate/calib_runner.h"
#include "calibrate/calib_settings.h"
#include "calibrate/compare_view.h"
#include "calibrate/export_files.h"
#include "calibrate/export_kind.h"
#include "calibrate/param_table.h"
#include "calibrate/results_text.h"
#include "calibrate/results_view.h"
#include "calibrate/site_settings.h"
#include "positioning/positioning_panel.h"
#include "positioning/positioning_text.h"
#include "positioning/positioning_view.h"
#include "prepare/prepare_model.h"
#include "prepare/prepare_panel.h"
#include "report/report_writer.h"
#include "session/session_store.h"
#include "shell/language_menu.h"
#include "shell/main_window.h"
#include "tensorcal/site_gradient.h"
#include "text/message_text.h"
#include "text/retranslate.h"

namespace tensorcal::ui {

std::shared_ptr<const CalibrationResult> CalibrationPanel::exportableResult(QString* why) const {
    auto result = session_->calibration();
    if (!result) *why = tr("There is no calibration yet: press Calibrate first.");
    return result;
}

Status CalibrationPanel::exportCalibration(const QString& path) {
    QString why;
    auto result = exportableResult(&why);
    if (!result) return Status::error(StatusCode::BadInput, why.toStdString());
    return exportCalibrationJson(path, *result, session_->snapshot(), session_->source(),
                                 result == prepared_result_ ? &result_preparation_ : nullptr);
}

Status CalibrationPanel::exportCorrectedLog(const QString& path) {
    QString why;
    auto result = exportableResult(&why);
    const ArrayCorrection* applied = apply_->correction();
    if (!applied && !result) return Status::error(StatusCode::BadInput, why.toStdString());
    // The correction on the Apply tab when one is loaded, else the latest calibration; each
    // sample at its own temperature when the calibration has temperature terms.
    const ArrayCorrection& correction = applied ? *applied : result->correction;
    const TemperatureTerms* terms =
        applied ? apply_->temperature() : usableTemperature(result->temperature);
    if (QFileInfo(path).suffix().toLower() == "xyz")
        return exportCorrectedXyz(path, session_->snapshot(), correction, session_->source(),
                                  terms);
    return exportCorrectedCsv(path, session_->snapshotToSave(), correction, terms);
}

Status CalibrationPanel::exportReport(const QString& path) {
    QString why;
    auto result = exportableResult(&why);
    if (!result) return Status::error(StatusCode::BadInput, why.toStdString());
    ReportInput in;
    in.log = session_->snapshot();
    in.log_name = session_->source().isEmpty() ? tr("live session") : session_->source();
    in.log_sha256 = logFingerprint(in.log, session_->source());
    in.result = *result;
    if (result == prepared_result_) in.preparation = preparationMessages(result_preparation_);
    // The positioning check, when the Positioning tab has one.
    PositioningView* view =
        window_ && window_->positioning() ? window_->positioning()->view() : nullptr;
    if (view && view->hasSummary()) {
        in.positioning = [view](QPainter& p, const QRectF& r) { view->renderTo(p, r); };
        const PositioningSummary& summary = *view->summary();
        for (const SummaryRow& row : summaryRows(summary))
            in.positioning_lines << tr("%1: %2").arg(positioningRowLabel(row),
                                                     positioningRowValue(row, summary));
    }
    return writeReportPdf(path, in);
}

Status CalibrationPanel::exportPlot(const QString& path) {
    return ui::exportPlot(results_->invariantPlot(), path);
}

// A result that is not calibrated is exported only when the operator says so: the file would
// carry a correction no one should apply.
bool CalibrationPanel::confirmExportOfUncalibrated(int kind) {
    const auto result = session_->calibration();
    if (kind != kJson && kind != kCsv) return true;  // a report or plot says what it is
    if (!result || result->outcome == CalibrationOutcome::Calibrated) return true;
    QMessageBox box(QMessageBox::Warning, tr("Export"),
                    tr("This result is not calibrated (%1). Export it anyway?")
                        .arg(outcomeTitle(outcomeOf(*result))),
                    QMessageBox::Yes | QMessageBox::No, this);
    box.setObjectName("exportUncalibratedBox");
    box.setDefaultButton(QMessageBox::No);
    box.button(QMessageBox::Yes)->setText(tr("Export anyway"));
    return box.exec() == QMessageBox::Yes;
}

void CalibrationPanel::exportWithDialog(int kind) {
    if (!confirmExportOfUncalibrated(kind)) return;
    QSettings s;
    const QString dir = s.value("folders/export", QDir::homePath()).toString();
    static const char* names[] = {"calibration.json", "corrected.csv", "calibration-report.pdf",
                                  "ct-before-after.png"};
    const QString filters[] = {
        tr("Calibration (*.json)"), tr("Log (*.csv)") + ";;" + tr("Geosoft XYZ (*.xyz)"),
        tr("PDF report (*.pdf)"), tr("Image (*.png);;Vector image (*.svg);;PDF (*.pdf)")};
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export"), QDir(dir).filePath(names[kind]), filters[kind]);
    if (path.isEmpty()) return;
    s.setValue("folders/export", QFileInfo(path).absolutePath());
    Status st;
    switch (kind) {
        case kJson:
            st = exportCalibration(path);
            break;
        case kCsv:
            st = exportCorrectedLog(path);
            break;
        case kReport:
            st = exportReport(path);
            break;
        default:
            st = exportPlot(path);
            break;
    }
    if (st.ok())
        showMessage([p = QDir::toNativeSeparators(path)] { return tr("Wrote %1").arg(p); }, false);
    else
        showMessage(
            [m = QString::fromStdString(st.message)] { return tr("Export failed: %1").arg(m); },
            true);
}

void CalibrationPanel::loadCalibrationWithDialog() {
    QSettings s;
    const QString dir = s.value("folders/calibration", QDir::homePath()).toString();
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Load calibration"), dir, tr("Calibration (*.json)"));
    if (path.isEmpty()) return;
    s.setValue("folders/calibration", QFileInfo(path).absolutePath());
    stack_->setCurrentIndex(1);
    tabs_->setCurrentWidget(apply_);
    const Status st = apply_->loadFile(path);
    if (!st.ok()) showMessage(QString::fromStdString(st.message), true);
}

}  // namespace tensorcal::ui
