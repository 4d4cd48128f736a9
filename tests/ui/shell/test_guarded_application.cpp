// SPDX-License-Identifier: GPL-3.0-or-later
// The GUI's last resort, with the application class tensorcal runs: an exception escaping an
// event handler shows a dialog naming the open session journal, the journal stays on disk,
// and the event loop goes on.
#include <QFile>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <stdexcept>

#include "session/journal_session.h"
#include "shell/guarded_application.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {
class Thrower : public QObject {
  public:
    bool event(QEvent* e) override {
        if (e->type() == QEvent::User) throw std::runtime_error("the plot has no axis");
        return QObject::event(e);
    }
};
}  // namespace

class TestGuardedApplication : public QObject {
    Q_OBJECT
  private slots:
    void anEscapingExceptionIsShownAndTheJournalKept() {
        QTemporaryDir dir;
        JournalSession journal(dir.path());
        QString error;
        QVERIFY2(journal.begin(simulate(paperScenario()).log, &error), qPrintable(error));
        const QString path = journal.currentPath();
        GuardedApplication::setJournalPathProvider([&] { return journal.currentPath(); });

        // The dialog the operator sees: found while it is up, read, closed.
        QString shown;
        QTimer::singleShot(200, [&] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (!box) return;
            shown = box->text();
            box->accept();
        });
        Thrower thrower;
        const int before = GuardedApplication::caught();
        QCoreApplication::postEvent(&thrower, new QEvent(QEvent::User));
        QTRY_COMPARE_WITH_TIMEOUT(GuardedApplication::caught(), before + 1, 5000);
        QVERIFY2(shown.startsWith("An internal error stopped the last action: the plot has no "
                                  "axis."),
                 qPrintable(shown));
        QVERIFY2(shown.contains("safe in the session journal " + path), qPrintable(shown));
        QVERIFY(QFile::exists(path));  // kept, still open: nothing acquired is lost
        QVERIFY(journal.writer());

        // The event loop goes on: a timer still fires, a second error is reported too.
        QStringList reported;
        GuardedApplication::setReporter([&](const QString& text) { reported << text; });
        bool fired = false;
        QTimer::singleShot(10, [&] { fired = true; });
        QCoreApplication::postEvent(&thrower, new QEvent(QEvent::User));
        QTRY_VERIFY_WITH_TIMEOUT(fired && reported.size() == 1, 5000);
        GuardedApplication::setJournalPathProvider({});
        QVERIFY(GuardedApplication::describe("x").contains("No acquisition was running"));
        GuardedApplication::setReporter({});
    }
};

int main(int argc, char** argv) {
    GuardedApplication app(argc, argv);
    TestGuardedApplication test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_guarded_application.moc"
