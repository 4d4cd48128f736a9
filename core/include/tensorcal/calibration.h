// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Calibration engine: objectives, pipelines (linear, LM, DA-LM) and the result value.
// Units: fields in nT, tensors in nT/m. No exceptions cross this API: see Result::status.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/geomag.h"
#include "tensorcal/geometry.h"
#include "tensorcal/message.h"
#include "tensorcal/model.h"
#include "tensorcal/site_model.h"
#include "tensorcal/status.h"
#include "tensorcal/tensor.h"

namespace tensorcal {

enum class Objective {
    Components,  // uniform field only: every measured tensor component is 0 (linear LS)
    CT,          // paper eq. 8 with f = C_T: C_T,i - c (with c = 0 posed as CtResidual says)
    I1,          // paper eq. 8 with f = I1 of the measured tensor: I1,i - c (the paper's)
    Scalar,      // |P B + Q| - F for the scalar and full models' reference sensor
};

// How the ct objective with c = 0 is posed to LM (same cost 0.5 sum C_T^2, same minimiser).
enum class CtResidual {
    Entries,    // 7 squared tensor entries per sample: full-rank Gauss-Newton model (Ceres LM)
    PerSample,  // the paper's literal residual C_T,i, one per sample; its Jacobian has rank <= 9
                // in a uniform field, so it runs on an exact trust-region LM (trust_region.h)
};

enum class Pipeline {
    Default,  // picks the most robust for the data and says what it picked
    Linear,   // closed form (uniform field, components objective)
    LM,       // Levenberg-Marquardt from the identity
    DALM,     // Dragonfly Algorithm global search, then LM (the paper)
};

// What a calibration is worth, in one word (rules in decideOutcome below). Exit codes of the
// CLI: calibrated 0; not_identifiable, not_converged and made_worse 3.
enum class CalibrationOutcome {
    Calibrated,       // converged, structurally identifiable, residual no larger than before
    NotIdentifiable,  // a null direction of the scaled problem (or too few samples)
    NotConverged,     // the last solver stage stopped without meeting its tolerances
    MadeWorse,        // the residual after is larger than before
    Cancelled,
    Failed,  // no fit ran: bad input or options
};

// Robust loss of the final fit (Ceres' HuberLoss / CauchyLoss, the same rho in the reweighted
// closed form), scaled by a MAD noise estimate: see robust.h.
enum class RobustLoss { None, Huber, Cauchy };

// Attitude balance: Cells weighs each sample by 1 / (samples in its attitude cell, the ~15 deg
// cells of held-out validation), normalised to sum to the sample count, so a long dwell at one
// attitude (a warm-up) counts as much as one cell of the rotation. None: every sample 1.
enum class Balance { None, Cells };

const char* toString(CalibrationOutcome o);  // "calibrated", "not_identifiable", ...
bool parseOutcome(const std::string& text, CalibrationOutcome* out);
const char* toString(RobustLoss l);  // "none", "huber", "cauchy"
bool parseRobustLoss(const std::string& text, RobustLoss* out);
const char* toString(Balance b);  // "none", "cells"
bool parseBalance(const std::string& text, Balance* out);
const char* toString(Objective o);
const char* toString(Pipeline p);
const char* toString(CtResidual r);  // "entries", "per-sample"
bool parseCtResidual(const std::string& text, CtResidual* out);
bool parseObjective(const std::string& text, Objective* out);
bool parsePipeline(const std::string& text, Pipeline* out);

struct Progress {
    std::string stage;  // "linear", "dragonfly", "levenberg-marquardt", "covariance"
    int iteration = 0;
    int iterations = 0;      // planned, 0 when unknown
    double best_cost = 0.0;  // 0.5 * sum of squared residuals
    double fraction = 0.0;   // 0..1 over the whole pipeline
};
// Return false to cancel (equivalent to raising the cancel flag).
using ProgressCallback = std::function<bool(const Progress&)>;

// Defaults: 40 agents x 300 iterations (12 000 evaluations, ~0.1 s on the paper scenario);
// the box I +- 0.03 and +- 500 nT holds the random errors (2 %, 1 deg, 500 nT).
struct DragonflyOptions {
    int population = 40;
    int iterations = 300;
    // Search box around the identity, in physical units: P entries I +- p_bound, Q +- q_bound_nT.
    double p_bound = 0.03;
    double q_bound_nT = 500.0;
    double c_bound = 0.0;  // invariant constant's box [0, c_bound]; 0 = from the raw data
    std::uint64_t seed = 1;
};

struct LmOptions {
    int max_iterations = 200;
    // Tight tolerances: Ceres' defaults stop short of the optimum on these problems.
    double function_tolerance = 1e-15;
    double gradient_tolerance = 1e-15;
    double parameter_tolerance = 1e-14;
    bool analytic = true;  // analytic derivatives (components, per-sample ct) instead of autodiff
};

struct CalibrationOptions {
    ModelKind model = ModelKind::Paper;
    std::optional<Objective> objective;  // unset = the model's and data's best
    Pipeline pipeline = Pipeline::Default;
    bool uniform_field = true;  // false: the invariant constant c is estimated
    // ct objective with c = 0 only; with c free the residual C_T,i - c is always per sample.
    CtResidual ct_residual = CtResidual::Entries;
    // Total field for the scalar and full models; unset = per-sample f_ref when given, else
    // the median of |B| of the reference sensor (absolute scale then not determined).
    std::optional<double> field_nT;
    // Or F = |B| of IGRF-14 at a place and date (geomag.h); exclusive with field_nT. A query
    // outside the model fails the calibration with BadInput.
    std::optional<IgrfQuery> field_igrf;
    DragonflyOptions da;
    LmOptions lm;
    int threads = 0;  // 0 = hardware concurrency; results do not depend on it
    int sensor = 0;   // scalar model: the sensor to calibrate (0-based)
    RobustLoss loss = RobustLoss::Huber;
    // Held-out validation: K folds of attitude cells (validation.h); 0 = off, else >= 2.
    int validation_folds = 5;
    // Cells: the components objective (default and linear pipelines), the scalar and the full
    // model; other combinations are refused (isValid), never run unweighted.
    Balance balance = Balance::None;
    ProgressCallback progress;
    const std::atomic<bool>* cancel = nullptr;

