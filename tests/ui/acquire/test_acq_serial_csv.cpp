// SPDX-License-Identifier: GPL-3.0-or-later
// CSV serial mode through a real pseudo-terminal: the test writes the log's own lines (header
// block, header row, rows) on the master side; the serial source reads the slave in CSV mode
// into the pipeline and the session store. Broken rows are counted and shown, never silent.
#include <unistd.h>

#include <QtTest>
#include <set>

#include "acquire/acq_pipeline.h"
#include "acquire/acquisition_panel.h"
#include "session/ring_buffer.h"
#include "session/session_store.h"
#include "sources/serial_source.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"
#include "ui/pty_fixture.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

// A simulated log with step and pass columns, as the log writer would save it.
Dataset simulatedLog(int n) {
    SimulationOptions o = paperScenario();
    o.orientations = n;
    o.noise_nT = 0.5;
    Dataset log = simulate(o).log;
    log.has_step = log.has_pass = true;
    for (std::size_t i = 0; i < log.samples.size(); ++i) {
        log.samples[i].step = static_cast<int>(i / 10);
        log.samples[i].pass = i % 2 ? 'B' : 'A';
    }
    return log;
}

constexpr std::size_t kTruncated = 700, kNotANumber = 1501;  // the two broken rows

// The log's text with row kTruncated cut short and a letter in a value of row kNotANumber,
// a comment in between and CRLF line ends in the second half; sent in ~4 kB chunks.
bool writeCsv(const Pty& pty, const Dataset& log) {
    std::string chunk = logHeaderText(log);
    for (std::size_t k = 0; k < log.samples.size(); ++k) {
        std::string row = logRowText(log, log.samples[k], k);
        if (k == kTruncated) row = row.substr(0, row.size() / 2) + "\n";
        if (k == kNotANumber) {
            const std::size_t c = row.find(',') + 1;  // the first character of b1x
            row = row.substr(0, c) + "x" + row.substr(c + 1);
        }
        if (k >= log.samples.size() / 2) row = row.substr(0, row.size() - 1) + "\r\n";
        if (k == 1000) chunk += "# operator: turntable paused\n";
        chunk += row;
        if (chunk.size() > 4096 || k + 1 == log.samples.size()) {
            if (!pty.write(chunk)) return false;
            chunk.clear();
            QCoreApplication::processEvents();
        }
    }
    return true;
}

// Every good row of `log` in the store, in order, with exactly its values.
bool storeHoldsGoodRows(const SessionStore& store, const Dataset& log, QString* why) {
    const Dataset d = store.snapshot();
    std::size_t j = 0;
    for (std::size_t k = 0; k < log.samples.size(); ++k) {
        if (k == kTruncated || k == kNotANumber) continue;
        if (j >= d.samples.size()) {
            *why = QStringLiteral("only %1 samples stored").arg(d.samples.size());
            return false;
        }
        const Sample& want = log.samples[k];
        const Sample& got = d.samples[j++];
        bool same = got.t_s == want.t_s && got.step == want.step && got.pass == want.pass;
        for (int i = 0; i < 4; ++i) same = same && got.b_nT[i] == want.b_nT[i];
        if (!same) {
            *why = QStringLiteral("row %1 (stored %2) differs: t %3 vs %4")
                       .arg(k)
                       .arg(j - 1)
                       .arg(got.t_s, 0, 'g', 17)
                       .arg(want.t_s, 0, 'g', 17);
            return false;
        }
    }
    if (j != d.samples.size()) {
        *why = QStringLiteral("%1 samples stored, %2 expected").arg(d.samples.size()).arg(j);
        return false;
    }
    return true;
}

}  // namespace

class TestAcqSerialCsv : public QObject {
    Q_OBJECT
  private slots:
    void csvLinesReachTheStoreExactly() {
        Pty pty;
        QVERIFY2(pty.master >= 0, "openpty failed");
        SessionStore store;
        LiveRing ring;
        AcqPipeline pipeline(&store, &ring);
        SerialSettings settings;
        settings.port = pty.slave;
        settings.mode = LineMode::CSV;
        SerialSource source(settings);
        QString error;
        QVERIFY2(source.start(&pipeline, &error), qPrintable(error));
        const Dataset log = simulatedLog(2500);
        QVERIFY(log.samples.size() > kNotANumber + 100);
        const std::size_t good = log.samples.size() - 2;
        QVERIFY(writeCsv(pty, log));
        QTRY_COMPARE_WITH_TIMEOUT(store.size(), good, 20000);
        QTest::qWait(200);  // nothing more arrives
        const ParserCounters c = source.counters();
        QCOMPARE(c.samples, quint64(good));
        QCOMPARE(c.malformed, quint64(2));  // the cut row and the one with a letter
        QCOMPARE(c.checksum_errors, quint64(0));
        QString why;
        QVERIFY2(storeHoldsGoodRows(store, log, &why), qPrintable(why));
        QCOMPARE(ring.totalPushed(), quint64(good));
        source.stop();
    }

    void panelShowsTheBrokenRows() {
        Pty pty;
        QVERIFY(pty.master >= 0);
        SessionStore store;
        AcquisitionPanel panel(&store);
        QTemporaryDir dir;
        panel.setJournalDirectory(dir.path());
        SerialSettings settings;
        settings.port = pty.slave;
        settings.mode = LineMode::CSV;
        QVERIFY(panel.startSerial(settings));
        const Dataset log = simulatedLog(2000);
        QVERIFY(writeCsv(pty, log));
        QTRY_COMPARE_WITH_TIMEOUT(store.size(), log.samples.size() - 2, 20000);
        QTRY_VERIFY2_WITH_TIMEOUT(panel.statusText().contains("2 unreadable lines"),
                                  qPrintable(panel.statusText()), 5000);
        QString why;
        QVERIFY2(storeHoldsGoodRows(store, log, &why), qPrintable(why));
        panel.shutdown();
    }
};

QTEST_MAIN(TestAcqSerialCsv)
#include "test_acq_serial_csv.moc"
