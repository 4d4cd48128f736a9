// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli calibrate LOG -o CAL.json`: runs calibrate() on a log, writes the calibration.
#include <cmath>
#include <cstdio>
#include <future>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.h"
#include "tensorcal/calibration.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"

namespace tensorcal::cli {
namespace {

struct CalibrateArgs {
    std::string log, out, model = "paper", objective, pipeline = "default", ct_residual = "entries";
    std::string loss = toString(CalibrationOptions{}.loss);
    int folds = CalibrationOptions{}.validation_folds;
    std::uint64_t seed = 1;
    int population = DragonflyOptions{}.population, iterations = DragonflyOptions{}.iterations;
    double p_bound = DragonflyOptions{}.p_bound, q_bound = DragonflyOptions{}.q_bound_nT;
    double c_bound = 0.0, field_nT = 0.0;
    int threads = 0, sensor = 1, lm_iterations = LmOptions{}.max_iterations;
    bool non_uniform = false, uniform = false, quiet = false;
};

void printStats(const char* label, const ResidualStats& s, const char* unit) {
    std::cout << "  " << std::left << std::setw(14) << label << std::right << std::setprecision(6)
              << " max " << std::setw(12) << s.max << "  rms " << std::setw(12) << s.rms << "  p95 "
              << std::setw(12) << s.p95 << "  " << unit << "\n";
}

void printSummary(const CalibrationResult& r) {
    std::cout << "model " << toString(r.model) << ", objective " << toString(r.objective);
    if (r.ct_residual) std::cout << " (residual " << toString(*r.ct_residual) << ")";
    std::cout << ", pipeline " << toString(r.pipeline_used) << " (requested "
              << toString(r.pipeline_requested) << "), " << r.samples << " samples, "
              << std::setprecision(3) << r.wall_seconds * 1e3 << " ms\n";
    if (r.pipeline_reason) std::cout << "  why: " << englishPipelineReason(r) << "\n";
    for (const StageSummary& s : r.stages)
        std::cout << "  stage " << s.stage << ": " << s.iterations << " iterations, cost "
                  << std::setprecision(6) << s.initial_cost << " -> " << s.final_cost << ", "
                  << std::setprecision(3) << s.seconds * 1e3 << " ms; " << s.message << "\n";
    if (!r.before.empty()) {
        printStats("C_T before", r.ct_before, "nT/m");
        printStats("C_T after", r.ct_after, "nT/m");
    }
    if (r.model != ModelKind::Paper) {
        printStats("|B|-F before", r.field_before, "nT");
        printStats("|B|-F after", r.field_after, "nT");
    }
    std::cout << "  parameter          value            sd\n";
    for (const Parameter& p : r.parameters)
        std::cout << "  " << std::left << std::setw(10) << p.name << std::right << std::setw(18)
                  << std::setprecision(10) << p.value << std::setw(14) << std::setprecision(3)
                  << p.sd << (p.determined ? "" : "  not determined") << "\n";
    if (r.invariant_constant)
        std::cout << "  invariant constant c = " << *r.invariant_constant << "\n";
    std::cout << "  noise sigma " << std::setprecision(4) << r.noise_sigma << ' '
              << noiseSigmaUnit(r) << ", condition number " << r.condition_number << "\n";
    if (r.loss != RobustLoss::None)
        std::cout << "  robust: " << toString(r.loss) << " loss, MAD scale " << r.robust_scale
                  << ' ' << (r.model == ModelKind::Paper ? "nT/m" : "nT") << ", "
                  << r.outliers.size() << " outliers\n";
    if (r.validation) {
        const ValidationSummary& v = *r.validation;
        std::cout << "  validation: " << v.method << ", " << v.folds << " folds: in-sample RMS "
                  << v.in_sample_rms << ' ' << v.unit << ", held-out " << v.held_out_rms << ' '
                  << v.unit << " (ratio " << std::setprecision(3)
                  << (v.in_sample_rms > 0 ? v.held_out_rms / v.in_sample_rms : 0.0) << ")\n";
        std::cout << "  " << renderEnglish(noiseFloorMessage(v)) << "\n";
    }
    std::cout << (r.identifiable ? "identifiable: " : "NOT identifiable: ") << englishVerdict(r)
              << "\n";
    for (const std::string& w : englishWarnings(r)) std::cout << "warning: " << w << "\n";
    std::cout << "outcome: " << toString(r.outcome) << "\n";
}

int run(const CalibrateArgs& a) {
    CalibrationOptions o;
    if (!parseModel(a.model, &o.model)) {
        std::cerr << "calibrate: --model must be paper, full or scalar, got '" << a.model << "'\n";
        return kUsage;
    }
    if (!a.objective.empty()) {
        Objective obj;
        if (!parseObjective(a.objective, &obj)) {
            std::cerr << "calibrate: --objective must be components, ct, i1 or scalar, got '"
                      << a.objective << "'\n";
            return kUsage;
        }
        o.objective = obj;
    }
    if (!parsePipeline(a.pipeline, &o.pipeline)) {
        std::cerr << "calibrate: --pipeline must be default, linear, lm or da-lm, got '"
                  << a.pipeline << "'\n";
        return kUsage;
    }
    if (!parseCtResidual(a.ct_residual, &o.ct_residual)) {
        std::cerr << "calibrate: --ct-residual must be entries or per-sample, got '"
                  << a.ct_residual << "'\n";
        return kUsage;
    }
    if (!parseRobustLoss(a.loss, &o.loss)) {
        std::cerr << "calibrate: --loss must be none, huber or cauchy, got '" << a.loss << "'\n";
        return kUsage;
    }
    o.validation_folds = a.folds;
    o.uniform_field = !a.non_uniform;
    o.da.seed = a.seed;
    o.da.population = a.population;
    o.da.iterations = a.iterations;
    o.da.p_bound = a.p_bound;
    o.da.q_bound_nT = a.q_bound;
    o.da.c_bound = a.c_bound;
    o.lm.max_iterations = a.lm_iterations;
    o.threads = a.threads;
    o.sensor = a.sensor - 1;
    if (a.field_nT > 0.0) o.field_nT = a.field_nT;
    std::string why;
    if (!o.isValid(&why)) {
        std::cerr << "calibrate: " << why << "\n";
        return kUsage;
    }
    // The provenance hash needs only the file: it runs on the second core meanwhile.
    std::future<std::string> log_sha256 = std::async(std::launch::async, sha256File, a.log);
    const LogReadResult lr = readLog(a.log);
    if (!lr.status.ok()) {
        std::cerr << "calibrate: " << lr.status.message << "\n";
        return kBadInput;
    }
    const CalibrationData data = calibrationData(lr.log);
    if (data.measured_nT.empty()) {
        std::cerr << "calibrate: " << a.log << ": no sample with every sensor measured\n";
        return kBadInput;
    }
    const bool progress = !a.quiet && stderrIsTerminal();
    if (progress)
        o.progress = [](const Progress& p) {
            std::fprintf(stderr, "\r%-20s %5.1f %%  iteration %d  cost %.6g   ", p.stage.c_str(),
                         100.0 * p.fraction, p.iteration, p.best_cost);
            return true;
        };
    const CalibrationResult r = calibrate(data, o);
    if (progress) std::fprintf(stderr, "\n");
    if (r.status.code == StatusCode::BadInput || r.status.code == StatusCode::Cancelled) {
        std::cerr << "calibrate: " << a.log << ": " << r.status.message << "\n";
        return kBadInput;
    }
    printSummary(r);
    CalibrationProvenance info;
    info.log_path = a.log;
    info.log_sha256 = log_sha256.get();
    info.geometry = data.geometry;
    const Status ws = writeCalibrationFile(a.out, r, info);
    if (!ws.ok()) {
        std::cerr << "calibrate: cannot write " << a.out << ": " << ws.message << "\n";
        return kBadInput;
    }
    std::cout << "wrote " << a.out << "\n";
    if (r.outcome == CalibrationOutcome::Calibrated) return kOk;
    std::cerr << "calibrate: " << toString(r.outcome) << ": " << r.status.message << "\n";
    return kNotIdentifiable;
}

const CommandRegistration kCalibrate(20, [](CLI::App& root, int& exit_code) {
    auto args = std::make_shared<CalibrateArgs>();
    CLI::App* cmd = root.add_subcommand(
        "calibrate",
        "Estimate sensor corrections from a log and write a calibration file.\n"
        "Example: tensorcal-cli calibrate run.csv -o cal.json --pipeline da-lm --objective ct");
    cmd->add_option("LOG", args->log, "tensorcal log v1 (CSV)")->required();
    cmd->add_option("-o,--output", args->out, "calibration file to write (JSON)")->required();
    cmd->add_option("--model", args->model, "paper | full | scalar")->capture_default_str();
    cmd->add_option("--objective", args->objective,
                    "components | ct | i1 (paper model), scalar (full/scalar); default: best for "
                    "the model and data");
    cmd->add_option("--pipeline", args->pipeline, "default | linear | lm | da-lm")
        ->capture_default_str();
    cmd->add_option("--ct-residual", args->ct_residual,
                    "objective ct, c = 0: entries (7 squared tensor entries per sample) | "
                    "per-sample (the paper's C_T,i)")
        ->capture_default_str();
    cmd->add_option("--seed", args->seed, "Dragonfly seed")->capture_default_str();
    cmd->add_option("--da-population", args->population, "Dragonfly population")
        ->capture_default_str();
    cmd->add_option("--da-iterations", args->iterations, "Dragonfly iterations")
        ->capture_default_str();
    cmd->add_option("--da-p-bound", args->p_bound, "DA box for P entries: I +- bound")
        ->capture_default_str();
    cmd->add_option("--da-q-bound", args->q_bound, "DA box for Q entries: +- bound (nT)")
        ->capture_default_str();
    cmd->add_option("--da-c-bound", args->c_bound, "DA box for c: [0, bound]; 0 = from the data")
        ->capture_default_str();
    cmd->add_option("--lm-iterations", args->lm_iterations, "LM iteration limit")
        ->capture_default_str();
    cmd->add_option("--field", args->field_nT, "total field F in nT (scalar/full models)");
    cmd->add_option("--sensor", args->sensor, "scalar model: sensor to calibrate (1-based)")
        ->capture_default_str();
    cmd->add_option("--threads", args->threads, "DA threads, 0 = all cores (same result)")
        ->capture_default_str();
    auto* u = cmd->add_flag("--uniform", args->uniform, "the field is uniform (default)");
    cmd->add_flag("--non-uniform", args->non_uniform,
                  "static non-uniform field: estimate the invariant constant c")
        ->excludes(u);
    cmd->add_option("--loss", args->loss,
                    "robust loss of the final fit, scaled by the MAD noise: none | huber | cauchy")
        ->capture_default_str();
    cmd->add_option("--folds", args->folds,
                    "held-out validation: K folds of attitude cells (0 = off)")
        ->capture_default_str();
    cmd->add_flag("-q,--quiet", args->quiet, "no progress on stderr");
    cmd->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace tensorcal::cli
