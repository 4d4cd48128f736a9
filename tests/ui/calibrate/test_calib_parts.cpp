// SPDX-License-Identifier: GPL-3.0-or-later
// The results side's pieces, against worked-out values: log histogram bins, parameter rows
// from known sensor errors, verdicts (never a success when not identifiable), solver settings
// persisted through QSettings (the C_T residual too), the comparison's cases, and the report of
// a non-identifiable fit.
#include <qwt_plot_curve.h>
#include <qwt_text.h>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>

#include "calibrate/calib_convergence_plot.h"
#include "calibrate/calib_settings.h"
#include "calibrate/compare_view.h"
#include "calibrate/param_rows.h"
#include "calibrate/results_plots.h"
#include "calibrate/results_text.h"
#include "calibrate/results_view.h"
#include "report/report_writer.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"
#include "widgets/histogram_plot.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

// A result with n samples at C_T before_nT_m before and after_nT_m after correction: what a
// report needs besides the parameters.
CalibrationResult reportable(int n, double before_nT_m, double after_nT_m) {
    CalibrationResult r;
    r.correction = ArrayCorrection::identity(4);
    Invariants inv;
    inv.CT_nT_m = before_nT_m;
    r.before.assign(std::size_t(n), inv);
    inv.CT_nT_m = after_nT_m;
    r.after.assign(std::size_t(n), inv);
    return r;
}

// The report of in as one line of text (pdftotext); empty when it could not be written.
QString reportText(const ReportInput& in, const QString& pdf) {
    if (!writeReportPdf(pdf, in).ok()) return {};
    return toolOutput("pdftotext", {pdf, "-"}).simplified();
}

QStringList curveTitles(const ConvergencePlot& plot) {
    QStringList out;
    for (const QwtPlotItem* item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        out << item->title().text();
    return out;
}

}  // namespace

