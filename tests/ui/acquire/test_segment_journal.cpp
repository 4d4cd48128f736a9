// SPDX-License-Identifier: GPL-3.0-or-later
// The operator's marks (Mark background / Mark target) reach the session journal as the rows'
// `segment` cells, so a journal recovered after a crash keeps them, and the saved session log
// has them too.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QDir>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include "acquire/acq_banner.h"
#include "acquire/acq_pipeline.h"
#include "acquire/acquisition_panel.h"
#include "acquire/segment_marks.h"
#include "session/journal_session.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "shell/session_actions.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {
// The schedule the child follows: unmarked, background, target, unmarked again.
struct Phase {
    const char* mark;
    int samples;
};
const Phase kPhases[] = {{"", 60}, {"background", 90}, {"target", 120}, {"", 30}};

std::string segmentOf(const Dataset& log, const Sample& s) {
    return s.segment >= 0 ? log.segment_names[static_cast<std::size_t>(s.segment)] : std::string();
}
}  // namespace

class TestSegmentJournal : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_segment_journal"); }

    // The buttons drive the pipeline's mark with the store's index of the name.
    void buttonsMarkTheSamples() {
        SessionStore store;
        AcquisitionPanel panel(&store);
        SegmentMarks* marks = panel.segmentMarks();
        marks->backgroundButton()->click();
        QCOMPARE(marks->current(), QString("background"));
        QCOMPARE(panel.pipeline()->segmentMark(), store.segmentIndex("background"));
        marks->targetButton()->click();
        QCOMPARE(panel.pipeline()->segmentMark(), store.segmentIndex("target"));
        marks->targetButton()->click();  // stops
        QCOMPARE(panel.pipeline()->segmentMark(), -1);
    }

    // A process marks while journalling, is killed (SIGKILL: no close, no rename), and the
    // next start recovers the journal with every mark where it was made.
    void marksSurviveAKill() {
        QTemporaryDir dir;
        const Dataset sim = simulate(paperScenario()).log;  // 360 samples
        int ready[2];
        QVERIFY(pipe(ready) == 0);
        const pid_t child = fork();
        QVERIFY(child >= 0);
        if (child == 0) {  // the TensorCal that crashes
            SessionStore store;
            Dataset header = sim;
            header.samples.clear();
            store.replace(header, "child");
            JournalSession journal(dir.path());
            QString error;
            if (!journal.begin(header, &error)) _exit(3);
            AcqPipeline pipeline(&store, nullptr);
            pipeline.setJournal(journal.writer());
            std::size_t next = 0;
            for (const Phase& p : kPhases) {
                pipeline.markSegment(p.mark);
                pipeline.push(std::span(sim.samples).subspan(next, std::size_t(p.samples)));
                next += std::size_t(p.samples);
            }
            if (!journal.writer()->flush().ok()) _exit(4);
            const char c = 'r';
            if (write(ready[1], &c, 1) != 1) _exit(5);
            pause();
            _exit(0);
        }
        char c = 0;
        QCOMPARE(read(ready[0], &c, 1), ssize_t(1));
        kill(child, SIGKILL);
        int status = 0;
        QCOMPARE(waitpid(child, &status, 0), child);
        QVERIFY(WIFSIGNALED(status));
        ::close(ready[0]);
        ::close(ready[1]);

        MainWindow window;
        window.acquisition()->setJournalDirectory(dir.path());
        window.acquisition()->checkForRecovery();
        QVERIFY2(window.acquisition()->bannerText().contains("was not closed"),
                 qPrintable(window.acquisition()->bannerText()));
        window.acquisition()->banner()->button(0)->click();  // Recover
        const Dataset got = window.session()->snapshot();
        QCOMPARE(got.samples.size(), std::size_t(300));
        std::size_t k = 0;
        for (const Phase& p : kPhases)
            for (int n = 0; n < p.samples; ++n, ++k) {
                QCOMPARE(QString::fromStdString(segmentOf(got, got.samples[k])), QString(p.mark));
                QCOMPARE(got.samples[k].t_s, sim.samples[k].t_s);
            }

        // Saved as the session log: the marks are in it too.
        const QString saved = QDir(dir.path()).filePath("saved.csv");
        QVERIFY(window.sessionActions()->saveTo(saved).ok());
        const LogReadResult read = readLog(saved.toStdString());
        QVERIFY2(read.status.ok(), read.status.message.c_str());
        int background = 0, target = 0;
        for (const Sample& s : read.log.samples) {
            background += segmentOf(read.log, s) == "background";
            target += segmentOf(read.log, s) == "target";
        }
        QCOMPARE(background, 90);
        QCOMPARE(target, 120);
    }

    // The panel's own journal, while acquiring: a mark made after the header was written
    // reaches the file (the header declares the column from the start).
    void liveJournalHasTheMarks() {
        QTemporaryDir dir;
        SessionStore store;
        AcquisitionPanel panel(&store);
        panel.setJournalDirectory(dir.path());
        panel.startDemo();
        QTRY_VERIFY_WITH_TIMEOUT(store.size() >= 20, 20000);
        panel.segmentMarks()->targetButton()->click();
        const std::size_t marked_from = store.size();
        QTRY_VERIFY_WITH_TIMEOUT(store.size() >= marked_from + 40, 20000);
        panel.segmentMarks()->targetButton()->click();
        JournalWriter* j = panel.journal()->writer();
        QVERIFY(j);
        const QString path = panel.journal()->currentPath();
        panel.stopSource();  // closes (and renames) the journal: every row on disk
        const QString closed = path.chopped(int(qstrlen(".journal.csv"))) + ".csv";
        const LogReadResult read = readLog(closed.toStdString());
        QVERIFY2(read.status.ok(), read.status.message.c_str());
        const Dataset mem = store.snapshot();
        QCOMPARE(read.log.samples.size(), mem.samples.size());
        int target = 0;
        for (std::size_t k = 0; k < mem.samples.size(); ++k) {
            QCOMPARE(segmentOf(read.log, read.log.samples[k]), segmentOf(mem, mem.samples[k]));
            target += segmentOf(mem, mem.samples[k]) == "target";
        }
        QVERIFY(target >= 40);
    }
};

QTEST_MAIN(TestSegmentJournal)
#include "test_segment_journal.moc"