    bool isValid(std::string* why) const;
};

// The data the calibration sees: complete readings (every sensor measured) per sample.
struct CalibrationData {
    ArrayGeometry geometry = crossGeometry();
    std::vector<Readings> measured_nT;
    std::vector<double> f_ref_nT;    // empty, or one per sample
    std::vector<std::int64_t> line;  // empty, or the log line of each sample (for messages)
};

// Calibration data from a log: complete samples (pairs two-pass logs first), with f_ref when
// every kept sample has one. For a single-sensor layout only sensor 1 must be measured.
CalibrationData calibrationData(const Dataset& log);

// Where the total field F of the scalar and full models came from.
enum class FieldSource {
    Given,      // CalibrationOptions::field_nT (the CLI's --field)
    Reference,  // the log's per-sample f_ref column
    Ellipsoid,  // the fitted ellipsoid's geometric-mean radius (det P = 1; no absolute scale)
    Igrf,       // IGRF-14 at CalibrationOptions::field_igrf (the CLI's --igrf)
};
const char* toString(FieldSource s);  // "given", "f_ref", "ellipsoid", "igrf"
bool parseFieldSource(const std::string& text, FieldSource* out);

// The F a scalar fit used: the value given, the f_ref column's mean, or the fitted radius.
struct FieldUsed {
    FieldSource source = FieldSource::Given;
    double F_nT = 0.0;
    std::optional<IgrfQuery> igrf = std::nullopt;  // the place and date, source Igrf only
};

struct ResidualStats {
    double max = 0.0, rms = 0.0, mean = 0.0, p50 = 0.0, p95 = 0.0, p99 = 0.0;
};
ResidualStats residualStats(std::span<const double> values);

struct Parameter {
    std::string name;  // e.g. "P3[0][1]", "Q4[2]", "c"
    int sensor = -1;   // 0-based sensor, -1 for the invariant constant
    double value = 0.0;
    double sd = 0.0;  // standard deviation (NaN when not determined)
    bool determined = true;
};

struct StageSummary {
    std::string stage;
    int iterations = 0;
    int evaluations = 0;
    double initial_cost = 0.0, final_cost = 0.0;
    double seconds = 0.0;
    std::string message;  // e.g. Ceres' termination reason: details for the log and the file
    // Why an iterative stage stopped, coded (a CalStop* message, or CalCancelled); none for
    // closed forms and searches.
    std::optional<Message> stop = std::nullopt;
    // False when the stage stopped at its iteration limit or failed without meeting its
    // tolerances (an LM stage); closed forms and searches always count as converged.
    bool converged = true;
};

// K-fold validation by attitude cell: each fold's samples are predicted by a fit that did not
// see them. RMS over the samples that are not outliers, in the fit residual's unit.
struct ValidationSummary {
    std::string method;  // e.g. "k-fold by attitude cell (30 cells), closed form"
    int folds = 0;
    int cells = 0;
    double in_sample_rms = 0.0;  // the full fit's residual
    double held_out_rms = 0.0;   // each sample's residual from the fit without its fold
    std::string unit;            // "nT/m" (tensor components) or "nT" (|B| - F)
    // The user's quantity: held-out C_T (paper model) or | |B| - F | (scalar), RMS, and the
    // floor that the estimated sensor noise allows for it (same unit; NaN when the log does
    // not resolve the noise, e.g. a fresh attitude every sample: the floor is then unknown).
    std::string quantity;  // "C_T" or "|B| - F"
    double held_out_quantity_rms = 0.0;
    double noise_floor = 0.0;
    std::string quantity_unit;
};

// Too few (complete) samples for the parameters: the fit did not run.
struct SampleShortfall {
    int samples = 0;
    int parameters = 0;
    int needed = 0;
};

// Undetermined parameters as the verdict groups them. Per sensor ("3" for P3 and Q3): the
// `column` (0 x, 1 y, 2 z) of P that cannot be separated from Q, or else a list; a name
// without a sensor (c) is a group of its own. Names in the order given.
struct UndeterminedGroup {
    std::string sensor;  // empty for names without a sensor
    int column = -1;     // >= 0: that column of P and all of Q; names lists them
    std::vector<std::string> names;
};
std::vector<UndeterminedGroup> undeterminedGroups(const std::vector<std::string>& names,
                                                  const std::vector<bool>& determined);

struct CalibrationResult {
    Status status;
    CalibrationOutcome outcome = CalibrationOutcome::Calibrated;
    ModelKind model = ModelKind::Paper;
    Objective objective = Objective::Components;
    Pipeline pipeline_requested = Pipeline::Default;
    Pipeline pipeline_used = Pipeline::Linear;
    std::optional<Message> pipeline_reason;  // why Default picked what it picked

