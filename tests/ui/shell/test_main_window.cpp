// SPDX-License-Identifier: GPL-3.0-or-later
#include <QAction>
#include <QTabWidget>
#include <QtTest>

#include "acquire/acquisition_panel.h"
#include "calibrate/calibration_panel.h"
#include "positioning/positioning_panel.h"
#include "session/session_store.h"
#include "shell/main_window.h"

using tensorcal::ui::MainWindow;

class TestMainWindow : public QObject {
    Q_OBJECT
  private slots:
    // The three panels in the order the work goes (acquire, calibrate, position), each tab
    // named with its number, and Ctrl+1..3 going to them: a count of 3 alone held for any
    // three widgets in any order.
    void opensOffscreenWithThePanelsInOrder() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTabWidget* tabs = window.tabs();
        QCOMPARE(tabs->count(), 3);
        QCOMPARE(tabs->widget(0), static_cast<QWidget*>(window.acquisition()));
        QCOMPARE(tabs->widget(1), static_cast<QWidget*>(window.calibration()));
        QCOMPARE(tabs->widget(2), static_cast<QWidget*>(window.positioning()));
        QCOMPARE(tabs->tabText(0), QString("1  Acquire"));
        QCOMPARE(tabs->tabText(1), QString("2  Calibrate"));
        QCOMPARE(tabs->tabText(2), QString("3  Positioning"));
        for (int k : {2, 0, 1}) {
            QAction* go = nullptr;
            for (QAction* a : window.actions())
                if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key(Qt::Key_1 + k))) go = a;
            QVERIFY2(go, qPrintable(QString("no Ctrl+%1").arg(k + 1)));
            go->trigger();
            QCOMPARE(tabs->currentIndex(), k);
        }
        QVERIFY(window.session() != nullptr);
        QCOMPARE(window.session()->size(), std::size_t(0));
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
