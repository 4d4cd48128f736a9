// SPDX-License-Identifier: GPL-3.0-or-later
// tensorcal-report LOG CAL.json -o report.pdf: the GUI's calibration report, headless.
// A program of its own so that tensorcal-cli never loads Qt: `tensorcal-cli report` execs this,
// and every other command starts in a few milliseconds.
#include <CLI/CLI.hpp>
#include <QApplication>
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "report/report_writer.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/version.h"

namespace {

using namespace tensorcal;
constexpr int kOk = 0, kUsage = 1, kBadInput = 2;

struct ReportArgs {
    std::string log, cal, out, created;
};

int runReport(const ReportArgs& a) {
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "tensorcal-report";
    static char* argv[] = {name, nullptr};
    if (Status s = checkOutputPaths({a.out}, {a.log, a.cal}); !s.ok()) {
        std::cerr << "error: " << s.message << "\n";
        return kUsage;
    }
    QApplication app(argc, argv);

    LogReadOptions read_options;
    read_options.sha256 = true;  // of the bytes read: no second open
    const LogReadResult log = readLog(a.log, read_options);
    if (!log.status.ok()) {
        std::cerr << "error: " << log.status.message << "\n";
        return kBadInput;
    }
    const CalibrationFileResult cal = readCalibrationFile(a.cal);
    if (!cal.status.ok()) {
        std::cerr << "error: " << cal.status.message << "\n";
        return kBadInput;
    }
    if (int(cal.file.correction.sensors.size()) != log.log.geometry.sensorCount()) {
        std::cerr << "error: " << a.cal << " calibrates " << cal.file.correction.sensors.size()
                  << " sensors but " << a.log << " has " << log.log.geometry.sensorCount() << "\n";
        return kBadInput;
    }
    ui::ReportInput in;
    in.log = log.log;
    in.log_name = QString::fromStdString(a.log);
    in.log_sha256 = log.sha256;
    in.result = ui::resultFromFile(cal.file, log.log);
    ui::setFileProvenance(in, cal.file, QString::fromStdString(a.cal));
    in.created_utc = QString::fromStdString(a.created);
    if (in.result.before.empty() && in.result.field_error_before_nT.empty()) {
        std::cerr << "error: " << a.log << ": no sample has every sensor measured\n";
        return kBadInput;
    }
    if (!cal.file.log_sha256.empty() && cal.file.log_sha256 != in.log_sha256)
        in.result.warnings.push_back(
            makeMessage(MessageCode::CalOtherLog,
                        {MessageArg::str("sha256", cal.file.log_sha256.substr(0, 16))}));
    const Status st = ui::writeReportPdf(QString::fromStdString(a.out), in);
    if (!st.ok()) {
        std::cerr << "error: " << st.message << "\n";
        return kBadInput;
    }
    std::cout << "wrote " << a.out << "\n";
    return kOk;
}

}  // namespace

static int runMain(int argc, char** argv) {
    ReportArgs args;
    CLI::App app{"Write the calibration report (PDF) of a calibration file applied to a log.",
                 "tensorcal-report"};
    app.set_version_flag("--version", std::string("tensorcal-report ") + versionString());
    app.add_option("LOG", args.log, "The log the calibration is checked on (tensorcal log v1)")
        ->required();
    app.add_option("CAL", args.cal, "The calibration file (JSON)")->required();
    app.add_option("-o,--output", args.out, "The report to write (PDF)")->required();
    app.add_option("--created", args.created,
                   "Date shown in the header (default: now, UTC, ISO 8601)");
    app.footer(
        "Example:\n  tensorcal-report rotation.csv cal.json -o report.pdf\n"
        "Exit codes: 0 written, 1 usage, 2 bad input (the message names the file).");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kOk : kUsage;
    }
    return runReport(args);
}

// The last resort: no exception leaves main; signals remove the temporary file.
int main(int argc, char** argv) {
    installTemporaryCleanupOnSignals();
    try {
        return runMain(argc, argv);
    } catch (const std::bad_alloc&) {
        std::cerr << "tensorcal-report: out of memory\n";
    } catch (const std::exception& e) {
        std::cerr << "tensorcal-report: internal error: " << e.what() << "\n";
    } catch (...) {
        std::cerr << "tensorcal-report: internal error (unknown exception)\n";
    }
    return kUsage;
}
