// SPDX-License-Identifier: GPL-3.0-or-later
// A real pseudo-terminal: the test writes $TCS lines on the master side, the serial source
// reads the slave through QSerialPort into the pipeline and the session store.
#include <fcntl.h>
#include <unistd.h>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "acquire/acq_pipeline.h"
#include "acquire/acquisition_panel.h"
#include "session/journal_session.h"
#include "session/ring_buffer.h"
#include "session/session_store.h"
#include "sources/serial_source.h"
#include "tensorcal/protocol.h"
#include "tensorcal/simulation.h"
#include "ui/pty_fixture.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

std::vector<Sample> simulatedSamples(int n) {
    SimulationOptions o = paperScenario();
    o.orientations = n;
    o.noise_nT = 0.5;
    return simulate(o).log.samples;
}

// Writes the lines in chunks of ~4 kB, letting the reader's event loop run in between.
bool writeLines(const Pty& pty, const std::vector<Sample>& samples, std::size_t from,
                std::size_t to, std::uint64_t seq0 = 0) {
    std::string chunk;
    for (std::size_t k = from; k < to; ++k) {
        chunk += encodeTCS(seq0 + k, samples[k]);
        if (chunk.size() > 4096 || k + 1 == to) {
            if (!pty.write(chunk)) return false;
            chunk.clear();
            QCoreApplication::processEvents();
        }
    }
    return true;
}

}  // namespace

class TestAcqSerial : public QObject {
    Q_OBJECT
  private slots:
    // What the system says on a hang-up ("Inappropriate ioctl for device") is not for the
    // operator: every way a port can go away is said in plain words, naming the port.
    void unplugIsSaidInPlainWords() {
        for (auto e : {QSerialPort::ReadError, QSerialPort::ResourceError,
                       QSerialPort::DeviceNotFoundError}) {
            const QString text =
                describeSerialError(e, "/dev/pts/3", "Inappropriate ioctl for device");
            QVERIFY2(text.startsWith("/dev/pts/3: "), qPrintable(text));
            QVERIFY2(!text.contains("ioctl"), qPrintable(text));
            QVERIFY2(text.contains("unplugged"), qPrintable(text));
        }
    }

    void ptyLinesReachTheStoreExactly() {
        Pty pty;
        QVERIFY2(pty.master >= 0, "openpty failed");
        SessionStore store;
        LiveRing ring;
        AcqPipeline pipeline(&store, &ring);
        SerialSettings settings;
        settings.port = pty.slave;
        SerialSource source(settings);
        QString error;
        QVERIFY2(source.start(&pipeline, &error), qPrintable(error));
        const std::vector<Sample> samples = simulatedSamples(3000);
        QVERIFY(writeLines(pty, samples, 0, 2000));
        // One bad checksum and a gap of 5: the parser counts them, the samples are exact.
        std::string bad = encodeTCS(2000, samples[2000]);
        bad[bad.size() - 3] = bad[bad.size() - 3] == 'A' ? 'B' : 'A';
        QVERIFY(pty.write(bad));
        QVERIFY(writeLines(pty, samples, 2006, 3000));
        QTRY_COMPARE_WITH_TIMEOUT(store.size(), std::size_t(2994), 20000);
        const ParserCounters c = source.counters();
        QCOMPARE(c.samples, quint64(2994));
        QCOMPARE(c.checksum_errors, quint64(1));
        QCOMPARE(c.seq_gaps, quint64(1));
        QCOMPARE(c.seq_missing, quint64(6));  // 2000 (bad checksum) .. 2005 never arrived
        const Dataset d = store.snapshot();
        QCOMPARE(d.samples[0].b_nT[2], samples[0].b_nT[2]);
        QCOMPARE(d.samples[1999].t_s, samples[1999].t_s);
        QCOMPARE(d.samples[2000].b_nT[3], samples[2006].b_nT[3]);
        QCOMPARE(d.samples.back().b_nT[1], samples.back().b_nT[1]);
        QCOMPARE(ring.totalPushed(), quint64(2994));
        source.stop();
        QVERIFY(!source.running());
    }

    void hangUpMidStreamKeepsEverySample() {
        QTemporaryDir dir;
        Pty pty;
        QVERIFY(pty.master >= 0);
        SessionStore store;
        AcquisitionPanel panel(&store);
        panel.setJournalDirectory(dir.path());
        SerialSettings settings;
        settings.port = pty.slave;
        QVERIFY(panel.startSerial(settings));
        QSignalSpy finished(&panel, &AcquisitionPanel::sourceFinished);
        const std::vector<Sample> samples = simulatedSamples(1500);
        QVERIFY(writeLines(pty, samples, 0, 1234));
        // Half a line, then the device goes away.
        const std::string last = encodeTCS(1234, samples[1234]);
        QVERIFY(pty.write(last.substr(0, last.size() / 2)));
        QTRY_COMPARE_WITH_TIMEOUT(store.size(), std::size_t(1234), 20000);
        pty.closeMaster();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 10000);
        QCOMPARE(store.size(), std::size_t(1234));
        const QString reason = finished.at(0).at(0).toString();
        QVERIFY2(reason.contains("1234 samples acquired are kept"), qPrintable(reason));
        QVERIFY2(panel.bannerText().contains("kept"), qPrintable(panel.bannerText()));
        QVERIFY(panel.source() == nullptr);
        // The journal holds every sample on disk, ready for a reconnect or a recovery.
        const QString journal = panel.journal()->currentPath();
        QVERIFY(!journal.isEmpty());
        const JournalRecovery r = JournalSession::recover(journal);
        QVERIFY2(r.status.ok(), r.message.c_str());
        QCOMPARE(r.log.samples.size(), std::size_t(1234));
        QCOMPARE(r.log.samples[1233].b_nT[0], samples[1233].b_nT[0]);
    }

    void missingDeviceSaysWhich() {
        SessionStore store;
        AcquisitionPanel panel(&store);
        SerialSettings settings;
        settings.port = "/dev/does-not-exist-tensorcal";
        QVERIFY(!panel.startSerial(settings));
        QVERIFY2(panel.bannerText().contains("/dev/does-not-exist-tensorcal"),
                 qPrintable(panel.bannerText()));
    }
};

QTEST_MAIN(TestAcqSerial)
#include "test_acq_serial.moc"
