// SPDX-License-Identifier: GPL-3.0-or-later
// The report of a one-sensor scalar fit, from the CLI as a lab manager makes it: a three-axis
// magnetometer's title, no tensor sections, | |B| - F | with its plot and distribution, the F
// used and its source; structural zeros and the unobservable rotation said, not numbered.
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;

namespace {
struct Run {
    int code = -1;
    QString out, err;
};

Run run(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(120000)) return r;
    r.code = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

const QString kCli = QStringLiteral(TENSORCAL_BIN_DIR "/tensorcal-cli");

// A single-sensor log with known errors, rotated at random.
QString writeSingleLog(const QTemporaryDir& dir, bool f_ref) {
    SimulationOptions so = paperScenario();
    so.geometry = singleGeometry();
    so.truth.clear();
    so.errors = randomErrors(1, RandomErrorRanges{}, 5);
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 300;
    so.noise_nT = 0.5;
    so.log_f_ref = f_ref;
    const QString log = dir.filePath(f_ref ? "single_fref.csv" : "single.csv");
    return writeLog(log.toStdString(), simulate(so).log).ok() ? log : QString();
}

// calibrate --model scalar, then report; the PDF's text and the calibration file.
struct Made {
    Run calibrate, report;
    QString text;
    CalibrationFileResult file;
};

Made make(const QTemporaryDir& dir, const QString& log, const QStringList& extra = {}) {
    Made m;
    const QString cal = dir.filePath("cal.json"), pdf = dir.filePath("report.pdf");
    m.calibrate = run(kCli, QStringList{"calibrate", log, "--model", "scalar", "-o", cal} + extra);
    m.file = readCalibrationFile(cal.toStdString());
    m.report = run(kCli, {"report", log, cal, "-o", pdf});
    m.text = run("pdftotext", {"-layout", pdf, "-"}).out;
    return m;
}
}  // namespace

class TestReportScalar : public QObject {
    Q_OBJECT
  private slots:
    void oneSensorReportHasNoTensorAndShowsTheField() {
        QTemporaryDir dir;
        const QString log = writeSingleLog(dir, false);
        QVERIFY(!log.isEmpty());
        const Made m = make(dir, log);
        QVERIFY2(m.calibrate.code == 0, qPrintable(m.calibrate.err + m.calibrate.out));
        QVERIFY2(m.report.code == 0, qPrintable(m.report.err));
        QVERIFY(m.file.status.ok());
        QVERIFY(m.file.file.field.has_value());
        QCOMPARE(m.file.file.field->source, FieldSource::Ellipsoid);
        const QString F = QString::number(m.file.file.field->F_nT, 'f', 1);
        // The CLI prints the F it recorded.
        QVERIFY2(
            m.calibrate.out.contains("field F = ") && m.calibrate.out.contains("source ellipsoid"),
            qPrintable(m.calibrate.out));
        const QString& t = m.text;
        QVERIFY2(t.contains("Three-axis magnetometer, one sensor"), qPrintable(t));
        for (const char* absent : {"C_T", "1 sensors", "baseline 0 m", "Invariant I1",
                                   "rotation invariant", "0.000000 ± 0"})
            QVERIFY2(!t.contains(QString::fromUtf8(absent)), absent);
        QVERIFY2(t.contains("Total field F = " + F + " nT"), qPrintable(t));
        QVERIFY(t.contains("geometric-mean radius"));
        QVERIFY(t.contains("Distribution of | |B| - F |"));
        QVERIFY(t.contains("| |B| - F | per sample"));  // the plot's title
        // Table cells wrap: the three structural zeros of P, the three misalignment cells.
        QVERIFY2(t.count("0 (fixed: upper-triangular") == 3, qPrintable(t));
        QVERIFY(t.contains("not observable from not observable from not observable from"));
        // The after RMS the report recomputes from the log is the one the fit reported.
        QVERIFY2(t.contains(QString::number(m.file.file.field_after.rms, 'g', 5)), qPrintable(t));
    }

    void sourceFollowsTheData() {
        QTemporaryDir dir;
        const Made given = make(dir, writeSingleLog(dir, false), {"--field", "51234.5"});
        QVERIFY2(given.report.code == 0, qPrintable(given.report.err + given.calibrate.err));
        QVERIFY(given.file.file.field && given.file.file.field->source == FieldSource::Given);
        QVERIFY2(given.text.contains("Total field F = 51234.5 nT, source: given"),
                 qPrintable(given.text));
        const Made fref = make(dir, writeSingleLog(dir, true));
        QVERIFY2(fref.report.code == 0, qPrintable(fref.report.err + fref.calibrate.err));
        QVERIFY(fref.file.file.field && fref.file.file.field->source == FieldSource::Reference);
        QVERIFY2(fref.text.contains("f_ref column"), qPrintable(fref.text));
    }
};

QTEST_MAIN(TestReportScalar)
#include "test_report_scalar.moc"
