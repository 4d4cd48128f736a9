// SPDX-License-Identifier: GPL-3.0-or-later
// The solver summary's times: the real wall time (ms under a second), never a rounded zero;
// a time that was not measured is not shown at all.
#include <QtTest>
#include <chrono>

#include "calibrate/results_text.h"
#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;
using namespace tensorcal::ui;

class TestSolverSummary : public QObject {
    Q_OBJECT
  private slots:
    void durations() {
        QCOMPARE(durationText(2.5), QString("2.50 s"));
        QCOMPARE(durationText(1.0), QString("1.00 s"));
        QCOMPARE(durationText(0.999), QString("999 ms"));
        QCOMPARE(durationText(0.0123), QString("12 ms"));
        QCOMPARE(durationText(0.0042), QString("4.2 ms"));
        QCOMPARE(durationText(0.0004), QString("0.4 ms"));
        QCOMPARE(durationText(2e-5), QString("under 0.1 ms"));
        QCOMPARE(durationText(0.0), QString());  // not measured: nothing, not "0.00 s"
        QCOMPARE(durationText(-1.0), QString());
    }

    // A linear fit of the paper's 360 orientations takes milliseconds: the summary says how
    // many, as measured around the call here (the result's own time can only be shorter).
    void summaryShowsTheRealWallTime() {
        const CalibrationData data = calibrationData(simulate(paperScenario()).log);
        CalibrationOptions o;
        o.model = ModelKind::Paper;
        o.objective = Objective::Components;
        o.pipeline = Pipeline::Linear;
        o.uniform_field = true;
        const auto t0 = std::chrono::steady_clock::now();
        const CalibrationResult r = calibrate(data, o);
        const double outer_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        QVERIFY(r.status.ok());
        QVERIFY(r.wall_seconds > 0.0 && r.wall_seconds <= outer_s);
        const QString lines = solverSummaryLines(r).join('\n');
        QVERIFY2(!lines.contains("0.00 s") && !lines.contains(" 0 ms"), qPrintable(lines));
        const QRegularExpression wall(QStringLiteral("wall time: ([0-9.]+) (ms|s)"));
        const QRegularExpressionMatch m = wall.match(lines);
        QVERIFY2(m.hasMatch(), qPrintable(lines));
        const double shown_s = m.captured(1).toDouble() * (m.captured(2) == "ms" ? 1e-3 : 1.0);
        QVERIFY(shown_s > 0.0);
        // Within half the last digit shown (0.05 ms below 10 ms, 0.5 ms below 1 s).
        const double half_digit_s = r.wall_seconds < 0.01 ? 0.05e-3
                                    : r.wall_seconds < 1  ? 0.5e-3
                                                          : 5e-3;
        QVERIFY2(std::abs(shown_s - r.wall_seconds) <= half_digit_s + 1e-12,
                 qPrintable(QString("%1 vs %2 s").arg(m.captured(0)).arg(r.wall_seconds)));
        // Grammar: one iteration is "1 iteration".
        QVERIFY2(!lines.contains(QRegularExpression("\\b1 iterations\\b")), qPrintable(lines));
    }
};

QTEST_MAIN(TestSolverSummary)
#include "test_solver_summary.moc"
