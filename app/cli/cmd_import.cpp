// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli import FOREIGN.csv -o LOG.csv`: another program's CSV as a tensorcal log.
#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "tensorcal/csv_import.h"
#include "tensorcal/log_io.h"

namespace tensorcal::cli {
namespace {

struct ImportArgs {
    std::string in, out, unit, time, time_unit, attitude, temp;
    std::vector<std::string> fields;
    double rate_Hz = 0.0, baseline_m = 0.2;
    bool skip_bad_rows = false, quiet = false, rate_given = false;
};

// "a,b,c" -> {a, b, c}; false unless exactly `n` non-empty names.
template <std::size_t N>
bool splitNames(const std::string& text, std::array<std::string, N>* out) {
    std::stringstream in(text);
    std::string item;
    std::size_t k = 0;
    while (std::getline(in, item, ',')) {
        if (k == N || item.empty()) return false;
        (*out)[k++] = item;
    }
    return k == N;
}

int run(const ImportArgs& a) {
    if (Status s = checkOutputPaths({a.out}, {a.in}); !s.ok()) {
        std::cerr << "import: " << s.message << "\n";
        return kUsage;
    }
    CsvImportOptions o;
    for (const std::string& f : a.fields) {
        std::array<std::string, 3> triple;
        if (!splitNames(f, &triple)) {
            std::cerr << "import: --field takes three column names X,Y,Z, not '" << f << "'\n";
            return kUsage;
        }
        o.field_columns.push_back(triple);
    }
    if (!a.attitude.empty() && !splitNames(a.attitude, &o.attitude_columns)) {
        std::cerr << "import: --attitude takes four column names QW,QX,QY,QZ, not '" << a.attitude
                  << "'\n";
        return kUsage;
    }
    if (!a.unit.empty() && !(nanoteslaPerUnit(a.unit) > 0.0)) {
        std::cerr << "import: unknown --unit '" << a.unit << "' (nT, uT, mT, T, G or mG)\n";
        return kUsage;
    }
    if (a.time_unit.empty())
        o.time_scale_s = 0.0;  // from the column's name (t_ms, stamp_us), else seconds
    else if (a.time_unit == "s")
        o.time_scale_s = 1.0;
    else if (a.time_unit == "ms")
        o.time_scale_s = 1e-3;
    else if (a.time_unit == "us")
        o.time_scale_s = 1e-6;
    else {
        std::cerr << "import: unknown --time-unit '" << a.time_unit << "' (s, ms or us)\n";
        return kUsage;
    }
    if (a.rate_given && !(std::isfinite(a.rate_Hz) && a.rate_Hz > 0.0)) {
        std::cerr << "import: --rate-Hz must be a finite sample rate > 0 Hz, got " << a.rate_Hz
                  << "\n";
        return kUsage;
    }
    if (!baselineInRange(a.baseline_m)) {
        std::cerr << "import: --baseline-m " << a.baseline_m << " is outside " << kBaselineRangeText
                  << "\n";
        return kUsage;
    }
    o.field_unit = a.unit;
    o.time_column = a.time;
    o.rate_Hz = a.rate_Hz;
    o.temperature_column = a.temp;
    o.baseline_m = a.baseline_m;
    o.skip_bad_rows = a.skip_bad_rows;
    const CsvImportResult r = importCsv(a.in, o);
    if (!r.status.ok()) {
        std::cerr << "import: " << r.status.message << "\n";
        return kBadInput;
    }
    if (r.skipped_rows)
        std::cerr << "import: skipped " << r.skipped_rows << " bad rows (first: " << r.first_skipped
                  << ")\n";
    if (Status s = writeLog(a.out, r.log); !s.ok()) {
        std::cerr << "import: " << s.message << "\n";
        return kBadInput;
    }
    if (!a.quiet) std::cout << "columns: " << r.mapping << "\n";
    std::cerr << "import: wrote " << r.rows << " samples ("
              << (r.log.geometry.sensorCount() == 4 ? "four sensors, the cross" : "one sensor")
              << ") to " << a.out << "\n";
    return kOk;
}

const CommandRegistration kImport(15, [](CLI::App& root, int& exit_code) {
    auto args = std::make_shared<ImportArgs>();
    CLI::App* cmd = root.add_subcommand(
        "import", "Convert another program's CSV (a magnetometer board, an IMU) to a log.");
    cmd->footer(
        "The field columns are found by name (mag_x_uT, mx, Bx [nT], b1x, ...: one x,y,z\n"
        "triple for one sensor, four for the cross in sensor order) unless --field names\n"
        "them. The unit comes from a column suffix (_nT, _uT, _G, ...) or --unit: it is\n"
        "never guessed. The time column is t, t_s, time or timestamp unless --time names it;\n"
        "without one, --rate-Hz gives t = row / rate. Every cell is checked; a bad one stops\n"
        "the import with its file and line (or is skipped with --skip-bad-rows).\n"
        "Examples:\n"
        "  tensorcal-cli import imu.csv -o imu-log.csv\n"
        "  tensorcal-cli import board.csv --unit G --rate-Hz 100 -o board-log.csv\n"
        "  tensorcal-cli import raw.csv --field Mx,My,Mz --time stamp_ms --time-unit ms -o "
        "log.csv");
    cmd->add_option("CSV", args->in, "the CSV to convert")->required();
    cmd->add_option("-o,--output", args->out, "tensorcal log to write")->required();
    cmd->add_option("--field", args->fields, "X,Y,Z column names of a sensor (repeat per sensor)");
    cmd->add_option("--unit", args->unit, "the field's unit: nT, uT, mT, T, G or mG");
    cmd->add_option("--time", args->time, "the time column");
    cmd->add_option("--time-unit", args->time_unit,
                    "the time column's unit: s, ms or us (default: the column name's suffix, "
                    "t_ms or stamp_us, else s; one that contradicts the suffix is refused)");
    cmd->add_option("--rate-Hz", args->rate_Hz, "sample rate when there is no time column");
    cmd->add_option("--attitude", args->attitude, "QW,QX,QY,QZ columns: array-to-lab quaternion");
    cmd->add_option("--temp", args->temp, "temperature column (degC)");
    cmd->add_option("--baseline-m", args->baseline_m, "four sensors: the cross's baseline (m)");
    cmd->add_flag("--skip-bad-rows", args->skip_bad_rows, "skip unparsable rows and count them");
    cmd->add_flag("-q,--quiet", args->quiet, "do not print the column mapping");
    cmd->callback([args, cmd, &exit_code] {
        args->rate_given = cmd->count("--rate-Hz") > 0;
        exit_code = run(*args);
    });
});

}  // namespace
}  // namespace tensorcal::cli
