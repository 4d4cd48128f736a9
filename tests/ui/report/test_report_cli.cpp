// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli report LOG CAL.json -o report.pdf`: the PDF is written headless, has the
// report's pages and the calibration's numbers as text; bad input exits 2 naming the file.
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "tensorcal/calibration.h"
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
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("QT_QPA_PLATFORM");  // the CLI must choose offscreen by itself
    p.setProcessEnvironment(env);
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(60000)) return r;
    r.code = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

const QString kCli = QStringLiteral(TENSORCAL_BIN_DIR "/tensorcal-cli");
}  // namespace

class TestReportCli : public QObject {
    Q_OBJECT
  private slots:
    void writesSearchableReport() {
        QTemporaryDir dir;
        SimulationOptions o = paperScenario();
        o.noise_nT = 0.2;
        SimulationResult sim = simulate(o);
        sim.log.setMeta("operator", "B. Operator");
        const QString log = dir.filePath("rotation.csv");
        QVERIFY(writeLog(log.toStdString(), sim.log).ok());
        CalibrationOptions opt;
        const CalibrationResult result = calibrate(calibrationData(sim.log), opt);
        QVERIFY2(result.status.ok(), result.status.message.c_str());
        CalibrationProvenance info;
        info.log_path = log.toStdString();
        const QString cal = dir.filePath("cal.json");
        QVERIFY(writeCalibrationFile(cal.toStdString(), result, info).ok());

        const QString pdf = dir.filePath("report.pdf");
        const Run r =
            run(kCli, {"report", log, cal, "-o", pdf, "--created", "2026-12-14T04:00:00Z"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Run info_run = run("pdfinfo", {pdf});
        QVERIFY2(info_run.out.contains(QRegularExpression("Pages:\\s+3\\b")),
                 qPrintable(info_run.out));
        const QString text = run("pdftotext", {"-layout", pdf, "-"}).out;
        QVERIFY(text.contains("B. Operator"));
        QVERIFY(text.contains("2026-12-14T04:00:00Z"));
        QVERIFY(text.contains(QString::fromStdString(sha256File(log.toStdString()))));
        // Parameter values of both estimated sensors, as printed text.
        for (int s : {2, 3})
            for (int k = 0; k < 3; ++k) {
                const QString p = QString::number(result.correction.sensors[s].P(k, k), 'f', 6);
                const QString q = QString::number(result.correction.sensors[s].Q_nT(k), 'f', 3);
                QVERIFY2(text.contains(p), qPrintable("missing " + p));
                QVERIFY2(text.contains(q), qPrintable("missing " + q));
            }
        // The statistics are recomputed from the log: after C_T max as the core computed it.
        QVERIFY(text.contains(QString::number(result.ct_after.max, 'g', 5)));
    }

    void badInputNamesTheFile() {
        QTemporaryDir dir;
        const QString bad = dir.filePath("broken.csv");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("# tensorcal-log v1\nt,b1x\n0,abc\n");
        f.close();
        const Run r =
            run(kCli, {"report", bad, dir.filePath("none.json"), "-o", dir.filePath("r.pdf")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("broken.csv"), qPrintable(r.err));
        QVERIFY(!QFile::exists(dir.filePath("r.pdf")));

        const Run usage = run(kCli, {"report"});
        QCOMPARE(usage.code, 1);
    }
};

QTEST_GUILESS_MAIN(TestReportCli)
#include "test_report_cli.moc"
