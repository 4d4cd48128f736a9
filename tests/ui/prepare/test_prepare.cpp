// SPDX-License-Identifier: GPL-3.0-or-later
// Calibrate > Prepare data with real widgets: a drag on the time plot
// excludes a range, the calibration leaves those samples out (the count, and a spike burst in
// the range no longer moves the offsets against the simulator's truth), the robust fit's
// outliers are marked and can be excluded and re-included, skip-bad-rows counts exactly the
// bad rows of a crafted log, and the acquisition's mark buttons write the segment column.
#include <qwt_plot.h>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QMouseEvent>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <random>

#include "acquire/acq_pipeline.h"
#include "acquire/segment_marks.h"
#include "calibrate/calib_settings.h"
#include "calibrate/calibration_panel.h"
#include "prepare/prepare_model.h"
#include "prepare/prepare_panel.h"
#include "session/session_store.h"
#include "sources/log_loader.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

// 2000 random attitudes at 10 Hz (t = 0 .. 199.9 s), Table 1 errors, 0.1 nT noise.
SimulationResult table1Random() {
    SimulationOptions so = paperScenario();
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 2000;
    so.noise_nT = 0.1;
    so.seed = 5;
    return simulate(so);
}

double offsetError(const CalibrationResult& r, const ArrayCorrection& truth) {
    double e = 0.0;
    for (int s = 2; s < 4; ++s)
        e = std::max(e,
                     (r.correction.sensors[s].Q_nT - truth.sensors[s].Q_nT).cwiseAbs().maxCoeff());
    return e;
}

CalibrationOptions leastSquares() {
    CalibrationOptions o;
    o.loss = RobustLoss::None;  // the burst moves a least-squares fit: only the mask can help
    o.validation_folds = 0;
    return o;
}

// A left-button drag on the plot's canvas from time t0 to t1 (mid-height).
void dragOnPlot(QwtPlot* plot, double t0, double t1) {
    QWidget* canvas = plot->canvas();
    const int y = canvas->height() / 2;
    const QPoint a(int(plot->transform(QwtPlot::xBottom, t0)), y);
    const QPoint b(int(plot->transform(QwtPlot::xBottom, t1)), y);
    auto send = [canvas](QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
        const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
        QMouseEvent e(type, QPointF(at), QPointF(canvas->mapToGlobal(at)), button, buttons,
                      Qt::NoModifier);
        QApplication::sendEvent(canvas, &e);
    };
    send(QEvent::MouseButtonPress, a, Qt::LeftButton);
    for (int k = 1; k <= 8; ++k) send(QEvent::MouseMove, a + (b - a) * k / 8, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, b, Qt::NoButton);
}

struct PanelOnLog {
    explicit PanelOnLog(const Dataset& log) : panel(&session) {
        panel.resize(1280, 820);
        panel.show();
        session.replace(log, "simulated random attitudes");
        panel.resultTabs()->setCurrentWidget(panel.preparePanel());
        QTest::qWait(50);  // laid out: the plot's scales map times to the canvas's pixels
        panel.preparePanel()->refresh();
    }
    bool calibrate() {
        const auto before = done.count();
        return panel.startCalibration() &&
               QTest::qWaitFor([&] { return done.count() > before; }, 60000);
    }
    SessionStore session;
    CalibrationPanel panel;
    QSignalSpy done{&panel, &CalibrationPanel::calibrationFinished};
};

}  // namespace

