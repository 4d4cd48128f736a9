// SPDX-License-Identifier: GPL-3.0-or-later
// The operator's session as a document, with real widgets: details remembered per
// instrument and written as log metadata; unsaved samples are never replaced or dropped
// without the save / discard / cancel question; Ctrl+1..3 switch tabs.
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <functional>

#include "acquire/acquisition_panel.h"
#include "calibrate/calibration_panel.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "shell/session_actions.h"
#include "shell/session_dialog.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

// Runs `act` on the next modal dialog once it is shown (exec() blocks the test).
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

// Answers the unsaved-samples question with `button`; *asked says it was asked.
void answer(QMessageBox::StandardButton button, bool* asked) {
    *asked = false;
    onNextModal([button, asked](QWidget* w) {
        auto* box = qobject_cast<QMessageBox*>(w);
        if (!box) return;
        *asked = box->objectName() == "unsavedSamplesBox";
        box->button(button)->click();
    });
}

// n samples at 10 Hz of a uniform field (every sensor reads the same).
Dataset fieldLog(int n, double t0_s = 0.0) {
    Dataset d;
    for (int k = 0; k < n; ++k) {
        Sample s;
        s.t_s = t0_s + 0.1 * k;
        for (int i = 0; i < 4; ++i)
            s.b_nT[std::size_t(i)] = Eigen::Vector3d(20000.0, 1000.0 * k, 40000.0);
        d.samples.push_back(s);
    }
    return d;
}

bool loadLog(MainWindow& window, const QString& path) {
    QSignalSpy loaded(window.acquisition(), &AcquisitionPanel::logLoaded);
    window.acquisition()->openLog(path);
    return loaded.wait(10000);
}

}  // namespace

