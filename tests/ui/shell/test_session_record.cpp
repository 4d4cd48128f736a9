// SPDX-License-Identifier: GPL-3.0-or-later
// What a device session's log records, with real widgets and a pseudo-terminal device: the
// session details, when the acquisition started and ended (UTC) and the software version;
// the next device session and a new window start without the last session's details.
#include <QDateTime>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include "acquire/acquisition_panel.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "shell/session_actions.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/protocol.h"
#include "tensorcal/simulation.h"
#include "tensorcal/version.h"
#include "ui/pty_fixture.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {
bool sendSamples(const Pty& pty, int n) {
    SimulationOptions o = paperScenario();
    o.orientations = n;
    const std::vector<Sample> samples = simulate(o).log.samples;
    std::string lines;
    for (std::size_t k = 0; k < samples.size(); ++k) lines += encodeTCS(k, samples[k]);
    return pty.write(lines);
}

QDateTime utc(const std::string* iso) {
    return iso ? QDateTime::fromString(QString::fromStdString(*iso), Qt::ISODate) : QDateTime();
}
}  // namespace

class TestSessionRecord : public QObject {
    Q_OBJECT
    QTemporaryDir settings_dir_;

  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("TensorCalTest");
        QCoreApplication::setApplicationName("test_session_record");
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir_.path());
    }

    void theLogRecordsWhoWhenAndWithWhat() {
        QTemporaryDir dir;
        MainWindow window;
        window.acquisition()->setJournalDirectory(dir.filePath("journal"));
        SessionActions* actions = window.sessionActions();
        actions->setDetails({"Ada Lovelace", "Hut 3", "TC-7", "S1 1042, S2 1043", "calm day"});
        Pty pty;
        QVERIFY(pty.master >= 0);
        SerialSettings settings;
        settings.port = pty.slave;
        const QDateTime before = QDateTime::currentDateTimeUtc().addSecs(-1);
        QVERIFY(window.acquisition()->startSerial(settings));
        QVERIFY(sendSamples(pty, 50));
        // The port may open after the first lines went out: most of them arrive.
        QTRY_VERIFY_WITH_TIMEOUT(window.session()->size() >= 40, 20000);
        window.acquisition()->stopSource();
        const QDateTime after = QDateTime::currentDateTimeUtc().addSecs(1);
        const QString path = dir.filePath("first.csv");
        QVERIFY(actions->saveTo(path).ok());
        const LogReadResult r = readLog(path.toStdString());
        QVERIFY2(r.status.ok(), r.status.message.c_str());
        const SessionInfo s = sessionInfoOf(r.log);
        QCOMPARE(s.operator_name, std::string("Ada Lovelace"));
        QCOMPARE(s.site, std::string("Hut 3"));
        QCOMPARE(s.instrument, std::string("TC-7"));
        QCOMPARE(s.array_serials, std::string("S1 1042, S2 1043"));
        QCOMPARE(s.notes, std::string("calm day"));
        QCOMPARE(s.software_version, std::string(versionString()));
        const QDateTime start = utc(r.log.meta("acquisition_start_utc"));
        const QDateTime end = utc(r.log.meta("acquisition_end_utc"));
        QVERIFY2(start.isValid() && end.isValid(),
                 qPrintable(QString::fromStdString(s.acquisition_start_utc + " " +
                                                   s.acquisition_end_utc)));
        QCOMPARE(start.timeSpec(), Qt::UTC);
        QVERIFY(before <= start && start <= end && end <= after);

        // Another device, a new session: none of the first one's details.
        Pty other;
        settings.port = other.slave;
        QVERIFY(window.acquisition()->startSerial(settings));
        QVERIFY(sendSamples(other, 20));
        QTRY_VERIFY_WITH_TIMEOUT(window.session()->size() >= 10 && window.session()->size() <= 20,
                                 20000);
        window.acquisition()->stopSource();
        const Dataset second = window.session()->snapshot();
        QVERIFY(!second.meta("notes"));
        QVERIFY(!second.meta("operator"));
        QVERIFY(second.meta("acquisition_start_utc"));
        QVERIFY(actions->details().empty());
        QVERIFY2(actions->statusButton()->text().contains("not entered"),
                 qPrintable(actions->statusButton()->text()));

        // A new window starts empty too; the instrument is still offered, without notes.
        MainWindow next;
        QVERIFY(next.sessionActions()->details().empty());
        QCOMPARE(rememberedInstruments().value(0), QString("TC-7"));
        QVERIFY(rememberedDetails("TC-7").notes.isEmpty());
        QCOMPARE(rememberedDetails("TC-7").operator_name, QString("Ada Lovelace"));
    }
};

QTEST_MAIN(TestSessionRecord)
#include "test_session_record.moc"
