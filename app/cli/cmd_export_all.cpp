// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli export-all LOG CAL -o DIR`: everything a calibration hands over, named
// <instrument>-<UTC date>-<kind>.<ext>: the calibration file, the corrected log (what `apply`
// writes), the PDF report (what `report` writes) and the C_T plot (SVG).
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/tensor.h"

namespace tensorcal::cli {
namespace {

struct ExportAllArgs {
    std::string log, cal, dir, instrument;
    bool no_report = false;
};

// This program's path (tensorcal-report sits beside it, in the build tree and installed).
std::string selfPath() {
    std::vector<char> buf(4096);
    const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
    return n > 0 ? std::string(buf.data(), static_cast<std::size_t>(n)) : "tensorcal-cli";
}

// Runs a program and waits; its exit status, or -1 when it could not run.
int runProgram(std::vector<std::string> words) {
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    std::cout.flush();
    std::cerr.flush();
    const pid_t child = fork();
    if (child < 0) return -1;
    if (child == 0) {
        execv(argv[0], argv.data());
        _exit(127);
    }
    int status = 0;
    if (waitpid(child, &status, 0) != child) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A file-name part: letters, digits, '.', '_' and '-' kept, anything else '-'.
std::string fileNamePart(const std::string& text) {
    std::string out;
    for (char c : text)
        out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'
                   ? c
                   : '-';
    return out.empty() || out == "." || out == ".." ? "instrument" : out;
}

std::string sessionText(const std::string& bytes, const char* key) {
    const auto j = nlohmann::json::parse(bytes, nullptr, false);
    if (!j.is_object() || !j.contains("session") || !j["session"].is_object()) return {};
    const auto& s = j["session"];
    return s.contains(key) && s[key].is_string() ? s[key].get<std::string>() : std::string();
}

std::string xmlText(const std::string& text) {
    std::string out;
    for (char c : text)
        out += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
    return out;
}

// Log-scale SVG of C_T per sample (the base correction: temperature terms are not applied), before
// (raw) and after the correction.
std::string ctPlotSvg(const std::vector<double>& before, const std::vector<double>& after,
                      const std::string& title) {
    constexpr double W = 800, H = 400, L = 70, R = 20, T = 40, B = 50;
    double lo = 1e300, hi = 0;
    for (const auto* s : {&before, &after})
        for (double v : *s)
            if (v > 0 && std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (hi <= 0) lo = 1, hi = 10;
    const double y0 = std::floor(std::log10(lo)), y1 = std::max(y0 + 1, std::ceil(std::log10(hi)));
    const std::size_t n = std::max<std::size_t>(2, std::max(before.size(), after.size()));
    auto px = [&](std::size_t i) { return L + (W - L - R) * double(i) / double(n - 1); };
    auto py = [&](double v) {
        return T + (H - T - B) * (y1 - std::log10(std::max(v, std::pow(10.0, y0)))) / (y1 - y0);
    };
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"white\"/>\n<text x=\""
      << L << "\" y=\"24\" font-size=\"14\">" << xmlText(title) << "</text>\n";
    for (double e = y0; e <= y1; ++e)
        o << "<line x1=\"" << L << "\" x2=\"" << W - R << "\" y1=\"" << py(std::pow(10, e))
          << "\" y2=\"" << py(std::pow(10, e)) << "\" stroke=\"#ddd\"/><text x=\"" << L - 8
          << "\" y=\"" << py(std::pow(10, e)) + 4 << "\" text-anchor=\"end\">1e" << e
          << "</text>\n";
    const char* colours[] = {"#c0392b", "#2471a3"};
    const char* names[] = {"C_T before (nT/m)", "C_T after (nT/m)"};
    const std::vector<double>* series[] = {&before, &after};
    for (int k = 0; k < 2; ++k) {
        o << "<polyline fill=\"none\" stroke=\"" << colours[k] << "\" points=\"";
        for (std::size_t i = 0; i < series[k]->size(); ++i)
            o << px(i) << "," << py((*series[k])[i]) << " ";
        o << "\"/>\n<text x=\"" << W - R - 160 << "\" y=\"" << T + 16 + 16 * k << "\" fill=\""
          << colours[k] << "\">" << names[k] << "</text>\n";
    }
    o << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 14
      << "\" text-anchor=\"middle\">sample</text>\n</svg>\n";
    return o.str();
}

Status writePlot(const std::string& path, const Dataset& log, const CalibrationFile& cal,
                 const std::string& title) {
    const std::vector<Readings> readings = completeReadings(log);
    const int n = log.geometry.sensorCount();
    std::vector<double> before, after;
    for (const Invariants& v :
         invariantSeries(log.geometry, ArrayCorrection::identity(n), readings))
        before.push_back(v.CT_nT_m);
    for (const Invariants& v : invariantSeries(log.geometry, cal.correction, readings))
        after.push_back(v.CT_nT_m);
    return writeFileAtomically(path, ctPlotSvg(before, after, title));
}

int run(const ExportAllArgs& a) {
    const CalibrationFileResult cal = readCalibrationFile(a.cal);
    if (!cal.status.ok()) {
        std::cerr << "export-all: " << cal.status.message << "\n";
        return kBadInput;
    }
    std::ifstream in(a.cal, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    const LogReadResult log = readLog(a.log);
    if (!log.status.ok()) {
        std::cerr << "export-all: " << log.status.message << "\n";
        return kBadInput;
    }
    if (static_cast<int>(cal.file.correction.sensors.size()) != log.log.geometry.sensorCount()) {
        std::cerr << "export-all: " << a.cal << " holds " << cal.file.correction.sensors.size()
                  << " sensors but " << a.log << " has " << log.log.geometry.sensorCount() << "\n";
        return kBadInput;
    }
    std::string instrument = a.instrument;
    if (instrument.empty()) instrument = sessionText(bytes.str(), "instrument");
    if (instrument.empty() && log.log.meta("instrument")) instrument = *log.log.meta("instrument");
    std::string when = sessionText(bytes.str(), "acquisition_start_utc");
    if (when.size() < 10) when = cal.file.created_utc;
    if (when.size() < 10) when = utcNowIso8601();
    const std::string prefix = fileNamePart(instrument) + "-" + fileNamePart(when.substr(0, 10));
    if (mkdir(a.dir.c_str(), 0755) != 0 && errno != EEXIST) {
        std::cerr << "export-all: cannot create " << a.dir << ": " << std::strerror(errno) << "\n";
        return kBadInput;
    }
    const std::string base = a.dir + "/" + prefix + "-";
    const std::string cal_out = base + "calibration.json", log_out = base + "corrected.csv",
                      pdf_out = base + "report.pdf", plot_out = base + "ct.svg";
    if (Status s = checkOutputPaths({cal_out, log_out, pdf_out, plot_out}, {a.cal, a.log});
        !s.ok()) {
        std::cerr << "export-all: " << s.message << "\n";
        return kUsage;
    }
    if (Status s = writeFileAtomically(cal_out, bytes.str()); !s.ok()) {
        std::cerr << "export-all: " << s.message << "\n";
        return kBadInput;
    }
    std::cout << "wrote " << cal_out << "\n";
    const std::string self = selfPath();
    const std::string dir = self.substr(0, self.rfind('/') + 1);
    if (int rc = runProgram({self, "apply", a.cal, a.log, "-o", log_out}); rc != 0) {
        std::cerr << "export-all: apply failed (exit " << rc << ")\n";
        return rc > 0 ? rc : kBadInput;
    }
    std::cout << "wrote " << log_out << "\n";
    if (Status s = writePlot(plot_out, log.log, cal.file, instrument + " " + when.substr(0, 10));
        !s.ok()) {
        std::cerr << "export-all: " << s.message << "\n";
        return kBadInput;
    }
    std::cout << "wrote " << plot_out << "\n";
    if (a.no_report) return kOk;
    const int rc = runProgram({dir + "tensorcal-report", a.log, a.cal, "-o", pdf_out});
    if (rc != 0) {
        std::cerr << "export-all: the report failed (" << dir << "tensorcal-report, exit " << rc
                  << "; it needs the GUI's libraries: --no-report skips it)\n";
        return rc > 0 ? rc : kUsage;
    }
    return kOk;
}

const CommandRegistration kExportAll(65, [](CLI::App& root, int& exit_code) {
    auto args = std::make_shared<ExportAllArgs>();
    CLI::App* cmd = root.add_subcommand(
        "export-all",
        "Write the calibration file, the corrected log, the PDF report and the C_T plot into a "
        "folder, named <instrument>-<UTC date>-<kind>.<ext>");
    cmd->add_option("LOG", args->log, "the calibrated log (tensorcal log v1)")->required();
    cmd->add_option("CAL", args->cal, "the calibration file (JSON)")->required();
    cmd->add_option("-o,--output", args->dir, "folder to write into (created if missing)")
        ->required();
    cmd->add_option("--instrument", args->instrument,
                    "instrument in the names (default: the file's session, else the log's "
                    "instrument metadata)");
    cmd->add_flag("--no-report", args->no_report, "skip the PDF (no tensorcal-report installed)");
    cmd->footer(
        "Example:\n  tensorcal-cli export-all run.csv cal.json -o handover/\n"
        "writes handover/GT-7-2026-01-05-calibration.json, -corrected.csv, -report.pdf, "
        "-ct.svg\n(the date: the session's acquisition start, else the calibration's "
        "creation, UTC).");
    cmd->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace tensorcal::cli
