// SPDX-License-Identifier: GPL-3.0-or-later
// The positioning panel offscreen: the simulated Table 2 case runs in the worker, and the
// numbers shown are the core's numbers for the same input.
#include <QComboBox>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>

#include "positioning/positioning_panel.h"
#include "positioning/positioning_view.h"
#include "session/session_store.h"

using namespace tensorcal;
using tensorcal::ui::PositioningPanel;

namespace {
int countColour(const QImage& img, const QColor& c) {
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const QColor p = img.pixelColor(x, y);
            n += std::abs(p.red() - c.red()) + std::abs(p.green() - c.green()) +
                     std::abs(p.blue() - c.blue()) <
                 60;
        }
    return n;
}
}  // namespace

class TestPositioningPanel : public QObject {
    Q_OBJECT
  private:
    void checkTableIsCore(const PositioningPanel& panel) {
        QVERIFY(panel.lastSummary().has_value());
        const PositioningSummary expected =
            summarizePositioning(panel.lastInput(), panel.lastOptions(), paperTable2Target());
        const auto rows = summaryRows(expected);
        QCOMPARE(panel.numbers()->rowCount(), int(rows.size()));
        for (int k = 0; k < int(rows.size()); ++k) {
            QCOMPARE(panel.numbers()->item(k, 0)->text().toStdString(), rows[k].label);
            QCOMPARE(panel.numbers()->item(k, 1)->text().toStdString(), rows[k].value);
        }
    }
    static QString value(const PositioningPanel& panel, const QString& label) {
        for (int k = 0; k < panel.numbers()->rowCount(); ++k)
            if (panel.numbers()->item(k, 0)->text() == label)
                return panel.numbers()->item(k, 1)->text();
        return {};
    }

  private slots:
    // A rotation run with no target near the array: the fit would "locate" the turning
    // Earth field as a target. The panel refuses it, says the array moves and what to use
    // instead, and shows no numbers.
    void rotationRunWithoutTargetIsRefused() {
        ui::SessionStore store;
        PositioningPanel panel(&store);
        SimulationOptions o = paperScenario();
        o.noise_nT = 0.2;
        store.replace(simulate(o).log, "rotation.csv");
        QSignalSpy done(&panel, &PositioningPanel::locateFinished);
        QVERIFY(panel.locateSession());
        QVERIFY(done.wait(60000));
        const QString message = panel.messageLabel()->text();
        QVERIFY2(message.contains("the array moves in the target data"), qPrintable(message));
        QVERIFY(message.contains("use a static stretch"));
        QVERIFY(!panel.lastSummary().has_value());
        QCOMPARE(panel.numbers()->rowCount(), 0);
        QVERIFY(!panel.view()->hasSummary());
    }

    void simulatedTable2ShowsTheCoreResult() {
        ui::SessionStore store;
        PositioningPanel panel(&store);
        panel.resize(1200, 560);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVERIFY(panel.simulateTable2(20, 0.05, 1));
        QTRY_VERIFY_WITH_TIMEOUT(!panel.isRunning() && panel.lastSummary().has_value(), 60000);
        checkTableIsCore(panel);
        const PositioningSummary& s = *panel.lastSummary();
        QVERIFY(s.corrected.status.ok());
        QVERIFY(s.errorCorrected_m() < 0.05);  // sd ~0.01 m at 0.05 nT
        QCOMPARE(value(panel, "After correction: distance error (m)"),
                 QString::number(s.errorCorrected_m(), 'f', 4));
        QVERIFY(panel.view()->hasSummary());

        const QImage shot = panel.grab().toImage();
        QVERIFY(shot.save("/tmp/positioning_panel.png"));
        QImage img(900, 420, QImage::Format_RGB32);
        QPainter p(&img);
        panel.view()->renderTo(p, QRectF(0, 0, 900, 420));
        p.end();
        QVERIFY(countColour(img, QColor(31, 119, 180)) > 20);  // the corrected estimate
    }

    // Without the background log the uncorrected array misses by metres, the corrected not.
    void noBackgroundShowsWhatCalibrationDoes() {
        ui::SessionStore store;
        PositioningPanel panel(&store);
        panel.resize(1200, 560);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        panel.backgroundBox()->setCurrentIndex(1);
        QVERIFY(panel.simulateTable2(5, 0.0, 1));
        QTRY_VERIFY_WITH_TIMEOUT(!panel.isRunning() && panel.lastSummary().has_value(), 60000);
        checkTableIsCore(panel);
        const PositioningSummary& s = *panel.lastSummary();
        QVERIFY(s.corrected.background_fitted);
        QVERIFY(s.errorUncorrected_m() > 0.5);
        QVERIFY(s.errorCorrected_m() < 0.02);
        QVERIFY(panel.grab().toImage().save("/tmp/positioning_panel_nobg.png"));
    }

    void emptySessionSaysSo() {
        ui::SessionStore store;
        PositioningPanel panel(&store);
        QVERIFY(!panel.locateSession());
        QVERIFY(panel.messageLabel()->text().contains("no samples"));
        panel.shutdown();
    }
};

QTEST_MAIN(TestPositioningPanel)
#include "test_positioning_panel.moc"