class TestPrepare : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_prepare"); }

    void dragExcludesARangeAndTheCalibrationLeavesItOut() {
        const SimulationResult sim = table1Random();
        const ArrayCorrection truth = relativeTruth(sim.truth);
        Dataset spiked = sim.log;
        int burst = 0;
        for (Sample& s : spiked.samples)
            if (s.t_s > 49.95 && s.t_s < 80.05) {  // 301 samples, 15 % of the log
                s.b_nT[2].x() += 3000.0;
                ++burst;
            }
        QCOMPARE(burst, 301);

        PanelOnLog f(spiked);
        // The GUI's fit (robust, as the form sets it) on the clean log: the error to beat.
        const CalibrationOptions gui = f.panel.settings()->options();
        const double clean = offsetError(calibrate(calibrationData(sim.log), gui), truth);
        // Without the exclusion the burst moves the offsets well beyond the clean error, even
        // through the robust loss (each spiked sample still pulls with its bounded weight).
        QVERIFY(f.calibrate());
        const double moved = offsetError(*f.panel.lastResult(), truth);
        qInfo("offset error vs truth: clean %.4g nT, with the burst %.4g nT", clean, moved);
        QVERIFY2(moved > 5.0 * clean,
                 qPrintable(QString("moved %1, clean %2").arg(moved).arg(clean)));

        // A drag from 49 s to 81 s (a margin of a few pixels either side of the burst).
        PreparePanel* prep = f.panel.preparePanel();
        QCOMPARE(prep->table()->rowCount(), 0);
        dragOnPlot(prep->plot(), 49.0, 81.0);
        const DataPreparation& p = f.panel.prepareModel()->preparation();
        QCOMPARE(int(p.exclusions.size()), 1);
        const Exclusion x = p.exclusions[0];
        QCOMPARE(x.reason, ExclusionReason::Operator);
        QVERIFY2(x.range.t0_s < 49.95 && x.range.t1_s > 80.05 && x.range.t0_s > 48.0 &&
                     x.range.t1_s < 82.0,
                 qPrintable(QString("%1..%2").arg(x.range.t0_s).arg(x.range.t1_s)));
        int inside = 0;
        for (const Sample& s : spiked.samples) inside += x.range.contains(s.t_s) ? 1 : 0;
        QCOMPARE(prep->table()->rowCount(), 1);
        QCOMPARE(prep->table()->item(0, 3)->text(), QString::number(inside));
        QVERIFY(prep->summaryLabel()->text().contains(QString::number(2000 - inside)));
        // Kept with the session: saved into its metadata (a session log carries it).
        QVERIFY(f.session.snapshot().meta(kExclusionsMetaKey)->find("operator") !=
                std::string::npos);

        QVERIFY(f.calibrate());
        const CalibrationResult& r = *f.panel.lastResult();
        QCOMPARE(r.samples, 2000 - inside);
        const double after = offsetError(r, truth);
        qInfo("offset error vs truth with the burst excluded: %.4g nT", after);
        QVERIFY2(after < 3.0 * clean,
                 qPrintable(QString("after %1, clean %2").arg(after).arg(clean)));

        // The calibration file records the exclusion and why.
        QTemporaryDir dir;
        QVERIFY(f.panel.exportCalibration(dir.filePath("cal.json")).ok());
        const CalibrationFileResult file =
            readCalibrationFile(dir.filePath("cal.json").toStdString());
        QVERIFY(file.status.ok());
        QVERIFY(file.file.preparation.has_value());
        QCOMPARE(int(file.file.preparation->exclusions.size()), 1);
        QCOMPARE(file.file.preparation->exclusions[0].samples, std::int64_t(inside));
        QCOMPARE(file.file.preparation->samples_kept, std::int64_t(2000 - inside));

        // And so does the report, in words.
        QVERIFY(f.panel.exportReport(dir.filePath("report.pdf")).ok());
        // No text (pdftotext missing or the PDF unreadable) is a failure: the words are the check.
        const QString pdf = toolOutput("pdftotext", {dir.filePath("report.pdf"), "-"});
        QVERIFY2(!pdf.isEmpty(), "pdftotext printed nothing (is poppler-utils installed?)");
        QVERIFY2(pdf.contains("Data preparation") &&
                     pdf.contains(QString("calibrated on %1 of 2000 samples").arg(2000 - inside)) &&
                     pdf.contains("excluded by the operator"),
                 qPrintable(pdf.left(3000)));

        // Removed from the list: every sample counts again.
        prep->table()->selectRow(0);
        QTest::mouseClick(prep->removeButton(), Qt::LeftButton);
        QCOMPARE(prep->table()->rowCount(), 0);
        QVERIFY(f.calibrate());
        QCOMPARE(f.panel.lastResult()->samples, 2000);
    }

    void dragSetsTheTimeWindow() {
        const SimulationResult sim = table1Random();
        PanelOnLog f(sim.log);
        PreparePanel* prep = f.panel.preparePanel();
        prep->setDragMode(PreparePanel::DragMode::Window);
        dragOnPlot(prep->plot(), 20.0, 120.0);
        const auto& w = f.panel.prepareModel()->preparation().window;
        QVERIFY(w.has_value());
        QVERIFY(std::abs(w->t0_s - 20.0) < 1.0 && std::abs(w->t1_s - 120.0) < 1.0);
        int inside = 0;
        for (const Sample& s : sim.log.samples) inside += w->contains(s.t_s) ? 1 : 0;
        f.panel.settings()->setOptions(leastSquares());
        QVERIFY(f.calibrate());
        QCOMPARE(f.panel.lastResult()->samples, inside);
    }

    void movingSegmentsAreExcludedOnRequest() {
        // 8 holds of 3 s at 10 Hz with 0.3 nT noise; 6 samples of turning between (42 in all).
        Dataset log;
        std::mt19937_64 rng(9);
        std::normal_distribution<double> noise(0.0, 0.3);
        int moving = 0;
        for (int h = 0; h < 8; ++h)
            for (int k = 0; k < (h < 7 ? 36 : 30); ++k) {
                const bool turning = k >= 30;
                const double angle = 0.6 * (h + (turning ? (k - 29) / 7.0 : 0.0));
                Sample s;
                s.t_s = 0.1 * double(log.samples.size());
                for (int i = 0; i < 4; ++i)
                    s.b_nT[std::size_t(i)] =
                        Eigen::Vector3d(48000 * std::cos(angle), 48000 * std::sin(angle), 9000) +
                        Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
                log.samples.push_back(s);
                moving += turning ? 1 : 0;
            }
        QCOMPARE(moving, 42);
        PanelOnLog f(log);
        PreparePanel* prep = f.panel.preparePanel();
        QCheckBox* box = prep->excludeMovingBox();
        const QPoint indicator(8, box->height() / 2);  // the box spans the row: click its square
        QTest::mouseClick(box, Qt::LeftButton, {}, indicator);
        QVERIFY(f.panel.prepareModel()->excludeMoving());
        QCOMPARE(prep->table()->rowCount(), 7);  // one per turn
        int listed = 0;
        for (int r = 0; r < 7; ++r) {
            QCOMPARE(prep->table()->item(r, 2)->text(), QString("moving"));
            listed += prep->table()->item(r, 3)->text().toInt();
        }
        QCOMPARE(listed, moving);
        QVERIFY(prep->summaryLabel()->text().contains(QString::number(log.samples.size() - 42)));
        QTest::mouseClick(box, Qt::LeftButton, {}, indicator);  // off: all back
        QCOMPARE(prep->table()->rowCount(), 0);
    }

    void outliersAreMarkedAndCanBeExcludedAndReincluded() {
        const SimulationResult sim = table1Random();
        Dataset spiked = sim.log;
        for (std::size_t i = 17; i < spiked.samples.size(); i += 100)  // 20 spikes
            spiked.samples[i].b_nT[i % 4](int(i % 3)) += 3000.0;
        PanelOnLog f(spiked);
        CalibrationOptions robust;
        robust.validation_folds = 0;
        f.panel.settings()->setOptions(robust);
        QVERIFY(f.calibrate());
        const int flagged = int(f.panel.lastResult()->outliers.size());
        QVERIFY2(flagged >= 16 && flagged <= 24, qPrintable(QString::number(flagged)));
        PreparePanel* prep = f.panel.preparePanel();
        QCOMPARE(prep->outlierMarkers(), flagged);
        QVERIFY(prep->excludeOutliersButton()->isEnabled());
        QTest::mouseClick(prep->excludeOutliersButton(), Qt::LeftButton);
        QCOMPARE(f.panel.prepareModel()->outlierExclusions(), flagged);
        QVERIFY(f.calibrate());
        QCOMPARE(f.panel.lastResult()->samples, 2000 - flagged);
        QVERIFY(prep->includeOutliersButton()->isEnabled());
        QTest::mouseClick(prep->includeOutliersButton(), Qt::LeftButton);
        QCOMPARE(f.panel.prepareModel()->outlierExclusions(), 0);
        QVERIFY(f.calibrate());
        QCOMPARE(f.panel.lastResult()->samples, 2000);
    }

    void skipBadRowsCountsExactlyTheBadRows() {
        QTemporaryDir dir;
        const QString path = dir.filePath("crafted.csv");
        QByteArray text = "# tensorcal-log v1\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z\n";
        const QList<int> bad = {5, 9, 10, 40};  // text, too few cells, NaN, a partial sensor
        for (int line = 3; line <= 52; ++line) {
            QByteArray row = QByteArray::number(line) + ",1,2,3,4,5,6,7,8,9,10,11,12\n";
            if (line == 5) row = "5,1,x,3,4,5,6,7,8,9,10,11,12\n";
            if (line == 9) row = "9,1,2,3\n";
            if (line == 10) row = "10,nan,2,3,4,5,6,7,8,9,10,11,12\n";
            if (line == 40) row = "40,1,,3,4,5,6,7,8,9,10,11,12\n";
            text += row;
        }
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text);
        out.close();

        SessionStore session;
        PrepareModel model(&session);
        PreparePanel panel(&session, &model);
        panel.show();
        LogLoader loader;
        QSignalSpy failed(&loader, &LogLoader::failed);
        std::shared_ptr<Dataset> log;
        QString note;
        connect(&loader, &LogLoader::loaded,
                [&](const QString&, std::shared_ptr<Dataset> l, const QString& n) {
                    log = std::move(l);
                    note = n;
                });
        // Strict by default: the first bad row fails the load, named by file and line.
        panel.skipBadRowsBox()->setChecked(false);
        loader.load(path);
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 10000);
        QVERIFY(failed.at(0).at(1).toString().contains("crafted.csv:5:"));
        // The option (a real check box) makes it skip and count them.
        QTest::mouseClick(panel.skipBadRowsBox(), Qt::LeftButton, {},
                          QPoint(8, panel.skipBadRowsBox()->height() / 2));
        QVERIFY(panel.skipBadRowsBox()->isChecked());
        loader.load(path);
        QTRY_VERIFY_WITH_TIMEOUT(log != nullptr, 10000);
        QCOMPARE(int(log->samples.size()), int(50 - bad.size()));
        QCOMPARE(loader.lastSkippedRows(), std::int64_t(bad.size()));
        QCOMPARE(loader.lastSkippedLines(), (std::vector<std::int64_t>{5, 9, 10, 40}));
        QVERIFY2(note.contains("4 unreadable rows") && note.contains("crafted.csv:5") &&
                     note.contains("crafted.csv:40"),
                 qPrintable(note));
        // The calibration records them.
        session.replace(*log, path, path);
        session.setSkippedRows(loader.lastSkippedRows(), loader.lastSkippedLines());
        const PreparedLog p = model.prepare(session.snapshot());
        QCOMPARE(p.summary.skipped_rows, std::int64_t(4));
        QCOMPARE(p.summary.skipped_lines, (std::vector<std::int64_t>{5, 9, 10, 40}));
        panel.skipBadRowsBox()->setChecked(false);
    }

    void markButtonsWriteTheSegmentColumn() {
        SessionStore session;
        AcqPipeline pipeline(&session, nullptr);
        SegmentMarks marks(&pipeline);
        marks.show();
        auto push = [&](int n) {
            std::vector<Sample> chunk(static_cast<std::size_t>(n));
            for (Sample& s : chunk) {
                s.t_s = double(session.size() + std::size_t(&s - chunk.data()));
                for (int i = 0; i < 4; ++i) s.b_nT[std::size_t(i)] = Eigen::Vector3d(1, 2, 3);
            }
            pipeline.push(chunk);
        };
        push(10);
        QTest::mouseClick(marks.backgroundButton(), Qt::LeftButton);
        QCOMPARE(marks.current(), QString("background"));
        push(20);
        QTest::mouseClick(marks.targetButton(), Qt::LeftButton);  // switches the mark
        QCOMPARE(marks.current(), QString("target"));
        QVERIFY(!marks.backgroundButton()->isChecked());
        push(15);
        QTest::mouseClick(marks.targetButton(), Qt::LeftButton);  // stops it
        QCOMPARE(marks.current(), QString());
        push(5);

        // Saved and read back, as positioning reads a session log.
        QTemporaryDir dir;
        const std::string path = dir.filePath("marked.csv").toStdString();
        QVERIFY(writeLog(path, session.snapshot()).ok());
        const LogReadResult back = readLog(path);
        QVERIFY(back.status.ok());
        QCOMPARE(int(back.log.samples.size()), 50);
        auto name = [&](std::size_t i) {
            const int s = back.log.samples[i].segment;
            return s < 0 ? std::string() : back.log.segment_names[std::size_t(s)];
        };
        int background = 0, target = 0;
        for (std::size_t i = 0; i < 50; ++i) {
            const std::string expected = i < 10   ? ""
                                         : i < 30 ? "background"
                                         : i < 45 ? "target"
                                                  : "";
            QCOMPARE(name(i), expected);
            background += name(i) == "background";
            target += name(i) == "target";
        }
        QCOMPARE(background, 20);
        QCOMPARE(target, 15);
    }
};

QTEST_MAIN(TestPrepare)
#include "test_prepare.moc"
