// `tensorcal-cli report LOG CAL.json -o report.pdf`: the GUI's calibration report, headless.
// The report draws Qwt plots, so a QApplication runs on the offscreen platform.
#include <iostream>
#include <memory>
#include <string>

#include "command.h"

#ifdef TENSORCAL_HAVE_UI
#include <QApplication>
#include <QFileInfo>

#include "report_writer.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#endif

namespace tensorcal::cli {
namespace {

struct ReportArgs {
    std::string log, cal, out, created;
};

#ifdef TENSORCAL_HAVE_UI
int runReport(const ReportArgs& a) {
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "tensorcal-cli";
    static char* argv[] = {name, nullptr};
    QApplication app(argc, argv);

    const LogReadResult log = readLog(a.log);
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
    in.log_sha256 = sha256File(a.log);
    in.result = ui::resultFromFile(cal.file, log.log);
    in.calibration_name = QString::fromStdString(a.cal);
    in.created_utc = QString::fromStdString(a.created);
    if (in.result.before.empty()) {
        std::cerr << "error: " << a.log << ": no sample has every sensor measured\n";
        return kBadInput;
    }
    if (!cal.file.log_sha256.empty() && cal.file.log_sha256 != in.log_sha256)
        in.result.warnings.push_back("The calibration was computed from another log (SHA-256 " +
                                     cal.file.log_sha256.substr(0, 16) +
                                     "...): the statistics are those of this log.");
    const Status st = ui::writeReportPdf(QString::fromStdString(a.out), in);
    if (!st.ok()) {
        std::cerr << "error: " << st.message << "\n";
        return kBadInput;
    }
    std::cout << "wrote " << a.out << "\n";
    return kOk;
}
#endif

const CommandRegistration kReport(60, [](CLI::App& root, int& exit_code) {
    auto args = std::make_shared<ReportArgs>();
    CLI::App* cmd = root.add_subcommand(
        "report", "Write the calibration report (PDF) of a calibration file applied to a log.");
    cmd->add_option("LOG", args->log, "The log the calibration is checked on (tensorcal log v1)")
        ->required();
    cmd->add_option("CAL", args->cal, "The calibration file (JSON)")->required();
    cmd->add_option("-o,--output", args->out, "The report to write (PDF)")->required();
    cmd->add_option("--created", args->created,
                    "Date shown in the header (default: now, UTC, ISO 8601)");
    cmd->footer(
        "Example:\n  tensorcal-cli report rotation.csv cal.json -o report.pdf\n"
        "Exit codes: 0 written, 1 usage, 2 bad input (the message names the file).");
    cmd->callback([args, &exit_code] {
#ifdef TENSORCAL_HAVE_UI
        exit_code = runReport(*args);
#else
        std::cerr << "error: this tensorcal-cli was built without the UI (TENSORCAL_BUILD_UI=OFF); "
                     "the report needs it\n";
        exit_code = kUsage;
#endif
    });
});

}  // namespace
}  // namespace tensorcal::cli
