// The results side's pieces, against worked-out values: log histogram bins, parameter rows
// from known sensor errors, verdicts (never a success when not identifiable), solver settings
// persisted through QSettings, and the report of a non-identifiable fit.
#include <QLabel>
#include <QProcess>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include "calib_settings.h"
#include "histogram_plot.h"
#include "param_rows.h"
#include "report_writer.h"
#include "results_text.h"
#include "results_view.h"

using namespace tensorcal;
using namespace tensorcal::ui;

class TestCalibParts : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("TensorCalTest");
        QCoreApplication::setApplicationName("test_calib_parts");
    }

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
        QCOMPARE(rows[0].cells[0], QString("1.010000"));
        QCOMPARE(rows[0].cells[1], QString("0.990000"));
        QCOMPARE(rows[2].cells[2], QString("0.5000"));
        QCOMPARE(rows[3].cells[0], QString("100.00"));
        QCOMPARE(rows[3].cells[1], QString("-50.00"));
        const auto corr = correctionRows(r);
        QCOMPARE(int(corr.size()), 4);
        QVERIFY(corr[0].cells[0].endsWith(QString::fromUtf8(" ± 1e-07")));
        QVERIFY(corr[3].cells[0].endsWith(QString::fromUtf8(" ± 0.01")));
        r.correction_sd.sensors[2].Q_nT(1) = std::nan("");
        QVERIFY(correctionRows(r)[3].cells[1].endsWith("n/d"));
    }

    void notIdentifiableIsNeverSuccess() {
        CalibrationResult r;
        QCOMPARE(outcomeOf(r), Outcome::Success);
        r.identifiable = false;
        r.verdict = "Rotation about z only: P3 row 3 is not determined.";
        QCOMPARE(outcomeOf(r), Outcome::NotIdentifiable);
        r.identifiable = true;
        r.status = Status::error(StatusCode::NotConverged, "iteration limit");
        QCOMPARE(outcomeOf(r), Outcome::NotConverged);
        r.status = Status::error(StatusCode::Cancelled, "cancelled");
        QCOMPARE(outcomeOf(r), Outcome::Cancelled);

        ResultsView view;
        CalibrationResult bad;
        bad.identifiable = false;
        bad.verdict = "Rotation about z only.";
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

    void reportOfNonIdentifiableFitSaysSo() {
        CalibrationResult r;
        r.identifiable = false;
        r.verdict = "Rotation about z only: the data do not determine P3 row 3.";
        r.warnings = {"Condition number 3.2e+14."};
        r.correction = ArrayCorrection::identity(4);
        r.correction_sd = ArrayCorrection::identity(4);
        Invariants inv;
        inv.CT_nT_m = 1200.0;
        r.before.assign(20, inv);
        inv.CT_nT_m = 3.0;
        r.after.assign(20, inv);
        ReportInput in;
        in.result = r;
        in.log_name = "z-only.csv";
        in.log_sha256 = std::string(64, 'a');
        QTemporaryDir dir;
        const QString pdf = dir.filePath("r.pdf");
        const Status st = writeReportPdf(pdf, in);
        if (qEnvironmentVariableIsSet("KEEP_PDF")) writeReportPdf("/tmp/r-nonid.pdf", in);
        QVERIFY2(st.ok(), st.message.c_str());
        QProcess p;
        p.start("pdftotext", {pdf, "-"});
        QVERIFY(p.waitForFinished(30000));
        const QString text = QString::fromUtf8(p.readAllStandardOutput()).simplified();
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
