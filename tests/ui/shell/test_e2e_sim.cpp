// SPDX-License-Identifier: GPL-3.0-or-later
// End to end through the real serial path: tensorcal-sim on a pseudo-terminal, the
// application's serial source reading it (offscreen), the guided procedure walked, the
// calibration run and exported; the exported file is checked against the simulator's truth
// file and the sample count against what the simulator says it delivered.
#include <QApplication>
#include <QComboBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include "acquire/acq_banner.h"
#include "acquire/acquisition_panel.h"
#include "acquire/guide_panel.h"
#include "calibrate/calibration_panel.h"
#include "session/journal_session.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "shell/session_actions.h"
#include "shell/session_dialog.h"
#include "sources/serial_source.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/journal.h"
#include "tensorcal/log_io.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

// tensorcal-sim as a child process; the first stdout line is the pty slave.
class Simulator {
  public:
    bool start(const QStringList& args) {
        process_.start(QStringLiteral(TENSORCAL_BIN_DIR "/tensorcal-sim"), args);
        if (!process_.waitForStarted(10000)) return false;
        while (!process_.canReadLine())
            if (!process_.waitForReadyRead(10000)) return false;
        slave_ = QString::fromUtf8(process_.readLine()).trimmed();
        return slave_.startsWith("/dev/");
    }
    int finish() {
        // waitForFinished() is false for a process that already ended: not a failure.
        if (process_.state() != QProcess::NotRunning && !process_.waitForFinished(30000)) return -1;
        return process_.exitCode();
    }
    QString slave() const { return slave_; }
    QString stderrText() { return QString::fromUtf8(process_.readAllStandardError()); }
    ~Simulator() {
        if (process_.state() != QProcess::NotRunning) {
            process_.kill();
            process_.waitForFinished(5000);
        }
    }

  private:
    QProcess process_;
    QString slave_;
};

// Screenshots for the README (tests/scripts/record_flow.sh sets TENSORCAL_RECORD_DIR).
class Recorder {
  public:
    Recorder() : dir_(qEnvironmentVariable("TENSORCAL_RECORD_DIR")) {}
    bool active() const { return !dir_.isEmpty(); }
    void shot(QWidget* window, const QString& name) {
        if (!active()) return;
        QDir().mkpath(dir_);
        window->grab().save(QString("%1/flow-%2.png").arg(dir_, name));
    }

  private:
    QString dir_;
};

// The stream speed: as fast as the port reads, unless recording (then visibly live).
QString streamSpeed() {
    return Recorder().active() ? qEnvironmentVariable("TENSORCAL_RECORD_SPEED", "20") : "0";
}

QJsonObject readJson(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

struct Flow {
    std::size_t stored = 0;
    quint64 written = 0;
    bool hung_up = false;
    QString banner;
};

// Streams the simulator into a main window until the device hangs up at the end.
Flow acquire(MainWindow& window, Simulator& sim, const QString& stats, const QString& journal,
             Recorder* recorder = nullptr) {
    Flow f;
    window.acquisition()->setJournalDirectory(journal);
    SerialSettings serial;
    serial.port = sim.slave();
    if (!window.acquisition()->startSerial(serial)) return f;
    // The source stops by itself when the pty is closed (end of stream or injected hang-up).
    QElapsedTimer t;
    t.start();
    int frame = 0;
    while (t.elapsed() < 60000) {
        QTest::qWait(50);
        if (recorder && t.elapsed() > 1000 * (frame + 1))
            recorder->shot(&window, QString("acquire-%1").arg(++frame, 2, 10, QChar('0')));
        AcqSource* src = window.acquisition()->source();
        if (!src || !src->running()) break;
    }
    sim.finish();
    QTest::qWait(200);  // let the last batch and the guide's timer land
    window.acquisition()->guide()->poll();
    const QJsonObject st = readJson(stats);
    f.stored = window.session()->size();
    f.written = static_cast<quint64>(st.value("samples_written").toDouble(-1));
    f.hung_up = st.value("hung_up").toBool();
    f.banner = window.acquisition()->bannerText();
    return f;
}

// Runs `act` on the next modal dialog once it is shown (QDialog::exec blocks the test).
void onNextModal(std::function<void(QWidget*)> act) {
    auto* timer = new QTimer;
    QObject::connect(timer, &QTimer::timeout, [timer, act] {
        if (QWidget* w = QApplication::activeModalWidget()) {
            timer->stop();
            timer->deleteLater();
            act(w);
        }
    });
    timer->start(20);
}

bool waitUntilStopped(MainWindow& window, int timeout_ms) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeout_ms) {
        QTest::qWait(50);
        AcqSource* src = window.acquisition()->source();
        if (!src || !src->running()) return true;
    }
    return false;
}

