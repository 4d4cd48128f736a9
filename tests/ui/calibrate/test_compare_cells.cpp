// SPDX-License-Identifier: GPL-3.0-or-later
// Compare's cells, with the real widget on the paper's log: the outcome is the short title
// (no sentence cut at a colon), the time a duration as people read it ("37 ms", "2.35 s").
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>

#include "calibrate/compare_view.h"
#include "calibrate/results_text.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

class TestCompareCells : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_compare_cells"); }

    void outcomeAndTimeCells() {
        const SimulationResult sim = simulate(paperScenario());
        CalibrationData d;
        d.geometry = sim.log.geometry;
        d.measured_nT = completeReadings(sim.log);
        CompareView view;
        view.setSources([d] { return d; },
                        [] {
                            CalibrationOptions o;
                            o.da.population = 12;
                            o.da.iterations = 60;
                            return o;
                        });
        QSignalSpy done(&view, &CompareView::allFinished);
        QVERIFY(view.start());
        QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
        QTableWidget* t = view.table();
        QCOMPARE(t->rowCount(), 4);
        int time_column = -1;
        for (int c = 0; c < t->columnCount(); ++c)
            if (t->horizontalHeaderItem(c)->text() == "Time") time_column = c;
        QVERIFY(time_column >= 0);
        const QStringList shorts = {"Calibrated", "Not identifiable", "Not converged",
                                    "Made worse", "Cancelled",        "Calibration failed"};
        const QRegularExpression duration(
            QStringLiteral("^(\\d+(\\.\\d+)? (ms|s)|under 0\\.1 ms)$"));
        for (int row = 0; row < 4; ++row) {
            const QString outcome = t->item(row, 2)->text();
            QVERIFY2(shorts.contains(outcome), qPrintable(outcome));
            const QString time = t->item(row, time_column)->text();
            QVERIFY2(duration.match(time).hasMatch(), qPrintable(time));
            QVERIFY(!time.contains("e+"));
        }
        // The paper's I1 row stalls: a short title, not "Calibrated".
        QVERIFY(t->item(1, 2)->text() != "Calibrated");
        QCOMPARE(outcomeShortTitle(Outcome::NotConverged), QString("Not converged"));
    }
};

QTEST_MAIN(TestCompareCells)
#include "test_compare_cells.moc"