    ArrayCorrection correction;     // every sensor, identity where not estimated
    ArrayCorrection correction_sd;  // standard deviations of P and Q entries
    std::vector<Parameter> parameters;
    std::optional<double> invariant_constant;  // c, when estimated (nT/m for CT)
    std::optional<CtResidual> ct_residual;     // the residual LM ran, when the objective is ct

    std::vector<Invariants> before, after;    // per sample
    ResidualStats ct_before, ct_after;        // C_T statistics, nT/m
    ResidualStats field_before, field_after;  // | |B| - F | per sample (scalar/full), nT
    // Scalar and full models: the F used, and per sample (data order) the reference sensor's
    // |B| - F before and after correction (signed, nT; field_before/after are their stats).
    std::optional<FieldUsed> field;
    std::vector<double> field_error_before_nT, field_error_after_nT;
    double final_cost = 0.0;
    double noise_sigma = 0.0;  // residual noise estimate used to whiten the covariance
    double condition_number = 0.0;
    bool identifiable = true;
    std::vector<Message> verdict;  // its clauses, joined by joinEnglish()
    // The verdict's numbers, also as fields.
    int rank = 0;  // paper model: determined directions of the covariance, of parameters.size()
    std::optional<SampleShortfall> too_few_samples;
    std::vector<Message> warnings;
    // Robust fit: the loss used, its MAD scale (fit residual unit), the samples whose residual
    // exceeds the outlier threshold (0-based indices into the data) and the final weights.
    RobustLoss loss = RobustLoss::None;
    double robust_scale = 0.0;
    std::vector<int> outliers;
    Balance balance = Balance::None;
    int balance_cells = 0;  // attitude cells the weights were taken over (0 without balance)
    std::optional<ValidationSummary> validation;
    std::vector<StageSummary> stages;
    // Set by calibrateSite() (site_gradient.h). With a site gradient, after and ct_after are
    // C_T of the measured tensor minus the modelled site gradient.
    std::optional<SiteGradient> site_gradient;
    std::optional<TemperatureTerms> temperature;
    // Per sample (the order of before and after), the array's temperature (degC) when the
    // data had temperatures: what the residual-against-temperature plot shows. Else empty.
    std::vector<double> sample_temp_C;
    std::uint64_t seed = 0;
    int samples = 0;
    double wall_seconds = 0.0;
};

// The unit of noise_sigma: the residual the covariance was whitened with ("nT/m" for the tensor
// components and C_T, "(nT/m)^2" for I1 with c estimated, "nT" for the scalar and full models).
const char* noiseSigmaUnit(const CalibrationResult& result);

CalibrationResult calibrate(const CalibrationData& data, const CalibrationOptions& options);

// The result's words in English, as the CLI prints them and the files store them.
std::string englishVerdict(const CalibrationResult& result);
std::string englishPipelineReason(const CalibrationResult& result);  // empty when none
std::vector<std::string> englishWarnings(const CalibrationResult& result);

// The verdict's pass/fail line: "held-out C_T RMS x nT/m: at the noise floor (...)" when the
// held-out quantity is within 1.5 times the floor, else "... 3.1 times the noise floor (...):
// model error remains".
Message noiseFloorMessage(const ValidationSummary& v);

// The outcome of a finished result, in this order: cancelled, failed (bad input), not
// identifiable, made worse (RMS and median of the residual after both above before: C_T for
// the paper model, | |B| - F | for the scalar and full models), not converged (a stage with
// converged == false), else calibrated.
CalibrationOutcome decideOutcome(const CalibrationResult& result);

}  // namespace tensorcal
