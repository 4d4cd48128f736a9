// SPDX-License-Identifier: GPL-3.0-or-later
#include <QTabWidget>
#include <QtTest>

#include "session/session_store.h"
#include "shell/main_window.h"

using tensorcal::ui::MainWindow;

class TestMainWindow : public QObject {
    Q_OBJECT
  private slots:
    void opensOffscreenWithThreePanels() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.tabs()->count(), 3);
        QVERIFY(window.session() != nullptr);
        QCOMPARE(window.session()->size(), std::size_t(0));
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
