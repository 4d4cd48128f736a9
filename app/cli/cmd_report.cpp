// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli report LOG CAL.json -o report.pdf`: runs tensorcal-report, the GUI's report
// writer, which lives in a program of its own so that tensorcal-cli never loads Qt.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.h"

namespace tensorcal::cli {
namespace {

struct ReportArgs {
    std::string log, cal, out, created;
};

// tensorcal-report sits beside tensorcal-cli, in the build tree and when installed.
std::string reportProgram() {
    std::vector<char> buf(4096);
    const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
    if (n <= 0) return "tensorcal-report";
    std::string self(buf.data(), static_cast<std::size_t>(n));
    const auto slash = self.rfind('/');
    return self.substr(0, slash + 1) + "tensorcal-report";
}

int runReport(const ReportArgs& a) {
    const std::string program = reportProgram();
    std::vector<std::string> words = {program, a.log, a.cal, "-o", a.out};
    if (!a.created.empty()) words.insert(words.end(), {"--created", a.created});
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    std::cout.flush();
    std::cerr.flush();
    execv(program.c_str(), argv.data());
    std::cerr << "error: cannot run " << program << ": " << std::strerror(errno)
              << " (the report needs the GUI's libraries: build with TENSORCAL_BUILD_UI=ON)\n";
    return kUsage;
}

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
        "Exit codes: 0 written, 1 usage, 2 bad input (the message names the file).\n"
        "The report is drawn by tensorcal-report (installed beside tensorcal-cli).");
    cmd->callback([args, &exit_code] { exit_code = runReport(*args); });
});

}  // namespace
}  // namespace tensorcal::cli
