// SPDX-License-Identifier: GPL-3.0-or-later
// The report's session details, each under its own label: operator, site, instrument, array
// serials, notes, when the log was acquired and with what software; from the log, else from
// the calibration file's "session". The procedure counts what the log holds, how much of it
// is complete and how much the fit used after the exclusions.
#include <QTemporaryDir>
#include <QtTest>

#include "report/report_writer.h"
#include "tensorcal/calibration_file.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {
// 200 complete samples, 20 more with sensor 3 missing; the fit used 150 of them.
ReportInput input() {
    ReportInput in;
    for (int k = 0; k < 220; ++k) {
        Sample s;
        s.t_s = 0.1 * k;
        for (int i = 0; i < 4; ++i)
            s.b_nT[std::size_t(i)] = Eigen::Vector3d(20000.0, 100.0 * k, 40000.0);
        if (k >= 200) s.b_nT[2].setConstant(kNotMeasured);
        in.log.samples.push_back(s);
    }
    CalibrationResult& r = in.result;
    r.correction = ArrayCorrection::identity(4);
    r.correction_sd = ArrayCorrection::identity(4);
    r.samples = 150;
    Invariants inv;
    inv.CT_nT_m = 30.0;
    r.before.assign(150, inv);
    inv.CT_nT_m = 1.0;
    r.after.assign(150, inv);
    r.identifiable = true;
    in.log_name = "session.csv";
    in.log_sha256 = std::string(64, 'a');
    in.created_utc = "2026-12-24T10:00:00Z";
    return in;
}

QString reportText(const ReportInput& in, const QString& pdf) {
    if (!writeReportPdf(pdf, in).ok()) return {};
    return toolOutput("pdftotext", {"-layout", pdf, "-"}).simplified();  // a row per line
}
}  // namespace

class TestReportSession : public QObject {
    Q_OBJECT
  private slots:
    void everyDetailUnderItsLabel() {
        ReportInput in = input();
        in.log.setMeta("operator", "Ada Lovelace");
        in.log.setMeta("site", "Hut 3");
        in.log.setMeta("instrument", "TC-7");
        in.log.setMeta("array_serials", "S1 1042, S2 1043");
        in.log.setMeta("notes", "calm day, heater off");
        in.log.setMeta("acquisition_start_utc", "2026-12-24T09:00:00Z");
        in.log.setMeta("acquisition_end_utc", "2026-12-24T09:12:30Z");
        in.log.setMeta("software_version", "9.8.7");
        QTemporaryDir dir;
        const QString t = reportText(in, dir.filePath("r.pdf"));
        QVERIFY(!t.isEmpty());
        QVERIFY2(t.contains("Array serials S1 1042, S2 1043"), qPrintable(t));
        QVERIFY(!t.contains("array_serials"));
        QVERIFY(t.contains("Notes calm day, heater off"));
        QVERIFY(t.contains("Operator Ada Lovelace"));
        QVERIFY(t.contains("Instrument TC-7"));
        QVERIFY(t.contains("Acquired (UTC) 2026-12-24T09:00:00Z to 2026-12-24T09:12:30Z"));
        QVERIFY(t.contains("Logged by TensorCal 9.8.7"));
        QVERIFY(t.contains("Report date (UTC) 2026-12-24T10:00:00Z"));
        // 220 rows, 200 with every sensor, 150 used: three numbers, not two run together.
        QVERIFY2(t.contains("The log holds 220 samples, 200 of them complete (every sensor "
                            "measured); 150 were used after the exclusions."),
                 qPrintable(t));
    }

    void theCalibrationFileFillsWhatTheLogLacks() {
        ReportInput in = input();
        CalibrationFile file;
        file.session.operator_name = "Charles Babbage";
        file.session.notes = "from the file";
        setFileProvenance(in, file, "cal.json");
        QTemporaryDir dir;
        const QString t = reportText(in, dir.filePath("r.pdf"));
        QVERIFY2(t.contains("Operator Charles Babbage"), qPrintable(t));
        QVERIFY(t.contains("Notes from the file"));
        QVERIFY(t.contains("Site not recorded"));
        QVERIFY(t.contains("Acquired (UTC) not recorded Logged by not recorded"));
    }
};

QTEST_MAIN(TestReportSession)
#include "test_report_session.moc"
