// SPDX-License-Identifier: GPL-3.0-or-later
// The whole results-side flow on a simulated log: calibrate, cancel once (latency measured,
// UI back to idle), calibrate again, export JSON, CSV, plots and the report PDF, and check
// each file against the core result and the simulator's truth.
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QTranslator>
#include <QtTest>

#include "calibrate/calib_apply_view.h"
#include "calibrate/calib_convergence_plot.h"
#include "calibrate/calib_settings.h"
#include "calibrate/calibration_panel.h"
#include "calibrate/compare_view.h"
#include "calibrate/export_files.h"
#include "calibrate/param_table.h"
#include "calibrate/results_view.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"
#include "tensorcal/tensor.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

SimulationResult paperLog(double noise_nT) {
    SimulationOptions o = paperScenario();
    o.noise_nT = noise_nT;
    o.seed = 7;
    SimulationResult sim = simulate(o);
    sim.log.setMeta("operator", "A. Tester");
    sim.log.setMeta("site", "Test field 3");
    sim.log.setMeta("sensor1_serial", "FG-1001");
    return sim;
}

double jsonNumber(const QJsonValue& v) {
    return v.toDouble(std::nan(""));
}

// A shown calibration panel on a session holding a log, as each panel test starts.
struct PanelOnLog {
    explicit PanelOnLog(const Dataset& log) : panel(&session) {
        panel.show();
        session.replace(log, "simulated paper scenario");
    }
    // Starts a run with the form's settings; true when it finished within a minute.
    bool calibrate() {
        const auto before = done.count();
        return panel.startCalibration() &&
               QTest::qWaitFor([&] { return done.count() > before; }, 60000);
    }

    SessionStore session;
    CalibrationPanel panel;
    QSignalSpy done{&panel, &CalibrationPanel::calibrationFinished};
};

}  // namespace

