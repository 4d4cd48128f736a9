// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli simulate`: a log (and optionally its true calibration) from the simulator.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "command.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/positioning.h"
#include "tensorcal/simulation.h"

namespace tensorcal::cli {
namespace {

struct SimulateArgs {
    std::string scenario = "paper", out, truth, gradient, target, temp_ramp, temp_drift;
    std::uint64_t seed = 1;
    double noise_nT = 0.0, attitude_error_deg = 0.0;
    int samples = 0, dwell = 1;
    bool two_pass = false, f_ref = false, attitude = false;
};

// Offset drifts of sensors 3 and 4 (the paper model's calibrated sensors): each component a
// magnitude drawn uniformly in [lo, hi] nT/degC with a random sign, from the seed.
std::vector<Eigen::Vector3d> drawDrifts(double lo, double hi, std::uint64_t seed) {
    std::mt19937_64 rng(seed ^ 0x7e3b0dULL);
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<Eigen::Vector3d> d(4, Eigen::Vector3d::Zero());
    for (int i = 2; i < 4; ++i)
        for (int k = 0; k < 3; ++k) {
            const double sign = rng() & 1 ? 1.0 : -1.0;  // drawn first: a fixed order
            d[i](k) = sign * u(rng);
        }
    return d;
}

bool numbers(const std::string& text, std::vector<double>* out) {
    out->clear();
    std::stringstream in(text);
    std::string cell;
    while (std::getline(in, cell, ',')) {
        double v = 0.0;
        auto [p, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        if (ec != std::errc() || p != cell.data() + cell.size() || !std::isfinite(v)) return false;
        out->push_back(v);
    }
    return !out->empty();
}

// Rows a simulation may write: its log must stay under the reader's kMaxLogBytes (~230 bytes
// a row), and its memory well under a few GB.
constexpr long long kMaxSimulatedRows = 5'000'000;
// |G| entries beyond this are no Earth-surface gradient (and soon exceed the reader's 1e9 nT).
constexpr double kMaxGradient_nT_m = 1e6;

int run(const SimulateArgs& a) {
    if (Status s = checkOutputPaths({a.out, a.truth}, {}); !s.ok()) {
        std::cerr << "simulate: " << s.message << "\n";
        return kUsage;
    }
    SimulationOptions o = paperScenario();
    if (a.scenario == "random" || a.scenario == "turntable" || a.scenario == "zonly") {
        o.truth.clear();
        o.errors = randomErrors(4, RandomErrorRanges{}, a.seed);
        o.schedule = a.scenario == "random"      ? AttitudeSchedule::Random
                     : a.scenario == "turntable" ? AttitudeSchedule::Turntable
                                                 : AttitudeSchedule::ZOnly;
        if (a.scenario == "turntable") o.samples_per_orientation = 5;
    } else if (a.scenario == "table2") {
        o.target = paperTable2Target();
    }
    o.seed = a.seed;
    o.noise_nT = a.noise_nT;
    o.two_pass = a.two_pass;
    o.log_f_ref = a.f_ref;
    if (a.samples > 0) o.orientations = a.samples;
    if (a.dwell > 1) o.samples_per_orientation = a.dwell;
    const long long rows = static_cast<long long>(o.orientations) *
                           std::max(1, o.samples_per_orientation) * (o.two_pass ? 2 : 1);
    if (rows > kMaxSimulatedRows) {
        std::cerr << "simulate: " << o.orientations << " orientations x "
                  << o.samples_per_orientation << " samples each"
                  << (o.two_pass ? " x 2 passes" : "") << " = " << rows << " rows; at most "
                  << kMaxSimulatedRows << "\n";
        return kUsage;
    }
    std::vector<double> v;
    if (!a.gradient.empty()) {
        if (!numbers(a.gradient, &v) || (v.size() != 1 && v.size() != 5) ||
            std::any_of(v.begin(), v.end(),
                        [](double g) { return !(std::fabs(g) <= kMaxGradient_nT_m); })) {
            std::cerr << "simulate: --gradient takes G or Gxx,Gxy,Gxz,Gyy,Gyz in nT/m (each at "
                         "most 1e6), got '"
                      << a.gradient << "'\n";
            return kUsage;
        }
        Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
        if (v.size() == 1) {  // a plain magnitude: a symmetric traceless field with |G| = g
            G(0, 0) = v[0] / std::sqrt(2.0);
            G(1, 1) = -v[0] / std::sqrt(2.0);
        } else {
            G << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], -v[0] - v[3];
        }
        o.gradient_nT_m = G;
    }
    if (!a.target.empty()) {
        if (!numbers(a.target, &v) || v.size() != 6) {
            std::cerr << "simulate: --target takes x,y,z,mx,my,mz (m, A m^2), got '" << a.target
                      << "'\n";
            return kUsage;
        }
        o.target = DipoleTarget{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
    }
    o.log_attitude = a.attitude;
    o.attitude_error_deg = a.attitude_error_deg;
    if (!a.temp_ramp.empty()) {
        auto in_range = [](double t) { return t >= kMinLogTemp_C && t <= kMaxLogTemp_C; };
        if (!numbers(a.temp_ramp, &v) || v.size() != 2 || !in_range(v[0]) || !in_range(v[1])) {
            std::cerr << "simulate: --temp-ramp takes START,END in degC (each within "
                         "-273.15..1000, the log's temperatures), got '"
                      << a.temp_ramp << "'\n";
            return kUsage;
        }
        o.temp_start_C = v[0];
        o.temp_end_C = v[1];
    }
    if (!a.temp_drift.empty()) {
        if (!numbers(a.temp_drift, &v) || v.size() > 2 || v[0] < 0 || v.back() < v[0]) {
            std::cerr << "simulate: --temp-drift takes K or LO,HI in nT/degC (>= 0), got '"
                      << a.temp_drift << "'\n";
            return kUsage;
        }
        if (a.temp_ramp.empty()) {
            std::cerr << "simulate: --temp-drift needs --temp-ramp START,END\n";
            return kUsage;
        }
        o.temp_drift_nT_per_C = drawDrifts(v[0], v.back(), a.seed);
    }
    // table2 is the paper's positioning experiment: the array still, a background stretch,
    // then the magnet (the segment column names them), so `locate` takes it as it is.
    SimulationResult sim =
        a.scenario == "table2"
            ? simulatePaperTable2(a.samples > 0 ? a.samples : 20, a.noise_nT, a.seed)
            : simulate(o);
    Dataset log = std::move(sim.log);  // not a copy: 5 M rows are over a GB
    log.setMeta("scenario", a.scenario);
    log.setMeta("noise_nT", formatNumber(a.noise_nT));
    if (Status s = writeLog(a.out, log); !s.ok()) {
        std::cerr << "simulate: " << s.message << "\n";
        return kBadInput;
    }
    std::cerr << "simulate: wrote " << log.samples.size() << " samples to " << a.out << "\n";
    if (!a.truth.empty()) {
        CalibrationProvenance info;
        info.log_path = a.out;
        info.geometry = o.geometry;
        info.seed = a.seed;
        CalibrationFile truth = makeTruthCalibrationFile(sim.truth, info);
        if (!sim.site_gradient_nT_m.isZero()) {
            SiteGradient g;
            g.G_lab_nT_m = sim.site_gradient_nT_m;
            g.ct_nT_m = g.G_lab_nT_m.norm();
            truth.site_gradient = g;
        }
        truth.temperature = sim.temperature;
        if (Status s = writeCalibrationFile(a.truth, truth); !s.ok()) {
            std::cerr << "simulate: " << s.message << "\n";
            return kBadInput;
        }
        std::cerr << "simulate: wrote the true corrections to " << a.truth << "\n";
    }
    return kOk;
}

const CommandRegistration kSimulate(20, [](CLI::App& root, int& exit_code) {
    auto args = std::make_shared<SimulateArgs>();
    CLI::App* cmd = root.add_subcommand("simulate", "Write a simulated log with known errors.");
    cmd->footer(
        "Scenarios: paper (Table 1 errors on sensors 3 and 4, 120 turns about each axis),\n"
        "  random / turntable / zonly (random errors on all four sensors, random attitudes,\n"
        "  a turntable schedule with dwell, or turns about z only), table2 (the paper's\n"
        "  positioning experiment: the array still, --samples rows of background then as many\n"
        "  with the Table 2 magnet, in a segment column; for `locate`).\n"
        "Examples:\n"
        "  tensorcal-cli simulate --scenario paper -o paper.csv --truth paper-truth.json\n"
        "  tensorcal-cli simulate --scenario random --seed 7 --noise 0.5 -o r.csv\n"
        "  tensorcal-cli simulate --scenario paper --gradient 290 --two-pass -o g.csv\n"
        "  tensorcal-cli simulate --scenario paper --target 1.25,1.285,-0.75,0,0,2 -o t.csv\n"
        "  tensorcal-cli simulate --gradient 100 --attitude --noise 0.1 -o site.csv --truth "
        "t.json\n"
        "  tensorcal-cli simulate --temp-ramp 15,35 --temp-drift 1,3 --noise 0.1 -o warm.csv");
    cmd->add_option("--scenario", args->scenario, "paper|random|turntable|zonly|table2")
        ->check(CLI::IsMember({"paper", "random", "turntable", "zonly", "table2"}))
        ->capture_default_str();
    cmd->add_option("-o,--output", args->out, "log file to write")->required();
    cmd->add_option("--truth", args->truth,
                    "also write the true corrections as a calibration file");
    cmd->add_option("--seed", args->seed, "random seed")->capture_default_str();
    cmd->add_option("--noise", args->noise_nT, "Gaussian noise per component, nT")
        ->check(CLI::Range(0.0, 1e6));
    cmd->add_option("--gradient", args->gradient,
                    "background gradient, nT/m: |G|, or Gxx,Gxy,Gxz,Gyy,Gyz");
    cmd->add_option("--target", args->target, "dipole x,y,z (m, world frame),mx,my,mz (A m^2)");
    cmd->add_option("--samples", args->samples, "number of orientations (default 360)")
        ->check(CLI::Range(1, 10000000));
    cmd->add_option("--dwell", args->dwell, "samples per orientation")->check(CLI::Range(1, 10000));
    cmd->add_flag("--two-pass", args->two_pass, "paper 3.2 rig: pass A (1 & 3), pass B (2 & 4)");
    cmd->add_flag("--f-ref", args->f_ref, "log the total field as f_ref");
    cmd->add_flag("--attitude", args->attitude,
                  "log the attitude as qw,qx,qy,qz (array -> lab, Hamilton)");
    cmd->add_option("--attitude-error", args->attitude_error_deg,
                    "RMS angle (deg) between the true and the logged attitude")
        ->check(CLI::Range(0.0, 90.0));
    cmd->add_option("--temp-ramp", args->temp_ramp,
                    "temperature ramp START,END (degC) over the run, logged as temp_C");
    cmd->add_option("--temp-drift", args->temp_drift,
                    "offset drift of sensors 3 and 4, K or LO,HI nT/degC per component "
                    "(random sign), about the ramp's mean");
    cmd->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace tensorcal::cli