QString pdfText(const QString& pdf) {
    QProcess p;
    p.start("pdftotext", {"-layout", pdf, "-"});
    if (!p.waitForFinished(30000)) return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}

CalibrationFile calibrateAndExport(MainWindow& window, const QString& path) {
    CalibrationPanel* cal = window.calibration();
    if (!cal->startCalibration()) return {};
    QElapsedTimer t;
    t.start();
    while (cal->isRunning() && t.elapsed() < 60000) QTest::qWait(50);
    if (cal->isRunning() || !cal->exportCalibration(path).ok()) return {};
    const CalibrationFileResult r = readCalibrationFile(path.toStdString());
    return r.status.ok() ? r.file : CalibrationFile{};
}

}  // namespace

class TestE2eSim : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("TensorCalTest");
        QCoreApplication::setApplicationName("test_e2e_sim");
    }

    // Noise-free guided turntable with the paper's errors: every sample stored, the guide
    // finished with enough data, and the exported P3, P4 within 1e-6 of the truth.
    void guidedProcedureRecoversTheTruth() {
        QTemporaryDir dir;
        const QString truth = dir.filePath("truth.json"), stats = dir.filePath("stats.json");
        Simulator sim;
        QVERIFY(sim.start({"--scenario", "turntable", "--rate", "20", "--speed", streamSpeed(),
                           "--truth", truth, "--stats", stats}));
        MainWindow window;
        window.resize(1280, 800);
        window.show();
        Recorder recorder;
        const Flow f = acquire(window, sim, stats, dir.filePath("journal"), &recorder);
        recorder.shot(&window, "guide-done");
        QVERIFY2(f.written > 2000, qPrintable(sim.stderrText()));
        QCOMPARE(static_cast<quint64>(f.stored), f.written);
        GuidePanel* guide = window.acquisition()->guide();
        QVERIFY2(guide->state().finished, qPrintable(guide->instructionText()));
        QVERIFY2(guide->assessment().enough, qPrintable(guide->verdictText()));

        const CalibrationFile got = calibrateAndExport(window, dir.filePath("cal.json"));
        if (recorder.active()) {
            window.showPanel(window.calibration());
            QTest::qWait(300);
            recorder.shot(&window, "calibrated");
        }
        QCOMPARE(got.correction.sensors.size(), std::size_t(4));
        const CalibrationFileResult want = readCalibrationFile(truth.toStdString());
        QVERIFY(want.status.ok());
        for (int s = 2; s < 4; ++s) {
            const SensorCorrection& g = got.correction.sensors[s];
            const SensorCorrection& w = want.file.correction.sensors[s];
            const double dP = (g.P - w.P).cwiseAbs().maxCoeff();
            const double dQ = (g.Q_nT - w.Q_nT).cwiseAbs().maxCoeff();
            qInfo("sensor %d: max |dP| = %.3g, max |dQ| = %.3g nT", s + 1, dP, dQ);
            QVERIFY2(dP < 1e-6, qPrintable(QString("P%1 off by %2").arg(s + 1).arg(dP)));
            // 1e-6 in P is 0.055 nT at 55000 nT: the same accuracy for Q.
            QVERIFY2(dQ < 0.055, qPrintable(QString("Q%1 off by %2 nT").arg(s + 1).arg(dQ)));
        }
    }

    // 0.1 nT noise: each estimated P and Q entry within 3 reported standard deviations.
    void noisyRunIsWithinThreeSigma() {
        QTemporaryDir dir;
        const QString truth = dir.filePath("truth.json"), stats = dir.filePath("stats.json");
        Simulator sim;
        QVERIFY(sim.start({"--scenario", "turntable", "--dwell", "1", "--move", "0.5", "--rate",
                           "20", "--speed", "0", "--noise", "0.1", "--seed", "4", "--truth", truth,
                           "--stats", stats}));
        MainWindow window;
        window.show();
        const Flow f = acquire(window, sim, stats, dir.filePath("journal"));
        QCOMPARE(static_cast<quint64>(f.stored), f.written);
        const CalibrationFile got = calibrateAndExport(window, dir.filePath("cal.json"));
        QCOMPARE(got.correction.sensors.size(), std::size_t(4));
        QCOMPARE(got.correction_sd.sensors.size(), std::size_t(4));
        const CalibrationFileResult want = readCalibrationFile(truth.toStdString());
        QVERIFY(want.status.ok());
        double worst = 0.0;
        for (int s = 2; s < 4; ++s) {
            const SensorCorrection& g = got.correction.sensors[s];
            const SensorCorrection& w = want.file.correction.sensors[s];
            const SensorCorrection& sd = got.correction_sd.sensors[s];
            for (int r = 0; r < 3; ++r) {
                for (int c = 0; c < 3; ++c) {
                    QVERIFY(sd.P(r, c) > 0.0);
                    worst = std::max(worst, std::abs(g.P(r, c) - w.P(r, c)) / sd.P(r, c));
                }
                QVERIFY(sd.Q_nT(r) > 0.0);
                worst = std::max(worst, std::abs(g.Q_nT(r) - w.Q_nT(r)) / sd.Q_nT(r));
            }
        }
        qInfo("largest |estimate - truth| / sd over P3, Q3, P4, Q4: %.2f", worst);
        QVERIFY2(worst <= 3.0, qPrintable(QString("an entry is %1 sd from the truth").arg(worst)));
    }

    // A hang-up mid-stream: the port closes, every sample the simulator delivered is kept.
    void hangupLosesNoSample() {
        QTemporaryDir dir;
        const QString stats = dir.filePath("stats.json");
        Simulator sim;
        QVERIFY(sim.start({"--scenario", "turntable", "--rate", "100", "--speed", "0", "--fault",
                           "hangup", "--fault-at", "37.5", "--stats", stats}));
        MainWindow window;
        window.show();
        const Flow f = acquire(window, sim, stats, dir.filePath("journal"));
        QVERIFY(f.hung_up);
        QCOMPARE(f.written, quint64(3750));  // 37.5 s at 100 Hz
        QCOMPARE(static_cast<quint64>(f.stored), f.written);
        QVERIFY2(!f.banner.isEmpty(), "the unplug is not shown to the operator");
    }

    // The operator's whole session: details entered in the dialog, the session saved, the
    // device hanging up and reconnected on the same link (the journal keeps every sample),
    // saved again with Ctrl+S, calibrated, the report exported. The calibration file names
    // and fingerprints the saved log; the report names it, the operator and the site.
    void operatorSessionIsTraceable() {
        QTemporaryDir dir;
        const QString link = dir.filePath("ttyTCS0"), saved = dir.filePath("session-e2e.csv");
        MainWindow window;
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        AcquisitionPanel* acq = window.acquisition();
        acq->setJournalDirectory(dir.filePath("journal"));

        bool filled = false;
        onNextModal([&](QWidget* w) {
            auto* d = qobject_cast<SessionDialog*>(w);
            if (!d) return;
            d->findChild<QLineEdit*>("sessionOperator")->setText("Ada Lovelace");
            d->findChild<QLineEdit*>("sessionSite")->setText("Hut 3, quiet site");
            d->findChild<QComboBox*>("sessionInstrument")->setCurrentText("TC-7 cross array");
            d->findChild<QLineEdit*>("sessionSerials")->setText("S1 1042, S2 1043");
            d->findChild<QPlainTextEdit*>("sessionNotes")->setPlainText("first line\nsecond");
            filled = true;
            d->accept();
        });
        QVERIFY(window.sessionActions()->editDetails());
        QVERIFY(filled);

        // First connection: the device hangs up after 20 s of stream.
        const QString stats1 = dir.filePath("s1.json"), stats2 = dir.filePath("s2.json");
        Simulator sim1;
        QVERIFY(sim1.start({"--scenario", "turntable", "--rate", "20", "--speed", "0", "--fault",
                            "hangup", "--fault-at", "20", "--link", link, "--stats", stats1}));
        SerialSettings serial;
        serial.port = link;
        QVERIFY(acq->startSerial(serial));
        QVERIFY(waitUntilStopped(window, 60000));
        QCOMPARE(sim1.finish(), 0);  // a hang-up is the scenario, not a simulator error
        QTest::qWait(200);
        const quint64 first = quint64(readJson(stats1).value("samples_written").toDouble(-1));
        QCOMPARE(first, quint64(400));
        QCOMPARE(quint64(window.session()->size()), first);
        QVERIFY(window.session()->unsavedSamples() == first);
        QVERIFY(window.sessionActions()->saveTo(saved).ok());
        QCOMPARE(window.session()->unsavedSamples(), std::size_t(0));
        QCOMPARE(window.session()->source(), saved);

        // The same link comes back: Reconnect continues the session and its journal.
        const QString journal = acq->journal()->currentPath();
        QVERIFY2(!journal.isEmpty(), "the journal was closed by the hang-up");
        QVERIFY(acq->banner()->isVisible());
        Simulator sim2;
        QVERIFY(sim2.start({"--scenario", "turntable", "--rate", "20", "--speed", "0", "--link",
                            link, "--stats", stats2}));
        QCOMPARE(acq->banner()->button(0)->text(), QString("Reconnect"));
        acq->banner()->button(0)->click();
        QVERIFY(acq->source() && acq->source()->running());
        QCOMPARE(acq->journal()->currentPath(), journal);
        QVERIFY(waitUntilStopped(window, 60000));
        sim2.finish();
        QTest::qWait(300);
        const quint64 second = quint64(readJson(stats2).value("samples_written").toDouble(-1));
        QVERIFY2(second > 2000, qPrintable(sim2.stderrText()));
        const quint64 total = first + second;
        QCOMPARE(quint64(window.session()->size()), total);
        // Every sample on disk: the journal holds both connections' samples.
        QVERIFY(acq->journal()->writer());
        QVERIFY(acq->journal()->writer()->flush().ok());
        LogReadOptions partial;
        partial.allow_empty = true;
        const LogReadResult on_disk = readLog(journal.toStdString(), partial);
        QVERIFY2(on_disk.status.ok(), on_disk.status.message.c_str());
        QCOMPARE(quint64(on_disk.log.samples.size()), total);
        // The saved log no longer holds every sample: it is not named as the data's file.
        QCOMPARE(window.session()->unsavedSamples(), std::size_t(second));
        QVERIFY(window.session()->source() != saved);

        // Ctrl+S writes the whole session to the same log, with the details as metadata.
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QTest::keyClick(&window, Qt::Key_S, Qt::ControlModifier);
        QCOMPARE(window.session()->unsavedSamples(), std::size_t(0));
        const LogReadResult log = readLog(saved.toStdString());
        QVERIFY2(log.status.ok(), log.status.message.c_str());
        QCOMPARE(quint64(log.log.samples.size()), total);
        QCOMPARE(*log.log.meta("operator"), std::string("Ada Lovelace"));
        QCOMPARE(*log.log.meta("site"), std::string("Hut 3, quiet site"));
        QCOMPARE(*log.log.meta("instrument"), std::string("TC-7 cross array"));
        QCOMPARE(*log.log.meta("array_serials"), std::string("S1 1042, S2 1043"));
        QCOMPARE(*log.log.meta("notes"), std::string("first line second"));

        const CalibrationFile cal = calibrateAndExport(window, dir.filePath("cal.json"));
        QCOMPARE(cal.correction.sensors.size(), std::size_t(4));
        QCOMPARE(QString::fromStdString(cal.log_path), saved);
        QCOMPARE(cal.log_sha256, sha256File(saved.toStdString()));
        const QString pdf = dir.filePath("report.pdf");
        const Status rep = window.calibration()->exportReport(pdf);
        QVERIFY2(rep.ok(), rep.message.c_str());
        const QString text = pdfText(pdf);
        QVERIFY2(text.contains("session-e2e.csv"), qPrintable(text.left(2000)));
        QVERIFY2(text.contains("Ada Lovelace"), qPrintable(text.left(2000)));
        QVERIFY2(text.contains("Hut 3, quiet site"), qPrintable(text.left(2000)));
        QVERIFY(text.contains(QString::fromStdString(cal.log_sha256).left(16)));
    }
};

QTEST_MAIN(TestE2eSim)
#include "test_e2e_sim.moc"
