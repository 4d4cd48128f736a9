// SPDX-License-Identifier: GPL-3.0-or-later
// The acquisition panel end to end, offscreen: the demo streaming into store, ring, plots
// and journal; log loading (good and bad); journal recovery after a simulated crash; the
// guide's step logic on simulated data fed through the session store.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <qwt_plot.h>
#include <qwt_text.h>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <thread>

#include "acquire/acq_pipeline.h"
#include "acquire/acquisition_panel.h"
#include "acquire/guide_panel.h"
#include "session/journal_session.h"
#include "session/ring_buffer.h"
#include "session/session_store.h"
#include "tensorcal/log_io.h"
#include "tensorcal/procedure.h"
#include "widgets/live_plot.h"

using namespace tensorcal;
using namespace tensorcal::ui;

class TestAcqPanel : public QObject {
    Q_OBJECT
  private slots:
    // One raw/corrected choice for the three live plots, said on each: a calibration
    // changes nothing until the operator chooses corrected values, then every plot (B, |B|,
    // C_T) shows them, the samples already plotted included.
    void rawOrCorrectedIsOneChoiceSaidOnEveryPlot() {
        QTemporaryDir dir;
        SessionStore store;
        AcquisitionPanel panel(&store);
        panel.setJournalDirectory(dir.path());
        store.replace(Dataset{}, "test");
        // A gradient: each sensor reads a little more along x than the one before.
        auto batch = [](int n, double t0_s) {
            std::vector<Sample> out;
            for (int k = 0; k < n; ++k) {
                Sample s;
                s.t_s = t0_s + 0.01 * k;
                for (int i = 0; i < 4; ++i)
                    s.b_nT[std::size_t(i)] =
                        Eigen::Vector3d(20000.0 + 150.0 * i, 3000.0 - 40.0 * i, 45000.0 + 7.0 * k);
                out.push_back(s);
            }
            return out;
        };
        panel.pipeline()->push(batch(50, 0.0));
        auto last = [&](int channel) {
            QVector<QPointF> points;
            panel.ring()->visible(channel, -1.0, 100.0, 1000, points);
            return points.isEmpty() ? 0.0 : points.back().y();
        };
        LivePlot* plot = panel.livePlot();
        auto titles = [&] {
            QStringList out;
            for (int p = 0; p < 3; ++p) out << plot->plot(p)->axisTitle(QwtPlot::yLeft).text();
            return out;
        };
        auto* values = plot->findChild<QComboBox*>("plotValues");
        QVERIFY(values && !values->isEnabled());
        for (const QString& t : titles()) QVERIFY2(t.endsWith(", raw"), qPrintable(t));
        const double ct = last(channel::kCT), bx = last(channel::component(0, 0)),
                     b2 = last(channel::total(1));
        QVERIFY(ct > 100.0);  // 150 nT over the 0.2 m baseline: a real gradient

        // Every reading doubled (P = 2 I, Q = 0): B, |B| and C_T double.
        auto result = std::make_shared<CalibrationResult>();
        SensorCorrection twice;
        twice.P = 2.0 * Eigen::Matrix3d::Identity();
        result->correction.sensors.assign(4, twice);
        store.setCalibration(result);
        QVERIFY(values->isEnabled());
        QCOMPARE(last(channel::kCT), ct);  // nothing changes by itself
        for (const QString& t : titles()) QVERIFY2(t.endsWith(", raw"), qPrintable(t));

        values->setCurrentIndex(1);
        QVERIFY(plot->showsCorrected());
        for (const QString& t : titles()) QVERIFY2(t.endsWith(", corrected"), qPrintable(t));
        QCOMPARE(panel.ring()->size(), store.size());  // the plotted samples re-derived
        QVERIFY(std::abs(last(channel::kCT) - 2.0 * ct) < 1e-4 * ct);
        QVERIFY(std::abs(last(channel::component(0, 0)) - 2.0 * bx) < 1e-4 * bx);
        QVERIFY(std::abs(last(channel::total(1)) - 2.0 * b2) < 1e-4 * b2);
        // New samples arrive corrected too.
        panel.pipeline()->push(batch(1, 1.0));
        QVERIFY(std::abs(last(channel::component(0, 0)) - 2.0 * bx) < 1e-4 * bx);
        QCOMPARE(panel.ring()->size(), std::size_t(51));

        // A new data set has no calibration: raw again, and said so.
        store.replace(Dataset{}, "other");
        QVERIFY(!plot->showsCorrected());
        QVERIFY(!values->isEnabled());
        for (const QString& t : titles()) QVERIFY2(t.endsWith(", raw"), qPrintable(t));
    }

