// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli locate TARGET.csv [--background BG.csv] [--cal CAL.json]`: where the magnet is.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/positioning.h"

namespace tensorcal::cli {
namespace {

struct LocateArgs {
    std::string target, background, cal, method = "fit";
    double noise_nT = 0.0;
    bool json = false, fit_background = false;
};

nlohmann::json vec(const Eigen::Vector3d& v) {
    nlohmann::json a = nlohmann::json::array();
    for (int k = 0; k < 3; ++k) a.push_back(std::isfinite(v(k)) ? nlohmann::json(v(k)) : nullptr);
    return a;
}

nlohmann::json num(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}

std::string triple(const Eigen::Vector3d& v, const char* format = "%.4f") {
    std::string out;
    char buf[64];
    for (int k = 0; k < 3; ++k) {
        std::snprintf(buf, sizeof buf, format, v(k));
        out += (k ? ", " : "") + std::string(buf);
    }
    return "(" + out + ")";
}

nlohmann::json toJson(const LocateResult& r) {
    nlohmann::json j;
    j["method"] = toString(r.method);
    j["position_m"] = vec(r.position_m);
    j["moment_Am2"] = vec(r.moment_Am2);
    j["position_sd_m"] = vec(r.position_sd_m);
    j["distance_m"] = num(r.distance_m);
    nlohmann::json el;
    el["semi_axes_1sigma_m"] = vec(r.ellipsoid.semi_axes_m);
    el["axes"] = {vec(r.ellipsoid.axes.col(0)), vec(r.ellipsoid.axes.col(1)),
                  vec(r.ellipsoid.axes.col(2))};
    j["ellipsoid"] = el;
    if (r.range_bracket_m)
        j["range_bracket_m"] = {r.range_bracket_m->first, r.range_bracket_m->second};
    if (r.background_nT) j["background_nT"] = vec(*r.background_nT);
    j["background_subtracted"] = r.background_subtracted;
    j["background_fitted"] = r.background_fitted;
    j["noise_nT"] = r.noise_nT;
    j["residual_rms_nT"] = r.residual_rms_nT;
    j["target_samples"] = r.target_samples;
    j["background_samples"] = r.background_samples;
    j["warnings"] = renderEnglish(r.warnings);
    return j;
}

void printText(const LocateResult& r, const std::string& cal) {
    std::cout << "method: " << toString(r.method)
              << (r.background_fitted ? " (dipole + uniform background)" : "")
              << (r.background_subtracted ? ", background log subtracted" : ", no background log")
              << (cal.empty() ? ", no calibration" : ", calibration " + cal) << "\n";
    if (r.position_m.allFinite()) {
        std::cout << "position_m: " << triple(r.position_m) << "  (array frame)\n";
        std::cout << "position_sd_m: " << triple(r.position_sd_m, "%.3g") << "\n";
        std::cout << "ellipsoid 95% semi-axes_m: "
                  << triple(2.7955 * r.ellipsoid.semi_axes_m, "%.3g") << "\n";
        std::cout << "moment_Am2: " << triple(r.moment_Am2, "%.3f")
                  << "  |m| = " << r.moment_Am2.norm() << "\n";
    }
    if (std::isfinite(r.distance_m)) std::cout << "distance_m: " << r.distance_m << "\n";
    if (r.range_bracket_m)
        std::cout << "range bracket from NSS and |B|: " << r.range_bracket_m->first << " .. "
                  << r.range_bracket_m->second << " m\n";
    std::cout << "samples: " << r.target_samples << " target, " << r.background_samples
              << " background; noise " << r.noise_nT << " nT per component\n";
    for (const Message& w : r.warnings) std::cout << "warning: " << renderEnglish(w) << "\n";
}

int runLocate(const LocateArgs& a) {
    LocateOptions o;
    if (!parseLocateMethod(a.method, &o.method)) {
        std::cerr << "error: --method must be euler, fit or star (got '" << a.method << "')\n";
        return kUsage;
    }
    if (!(a.noise_nT >= 0.0)) {
        std::cerr << "error: --noise must be >= 0 nT (0: from the samples' scatter), got "
                  << a.noise_nT << "\n";
        return kUsage;
    }
    o.noise_nT = a.noise_nT;
    if (a.fit_background) o.fit_background = true;
    const LogReadResult target = readLog(a.target);
    if (!target.status.ok()) {
        std::cerr << "error: " << target.status.message << "\n";
        return kBadInput;
    }
    LogReadResult background;
    if (!a.background.empty()) {
        background = readLog(a.background);
        if (!background.status.ok()) {
            std::cerr << "error: " << background.status.message << "\n";
            return kBadInput;
        }
    }
    if (!a.cal.empty()) {
        const CalibrationFileResult cal = readCalibrationFile(a.cal);
        if (!cal.status.ok()) {
            std::cerr << "error: " << cal.status.message << "\n";
            return kBadInput;
        }
        if (int(cal.file.correction.sensors.size()) != target.log.geometry.sensorCount()) {
            std::cerr << "error: " << a.cal << " calibrates " << cal.file.correction.sensors.size()
                      << " sensors but " << a.target << " has " << target.log.geometry.sensorCount()
                      << "\n";
            return kBadInput;
        }
        o.correction = cal.file.correction;
    }
    LocateInput in;
    const Status st =
        makeLocateInput(target.log, a.background.empty() ? nullptr : &background.log, &in);
    if (!st.ok()) {
        std::cerr << "error: " << a.target << ": " << st.message << "\n";
        return kBadInput;
    }
    const LocateResult r = locate(in, o);
    if (!r.status.ok()) {
        std::cerr << "error: " << r.status.message << "\n";
        return r.status.code == StatusCode::BadInput ? kBadInput : kNotIdentifiable;
    }
    // No anomaly (or one too weak) gives no position: a NaN or sd-0 answer is not a result.
    const bool positioned = r.method == LocateMethod::Star ||
                            (r.position_m.allFinite() && r.position_sd_m.allFinite() &&
                             r.ellipsoid.semi_axes_m.allFinite());
    if (!positioned) {
        std::cerr << "error: " << a.target
                  << ": the target is not located: no measurable anomaly (position or its "
                     "uncertainty is not finite)\n";
        return kNotIdentifiable;
    }
    if (a.json)
        std::cout << toJson(r).dump(2) << "\n";
    else
        printText(r, a.cal);
    return kOk;
}

const CommandRegistration kLocate(50, [](CLI::App& root, int& exit_code) {
    auto args = std::make_shared<LocateArgs>();
    CLI::App* cmd =
        root.add_subcommand("locate", "Locate a magnetic dipole target from a static array's log.");
    cmd->add_option("TARGET", args->target,
                    "Log with the target present (array static); a `segment` column with "
                    "\"target\" and \"background\" rows may hold both")
        ->required();
    cmd->add_option("--background", args->background, "Log of the same array without the target");
    cmd->add_option("--cal", args->cal, "Calibration file (JSON) applied to every reading first");
    cmd->add_option("--method", args->method,
                    "euler (closed form, needs the background), fit (default: dipole fit to all "
                    "12 components), star (range only)");
    cmd->add_option("--noise", args->noise_nT,
                    "Noise sd per component and sample, nT (default: from the samples' scatter)");
    cmd->add_flag("--fit-background", args->fit_background,
                  "Fit a uniform background even when a background log is given");
    cmd->add_flag("--json", args->json,
                  "Print a JSON object (position_m, moment_Am2, position_sd_m, method, warnings)");
    cmd->footer(
        "Examples:\n  tensorcal-cli locate target.csv --background bg.csv --cal cal.json\n"
        "  tensorcal-cli locate table2.csv --method euler --json\n"
        "Without a background log the fit estimates a uniform background too: it then needs a "
        "calibration, as uncorrected sensor errors read as gradient.\n"
        "Exit codes: 0 located, 1 usage, 2 bad input (the message names the file), 3 not "
        "identifiable from these data.");
    cmd->callback([args, &exit_code] { exit_code = runLocate(*args); });
});

}  // namespace
}  // namespace tensorcal::cli