class TestCalibFlow : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_calib_flow"); }

    void emptySessionSaysWhatToDo() {
        SessionStore session;
        CalibrationPanel panel(&session);
        panel.show();
        QVERIFY(!panel.startCalibration());
        QVERIFY(panel.messageLabel()->text().contains("open a log"));
        QVERIFY(!panel.isRunning());
        QTemporaryDir dir;
        const Status st = panel.exportCalibration(dir.filePath("x.json"));
        QCOMPARE(st.code, StatusCode::BadInput);
        QVERIFY(!QFile::exists(dir.filePath("x.json")));
    }

    void wholeFlow() {
        const SimulationResult sim = paperLog(0.5);
        PanelOnLog f(sim.log);
        CalibrationPanel& panel = f.panel;
        const SessionStore& session = f.session;
        panel.resize(1280, 820);

        // A deliberately long DA-LM run, cancelled while the Dragonfly stage works.
        CalibrationOptions slow;
        slow.pipeline = Pipeline::DALM;
        slow.objective = Objective::CT;
        slow.da.population = 60;
        slow.da.iterations = 50000;
        panel.settings()->setOptions(slow);
        int ticks = 0;
        QTimer ticker;
        connect(&ticker, &QTimer::timeout, [&] { ++ticks; });
        ticker.start(10);
        QVERIFY(panel.startCalibration());
        QVERIFY(panel.isRunning());
        QVERIFY(!panel.calibrateButton()->isEnabled());
        QVERIFY(panel.cancelButton()->isEnabled());
        QTest::qWait(400);
        QVERIFY2(ticks > 0, "the event loop must keep running during a calibration");
        panel.cancelCalibration();
        QTRY_VERIFY_WITH_TIMEOUT(!panel.isRunning(), 20000);
        qInfo("cancel latency: %.1f ms (event-loop ticks during the run: %d)",
              panel.lastCancelLatencyMs(), ticks);
        QVERIFY(panel.lastCancelLatencyMs() >= 0.0);
        QVERIFY(panel.lastResult());
        QCOMPARE(panel.lastResult()->status.code, StatusCode::Cancelled);
        QVERIFY(panel.calibrateButton()->isEnabled());
        QVERIFY(!panel.cancelButton()->isEnabled());
        QVERIFY(!session.calibration());  // a cancelled run never replaces a calibration
        // Said as it is: how long it ran (at least the 0.4 s waited), and no earlier result.
        const QLabel* stage = panel.findChild<QLabel*>("stageLabel");
        QVERIFY(stage);
        auto ranSeconds = [&] {
            return stage->text().section("Cancelled after ", 1).section(" s", 0, 0).toDouble();
        };
        QVERIFY2(stage->text().endsWith("there is no calibration yet."), qPrintable(stage->text()));
        QVERIFY2(ranSeconds() >= 0.4 && ranSeconds() < 20.0, qPrintable(stage->text()));

        // Calibrate again with the defaults, to the end.
        panel.settings()->restoreDefaults();
        QVERIFY(f.calibrate());
        const auto result = session.calibration();
        QVERIFY(result);
        QVERIFY2(result->status.ok(), result->status.message.c_str());
        QVERIFY(result->identifiable);
        QCOMPARE(int(result->before.size()), 360);
        QVERIFY(panel.results()->banner()->text().contains("Calibrated"));
        // Cancelled with a calibration in hand: that one is kept, and said to be.
        panel.settings()->setOptions(slow);
        QVERIFY(panel.startCalibration());
        QTest::qWait(200);
        panel.cancelCalibration();
        QTRY_VERIFY_WITH_TIMEOUT(!panel.isRunning(), 20000);
        QVERIFY2(stage->text().endsWith("the previous calibration is kept."),
                 qPrintable(stage->text()));
        QCOMPARE(session.calibration(), result);
        panel.settings()->restoreDefaults();

        // The estimate against the simulator's truth (Table 1, 0.5 nT noise).
        const ArrayCorrection truth = relativeTruth(sim.truth);
        for (int s : {2, 3}) {
            const auto& est = result->correction.sensors[std::size_t(s)];
            const auto& tru = truth.sensors[std::size_t(s)];
            QVERIFY2((est.P - tru.P).cwiseAbs().maxCoeff() < 1e-4, "P differs from the truth");
            QVERIFY2((est.Q_nT - tru.Q_nT).cwiseAbs().maxCoeff() < 2.0, "Q differs from truth");
        }
        // Before ~1e3 nT/m, after at the noise level: the plot and numbers show both.
        QVERIFY(result->ct_before.max > 1000.0);
        QVERIFY(result->ct_after.max < 50.0);

        // The parameter table shows both estimated sensors, P rows and Q with sd.
        QTableWidget* table = panel.parameters()->correctionTable();
        QCOMPARE(table->rowCount(), 8);
        QCOMPARE(table->item(0, 0)->text(), QString("Sensor 3"));
        const QString p00 = QString::number(result->correction.sensors[2].P(0, 0), 'f', 6);
        QVERIFY2(table->item(0, 2)->text().startsWith(p00), qPrintable(table->item(0, 2)->text()));
        QVERIFY(table->item(0, 2)->text().contains(QString::fromUtf8("±")));
        QCOMPARE(panel.parameters()->physicalTable()->rowCount(), 8);

        QTemporaryDir dir;
        QVERIFY(dir.isValid());

        // JSON: the numbers equal the core result.
        const QString json_path = dir.filePath("cal.json");
        QVERIFY(panel.exportCalibration(json_path).ok());
        QFile jf(json_path);
        QVERIFY(jf.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(jf.readAll()).object();
        QCOMPARE(root.value("format").toString(), QString("tensorcal-calibration"));
        const QJsonArray sensors = root.value("sensors").toArray();
        QCOMPARE(sensors.size(), 4);
        for (int s = 0; s < 4; ++s) {
            const QJsonObject js = sensors[s].toObject();
            const auto& c = result->correction.sensors[std::size_t(s)];
            for (int i = 0; i < 3; ++i) {
                QCOMPARE(jsonNumber(js["Q"].toArray()[i]), c.Q_nT(i));
                for (int k = 0; k < 3; ++k)
                    QCOMPARE(jsonNumber(js["P"].toArray()[i].toArray()[k]), c.P(i, k));
            }
        }

        // The file applied to the session's stream gives the result's corrected C_T.
        CalibApplyView* apply = panel.applyView();
        QVERIFY(apply->loadFile(json_path).ok());
        QVERIFY(apply->fromFile());
        apply->refresh();
        QVERIFY(std::abs(apply->lastCorrectedCt() - result->after.back().CT_nT_m) <=
                1e-9 * (1.0 + result->after.back().CT_nT_m));
        QCOMPARE(apply->loadFile(dir.filePath("missing.json")).ok(), false);
        QVERIFY(apply->fromFile());  // a failed load keeps what was applied

        // Corrected CSV: the tensor of its readings is the result's "after" series.
        const QString csv_path = dir.filePath("corrected.csv");
        QVERIFY(panel.exportCorrectedLog(csv_path).ok());
        const LogReadResult back = readLog(csv_path.toStdString());
        QVERIFY2(back.status.ok(), back.status.message.c_str());
        QCOMPARE(back.log.samples.size(), sim.log.samples.size());
        for (std::size_t i = 0; i < back.log.samples.size(); i += 37) {
            const double ct =
                invariants(gradientTensor(back.log.geometry, back.log.samples[i].b_nT)).CT_nT_m;
            QVERIFY(std::abs(ct - result->after[i].CT_nT_m) <= 1e-6 * (1.0 + ct));
        }

        // The same as Geosoft XYZ (by suffix): its C_T column is the result's "after" series.
        const QString xyz_path = dir.filePath("corrected.xyz");
        QVERIFY(panel.exportCorrectedLog(xyz_path).ok());
        QFile xyz(xyz_path);
        QVERIFY(xyz.open(QIODevice::ReadOnly | QIODevice::Text));
        QStringList names;
        std::size_t xyz_rows = 0;
        while (!xyz.atEnd()) {
            const QString line = QString::fromUtf8(xyz.readLine()).trimmed();
            if (line.startsWith('/')) {
                names = line.mid(1).split(' ', Qt::SkipEmptyParts);  // the last names columns
                continue;
            }
            const QStringList cells = line.split(' ', Qt::SkipEmptyParts);
            QCOMPARE(cells.size(), names.size());
            if (xyz_rows % 37 == 0) {
                const double ct = cells[names.indexOf("CT_nT_m")].toDouble();
                QVERIFY(std::abs(ct - result->after[xyz_rows].CT_nT_m) <= 1e-6 * (1.0 + ct));
            }
            ++xyz_rows;
        }
        QCOMPARE(xyz_rows, sim.log.samples.size());

        // Plots in three formats.
        for (const char* suffix : {"png", "svg", "pdf"}) {
            const QString path = dir.filePath(QString("ct.%1").arg(suffix));
            QVERIFY(panel.exportPlot(path).ok());
            QVERIFY(QFileInfo(path).size() > 1000);
        }
        QVERIFY(!QImage(dir.filePath("ct.png")).isNull());
        QCOMPARE(panel.exportPlot(dir.filePath("ct.bmp")).code, StatusCode::BadInput);

        // Report PDF: pages and searchable text, including the parameter values.
        const QString pdf = dir.filePath("report.pdf");
        QVERIFY(panel.exportReport(pdf).ok());
        const QString info = toolOutput("pdfinfo", {pdf});
        // 3 pages, or 4 once the solver summary (stages, loss, validation) runs over.
        QVERIFY2(info.contains(QRegularExpression("Pages:\\s+[34]\\b")), qPrintable(info));
        const QString text = toolOutput("pdftotext", {"-layout", pdf, "-"});
        for (const QString& needle :
             {QString("Calibration report"), QString("A. Tester"), QString("Test field 3"),
              QString("FG-1001"), QString("Sensor 3"), QString("Sensor 4"), p00,
              QString::number(result->correction.sensors[3].Q_nT(1), 'f', 3),
              QString("Identifiability"), QString("Calibrated"),
              QString::fromStdString(logFingerprint(sim.log, "simulated paper scenario")).left(16)})
            QVERIFY2(text.contains(needle), qPrintable("missing in the report: " + needle));
    }

    void ctResidualReachesTheResult() {
        PanelOnLog f(paperLog(0.5).log);
        CalibrationPanel& panel = f.panel;
        CalibrationOptions o;
        o.pipeline = Pipeline::LM;
        o.objective = Objective::CT;
        o.ct_residual = CtResidual::PerSample;
        panel.settings()->setOptions(o);
        QCOMPARE(panel.settings()->options().ct_residual, CtResidual::PerSample);
        QVERIFY(f.calibrate());
        auto result = f.session.calibration();
        QVERIFY(result && result->ct_residual);
        QCOMPARE(*result->ct_residual, CtResidual::PerSample);
        QVERIFY(panel.results()->summary()->toPlainText().contains("per-sample C_T"));
        QVERIFY(panel.parameters()->note()->text().contains("per-sample C_T"));

        o.ct_residual = CtResidual::Entries;
        panel.settings()->setOptions(o);
        QVERIFY(f.calibrate());
        result = f.session.calibration();
        QVERIFY(result && result->ct_residual);
        QCOMPARE(*result->ct_residual, CtResidual::Entries);
        QVERIFY(panel.results()->summary()->toPlainText().contains("residual: tensor entries"));
    }

    void stageLabelAndConvergenceFollowTheData() {
        const SimulationResult sim = paperLog(0.5);
        PanelOnLog f(sim.log);
        CalibrationPanel& panel = f.panel;
        SessionStore& session = f.session;
        CalibrationOptions linear;
        linear.pipeline = Pipeline::Linear;
        linear.objective = Objective::Components;
        panel.settings()->setOptions(linear);
        QVERIFY(f.calibrate());
        QVERIFY(panel.stageLabel()->text().startsWith("Finished in"));
        QCOMPARE(panel.progressBar()->value(), 1000);

        // The closed form's drop: its initial and final cost, not only the final one.
        const auto result = session.calibration();
        QVERIFY(result);
        QCOMPARE(result->stages.front().stage, std::string("linear"));
        const QVector<QPointF> pts = panel.convergence()->stagePoints("linear");
        QCOMPARE(pts.size(), 2);
        QCOMPARE(pts.front().y(), result->stages.front().initial_cost);
        QCOMPARE(pts.back().y(), result->stages.front().final_cost);
        // Raw data are ~1e3 nT/m off, the fit at the 0.5 nT noise: many decades apart.
        QVERIFY(pts.front().y() > 1e4 * pts.back().y());

        // New data: the label no longer claims the current data are calibrated.
        const std::vector<Sample> more(sim.log.samples.begin(), sim.log.samples.begin() + 5);
        session.append(more);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.stageLabel()->text().startsWith("Finished"), 2000);
        QVERIFY2(panel.stageLabel()->text().startsWith(
                     "New data since the last calibration (5 more samples)"),
                 qPrintable(panel.stageLabel()->text()));
        QCOMPARE(panel.progressBar()->value(), 0);
        QVERIFY(session.calibration());  // the result itself is kept

        // Cleared: idle, and the convergence of a result that is gone is gone too.
        QVERIFY(f.calibrate());
        QVERIFY(panel.stageLabel()->text().startsWith("Finished in"));
        session.clear();
        QTRY_COMPARE_WITH_TIMEOUT(panel.stageLabel()->text(), QString("Idle."), 2000);
        QCOMPARE(panel.convergence()->pointCount(), 0);
        QVERIFY(panel.convergence()->stagePoints("linear").isEmpty());
    }

    // Not a check: with TENSORCAL_SCREENSHOT_DIR set (tests/scripts/screenshots_results.sh),
    // the main window after a calibration is saved as PNGs for the README.
    void screenshots() {
        const QString out = qEnvironmentVariable("TENSORCAL_SCREENSHOT_DIR");
        if (out.isEmpty()) QSKIP("set TENSORCAL_SCREENSHOT_DIR to take screenshots");
        // TENSORCAL_SCREENSHOT_LANG=zh_CN: the same views translated, to check they render.
        QTranslator translator;
        const QString lang = qEnvironmentVariable("TENSORCAL_SCREENSHOT_LANG");
        if (!lang.isEmpty()) {
            QVERIFY2(translator.load(QString(":/i18n/tensorcal_%1.qm").arg(lang)),
                     qPrintable("no translation " + lang));
            QCoreApplication::installTranslator(&translator);
        }
        const SimulationResult sim = paperLog(0.5);
        MainWindow window;
        window.resize(1400, 860);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.session()->replace(sim.log, "paper-scenario.csv");
        CalibrationPanel* panel = window.calibration();
        window.showPanel(panel);
        CalibrationOptions dalm;  // the paper's pipeline: its convergence is worth a look
        dalm.pipeline = Pipeline::DALM;
        dalm.objective = Objective::CT;
        panel->settings()->setOptions(dalm);
        QSignalSpy done(panel, &CalibrationPanel::calibrationFinished);
        QVERIFY(panel->startCalibration());
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 60000);
        QTest::qWait(200);
        auto grab = [&](const QString& name) {
            QTest::qWait(100);
            QVERIFY(window.grab().save(QDir(out).filePath(name)));
        };
        grab("results-invariants.png");
        panel->results()->setInvariant(InvariantKind::I1);
        grab("results-i1.png");
        panel->results()->setInvariant(InvariantKind::CT);
        panel->resultTabs()->setCurrentWidget(panel->parameters());
        grab("results-parameters.png");
        panel->resultTabs()->setCurrentWidget(panel->compare());
        QSignalSpy compared(panel->compare(), &CompareView::allFinished);
        QVERIFY(panel->compare()->start());
        QTRY_VERIFY_WITH_TIMEOUT(compared.count() == 1, 120000);
        grab("results-compare.png");
        panel->resultTabs()->setCurrentWidget(panel->applyView());
        grab("results-apply.png");
        QVERIFY(panel->exportReport(QDir(out).filePath("report.pdf")).ok());
        window.session()->clear();
        grab("results-empty.png");
    }
};

QTEST_MAIN(TestCalibFlow)
#include "test_calib_flow.moc"
