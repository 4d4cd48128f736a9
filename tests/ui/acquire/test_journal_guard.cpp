// SPDX-License-Identifier: GPL-3.0-or-later
// The session journal between instances: a journal another running instance holds is never
// offered for recovery (until that instance dies), a dismissed offer is not made again, and
// session details entered after the journal began are recovered with it.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QFile>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include "acquire/acquisition_panel.h"
#include "session/journal_session.h"
#include "session/session_store.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

class TestJournalGuard : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_journal_guard"); }

    void anotherInstancesJournalIsNotOffered() {
        QTemporaryDir dir;
        const Dataset log = simulate(paperScenario()).log;
        int ready[2];
        QVERIFY(pipe(ready) == 0);
        const pid_t child = fork();
        QVERIFY(child >= 0);
        if (child == 0) {  // another TensorCal, journalling
            JournalSession j(dir.path());
            QString error;
            if (!j.begin(log, &error)) _exit(3);
            j.writer()->append(std::span(log.samples).first(50));
            j.writer()->flush();
            const char c = 'r';
            if (write(ready[1], &c, 1) != 1) _exit(4);
            pause();
            _exit(0);
        }
        char c = 0;
        QCOMPARE(read(ready[0], &c, 1), ssize_t(1));
        JournalSession mine(dir.path());
        QCOMPARE(QDir(dir.path()).entryList({"*.journal.csv"}).size(), 1);
        QVERIFY2(mine.unfinished().isEmpty(), qPrintable(mine.unfinished().join(", ")));
        {
            SessionStore store;
            AcquisitionPanel panel(&store);
            panel.setJournalDirectory(dir.path());
            panel.checkForRecovery();
            QVERIFY2(panel.bannerText().isEmpty(), qPrintable(panel.bannerText()));
        }
        // That instance dies: its journal is unfinished now, and offered.
        kill(child, SIGKILL);
        int status = 0;
        QCOMPARE(waitpid(child, &status, 0), child);
        QCOMPARE(mine.unfinished().size(), 1);

        // Offered once; dismissed, it is set aside (kept) and not offered at the next start.
        SessionStore store;
        {
            AcquisitionPanel panel(&store);
            panel.setJournalDirectory(dir.path());
            panel.checkForRecovery();
            QVERIFY2(panel.bannerText().contains("was not closed"), qPrintable(panel.bannerText()));
            QPushButton* dismiss = panel.findChild<QPushButton*>("bannerDismiss");
            QVERIFY(dismiss);
            dismiss->click();
        }
        QCOMPARE(QDir(dir.path()).entryList({"*.dismissed.csv"}).size(), 1);
        AcquisitionPanel again(&store);
        again.setJournalDirectory(dir.path());
        again.checkForRecovery();
        QVERIFY2(again.bannerText().isEmpty(), qPrintable(again.bannerText()));
        ::close(ready[0]);
        ::close(ready[1]);
    }

    void detailsEnteredLaterAreRecovered() {
        QTemporaryDir dir;
        Dataset log = simulate(paperScenario()).log;
        JournalSession j(dir.path());
        QString error;
        QVERIFY2(j.begin(log, &error), qPrintable(error));
        j.writer()->append(std::span(log.samples).first(20));
        QVERIFY(j.writer()->flush().ok());
        // Entered after the header was written (a note with a line break stays one value).
        QVERIFY(j.writeDetails({{"operator", "Li Wei"}, {"site", "lab 2"}, {"notes", "a\nb"}}));
        const JournalRecovery r = JournalSession::recover(j.currentPath());
        QVERIFY2(r.status.ok(), r.message.c_str());
        QCOMPARE(r.log.samples.size(), std::size_t(20));
        QVERIFY(r.log.meta("operator") && *r.log.meta("operator") == "Li Wei");
        QVERIFY(r.log.meta("site") && *r.log.meta("site") == "lab 2");
        QVERIFY(r.log.meta("notes") && *r.log.meta("notes") == "a b");
        // Retired with its journal.
        const QString path = j.currentPath();
        j.end();
        QVERIFY(!QFile::exists(path + ".details"));
        QVERIFY(QFile::exists(path.chopped(int(qstrlen(".journal.csv"))) + ".csv.details"));
    }
};

QTEST_MAIN(TestJournalGuard)
#include "test_journal_guard.moc"