    void demoStreamsIntoStoreRingPlotsAndJournal() {
        QTemporaryDir dir;
        SessionStore store;
        AcquisitionPanel panel(&store);
        panel.setJournalDirectory(dir.path());
        panel.resize(1300, 800);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        panel.startDemo();
        QVERIFY(panel.source() && panel.source()->running());
        QTRY_VERIFY_WITH_TIMEOUT(store.size() > 150, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(panel.livePlot()->frames() > 3, 5000);
        QVERIFY(panel.livePlot()->curvePoints(2, 0) > 10);  // C_T has points
        QVERIFY(panel.livePlot()->curvePoints(1, 3) > 10);  // |B4| has points
        panel.stopSource();
        const std::size_t n = store.size();
        QCOMPARE(panel.ring()->totalPushed(), quint64(n));
        // The demo is the paper's scenario: sensor 1 is ideal, |B1| = 55000 nT +- noise.
        const Dataset d = store.snapshot();
        QVERIFY(std::abs(d.samples.back().b_nT[0].norm() - 55000.0) < 5.0);
        // Stopping archived the journal with every sample.
        const QStringList files = QDir(dir.path()).entryList({"session-*.csv"}, QDir::Files);
        QCOMPARE(files.size(), 1);
        QVERIFY(!files.front().endsWith(".journal.csv"));
        const LogReadResult r = readLog((dir.path() + "/" + files.front()).toStdString());
        QVERIFY2(r.status.ok(), r.status.message.c_str());
        QCOMPARE(r.log.samples.size(), n);
        QCOMPARE(r.log.samples.back().b_nT[3], d.samples.back().b_nT[3]);
        QVERIFY(panel.statusText().contains("samples"));
    }

    void loadsALogInTheWorkerAndReportsBadLines() {
        QTemporaryDir dir;
        SimulationOptions o = paperScenario();
        o.noise_nT = 0.2;
        const Dataset log = simulate(o).log;
        const QString good = dir.path() + "/good.csv";
        QVERIFY(writeLog(good.toStdString(), log).ok());
        SessionStore store;
        AcquisitionPanel panel(&store);
        panel.setJournalDirectory(dir.path() + "/journal");
        QSignalSpy loaded(&panel, &AcquisitionPanel::logLoaded);
        panel.openLog(good);
        QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), 1, 10000);
        QCOMPARE(store.size(), std::size_t(360));
        QCOMPARE(store.source(), good);
        QCOMPARE(panel.ring()->size(), std::size_t(360));
        // A damaged row: the banner names the file and the line.
        QFile f(dir.path() + "/bad.csv");
        QVERIFY(f.open(QIODevice::WriteOnly));
        QByteArray text = QByteArray::fromStdString(logHeaderText(log));
        const int header_lines = text.count('\n');
        for (int k = 0; k < 5; ++k)
            text += QByteArray::fromStdString(logRowText(log, log.samples[k], k));
        text += "0.6,abc,1,2,3,4,5,6,7,8,9,10,11,12\n";
        f.write(text);
        f.close();
        panel.openLog(f.fileName());
        QTRY_VERIFY_WITH_TIMEOUT(!panel.loading() && !panel.bannerText().isEmpty(), 10000);
        const QString expected = QStringLiteral("bad.csv:%1").arg(header_lines + 6);
        QVERIFY2(panel.bannerText().contains(expected), qPrintable(panel.bannerText()));
        QCOMPARE(store.size(), std::size_t(360));  // the good session is kept
    }

    void recoversTheJournalOfACrashedSession() {
        QTemporaryDir dir;
        SimulationOptions o = paperScenario();
        const Dataset log = simulate(o).log;
        const QString path = dir.path() + "/session-20261214-010203-000.journal.csv";
        const pid_t child = fork();
        QVERIFY(child >= 0);
        if (child == 0) {
            JournalWriter w;
            if (!w.open(path.toStdString(), log).ok()) _exit(3);
            w.append(std::span(log.samples).first(300));
            while (w.written() < 300) std::this_thread::sleep_for(std::chrono::milliseconds(5));
            kill(getpid(), SIGKILL);
        }
        int status = 0;
        QCOMPARE(waitpid(child, &status, 0), child);
        QVERIFY(WIFSIGNALED(status));
        QFile::resize(path, QFileInfo(path).size() - 5);  // cut inside the final row

        SessionStore store;
        AcquisitionPanel panel(&store);
        panel.setJournalDirectory(dir.path());
        panel.checkForRecovery();
        QVERIFY2(panel.bannerText().contains("was not closed"), qPrintable(panel.bannerText()));
        const auto buttons = panel.findChildren<QPushButton*>();
        QPushButton* button = nullptr;
        for (QPushButton* b : buttons)
            if (b->text() == "Recover") button = b;
        QVERIFY(button);
        button->click();
        QCOMPARE(store.size(), std::size_t(299));
        QVERIFY2(panel.bannerText().contains("was dropped"), qPrintable(panel.bannerText()));
        QCOMPARE(store.snapshot().samples[298].b_nT[2], log.samples[298].b_nT[2]);
        // Retired, not deleted: the next start offers nothing.
        QVERIFY(!QFile::exists(path));
        QVERIFY(JournalSession(dir.path()).unfinished().isEmpty());
    }

    void guideStepsOnSimulatedData() {
        SessionStore store;
        GuidePanel guide(&store);
        const ProcedurePlan plan = turntablePlan();
        guide.setPlan(plan);
        SimulationOptions o = paperScenario();
        o.noise_nT = 0.3;
        ProcedureSimulator sim(o, plan);
        std::size_t i = 0;
        auto feed = [&](double until_s) {
            std::vector<Sample> chunk;
            for (; static_cast<double>(i) / 50.0 <= until_s; ++i)
                chunk.push_back(sim.sampleAt(static_cast<double>(i) / 50.0));
            store.append(chunk);
            guide.poll();
        };
        feed(0.2);  // still, but not for a window (0.3 s) yet
        QCOMPARE(guide.state().step, 0);
        QVERIFY2(guide.instructionText().contains("Step 1 of 72"),
                 qPrintable(guide.instructionText()));
        feed(1.6);
        QCOMPARE(guide.state().step, 1);
        QVERIFY2(guide.instructionText().contains("Hold still"),
                 qPrintable(guide.instructionText()));
        feed(3.0 * 12 - 1.0);  // the first tilt's last hold: turns about z only
        QCOMPARE(guide.state().step, 12);
        QVERIFY(!guide.assessment().enough);
        QVERIFY2(guide.verdictText().contains("not identifiable"), qPrintable(guide.verdictText()));
        QSignalSpy enough(&guide, &GuidePanel::enoughChanged);
        feed(sim.duration_s());
        QCOMPARE(guide.state().step, 72);
        QVERIFY(guide.state().finished);
        QVERIFY(guide.assessment().enough);
        QCOMPARE(enough.count(), 1);
        QVERIFY2(guide.verdictText().startsWith("Enough data"), qPrintable(guide.verdictText()));
        // A new session starts the guide over.
        store.clear();
        guide.poll();
        QCOMPARE(guide.state().step, 0);
    }
};

QTEST_MAIN(TestAcqPanel)
#include "test_acq_panel.moc"
