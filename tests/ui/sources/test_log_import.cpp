// SPDX-License-Identifier: GPL-3.0-or-later
// Opening another program's CSV in the GUI: the BROAD capture as its producer wrote it loads
// (its unit is in the column names), the ck-explorer board's (no unit, no time) is refused
// with what to name, and a real tensorcal log still goes to the log reader. In the window, the
// one-sensor capture gets no tensor words: the guide says there is no quick C_T check and
// offers the one-sensor plan, the |B| plot lists only |B1|, and no C_T view is offered.
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>
#include <QComboBox>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "acquire/acquisition_panel.h"
#include "acquire/guide_panel.h"
#include "calibrate/calib_settings.h"
#include "calibrate/calibration_panel.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "sources/log_loader.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"
#include "widgets/live_plot.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {
// The same turntable positions, in the same order.
bool sameSteps(const ProcedurePlan& a, const ProcedurePlan& b) {
    if (a.steps.size() != b.steps.size()) return false;
    for (std::size_t k = 0; k < a.steps.size(); ++k)
        if (a.steps[k].tilt_axis != b.steps[k].tilt_axis ||
            a.steps[k].tilt_deg != b.steps[k].tilt_deg ||
            a.steps[k].heading_deg != b.steps[k].heading_deg)
            return false;
    return true;
}
}  // namespace

class TestLogImport : public QObject {
    Q_OBJECT
    struct Outcome {
        std::shared_ptr<Dataset> log;
        QString note, error;
    };
    static Outcome load(const QString& path) {
        LogLoader loader;
        Outcome out;
        bool done = false;
        connect(&loader, &LogLoader::loaded,
                [&](const QString&, std::shared_ptr<Dataset> l, const QString& n) {
                    out.log = std::move(l);
                    out.note = n;
                    done = true;
                });
        connect(&loader, &LogLoader::failed, [&](const QString&, const QString& m) {
            out.error = m;
            done = true;
        });
        loader.load(path);
        if (!QTest::qWaitFor([&] { return done; }, 20000)) out.error = "timed out";
        return out;
    }

  private slots:
    void initTestCase() { useTestSettings("test_log_import"); }

    void broadCaptureLoadsAsItIs() {
        const QString path =
            QString(TENSORCAL_TEST_DATA) + "/broad/02_undisturbed_slow_rotation_B_every20.csv";
        const Outcome o = load(path);
        QVERIFY2(o.error.isEmpty(), qPrintable(o.error));
        QVERIFY(o.log);
        QCOMPARE(o.log->geometry.sensorCount(), 1);
        // Every data row of the slice (its first line is the header).
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const int rows = int(f.readAll().count('\n')) - 1;
        QCOMPARE(int(o.log->samples.size()), rows);
        // First row of the file: 0.4058 uT -> 405.8 nT, exactly the decimal.
        QCOMPARE(o.log->samples[0].b_nT[0].x(), 405.8);
        QVERIFY2(o.note.contains("Imported") && o.note.contains("mag_x_uT"), qPrintable(o.note));
    }

    // Calibrate on the one-sensor capture: the paper model (the default) cannot apply, so the
    // panel says it uses the scalar model, and the |B| spread falls (as tensorcal-cli's
    // calibrate --model scalar on the same slice: 1033 -> 839 nT RMS, test_cli_real_data).
    void oneSensorCalibratesWithTheScalarModel() {
        const Outcome o = load(QString(TENSORCAL_TEST_DATA) +
                               "/broad/02_undisturbed_slow_rotation_B_every20.csv");
        QVERIFY(o.log);
        SessionStore session;
        CalibrationPanel panel(&session);
        panel.resize(1280, 820);
        panel.show();
        CalibrationOptions paper;
        paper.model = ModelKind::Paper;
        panel.findChild<CalibSettingsWidget*>()->setOptions(paper);
        session.replace(*o.log, "broad slice");
        QSignalSpy done(&panel, &CalibrationPanel::calibrationFinished);
        QVERIFY(panel.startCalibration());
        QVERIFY(done.wait(60000));
        const auto r = panel.lastResult();
        QVERIFY(r);
        QCOMPARE(r->model, ModelKind::Scalar);
        QCOMPARE(r->outcome, CalibrationOutcome::Calibrated);
        QVERIFY2(r->field_after.rms < r->field_before.rms,
                 qPrintable(QString("%1 -> %2").arg(r->field_before.rms).arg(r->field_after.rms)));
        bool said = false;
        for (QLabel* l : panel.findChildren<QLabel*>())
            said = said || l->text().contains("the error model is set to scalar");
        QVERIFY(said);
    }

