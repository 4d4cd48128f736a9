// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli calibrate LOG -o CAL.json`: runs calibrate() on a log, writes the calibration.
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.h"
#include "history.h"
#include "tensorcal/advice.h"
#include "tensorcal/calibration.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/data_preparation.h"
#include "tensorcal/geomag.h"
#include "tensorcal/log_io.h"
#include "tensorcal/message.h"
#include "tensorcal/site_gradient.h"

namespace tensorcal::cli {
namespace {

struct CalibrateArgs {
    std::string log, out, model = "paper", objective, pipeline = "default", ct_residual = "entries";
    std::string loss = toString(CalibrationOptions{}.loss);
    int folds = CalibrationOptions{}.validation_folds;
    std::string balance = toString(CalibrationOptions{}.balance);
    std::uint64_t seed = 1;
    int population = DragonflyOptions{}.population, iterations = DragonflyOptions{}.iterations;
    double p_bound = DragonflyOptions{}.p_bound, q_bound = DragonflyOptions{}.q_bound_nT;
    double c_bound = 0.0, field_nT = 0.0;
    int threads = 0, sensor = 1, lm_iterations = LmOptions{}.max_iterations;
    bool non_uniform = false, uniform = false, quiet = false, field_given = false;
    bool site_gradient = false;
    std::string attitude = "auto", temperature = "none";
    double min_temp_span_C = SiteFitOptions{}.min_temp_span_C;
    std::string window, igrf;
    std::vector<std::string> exclude;
    bool exclude_moving = false, skip_bad_rows = false, register_it = false;
};

// The window and exclusions: the log's own (a saved session's `window`, `exclusions`
// metadata), then the command line's; moving segments last. False: message printed.
// --window and --exclude; false (message printed) when a time range is malformed.
bool parseRanges(const CalibrateArgs& a, DataPreparation* out) {
    std::string why;
    if (!a.window.empty()) {
        TimeRange r;
        if (!parseTimeRange(a.window, &r, &why)) {
            std::cerr << "calibrate: --window " << why << "\n";
            return false;
        }
        out->window = r;
    }
    for (const std::string& text : a.exclude) {
        Exclusion e;
        if (!parseTimeRange(text, &e.range, &why)) {
            std::cerr << "calibrate: --exclude " << why << "\n";
            return false;
        }
        out->exclusions.push_back(e);
    }
    return true;
}

// Takes lr's samples (moved, not copied, when nothing is excluded).
bool prepare(const CalibrateArgs& a, const DataPreparation& options, LogReadResult& lr,
             PreparedLog* out) {
    DataPreparation prep;
    std::string why;
    if (!preparationFromMetadata(lr.log, &prep, &why)) {
        std::cerr << "calibrate: " << a.log << ": " << why << "\n";
        return false;
    }
    // A saved session's window is the one it was calibrated in: another --window is refused,
    // not silently put in its place (the exclusions of both apply, the union).
    if (options.window && prep.window && !(*options.window == *prep.window)) {
        std::cerr << "calibrate: --window " << a.window << " conflicts with " << a.log
                  << "'s window=" << *lr.log.meta(kWindowMetaKey)
                  << " (a saved session's): give that window, or remove the line\n";
        return false;
    }
    if (options.window) prep.window = options.window;
    prep.exclusions.insert(prep.exclusions.end(), options.exclusions.begin(),
                           options.exclusions.end());
    std::optional<double> threshold;
    if (a.exclude_moving) {
        const MovingDetection m = detectMoving(lr.log);
        threshold = m.still_nT;
        if (m.static_segments == 0)
            std::cout << "warning: "
                      << renderEnglish(makeMessage(MessageCode::PrepNoStaticSegment,
                                                   {MessageArg::num("still", m.still_nT, "nT")}))
                      << "\n";
        prep.exclusions.insert(prep.exclusions.end(), m.moving.begin(), m.moving.end());
    }
    *out = prepareLog(std::move(lr.log), prep);
    PreparationSummary& s = out->summary;
    s.moving_threshold_nT = threshold;
    s.skipped_rows = lr.skipped_rows;
    s.skipped_lines = lr.skipped_lines;
    for (const Message& m : preparationMessages(s))
        std::cout << (m.severity == Severity::Info ? "prepare: " : "warning: ") << renderEnglish(m)
                  << "\n";
    if (lr.skipped_rows > 0) std::cout << "  first skipped: " << lr.first_skipped << "\n";
    if (s.samples_kept == 0 && s.samples_total > 0) {
        std::cerr << "calibrate: " << a.log << ": "
                  << renderEnglish(makeMessage(MessageCode::PrepNothingKept,
                                               {MessageArg::count("n", s.samples_total)}))
                  << "\n";
        return false;
    }
    return true;
}

// The scalar and full models take F from the f_ref column only when every kept sample has
// one: a bad cell is named and refused, and empty cells are said to drop the column.
bool checkReferenceField(const std::string& name, const Dataset& log) {
    std::size_t empty = 0, used = 0;
    std::int64_t first_empty = 0;
    for (const Sample& s : log.samples) {
        if (!log.allMeasured(s)) continue;
        ++used;
        if (std::isnan(s.f_ref_nT)) {
            if (empty++ == 0) first_empty = s.line;
            continue;
        }
        if (!(s.f_ref_nT > 0.0)) {
            std::cerr << "calibrate: " << name << ":" << s.line << ": f_ref = " << s.f_ref_nT
                      << " nT is not a total field (it must be > 0): correct or empty the "
                         "cell, or give --field\n";
            return false;
        }
    }
    if (empty > 0 && empty < used)
        std::cout << "warning: " << name << ": f_ref is empty in " << empty << " of " << used
                  << " samples (first: line " << first_empty << "): the f_ref column is not used\n";
    return true;
}

// --attitude, --temperature and --min-temp-span; false (message printed) on a usage error.
bool siteOptions(const CalibrateArgs& a, SiteFitOptions* site) {
    site->site_gradient = a.site_gradient;
    site->min_temp_span_C = a.min_temp_span_C;
    if (!parseAttitudeSource(a.attitude, &site->attitude)) {
        std::cerr << "calibrate: --attitude must be auto, columns, plan or none, got '"
                  << a.attitude << "'\n";
        return false;
    }
    if (site->site_gradient && site->attitude == AttitudeSource::None) {
        std::cerr << "calibrate: --site-gradient needs the array's attitude, and --attitude none "
                     "gives none: use --attitude auto, columns or plan\n";
        return false;
    }
    if (!parseTemperatureModel(a.temperature, &site->temperature)) {
        std::cerr << "calibrate: --temperature must be offset, offset+scale or none, got '"
                  << a.temperature << "'\n";
        return false;
    }
    return true;
}

// --attitude plan looks each row's attitude up by its step: an empty step cell is named.
bool everyStepGiven(const std::string& name, const Dataset& log) {
    for (const Sample& s : log.samples)
        if (log.allMeasured(s) && s.step < 0) {
            std::cerr << "calibrate: " << name << ":" << s.line
                      << ": the step cell is empty: --attitude plan looks each row's attitude "
                         "up by its step\n";
            return false;
        }
    return true;
}

void printSiteTerms(const CalibrationResult& r) {
    if (r.site_gradient) {
        const SiteGradient& g = *r.site_gradient;
        std::cout << "  site gradient G_lab (nT/m, lab frame), C_T " << std::setprecision(4)
                  << g.ct_nT_m << " nT/m:\n";
        for (int k = 0; k < 3; ++k) {
            std::cout << "  ";
            for (int j = 0; j < 3; ++j)
                std::cout << std::setw(12) << std::setprecision(5) << g.G_lab_nT_m(k, j) << " +- "
                          << std::left << std::setw(8) << std::setprecision(2) << g.sd_nT_m(k, j)
                          << std::right;
            std::cout << "\n";
        }
        std::cout << "  (C_T after is of the measured tensor minus this site gradient)\n";
    }
    if (r.temperature) {
        const TemperatureTerms& t = *r.temperature;
        std::cout << "  temperature terms (" << (t.scale ? "offset+scale" : "offset")
                  << ") about temp_ref_C " << std::setprecision(5) << t.ref_C << " degC, span "
                  << t.span_C << " degC" << (t.identifiable ? "" : ": NOT identifiable") << "\n";
    }
}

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
    if (r.field) {
        // The F the fit used, as data (also "field" in the calibration file).
        const char* why =
            r.field->source == FieldSource::Given       ? "given by --field"
            : r.field->source == FieldSource::Reference ? "mean of the f_ref column"
            : r.field->source == FieldSource::Igrf
                ? "IGRF-14, the main field only: local and crustal fields are not in it"
                : "fitted ellipsoid's geometric-mean radius";
        std::cout << "  field F = " << std::setprecision(8) << r.field->F_nT << " nT (source "
                  << toString(r.field->source) << ": " << why << ")\n";
        if (const auto& q = r.field->igrf) {
            const IgrfResult g = igrfField(*q);
            std::cout << "  IGRF-14 at " << std::setprecision(10) << q->lat_deg << " deg, "
                      << q->lon_deg << " deg, " << q->alt_m << " m (WGS84) on " << igrfDateText(*q)
                      << ": north " << std::setprecision(7) << g.north_nT << ", east " << g.east_nT
                      << ", down " << g.down_nT << " nT\n";
        }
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
    std::cout << "  balance: " << toString(r.balance);
    if (r.balance == Balance::Cells)
        std::cout << " (" << r.balance_cells << " attitude cells, each weighted equally)";
    std::cout << "\n";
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
    if (!parseBalance(a.balance, &o.balance)) {
        std::cerr << "calibrate: --balance must be cells or none, got '" << a.balance << "'\n";
        return kUsage;
    }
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
    // The paper model fits no total field: a field given to it would be quietly unused.
    if ((a.field_given || !a.igrf.empty()) && o.model == ModelKind::Paper) {
        std::cerr << "calibrate: " << (a.field_given ? "--field" : "--igrf")
                  << " sets the total field of the scalar and full models; the paper model fits "
                     "no total field (add --model scalar or --model full)\n";
        return kUsage;
    }
    if (a.field_given) {
        if (!(a.field_nT > 0.0 && a.field_nT <= kMaxLogValue)) {
            std::cerr << "calibrate: --field must be the total field in nT, > 0 and at most 1e9, "
                         "got "
                      << a.field_nT << "\n";
            return kUsage;
        }
        o.field_nT = a.field_nT;
    }
    if (!a.igrf.empty()) {
        IgrfQuery q;
        std::string why;
        if (!parseIgrfQuery(a.igrf, &q, &why)) {
            std::cerr << "calibrate: --igrf '" << a.igrf << "': " << why << "\n";
            return kBadInput;
        }
        o.field_igrf = q;
    }
    std::string why;
    if (!o.isValid(&why)) {
        std::cerr << "calibrate: " << why << "\n";
        // Valid options that --balance cells cannot honour conflict (exit 2, like the site
        // terms with --objective ct); anything else is a usage error.
        CalibrationOptions unbalanced = o;
        unbalanced.balance = Balance::None;
        return o.balance != Balance::None && unbalanced.isValid(nullptr) ? kBadInput : kUsage;
    }
    DataPreparation ranges;
    if (!parseRanges(a, &ranges)) return kUsage;
    if (Status s = checkOutputPaths({a.out}, {a.log}); !s.ok()) {
        std::cerr << "calibrate: " << s.message << "\n";
        return kUsage;
    }
    // One reading of the log; the provenance hash is of those very bytes (a FIFO has no
    // second reading), computed on the second core while they are parsed.
    LogReadOptions read_options;
    read_options.sha256 = true;
    read_options.skip_bad_rows = a.skip_bad_rows;
    LogReadResult lr = readLog(a.log, read_options);
    if (!lr.status.ok()) {
        std::cerr << "calibrate: " << lr.status.message << "\n";
        return kBadInput;
    }
    PreparedLog prepared;
    if (!prepare(a, ranges, lr, &prepared)) return kBadInput;
    if (o.model != ModelKind::Paper && !o.field_nT && !o.field_igrf && prepared.log.has_f_ref &&
        !checkReferenceField(a.log, prepared.log))
        return kBadInput;
    SiteFitOptions site;
    if (!siteOptions(a, &site)) return kUsage;
    const bool site_fit = site.site_gradient || site.temperature != TemperatureModel::None;
    // Conflicting options, refused before the log is fitted with exit 2 like --objective ct
    // with the site terms: the site fit models the gradient on the tensor components, and the
    // invariant constant c of --non-uniform is what the modelled gradient replaces.
    const std::string site_flags = site.site_gradient && site.temperature != TemperatureModel::None
                                       ? "--site-gradient and --temperature"
                                   : site.site_gradient ? "--site-gradient"
                                                        : "--temperature";
    if (site_fit && a.non_uniform) {
        std::cerr << "calibrate: --non-uniform conflicts with " << site_flags
                  << ": the site fit models the lab's gradient on the tensor components "
                     "(with attitudes, --site-gradient), which the invariant constant c of "
                     "--non-uniform only stands in for; drop --non-uniform\n";
        return kBadInput;
    }
    if (site_fit && o.model != ModelKind::Paper) {
        std::cerr << "calibrate: --model " << a.model << " conflicts with " << site_flags
                  << ": the site terms go with the paper model (--model paper)\n";
        return kBadInput;
    }
    if (site.site_gradient && site.attitude == AttitudeSource::Plan &&
        !everyStepGiven(a.log, prepared.log))
        return kBadInput;
    SiteData site_data;
    if (site_fit) {
        if (Status s = siteData(prepared.log, a.log, site, &site_data); !s.ok()) {
            std::cerr << "calibrate: " << s.message << "\n";
            return kBadInput;
        }
    } else {
        site_data.base = calibrationData(prepared.log);
    }
    // The samples live on in site_data: free the rows, keep the metadata and column flags.
    std::vector<Sample>().swap(prepared.log.samples);
    for (auto& column : prepared.log.extra_values) std::vector<std::string>().swap(column);
    const CalibrationData& data = site_data.base;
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
    CalibrationResult r = site_fit ? calibrateSite(site_data, o, site) : calibrate(data, o);
    // The invariant constant cannot stand in for a site gradient; attitudes can.
    if (a.non_uniform && r.status.code == StatusCode::NotIdentifiable)
        r.verdict.push_back(makeMessage(MessageCode::SiteAttitudesWouldHelp));
    if (progress) std::fprintf(stderr, "\n");
    if (r.status.code == StatusCode::BadInput || r.status.code == StatusCode::Cancelled) {
        std::cerr << "calibrate: " << a.log << ": " << r.status.message << "\n";
        return kBadInput;
    }
    printSummary(r);
    printSiteTerms(r);
    // Above the noise floor: the likely cause and the fix the log allows (the GUI's words).
    if (const auto advice = floorAdvice(r, prepared.log.has_attitude,
                                        prepared.log.has_temp || prepared.log.has_sensor_temp))
        std::cout << "advice: " << renderEnglish(*advice) << "\n";
    CalibrationProvenance info;
    info.log_path = a.log;
    info.log_sha256 = lr.sha256;
    info.geometry = data.geometry;
    info.preparation = prepared.summary;
    info.session = sessionInfoOf(prepared.log);
    const Status ws = writeCalibrationFile(a.out, r, info);
    if (!ws.ok()) {
        std::cerr << "calibrate: cannot write " << a.out << ": " << ws.message << "\n";
        return kBadInput;
    }
    std::cout << "wrote " << a.out << "\n";
    if (a.register_it && registerCalibration(a.out, prepared.log, "") != kOk) return kBadInput;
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
    auto* field =
        cmd->add_option("--field", args->field_nT, "total field F in nT (scalar/full models)");
    cmd->add_option("--igrf", args->igrf,
                    "LAT,LON,ALT_M,YYYY-MM-DD: F = |B| of IGRF-14 at that place (geodetic WGS84 "
                    "degrees, metres above the ellipsoid) and date (scalar/full models)")
        ->excludes(field);
    cmd->add_option("--sensor", args->sensor, "scalar model: sensor to calibrate (1-based)")
        ->check(CLI::Range(1, kMaxSensors))
        ->capture_default_str();
    cmd->add_option("--threads", args->threads, "DA threads, 0 = all cores (same result)")
        ->capture_default_str();
    auto* u = cmd->add_flag("--uniform", args->uniform, "the field is uniform (default)");
    cmd->add_flag("--non-uniform", args->non_uniform,
                  "static non-uniform field: estimate the invariant constant c")
        ->excludes(u);
    cmd->add_flag("--site-gradient", args->site_gradient,
                  "estimate the site's gradient G_lab with the sensors (needs attitudes)");
    cmd->add_option("--attitude", args->attitude,
                    "auto (the qw,qx,qy,qz columns when present) | columns | plan (the guided "
                    "turntable plan's attitude of each step) | none")
        ->capture_default_str();
    cmd->add_option("--temperature", args->temperature,
                    "none | offset | offset+scale: linear temperature terms about the log's "
                    "mean temperature")
        ->capture_default_str();
    cmd->add_option("--min-temp-span", args->min_temp_span_C,
                    "temperature terms need at least this span (degC)")
        ->capture_default_str();
    cmd->add_option("--loss", args->loss,
                    "robust loss of the final fit, scaled by the MAD noise: none | huber | cauchy")
        ->capture_default_str();
    cmd->add_option("--folds", args->folds,
                    "held-out validation: K folds of attitude cells (0 = off)")
        ->capture_default_str();
    cmd->add_option("--balance", args->balance,
                    "cells: weigh each sample by 1 / (samples in its ~15 deg attitude cell), so a "
                    "long dwell at one attitude does not outweigh the rotation | none")
        ->capture_default_str();
    cmd->add_option("--window", args->window,
                    "T0:T1: calibrate only the samples with T0 <= t <= T1 (seconds of the t "
                    "column)");
    cmd->add_option("--exclude", args->exclude,
                    "T0:T1: leave out the samples with T0 <= t <= T1 (repeatable); a saved "
                    "session's exclusions metadata is applied as well");
    cmd->add_flag("--exclude-moving", args->exclude_moving,
                  "leave out the moving segments (static-segment detector, threshold from the "
                  "noise)");
    cmd->add_flag("--skip-bad-rows", args->skip_bad_rows,
                  "skip unreadable rows, count them and name their first lines (default: "
                  "refuse the log)");
    cmd->add_flag("-q,--quiet", args->quiet, "no progress on stderr");
    cmd->add_flag("--register", args->register_it,
                  "also add the calibration to the instrument register (tensorcal-cli history)");
    cmd->callback([args, cmd, &exit_code] {
        args->field_given = cmd->count("--field") > 0;
        exit_code = run(*args);
    });
});

}  // namespace
}  // namespace tensorcal::cli
