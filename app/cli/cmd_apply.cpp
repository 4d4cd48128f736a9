// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli apply CAL.json LOG -o OUT.csv`: the log with every reading corrected.
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "missing_temperature.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "xyz_output.h"

namespace tensorcal::cli {
namespace {

struct ApplyArgs {
    std::string cal, log, out, format = "csv";
    bool skip_bad_rows = false;
};

int run(const ApplyArgs& a) {
    if (Status s = checkOutputPaths({a.out}, {a.cal, a.log}); !s.ok()) {
        std::cerr << "apply: " << s.message << "\n";
        return kUsage;
    }
    if (a.format != "csv" && a.format != "xyz") {
        std::cerr << "apply: unknown --format '" << a.format << "' (csv or xyz)\n";
        return kUsage;
    }
    const CalibrationFileResult cal = readCalibrationFile(a.cal);
    if (!cal.status.ok()) {
        std::cerr << "apply: " << cal.status.message << "\n";
        return kBadInput;
    }
    LogReadOptions options;
    options.skip_bad_rows = a.skip_bad_rows;
    LogReadResult r = readLog(a.log, options);
    if (!r.status.ok()) {
        std::cerr << "apply: " << r.status.message << "\n";
        return kBadInput;
    }
    if (r.skipped_rows)
        std::cerr << "apply: skipped " << r.skipped_rows << " bad rows (first: " << r.first_skipped
                  << ")\n";
    Dataset& log = r.log;
    const int n = log.geometry.sensorCount();
    if (static_cast<int>(cal.file.correction.sensors.size()) != n) {
        std::cerr << "apply: " << a.cal << " holds " << cal.file.correction.sensors.size()
                  << " sensors but " << a.log << " has " << n << " (layout "
                  << toString(log.geometry.layout) << ")\n";
        return kBadInput;
    }
    if (cal.file.geometry.layout == Layout::Cross && log.geometry.layout == Layout::Cross &&
        std::abs(cal.file.geometry.baseline_m - log.geometry.baseline_m) > 1e-9)
        std::cerr << "apply: warning: calibration baseline " << cal.file.geometry.baseline_m
                  << " m differs from the log's " << log.geometry.baseline_m << " m\n";
    if (!cal.file.identifiable)
        std::cerr << "apply: warning: " << a.cal << " is marked not identifiable\n";
    // Temperature terms: each sensor corrected at its own temperature (at temp_ref_C when a
    // row has none).
    const TemperatureTerms* terms = cal.file.temperature && cal.file.temperature->identifiable
                                        ? &*cal.file.temperature
                                        : nullptr;
    if (terms && !log.has_temp && !log.has_sensor_temp)
        std::cerr << "apply: warning: " << a.cal << " has temperature terms but " << a.log
                  << " has no temperatures: corrected at temp_ref_C = " << terms->ref_C
                  << " degC\n";
    MissingTemperature missing;
    if (terms && (log.has_temp || log.has_sensor_temp))
        for (const Sample& s : log.samples) missing.add(s, *terms, n);
    if (terms) missing.warn("apply", a.log, *terms);
    for (Sample& s : log.samples)
        for (int i = 0; i < n; ++i)
            if (s.measured(i))
                s.b_nT[i] = (terms ? terms->at(cal.file.correction.sensors[i], i, s.temperature(i))
                                   : cal.file.correction.sensors[i])
                                .apply(s.b_nT[i]);
    log.setMeta("calibration", a.cal);
    log.setMeta("calibration_sha256", cal.sha256);  // of the bytes read: no second open
    log.setMeta("corrected", "true");
    if (a.format == "xyz") return writeXyzOutput(a.out, log, cal.file, a.log);
    if (Status s = writeLog(a.out, log); !s.ok()) {
        std::cerr << "apply: " << s.message << "\n";
        return kBadInput;
    }
    std::cerr << "apply: wrote " << log.samples.size() << " corrected samples to " << a.out << "\n";
    return kOk;
}

const CommandRegistration kApply(40, [](CLI::App& root, int& exit_code) {
    auto args = std::make_shared<ApplyArgs>();
    CLI::App* cmd = root.add_subcommand(
        "apply", "Apply a calibration file to a log: B = P B_measured + Q for every sensor.");
    cmd->footer(
        "The output is a tensorcal log v1 with the corrected readings and the metadata\n"
        "calibration, calibration_sha256 and corrected=true added. --format xyz writes\n"
        "Geosoft XYZ instead: '/' comment lines with the provenance and the column names,\n"
        "then per sample t, the corrected field of each sensor, the completed tensor and\n"
        "C_T ('*' where a value does not exist).\n"
        "Examples:\n"
        "  tensorcal-cli apply cal.json survey.csv -o survey-corrected.csv\n"
        "  tensorcal-cli apply cal.json noisy.csv -o out.csv --skip-bad-rows\n"
        "  tensorcal-cli apply cal.json survey.csv --format xyz -o survey.xyz");
    cmd->add_option("CAL", args->cal, "calibration file (JSON)")->required();
    cmd->add_option("LOG", args->log, "log to correct")->required();
    cmd->add_option("-o,--output", args->out, "corrected log to write")->required();
    cmd->add_option("--format", args->format, "csv (tensorcal log, default) or xyz (Geosoft)");
    cmd->add_flag("--skip-bad-rows", args->skip_bad_rows, "skip unparsable rows and count them");
    cmd->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace tensorcal::cli
