// SPDX-License-Identifier: GPL-3.0-or-later
// Green means calibrated at the noise floor. With real widgets: a calibrated fit whose
// held-out C_T is above 1.5 times the floor gets an amber banner that names the fix its log
// allows, in the GUI's words; the PDF report says the same; exporting a result that is not
// calibrated asks first, and No writes nothing.
#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "calibrate/calibration_panel.h"
#include "calibrate/export_kind.h"
#include "calibrate/results_view.h"
#include "report/report_writer.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {
// A calibrated result of 100 samples whose held-out C_T RMS is held_out_nT_m against a
// 0.5 nT/m noise floor.
std::shared_ptr<CalibrationResult> result(double held_out_nT_m) {
    auto r = std::make_shared<CalibrationResult>();
    r->correction = ArrayCorrection::identity(4);
    r->correction_sd = ArrayCorrection::identity(4);
    r->outcome = CalibrationOutcome::Calibrated;
    r->identifiable = true;
    r->samples = 100;
    Invariants inv;
    inv.CT_nT_m = 30.0;
    r->before.assign(100, inv);
    inv.CT_nT_m = held_out_nT_m;
    r->after.assign(100, inv);
    ValidationSummary v;
    v.folds = 5;
    v.cells = 30;
    v.quantity = "C_T";
    v.quantity_unit = "nT/m";
    v.unit = "nT/m";
    v.in_sample_rms = v.held_out_rms = held_out_nT_m;
    v.held_out_quantity_rms = held_out_nT_m;
    v.noise_floor = 0.5;
    r->validation = v;
    return r;
}

// Answers every modal dialog while it lives: a message box with No, any other dialog with
// Cancel; what it saw, in order ("box:NAME" or "dialog:CLASS").
struct ModalWatcher {
    QTimer timer;
    QStringList seen;
    ModalWatcher() {
        QObject::connect(&timer, &QTimer::timeout, [this] {
            QWidget* w = QApplication::activeModalWidget();
            if (!w) return;
            if (auto* box = qobject_cast<QMessageBox*>(w)) {
                seen << "box:" + box->objectName();
                box->button(QMessageBox::No)->click();
            } else if (auto* d = qobject_cast<QDialog*>(w)) {
                seen << QString("dialog:") + d->metaObject()->className();
                d->reject();
            }
        });
        timer.start(20);
    }
};
}  // namespace

class TestFloorBanner : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_floor_banner"); }

    void aboveTheFloorIsAmberWithTheFix() {
        ResultsView view;
        view.show();
        view.setLogTerms(true, true);
        view.setResult(result(2.0));  // 4 times the floor
        const QString text = view.bannerText();
        QVERIFY2(text.contains("Calibrated, above the noise floor"), qPrintable(text));
        QVERIFY(text.contains("the log has attitudes: estimate the site gradient"));
        QVERIFY(text.contains("the log has temperatures: add the temperature term"));
        QVERIFY(!text.contains("--"));
        auto* banner = view.findChild<QLabel*>("verdictBanner");
        QVERIFY(banner->styleSheet().contains("#9a5b00"));

        view.setLogTerms(false, true);
        view.setResult(result(2.0));
        QVERIFY(!view.bannerText().contains("site gradient"));
        QVERIFY(view.bannerText().contains("add the temperature term"));

        view.setResult(result(0.6));  // 1.2 times: at the floor, green, no advice
        QVERIFY2(!view.bannerText().contains("above the noise floor"),
                 qPrintable(view.bannerText()));
        QVERIFY(banner->styleSheet().contains("#1e7b34"));
    }

    void theReportSaysTheSame() {
        ReportInput in;
        in.result = *result(2.0);
        in.log.has_attitude = true;
        for (int k = 0; k < 100; ++k) in.log.samples.push_back(Sample{});
        in.log_name = "site.csv";
        QTemporaryDir dir;
        const QString pdf = dir.filePath("r.pdf");
        QVERIFY(writeReportPdf(pdf, in).ok());
        const QString t = toolOutput("pdftotext", {pdf, "-"}).simplified();
        QVERIFY2(t.contains("Calibrated, above the noise floor"), qPrintable(t.left(800)));
        QVERIFY(t.contains("the log has attitudes: estimate the site gradient"));
    }

    // Not a check: with TENSORCAL_SCREENSHOT_DIR set, the Calibrate tab with an amber banner
    // at 1024x700 and 1920x1080.
    void screenshots() {
        const QString out = qEnvironmentVariable("TENSORCAL_SCREENSHOT_DIR");
        if (out.isEmpty()) QSKIP("set TENSORCAL_SCREENSHOT_DIR to take screenshots");
        SimulationOptions o = paperScenario();
        o.log_attitude = true;
        const Dataset log = simulate(o).log;
        for (const QSize size : {QSize(1024, 700), QSize(1920, 1080)}) {
            MainWindow window;
            window.resize(size);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            window.session()->replace(log, "site.csv");
            window.showPanel(window.calibration());
            window.session()->setCalibration(result(2.0));
            QTest::qWait(300);
            QVERIFY(window.grab().save(QDir(out).filePath(
                QString("amber-%1x%2.png").arg(size.width()).arg(size.height()))));
        }
    }

    void exportingAnUncalibratedResultAsks() {
        SessionStore session;
        CalibrationPanel panel(&session);
        auto bad = result(2.0);
        bad->outcome = CalibrationOutcome::NotConverged;
        session.setCalibration(bad);
        ModalWatcher watcher;
        panel.exportWithDialog(kJson);  // No: nothing more opens
        QCOMPARE(watcher.seen, QStringList{"box:exportUncalibratedBox"});
        // Calibrated: straight to the file dialog, no question.
        session.setCalibration(result(0.6));
        watcher.seen.clear();
        panel.exportWithDialog(kJson);
        QCOMPARE(watcher.seen, QStringList{"dialog:QFileDialog"});
    }
};

QTEST_MAIN(TestFloorBanner)
#include "test_floor_banner.moc"