class TestCalibParts : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_calib_parts"); }

    void histogramBinsAreLogSpaced() {
        // The zero is floored at 1e-12, so 1e-12 .. 1e3: 15 decades in 9 bins.
        const LogHistogram h = logHistogram({1e3, 2e2, 5e2}, {1e-6, 3e-6, 0.0}, 9);
        QCOMPARE(int(h.edges.size()), 10);
        QCOMPARE(h.edges.front(), 1e-12);
        QCOMPARE(h.after[3], 2);  // 1e-6 and 3e-6: log10 -6 and -5.5 map to bin 3.6 and 3.9
        QCOMPARE(h.before[8] + h.before[7], 3);
        QCOMPARE(h.after[0], 1);  // the zero
        int total = 0;
        for (int c : h.after) total += c;
        QCOMPARE(total, 3);
        const LogHistogram g = logHistogram({10.0, 100.0}, {1.0}, 2);
        QCOMPARE(g.edges[0], 1.0);
        QCOMPARE(g.edges[2], 100.0);
        QCOMPARE(g.after[0], 1);
        QCOMPARE(g.before[1], 2);  // 10 sits on an inner edge: the upper bin; 100 is clamped
    }

    void physicalRowsFromKnownErrors() {
        SensorErrors e;
        e.scale = {1.01, 0.99, 1.002};
        e.misalignment_deg = {0.0, 0.0, 0.5};
        e.offset_nT = {100.0, -50.0, 25.0};
        CalibrationResult r;
        r.correction = ArrayCorrection::identity(4);
        r.correction.sensors[2] = e.correction();
        r.correction_sd = ArrayCorrection::identity(4);
        r.correction_sd.sensors[2].P.setConstant(1e-7);
        r.correction_sd.sensors[2].Q_nT.setConstant(0.01);
        r.parameters.push_back({"Q3[0]", 2, 0.0, 0.01, true});
        QCOMPARE(estimatedSensors(r), std::vector<int>{2});
        const auto rows = physicalRows(r);
        QCOMPARE(int(rows.size()), 4);
        const QString pm = QString::fromUtf8(" ± ");
        QVERIFY(rows[0].cells[0].startsWith("1.010000" + pm));
        QVERIFY(rows[0].cells[1].startsWith("0.990000" + pm));
        QVERIFY(rows[2].cells[2].startsWith("0.5000" + pm));
        QVERIFY(rows[3].cells[0].startsWith("100.00" + pm));
        QVERIFY(rows[3].cells[1].startsWith("-50.00" + pm));
        const auto corr = correctionRows(r);
        QCOMPARE(int(corr.size()), 4);
        QVERIFY(corr[0].cells[0].endsWith(QString::fromUtf8(" ± 1e-07")));
        QVERIFY(corr[3].cells[0].endsWith(QString::fromUtf8(" ± 0.01")));
        r.correction_sd.sensors[2].Q_nT(1) = std::nan("");
        QVERIFY(correctionRows(r)[3].cells[1].endsWith("n/d"));
    }

    void physicalSdToFirstOrder() {
        // M = diag(1.01, 0.99, 1.002), no misalignment: P = M^-1, B0 = (100, -50, 25) nT.
        SensorErrors e;
        e.scale = {1.01, 0.99, 1.002};
        e.offset_nT = {100.0, -50.0, 25.0};
        const SensorCorrection c = e.correction();
        SensorCorrection sd;
        sd.P.setConstant(1e-7);
        sd.Q_nT.setConstant(0.01);
        const PhysicalErrors out = physicalSd(c, sd);
        // Scale k is K_kk of M = T K; dM = -M dP M, so d scale_k = -M_kk^2 dP_kk.
        QVERIFY(std::abs(out.scale(0) - 1.01 * 1.01 * 1e-7) < 1e-3 * 1e-7);
        QVERIFY(std::abs(out.scale(1) - 0.99 * 0.99 * 1e-7) < 1e-3 * 1e-7);
        // B0 = -M Q: dB0 = -M dQ + M dP M Q = -M dQ - M dP B0, so for x:
        // M_00 sd_Q from Q_x, M_00 |B0_k| sd_P from P_0k (k = 0, 1, 2).
        const double sx =
            std::sqrt(std::pow(1.01 * 0.01, 2) +
                      std::pow(1.01 * 1e-7, 2) * (100.0 * 100.0 + 50.0 * 50.0 + 25.0 * 25.0));
        QVERIFY2(std::abs(out.offset_nT(0) - sx) < 1e-6 * sx,
                 qPrintable(QString::number(out.offset_nT(0), 'g', 12)));
        QVERIFY(out.misalignment_deg.allFinite() && out.misalignment_deg.minCoeff() > 0.0);
        sd.Q_nT(2) = std::nan("");
        QVERIFY(std::isnan(physicalSd(c, sd).scale(0)));
    }

    void notIdentifiableIsNeverSuccess() {
        CalibrationResult r;
        QCOMPARE(outcomeOf(r), Outcome::Success);
        r.identifiable = false;
        r.verdict = {genericMessage("Rotation about z only: P3 row 3 is not determined.")};
        QCOMPARE(outcomeOf(r), Outcome::NotIdentifiable);
        r.identifiable = true;
        r.status = Status::error(StatusCode::NotConverged, "iteration limit");
        QCOMPARE(outcomeOf(r), Outcome::NotConverged);
        r.status = Status::error(StatusCode::Cancelled, "cancelled");
        QCOMPARE(outcomeOf(r), Outcome::Cancelled);

        ResultsView view;
        CalibrationResult bad;
        bad.identifiable = false;
        bad.verdict = {genericMessage("Rotation about z only.")};
        bad.before.resize(5);
        bad.after.resize(5);
        view.setResult(std::make_shared<const CalibrationResult>(bad));
        QVERIFY(view.banner()->text().contains("Not identifiable"));
        QVERIFY(!view.banner()->text().contains("Calibrated"));
    }

    void settingsPersist() {
        QTemporaryDir dir;
        QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
        CalibSettingsWidget a;
        CalibrationOptions o;
        o.model = ModelKind::Full;
        o.objective = Objective::I1;
        o.pipeline = Pipeline::DALM;
        o.uniform_field = false;
        o.da.population = 77;
        o.da.iterations = 123;
        o.da.p_bound = 0.05;
        o.da.q_bound_nT = 750.0;
        o.da.seed = 42;
        o.lm.max_iterations = 321;
        a.setOptions(o);
        a.save(store);
        CalibSettingsWidget b;
        b.load(store);
        const CalibrationOptions r = b.options();
        QCOMPARE(r.model, ModelKind::Full);
        QVERIFY(r.objective && *r.objective == Objective::I1);
        QCOMPARE(r.pipeline, Pipeline::DALM);
        QCOMPARE(r.uniform_field, false);
        QCOMPARE(r.da.population, 77);
        QCOMPARE(r.da.iterations, 123);
        QCOMPARE(r.da.p_bound, 0.05);
        QCOMPARE(r.da.q_bound_nT, 750.0);
        QCOMPARE(r.da.seed, std::uint64_t(42));
        QCOMPARE(r.lm.max_iterations, 321);
        b.restoreDefaults();
        QVERIFY(!b.options().objective);
        QCOMPARE(b.options().da.population, CalibrationOptions{}.da.population);
    }

    void ctResidualChoiceReachesTheOptions() {
        CalibSettingsWidget w;
        auto* box = w.findChild<QComboBox*>("ct_residual");
        auto* objective = w.findChild<QComboBox*>("objective");
        QVERIFY(box && objective);
        // Defaults: automatic objective (may pick ct), entries residual, choice enabled.
        QCOMPARE(w.options().ct_residual, CtResidual::Entries);
        QVERIFY(box->isEnabled());
        box->setCurrentIndex(box->findData(int(CtResidual::PerSample)));
        QCOMPARE(w.options().ct_residual, CtResidual::PerSample);
        objective->setCurrentIndex(objective->findData(int(Objective::Components)));
        QVERIFY(!box->isEnabled());  // the residual only poses the ct objective
        objective->setCurrentIndex(objective->findData(int(Objective::I1)));
        QVERIFY(!box->isEnabled());
        objective->setCurrentIndex(objective->findData(int(Objective::CT)));
        QVERIFY(box->isEnabled());
        QVERIFY(box->toolTip().contains("paper"));

        QTemporaryDir dir;
        QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
        w.save(store);
        QCOMPARE(store.value("solver/ct_residual").toString(), QString("per-sample"));
        CalibSettingsWidget b;
        b.load(store);
        QCOMPARE(b.options().ct_residual, CtResidual::PerSample);
        b.restoreDefaults();
        QCOMPARE(b.options().ct_residual, CtResidual::Entries);
    }

    void compareRunsThePaperBesideOurs() {
        CalibrationOptions base;
        base.da.population = 12;
        base.da.seed = 9;
        base.ct_residual = CtResidual::PerSample;  // the form's choice must not leak into ours
        const std::vector<CompareCase> cases = defaultCompareCases(base);
        QCOMPARE(int(cases.size()), 4);
        const CalibrationOptions& paper = cases[0].options;
        QCOMPARE(paper.pipeline, Pipeline::DALM);
        QVERIFY(paper.objective && *paper.objective == Objective::CT);
        QCOMPARE(paper.ct_residual, CtResidual::PerSample);
        QCOMPARE(paper.da.population, 12);  // the Dragonfly settings are the form's
        QVERIFY(cases[1].options.objective && *cases[1].options.objective == Objective::I1);
        QCOMPARE(cases[2].options.ct_residual, CtResidual::Entries);
        QCOMPARE(cases[2].options.pipeline, Pipeline::DALM);
        QCOMPARE(cases[3].options.pipeline, Pipeline::Default);
        QVERIFY(!cases[3].options.objective);
        QCOMPARE(cases[3].options.ct_residual, CtResidual::Entries);
    }

    // The paper's I1 DA-LM stalls; its Compare row is red and never "Calibrated",
    // while the default on the same data is.
    void compareRowIsRedUnlessCalibrated() {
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
        QCOMPARE(view.table()->rowCount(), 4);
        const int outcome_column = 2;
        const QColor red_row(249, 222, 220);
        QTableWidgetItem* i1 = view.table()->item(1, outcome_column);
        QVERIFY2(!i1->text().contains("Calibrated"), qPrintable(i1->text()));
        QCOMPARE(view.table()->item(1, 0)->background().color(), red_row);
        QTableWidgetItem* ours = view.table()->item(3, outcome_column);
        QCOMPARE(ours->text(), QString("Calibrated"));
        QVERIFY(view.table()->item(3, 0)->background().color() != red_row);
    }

    void summaryNamesTheResidual() {
        CalibrationResult r;
        r.objective = Objective::CT;
        r.ct_residual = CtResidual::PerSample;
        r.invariant_constant = 289.8;  // c estimated: a non-uniform field
        const QString lines = solverSummaryLines(r).join('\n');
        QVERIFY2(lines.contains("objective: C_T - c (residual: per-sample C_T, as in the paper)"),
                 qPrintable(lines));
        r.ct_residual = CtResidual::Entries;
        r.invariant_constant.reset();  // a uniform field: c = 0 is no term of the residual
        QVERIFY2(fitDescription(r).contains("objective: C_T (residual: tensor entries)"),
                 qPrintable(fitDescription(r)));
        r.objective = Objective::Components;
        r.ct_residual.reset();
        QVERIFY(!fitDescription(r).contains("residual"));
    }

    // A fast fit's times in ms (never "0.00 s"), and counts in the singular when they are 1.
    void summaryTimesAndCounts() {
        CalibrationResult r;
        r.samples = 360;
        r.wall_seconds = 0.0034;
        StageSummary closed;
        closed.stage = "linear";
        closed.iterations = 1;
        closed.evaluations = 2;
        closed.seconds = 0.00004;
        StageSummary lm;
        lm.stage = "levenberg-marquardt";
        lm.iterations = 12;
        lm.evaluations = 1;
        lm.seconds = 1.5;
        r.stages = {closed, lm};
        const QString lines = solverSummaryLines(r).join('\n');
        QVERIFY2(lines.contains("wall time: 3.4 ms"), qPrintable(lines));
        QVERIFY2(lines.contains(": 1 iteration, 2 evaluations,"), qPrintable(lines));
        QVERIFY2(lines.contains("under 0.1 ms"), qPrintable(lines));
        QVERIFY2(lines.contains(": 12 iterations, 1 evaluation,"), qPrintable(lines));
        QVERIFY2(lines.contains("1.50 s"), qPrintable(lines));
        QVERIFY2(!lines.contains("0.00 s") && !lines.contains("1 iterations"), qPrintable(lines));
    }

    void objectiveNamesDropCWhenItIsZero() {
        CalibrationResult r;
        r.objective = Objective::CT;
        QCOMPARE(objectiveName(r), QString("C_T"));
        r.objective = Objective::I1;
        QCOMPARE(objectiveName(r), QString("I1"));
        r.invariant_constant = -12.5;
        QCOMPARE(objectiveName(r), QString("I1 - c"));
        r.objective = Objective::CT;
        QCOMPARE(objectiveName(r), QString("C_T - c"));
        r.objective = Objective::Scalar;  // no constant of its own: the name is unchanged
        QCOMPARE(objectiveName(r), objectiveName(Objective::Scalar));

        // The form says the same as soon as the field is declared uniform or not.
        CalibSettingsWidget w;
        auto* objective = w.findChild<QComboBox*>("objective");
        auto* uniform = w.findChild<QCheckBox*>("uniform");
        QVERIFY(objective && uniform);
        const int ct = objective->findData(int(Objective::CT));
        const int i1 = objective->findData(int(Objective::I1));
        QVERIFY(uniform->isChecked());  // the default
        QCOMPARE(objective->itemText(ct), QString("C_T"));
        QCOMPARE(objective->itemText(i1), QString("I1 (second invariant)"));
        uniform->setChecked(false);
        QCOMPARE(objective->itemText(ct), QString("C_T - c"));
        QCOMPARE(objective->itemText(i1), QString("I1 - c (second invariant)"));
    }

    void stageNamesInEnglishAndChinese() {
        QCOMPARE(stageName("linear"), QString("linear"));
        QCOMPARE(stageName("dragonfly"), QString("Dragonfly"));
        QCOMPARE(stageName("levenberg-marquardt"), QString("Levenberg-Marquardt"));
        QCOMPARE(stageName("covariance"), QString("covariance"));
        QCOMPARE(stageName("polish-2"), QString("polish-2"));  // unknown: the id itself

        // The convergence legend names the stages so; the series stay keyed by id.
        ConvergencePlot plot;
        plot.addPoints({{"dragonfly", 1, 10, 5.0, 0.1},
                        {"levenberg-marquardt", 1, 10, 2.0, 0.5},
                        {"polish-2", 1, 1, 1.0, 0.9}});
        QCOMPARE(curveTitles(plot), (QStringList{"Dragonfly", "Levenberg-Marquardt", "polish-2"}));
        QCOMPARE(plot.stagePoints("dragonfly").size(), 1);

        QTranslator zh;
        QVERIFY(zh.load(":/i18n/tensorcal_zh_CN.qm"));
        QCoreApplication::installTranslator(&zh);
        const QString dragonfly = stageName("dragonfly"), lm = stageName("levenberg-marquardt"),
                      linear = stageName("linear"), covariance = stageName("covariance"),
                      unknown = stageName("polish-2");
        ConvergencePlot translated;
        translated.addPoints({{"linear", 1, 1, 3.0, 0.1}});
        const QStringList titles = curveTitles(translated);
        QCoreApplication::removeTranslator(&zh);
        QCOMPARE(dragonfly, QString::fromUtf8("蜻蜓算法"));
        QCOMPARE(lm, QString("Levenberg-Marquardt"));  // a name, kept in Latin letters
        QCOMPARE(linear, QString::fromUtf8("线性"));
        QCOMPARE(covariance, QString::fromUtf8("协方差"));
        QCOMPARE(unknown, QString("polish-2"));
        QCOMPARE(titles, QStringList{QString::fromUtf8("线性")});
    }

    void powerOfTenLabels() {
        QCOMPARE(powerOfTenLabel(1e-18), QString("10<sup>-18</sup>"));
        QCOMPARE(powerOfTenLabel(1e5), QString("10<sup>5</sup>"));
        QCOMPARE(powerOfTenLabel(10.0), QString("10"));
        QCOMPARE(powerOfTenLabel(1.0), QString("1"));
        QCOMPARE(powerOfTenLabel(2e3), QString("2e+03"));
    }

    void reportNamesTheFitAndItsProvenance() {
        CalibrationResult r = reportable(10, 900.0, 2.0);
        r.objective = Objective::CT;
        r.ct_residual = CtResidual::PerSample;
        r.pipeline_requested = r.pipeline_used = Pipeline::DALM;
        CalibrationFile file;
        file.software_version = "9.8.7-test";
        file.created_utc = "2031-01-02T03:04:05Z";
        file.log_sha256 = std::string(64, 'b');
        ReportInput in;
        in.result = r;
        in.log_name = "rotation.csv";
        in.log_sha256 = std::string(64, 'a');
        setFileProvenance(in, file, "cal.json");
        QTemporaryDir dir;
        const QString text = reportText(in, dir.filePath("r.pdf"));
        if (qEnvironmentVariableIsSet("KEEP_PDF")) writeReportPdf("/tmp/r-prov.pdf", in);
        QVERIFY2(text.contains("residual: per-sample C_T, as in the paper"), qPrintable(text));
        QVERIFY(text.contains("DA-LM"));
        // The physical errors named as on screen and in the method notes: P = (T L A)^-1.
        QVERIFY2(text.contains("From P = (T L A)^-1, Q = -P B0"), qPrintable(text));
        QVERIFY(text.contains("TensorCal 9.8.7-test on 2031-01-02T03:04:05Z"));
        // The file's log differs from this one: both fingerprints in full.
        QVERIFY(text.contains("Calibrated from log"));
        QVERIFY(text.contains(QString(64, 'b')));
        QVERIFY(text.contains(QString(64, 'a')));
    }

    void reportOfNonIdentifiableFitSaysSo() {
        CalibrationResult r = reportable(20, 1200.0, 3.0);
        r.identifiable = false;
        r.verdict = {genericMessage("Rotation about z only: the data do not determine P3 row 3.")};
        r.warnings = {genericMessage("Condition number 3.2e+14.")};
        r.correction_sd = ArrayCorrection::identity(4);
        ReportInput in;
        in.result = r;
        in.log_name = "z-only.csv";
        in.log_sha256 = std::string(64, 'a');
        QTemporaryDir dir;
        const QString text = reportText(in, dir.filePath("r.pdf"));
        if (qEnvironmentVariableIsSet("KEEP_PDF")) writeReportPdf("/tmp/r-nonid.pdf", in);
        QVERIFY2(!text.isEmpty(), "no report written");
        QVERIFY(text.contains("Not identifiable"));
        QVERIFY(text.contains("do NOT determine"));
        QVERIFY(text.contains("Condition number 3.2e+14."));
        QVERIFY(!QFile::exists(dir.filePath(".r.pdf.part")));

        in.result.before.clear();  // nothing to report: a clear error, no file
        QCOMPARE(writeReportPdf(dir.filePath("empty.pdf"), in).code, StatusCode::BadInput);
        QVERIFY(!QFile::exists(dir.filePath("empty.pdf")));
    }
};

QTEST_MAIN(TestCalibParts)
#include "test_calib_parts.moc"