    // File > Open of the one-sensor capture, as the operator does it.
    void oneSensorLogHasNoTensorWords() {
        MainWindow window;
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy loaded(window.acquisition(), &AcquisitionPanel::logLoaded);
        window.acquisition()->openLog(QString(TENSORCAL_TEST_DATA) +
                                      "/broad/02_undisturbed_slow_rotation_B_every20.csv");
        QVERIFY(loaded.wait(20000));
        QCOMPARE(window.session()->geometry().sensorCount(), 1);
        // The guide's verdict: no quick calibration ran, so no "max C_T 0 -> 0.00 nT/m".
        QTRY_VERIFY(!window.acquisition()->guide()->verdictText().isEmpty());
        const QString verdict = window.acquisition()->guide()->verdictText();
        QVERIFY2(!verdict.contains("C_T 0") && !verdict.contains("-> 0.00"), qPrintable(verdict));
        QVERIFY2(verdict.contains("One sensor: no gradient tensor, so no quick C_T check"),
                 qPrintable(verdict));
        // The |B| plot: one curve drawn and listed, |B1|.
        QStringList listed;
        for (QwtPlotItem* item :
             window.acquisition()->livePlot()->plot(1)->itemList(QwtPlotItem::Rtti_PlotCurve))
            if (item->isVisible() && item->testItemAttribute(QwtPlotItem::Legend))
                listed << item->title().text();
        QCOMPARE(listed, QStringList{"|B1|"});
        QCOMPARE(window.acquisition()->livePlot()->sensorCount(), 1);
        // No "C_T only" choice for a plot that is not there, and the guide's plan is the
        // one-sensor plan (one pass, no turntable-for-four words).
        auto* right = window.acquisition()->livePlot()->findChild<QComboBox*>("plotRight");
        QVERIFY(right && !right->isVisible());
        QVERIFY(!window.acquisition()->livePlot()->plot(2)->isVisible());
        GuidePanel* guide = window.acquisition()->guide();
        QVERIFY(sameSteps(guide->plan(), oneSensorPlan()));
        QVERIFY2(!guide->planText().contains("turntable"), qPrintable(guide->planText()));
        auto* mode = guide->findChild<QComboBox*>("guideMode");
        QVERIFY(mode && !mode->isEnabled());
        QVERIFY2(!mode->currentText().contains("four sensors"), qPrintable(mode->currentText()));
    }

    void boardWithoutUnitSaysWhatToName() {
        const Outcome o =
            load(QString(TENSORCAL_TEST_DATA) + "/ck-explorer/acc_mag_log_first4000.csv");
        QVERIFY(!o.log);
        QVERIFY2(o.error.contains("is not a TensorCal log") && o.error.contains("--unit") &&
                     o.error.contains("tensorcal-cli import"),
                 qPrintable(o.error));
    }

    void aTensorcalLogStillGoesToTheReader() {
        QTemporaryDir dir;
        const QString path = dir.filePath("paper.csv");
        QVERIFY(writeLog(path.toStdString(), simulate(paperScenario()).log).ok());
        const Outcome o = load(path);
        QVERIFY2(o.error.isEmpty(), qPrintable(o.error));
        QCOMPARE(int(o.log->samples.size()), 360);
        QVERIFY(!o.note.contains("Imported"));
    }
};

QTEST_MAIN(TestLogImport)
#include "test_log_import.moc"
