// SPDX-License-Identifier: GPL-3.0-or-later
// The calibrate settings' robust loss and validation folds: real widgets, persisted
// through QSettings, passed to core (the result carries them) and shown in the solver summary
// and the PDF report.
#include <QComboBox>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include "calibrate/calib_settings.h"
#include "calibrate/results_text.h"
#include "report/report_writer.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

// The paper's schedule with 0.1 nT noise and two spikes of 3000 nT: something to down-weight.
CalibrationData spikedPaperData() {
    SimulationOptions so = paperScenario();
    so.noise_nT = 0.1;
    const SimulationResult sim = simulate(so);
    CalibrationData d;
    d.geometry = sim.log.geometry;
    d.measured_nT = completeReadings(sim.log);
    d.measured_nT[50][2](0) += 3000.0;
    d.measured_nT[250][3](2) += 3000.0;
    return d;
}

}  // namespace

class TestCalibRobustSettings : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_calib_robust_settings"); }

    void lossAndFoldsReachTheOptionsAndPersist() {
        CalibSettingsWidget w;
        auto* loss = w.findChild<QComboBox*>("loss");
        auto* folds = w.findChild<QSpinBox*>("validation_folds");
        QVERIFY(loss && folds);
        // The defaults are core's: Huber, 5 folds.
        QCOMPARE(w.options().loss, RobustLoss::Huber);
        QCOMPARE(w.options().validation_folds, 5);
        QCOMPARE(folds->minimum(), 1);
        QCOMPARE(folds->maximum(), 10);
        loss->setCurrentIndex(loss->findData(int(RobustLoss::Cauchy)));
        folds->setValue(3);
        QCOMPARE(w.options().loss, RobustLoss::Cauchy);
        QCOMPARE(w.options().validation_folds, 3);
        QVERIFY(w.options().isValid(nullptr));

        QTemporaryDir dir;
        QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
        w.save(store);
        QCOMPARE(store.value("solver/loss").toString(), QString("cauchy"));
        QCOMPARE(store.value("solver/validation_folds").toInt(), 3);
        CalibSettingsWidget b;
        b.load(store);
        QCOMPARE(b.options().loss, RobustLoss::Cauchy);
        QCOMPARE(b.options().validation_folds, 3);

        // The spin box's lowest value is "Off": no validation (folds = 0, which core accepts).
        folds->setValue(folds->minimum());
        QCOMPARE(folds->text(), QString("Off"));
        QCOMPARE(w.options().validation_folds, 0);
        QVERIFY(w.options().isValid(nullptr));
        loss->setCurrentIndex(loss->findData(int(RobustLoss::None)));
        w.save(store);
        QCOMPARE(store.value("solver/loss").toString(), QString("none"));
        b.load(store);
        QCOMPARE(b.options().loss, RobustLoss::None);
        QCOMPARE(b.options().validation_folds, 0);
        QCOMPARE(b.findChild<QSpinBox*>("validation_folds")->text(), QString("Off"));

        b.restoreDefaults();
        QCOMPARE(b.options().loss, RobustLoss::Huber);
        QCOMPARE(b.options().validation_folds, 5);
    }

    // "Balance attitudes" beside "Robust loss": none by default (core's), persisted as
    // solver/balance, named in the solver summary.
    void balanceReachesTheOptionsPersistsAndIsNamed() {
        CalibSettingsWidget w;
        auto* balance = w.findChild<QComboBox*>("balance");
        QVERIFY(balance);
        QCOMPARE(w.options().balance, Balance::None);
        balance->setCurrentIndex(balance->findData(int(Balance::Cells)));
        QCOMPARE(w.options().balance, Balance::Cells);
        QVERIFY(w.options().isValid(nullptr));
        QTemporaryDir dir;
        QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
        w.save(store);
        QCOMPARE(store.value("solver/balance").toString(), QString("cells"));
        CalibSettingsWidget b;
        b.load(store);
        QCOMPARE(b.options().balance, Balance::Cells);
        const CalibrationResult r = calibrate(spikedPaperData(), b.options());
        QCOMPARE(r.balance, Balance::Cells);
        QVERIFY(r.status.ok());
        const QString lines = solverSummaryLines(r).join('\n');
        QVERIFY2(lines.contains("Balance attitudes: equal attitude cells"), qPrintable(lines));
        b.restoreDefaults();
        QCOMPARE(b.options().balance, Balance::None);
    }

    void settingsReachCoreAndTheSummary() {
        const CalibrationData d = spikedPaperData();
        CalibSettingsWidget w;
        auto* loss = w.findChild<QComboBox*>("loss");
        auto* folds = w.findChild<QSpinBox*>("validation_folds");

        loss->setCurrentIndex(loss->findData(int(RobustLoss::Cauchy)));
        folds->setValue(4);
        const CalibrationResult robust = calibrate(d, w.options());
        QCOMPARE(robust.outcome, CalibrationOutcome::Calibrated);
        QCOMPARE(robust.loss, RobustLoss::Cauchy);
        QVERIFY(robust.outliers.size() >= 2);  // the two spikes
        QVERIFY(robust.validation && robust.validation->folds == 4);
        const QString lines = solverSummaryLines(robust).join('\n');
        QVERIFY2(lines.contains("Robust loss: Cauchy, scaled by the MAD noise"), qPrintable(lines));
        QVERIFY2(lines.contains("Validation: 4 folds by attitude"), qPrintable(lines));

        loss->setCurrentIndex(loss->findData(int(RobustLoss::None)));
        folds->setValue(folds->minimum());
        const CalibrationResult plain = calibrate(d, w.options());
        QCOMPARE(plain.loss, RobustLoss::None);
        QVERIFY(plain.outliers.empty());
        QVERIFY(!plain.validation);
        const QString plain_lines = solverSummaryLines(plain).join('\n');
        QVERIFY(plain_lines.contains("Robust loss: none (least squares)"));
        QVERIFY(plain_lines.contains("Validation: not run"));

        // The PDF report's solver summary says the same.
        ReportInput in;
        in.result = robust;
        in.log_name = "spiked.csv";
        in.log_sha256 = std::string(64, 'a');
        QTemporaryDir dir;
        const QString pdf = dir.filePath("r.pdf");
        QVERIFY(writeReportPdf(pdf, in).ok());
        const QString text = toolOutput("pdftotext", {pdf, "-"}).simplified();
        QVERIFY2(text.contains("Robust loss: Cauchy"), qPrintable(text.left(2000)));
        QVERIFY(text.contains("Validation: 4 folds by attitude"));
    }
};

QTEST_MAIN(TestCalibRobustSettings)
#include "test_calib_robust_settings.moc"