class TestSession : public QObject {
    Q_OBJECT
    QTemporaryDir settings_dir_;

  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("TensorCalTest");
        QCoreApplication::setApplicationName("test_session");
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir_.path());
    }

    // Choosing an instrument used before fills in what was entered with it; the details
    // tag the session and reach the saved log as metadata.
    void detailsAreRememberedPerInstrumentAndSaved() {
        QTemporaryDir dir;
        MainWindow window;
        window.acquisition()->setJournalDirectory(dir.filePath("journal"));
        SessionActions* actions = window.sessionActions();
        SessionDetails a{"Ada Lovelace", "Hut 3", "TC-7", "S1 1042", "calm day"};
        SessionDetails b{"Charles Babbage", "Roof", "TC-9", "S1 2001", ""};
        actions->setDetails(a);
        actions->setDetails(b);
        QCOMPARE(rememberedInstruments().mid(0, 2), QStringList({"TC-9", "TC-7"}));

        SessionDetails shown;
        onNextModal([&](QWidget* w) {
            auto* d = qobject_cast<SessionDialog*>(w);
            if (!d) return;
            auto* instrument = d->findChild<QComboBox*>("sessionInstrument");
            const int k = instrument->findText("TC-7");
            instrument->setCurrentIndex(k);
            emit instrument->activated(k);  // what a click in the list sends
            shown = d->details();
            d->accept();
        });
        QVERIFY(actions->editDetails());
        QCOMPARE(shown.operator_name, QString("Ada Lovelace"));
        QCOMPARE(shown.site, QString("Hut 3"));
        QCOMPARE(shown.array_serials, QString("S1 1042"));
        QCOMPARE(actions->details().instrument, QString("TC-7"));
        QVERIFY(actions->statusButton()->text().contains("Ada Lovelace"));

        // A new window is a new session: it starts empty (test_session_record has more).
        MainWindow next;
        QVERIFY(next.sessionActions()->details().empty());

        window.session()->replace(fieldLog(12), "Serial /dev/pts/9");
        window.session()->setMetadata(actions->details().metadata());
        const QString path = dir.filePath("saved.csv");
        QVERIFY(actions->saveTo(path).ok());
        const LogReadResult r = readLog(path.toStdString());
        QVERIFY2(r.status.ok(), r.status.message.c_str());
        QCOMPARE(r.log.samples.size(), std::size_t(12));
        QCOMPARE(*r.log.meta("operator"), std::string("Ada Lovelace"));
        QCOMPARE(*r.log.meta("site"), std::string("Hut 3"));
        QCOMPARE(*r.log.meta("array_serials"), std::string("S1 1042"));
        QCOMPARE(window.session()->source(), path);
    }

    // Opening a log over unsaved samples asks: Cancel keeps them, Save writes them to the
    // session's log first, Discard drops them; quitting asks the same.
    // A live session opens f_ref, attitude and temperature columns in case the device sends
    // them; the saved log keeps only those it did send (here one attitude, no f_ref or temps).
    void savedLogKeepsOnlyTheColumnsTheDeviceSent() {
        QTemporaryDir dir;
        MainWindow window;
        Dataset live = fieldLog(5);
        live.has_f_ref = live.has_attitude = live.has_temp = live.has_sensor_temp = true;
        live.samples[3].q = {1.0, 0.0, 0.0, 0.0};
        window.session()->replace(live, "Serial /dev/pts/9");
        const QString path = dir.filePath("live.csv");
        QVERIFY(window.sessionActions()->saveTo(path).ok());
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(f.readAll());
        QVERIFY2(text.contains("\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,qw,qx,qy,qz\n"),
                 qPrintable(text.left(400)));
        QVERIFY(!text.contains("f_ref") && !text.contains("temp"));
        const LogReadResult r = readLog(path.toStdString());
        QVERIFY2(r.status.ok(), r.status.message.c_str());
        QCOMPARE(r.log.samples.size(), std::size_t(5));
        QVERIFY(r.log.samples[3].hasAttitude() && !r.log.samples[2].hasAttitude());
    }

    void unsavedSamplesAreNeverReplacedSilently() {
        QTemporaryDir dir;
        const QString other = dir.filePath("other.csv"), own = dir.filePath("own.csv");
        QVERIFY(writeLog(other.toStdString(), fieldLog(10)).ok());
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.acquisition()->setJournalDirectory(dir.filePath("journal"));
        SessionStore* store = window.session();
        store->replace(fieldLog(5), "Serial /dev/pts/9");
        QCOMPARE(store->unsavedSamples(), std::size_t(5));

        bool asked = false;
        answer(QMessageBox::Cancel, &asked);
        window.acquisition()->openLog(other);
        QVERIFY(asked);
        QVERIFY(!window.acquisition()->loading());
        QCOMPARE(store->size(), std::size_t(5));

        // Saved once, then 3 more samples: Save writes all 8 to the same log, then loads.
        QVERIFY(window.sessionActions()->saveTo(own).ok());
        const Dataset more = fieldLog(3, 1.0);
        store->append(more.samples);
        QCOMPARE(store->unsavedSamples(), std::size_t(3));
        QVERIFY(store->source() != own);  // the saved log no longer holds every sample
        answer(QMessageBox::Save, &asked);
        QVERIFY(loadLog(window, other));
        QVERIFY(asked);
        QCOMPARE(readLog(own.toStdString()).log.samples.size(), std::size_t(8));
        QCOMPARE(store->size(), std::size_t(10));
        QCOMPARE(store->unsavedSamples(), std::size_t(0));  // a loaded log is its own file
        QCOMPARE(store->source(), other);

        // Nothing unsaved: no question.
        asked = false;
        QVERIFY(loadLog(window, other));

        store->replace(fieldLog(4), "Serial /dev/pts/9");
        answer(QMessageBox::Discard, &asked);
        QVERIFY(loadLog(window, other));
        QVERIFY(asked);
        QCOMPARE(store->size(), std::size_t(10));

        store->replace(fieldLog(4), "Serial /dev/pts/9");
        answer(QMessageBox::Cancel, &asked);
        QVERIFY(!window.close());
        QVERIFY(asked);
        QVERIFY(window.isVisible());
        answer(QMessageBox::Discard, &asked);
        QVERIFY(window.close());
        QVERIFY(asked);
    }

    // After a calibration, "New data since ..." counts every sample that arrives, not only
    // those of the first update.
    void newDataSinceTheCalibrationKeepsCounting() {
        MainWindow window;
        SimulationOptions o = paperScenario();
        o.noise_nT = 0.2;
        const Dataset log = simulate(o).log;
        window.session()->replace(log, "paper.csv");
        CalibrationPanel* cal = window.calibration();
        QSignalSpy done(cal, &CalibrationPanel::calibrationFinished);
        QVERIFY(cal->startCalibration());
        QVERIFY(done.wait(60000));
        auto* stage = cal->findChild<QLabel*>("stageLabel");
        QVERIFY(stage);
        window.session()->append(std::span(log.samples).first(3));
        QTRY_VERIFY_WITH_TIMEOUT(stage->text().contains("(3 more samples)"), 5000);
        window.session()->append(std::span(log.samples).first(1));
        QTRY_VERIFY_WITH_TIMEOUT(stage->text().contains("(4 more samples)"), 5000);
        window.session()->append(log.samples);
        QTRY_VERIFY_WITH_TIMEOUT(stage->text().contains("(364 more samples)"), 5000);
    }

    void ctrlDigitSwitchesTabs() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QTest::keyClick(&window, Qt::Key_2, Qt::ControlModifier);
        QCOMPARE(window.tabs()->currentIndex(), 1);
        QTest::keyClick(&window, Qt::Key_3, Qt::ControlModifier);
        QCOMPARE(window.tabs()->currentIndex(), 2);
        QTest::keyClick(&window, Qt::Key_1, Qt::ControlModifier);
        QCOMPARE(window.tabs()->currentIndex(), 0);
    }
};

QTEST_MAIN(TestSession)
#include "test_session.moc"
