// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli export CAL.json --format c-header|csv|json -o FILE`: the calibration for
// other programs (firmware, spreadsheets, scripts), with its provenance.
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "tensorcal/calibration_export.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/message.h"

namespace tensorcal::cli {
namespace {

struct ExportArgs {
    std::string cal, format = "c-header", out;
};

void warn(const Message& m) {
    std::cerr << "export: warning: " << renderEnglish(m) << "\n";
}

int run(const ExportArgs& a) {
    CalibrationExportFormat format{};
    if (!parseCalibrationExportFormat(a.format, &format)) {
        std::cerr << "export: unknown --format '" << a.format << "' (c-header, csv or json)\n";
        return kUsage;
    }
    // As every command: not the input (by device and inode), not a folder, device or FIFO.
    if (Status s = checkOutputPaths({a.out}, {a.cal}); !s.ok()) {
        std::cerr << "export: " << s.message << "\n";
        return kUsage;
    }
    const CalibrationFileResult cal = readCalibrationFile(a.cal);
    if (!cal.status.ok()) {
        std::cerr << "export: " << cal.status.message << "\n";
        return kBadInput;
    }
    CalibrationExportSource source;
    source.calibration_path = a.cal;
    source.calibration_sha256 = sha256File(a.cal);
    const CalibrationExportText text = exportCalibration(cal.file, format, source);
    if (!text.status.ok()) {
        std::cerr << "export: " << a.cal << ": " << text.status.message << "\n";
        return kBadInput;
    }
    if (Status s = writeFileAtomically(a.out, text.text); !s.ok()) {
        std::cerr << "export: " << s.message << "\n";
        return kBadInput;
    }
    std::cerr << "export: wrote " << a.out << " (" << toString(format) << ", "
              << cal.file.correction.sensors.size() << " sensors)\n";
    // Written, but not a success: the file says so, and so does the exit code.
    const CalibrationFile& f = cal.file;
    switch (exportedOutcome(f)) {
        case CalibrationOutcome::Calibrated:
            return kOk;
        case CalibrationOutcome::NotIdentifiable:
            warn(makeMessage(MessageCode::ExportNotIdentifiable, {MessageArg::str("file", a.cal)}));
            return kNotIdentifiable;
        case CalibrationOutcome::MadeWorse:
            warn(makeMessage(
                MessageCode::ExportMadeWorse,
                {MessageArg::str("file", a.cal), MessageArg::num("before", f.ct_before.rms),
                 MessageArg::num("after", f.ct_after.rms)}));
            return kNotIdentifiable;
        default:
            warn(makeMessage(MessageCode::ExportNotCalibrated,
                             {MessageArg::str("file", a.cal),
                              MessageArg::str("outcome", toString(exportedOutcome(f)))}));
            return kNotIdentifiable;
    }
}

const CommandRegistration kExport(45, [](CLI::App& root, int& exit_code) {
    auto args = std::make_shared<ExportArgs>();
    CLI::App* cmd = root.add_subcommand(
        "export", "Export a calibration file as a C header, a CSV or a compact JSON.");
    cmd->footer(
        "c-header: C99 arrays tensorcal_P[N][3][3] and tensorcal_Q[N][3] (nT), float twins\n"
        "  tensorcal_P_f, tensorcal_Q_f, tensorcal_sensor_count, tensorcal_identifiable,\n"
        "  tensorcal_calibrated, tensorcal_outcome and the temperature terms\n"
        "  tensorcal_temp_ref_C, tensorcal_Q_temp, tensorcal_P_temp (zero where absent), for\n"
        "  firmware applying corrected = (P + P_temp dT) measured + Q + Q_temp dT on the\n"
        "  device; the comment at the top gives the source log's SHA-256, dates, software\n"
        "  version and outcome.\n"
        "csv: one row per sensor (P, Q, their standard deviations, the physical errors, the\n"
        "  temperature terms, the outcome).\n"
        "json: {\"format\": \"tensorcal-correction\", provenance, temperature_terms, sensors}.\n"
        "Exit code 3: the file is written but its outcome is not \"calibrated\" (not\n"
        "identifiable, not converged, made worse, cancelled or failed); the export says so.\n"
        "Examples:\n"
        "  tensorcal-cli export cal.json --format c-header -o tensorcal_cal.h\n"
        "  tensorcal-cli export cal.json --format csv -o sensors.csv");
    cmd->add_option("CAL", args->cal, "calibration file (JSON)")->required();
    cmd->add_option("--format", args->format, "c-header (default), csv or json")
        ->capture_default_str();
    cmd->add_option("-o,--output", args->out, "file to write")->required();
    cmd->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace tensorcal::cli
