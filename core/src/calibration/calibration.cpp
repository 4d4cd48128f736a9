// SPDX-License-Identifier: GPL-3.0-or-later
// calibrate(): validation, dispatch to the model, and the before/after statistics.
#include "tensorcal/calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "calibration/calibration_internal.h"

namespace tensorcal {
namespace {

bool finitePositive(double v) {
    return std::isfinite(v) && v > 0.0;
}

Status validateData(const CalibrationData& data, const CalibrationOptions& o) {
    const ArrayGeometry& g = data.geometry;
    if (data.measured_nT.empty())
        return Status::error(StatusCode::BadInput, "no complete samples to calibrate");
    std::vector<int> used;
    if (o.model == ModelKind::Scalar) {
        if (o.sensor < 0 || o.sensor >= g.sensorCount())
            return Status::error(StatusCode::BadInput,
                                 "scalar model: sensor " + std::to_string(o.sensor + 1) +
                                     " does not exist in a " + toString(g.layout) + " layout");
        used = {o.sensor};
    } else {
        if (g.layout != Layout::Cross || g.sensorCount() != 4 || g.pairs.size() != 2)
            return Status::error(StatusCode::BadInput,
                                 std::string("model '") + toString(o.model) +
                                     "' needs the cross layout with 4 sensors (got " +
                                     toString(g.layout) + ")");
        for (const GradientPair& p : g.pairs)
            if (!finitePositive(p.distance_m))
                return Status::error(StatusCode::BadInput, "geometry: pair distance must be > 0 m");
        used = {0, 1, 2, 3};
    }
    for (std::size_t i = 0; i < data.measured_nT.size(); ++i)
        for (int s : used)
            if (!data.measured_nT[i][s].allFinite())
                return Status::error(StatusCode::BadInput, "sample " + std::to_string(i + 1) +
                                                               ": sensor " + std::to_string(s + 1) +
                                                               " reading is not finite");
    if (!data.f_ref_nT.empty()) {
        if (data.f_ref_nT.size() != data.measured_nT.size())
            return Status::error(StatusCode::BadInput,
                                 "f_ref has " + std::to_string(data.f_ref_nT.size()) +
                                     " values for " + std::to_string(data.measured_nT.size()) +
                                     " samples");
        for (std::size_t i = 0; i < data.f_ref_nT.size(); ++i)
            if (!finitePositive(data.f_ref_nT[i]))
                return Status::error(StatusCode::BadInput,
                                     "sample " + std::to_string(i + 1) + ": f_ref must be > 0 nT");
    }
    return Status::success();
}

void fillInvariantStats(const CalibrationData& data, CalibrationResult& r) {
    if (!data.geometry.hasTensor() || r.correction.sensors.empty()) return;
    r.before = invariantSeries(
        data.geometry, ArrayCorrection::identity(data.geometry.sensorCount()), data.measured_nT);
    r.after = invariantSeries(data.geometry, r.correction, data.measured_nT);
    std::vector<double> v(r.before.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = r.before[i].CT_nT_m;
    r.ct_before = residualStats(v);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = r.after[i].CT_nT_m;
    r.ct_after = residualStats(v);
}

}  // namespace

const char* toString(Objective o) {
    switch (o) {
        case Objective::Components:
            return "components";
        case Objective::CT:
            return "ct";
        case Objective::I1:
            return "i1";
        case Objective::Scalar:
            return "scalar";
    }
    return "components";
}

const char* toString(Pipeline p) {
    switch (p) {
        case Pipeline::Default:
            return "default";
        case Pipeline::Linear:
            return "linear";
        case Pipeline::LM:
            return "lm";
        case Pipeline::DALM:
            return "da-lm";
    }
    return "default";
}

bool parseObjective(const std::string& t, Objective* out) {
    if (t == "components")
        *out = Objective::Components;
    else if (t == "ct")
        *out = Objective::CT;
    else if (t == "i1")
        *out = Objective::I1;
    else if (t == "scalar")
        *out = Objective::Scalar;
    else
        return false;
    return true;
}

bool parsePipeline(const std::string& t, Pipeline* out) {
    if (t == "default")
        *out = Pipeline::Default;
    else if (t == "linear")
        *out = Pipeline::Linear;
    else if (t == "lm")
        *out = Pipeline::LM;
    else if (t == "da-lm" || t == "dalm")
        *out = Pipeline::DALM;
    else
        return false;
    return true;
}

const char* toString(Balance b) {
    return b == Balance::Cells ? "cells" : "none";
}

bool parseBalance(const std::string& t, Balance* out) {
    if (t == "cells")
        *out = Balance::Cells;
    else if (t == "none")
        *out = Balance::None;
    else
        return false;
    return true;
}

bool CalibrationOptions::isValid(std::string* why) const {
    auto fail = [why](const std::string& m) {
        if (why) *why = m;
        return false;
    };
    if (da.population < 2 || da.population > 100000)
        return fail("DA population must be in [2, 100000]");
    if (da.iterations < 1 || da.iterations > 1000000)
        return fail("DA iterations must be in [1, 1000000]");
    if (!finitePositive(da.p_bound) || da.p_bound > 1.0)
        return fail("DA P bound must be in (0, 1]");
    if (!finitePositive(da.q_bound_nT) || da.q_bound_nT > 1e6)
        return fail("DA Q bound must be in (0, 1e6] nT");
    if (!std::isfinite(da.c_bound) || da.c_bound < 0.0)
        return fail("DA c bound must be >= 0 (0 = from the data)");
    if (lm.max_iterations < 1 || lm.max_iterations > 100000)
        return fail("LM max iterations must be in [1, 100000]");
    for (double t : {lm.function_tolerance, lm.gradient_tolerance, lm.parameter_tolerance})
        if (!std::isfinite(t) || t < 0.0) return fail("LM tolerances must be finite and >= 0");
    if (threads < 0 || threads > 1024) return fail("threads must be in [0, 1024]");
    if (field_nT && !finitePositive(*field_nT)) return fail("field_nT must be > 0");
    if (field_nT && field_igrf) return fail("the total field comes from field_nT or field_igrf");
    if (model == ModelKind::Paper && objective == Objective::Scalar)
        return fail("objective 'scalar' needs the scalar or full model");
    if (model != ModelKind::Paper && objective && *objective != Objective::Scalar)
        return fail(std::string("model '") + toString(model) +
                    "' fits |P B + Q| = F: only objective 'scalar' applies");
    if (validation_folds < 0 || validation_folds == 1 || validation_folds > 100)
        return fail("validation folds must be 0 (off) or in [2, 100]");
    if (model == ModelKind::Full && !uniform_field)
        return fail("the full model aligns sensors in a uniform field (--uniform)");
    // In a uniform field every paper-model stage is weighted (the data's costs carry the
    // weights) and the sandwich covariance comes from the components Jacobian. With c free
    // (non-uniform) the covariance is the invariant residual's, for which no sandwich is
    // built: refused rather than given sds that ignore the balance.
    if (balance == Balance::Cells && model == ModelKind::Paper && !uniform_field)
        return fail(
            "balance 'cells' with the paper model needs a uniform field: the non-uniform fit's "
            "sds have no balanced (sandwich) form; use balance 'none' with --non-uniform");
    return true;
}

ResidualStats residualStats(std::span<const double> values) {
    ResidualStats s;
    if (values.empty()) return s;
    std::vector<double> a(values.size());
    double sum = 0.0, sq = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        a[i] = std::abs(values[i]);
        largest = std::max(largest, a[i]);
        sum += values[i];
        sq += values[i] * values[i];
    }
    // Linear interpolation between order statistics lo and lo + 1, found by selection
    // (O(n); a full sort was a tenth of a 30 000-sample calibrate). Quantiles are asked in
    // increasing order, so each selection runs on what lies above the previous one.
    std::size_t settled = 0;  // a[settled..] all lie at or above a[settled - 1]
    const auto pct = [&a, &settled](double q) {
        const double pos = q * double(a.size() - 1);
        const std::size_t lo = static_cast<std::size_t>(pos);
        if (lo >= settled)
            std::nth_element(a.begin() + long(settled), a.begin() + long(lo), a.end());
        const double lo_value = a[lo];
        const double hi_value =
            lo + 1 < a.size() ? *std::min_element(a.begin() + long(lo) + 1, a.end()) : lo_value;
        settled = std::max(settled, lo + 1);
        return lo_value + (hi_value - lo_value) * (pos - double(lo));
    };
    s.max = largest;
    s.rms = std::sqrt(sq / double(a.size()));
    s.mean = sum / double(a.size());
    s.p50 = pct(0.50);
    s.p95 = pct(0.95);
    s.p99 = pct(0.99);
    return s;
}

const char* toString(FieldSource s) {
    switch (s) {
        case FieldSource::Given:
            return "given";
        case FieldSource::Reference:
            return "f_ref";
        case FieldSource::Ellipsoid:
            return "ellipsoid";
        case FieldSource::Igrf:
            return "igrf";
    }
    return "?";
}

bool parseFieldSource(const std::string& text, FieldSource* out) {
    for (FieldSource s :
         {FieldSource::Given, FieldSource::Reference, FieldSource::Ellipsoid, FieldSource::Igrf})
        if (text == toString(s)) {
            *out = s;
            return true;
        }
    return false;
}

const char* noiseSigmaUnit(const CalibrationResult& r) {
    if (r.model != ModelKind::Paper) return "nT";
    // In a uniform field the sds come from the components residual whatever the objective.
    return r.invariant_constant && r.objective == Objective::I1 ? "(nT/m)^2" : "nT/m";
}

std::string englishVerdict(const CalibrationResult& r) {
    return joinEnglish(r.verdict);
}

std::string englishPipelineReason(const CalibrationResult& r) {
    return r.pipeline_reason ? renderEnglish(*r.pipeline_reason) : std::string();
}

std::vector<std::string> englishWarnings(const CalibrationResult& r) {
    return renderEnglish(r.warnings);
}

CalibrationData calibrationData(const Dataset& log) {
    CalibrationData d;
    d.geometry = log.geometry;
    // A complete log is used as it is (no copy); only a two-pass log is paired first.
    Dataset paired_copy;
    const Dataset* paired = &log;
    if (std::none_of(log.samples.begin(), log.samples.end(),
                     [&log](const Sample& s) { return log.allMeasured(s); }) &&
        log.has_step) {
        paired_copy = pairTwoPass(log);
        paired = &paired_copy;
    }
    bool all_f = paired->has_f_ref;
    d.measured_nT.reserve(paired->samples.size());
    d.f_ref_nT.reserve(paired->samples.size());
    bool all_lines = paired == &log;  // a paired sample has no one line
    for (const Sample& s : paired->samples) {
        if (!paired->allMeasured(s)) continue;
        d.measured_nT.push_back(s.b_nT);
        d.line.push_back(s.line);
        all_lines = all_lines && s.line > 0;
        d.f_ref_nT.push_back(s.f_ref_nT);
        all_f = all_f && std::isfinite(s.f_ref_nT) && s.f_ref_nT > 0.0;
    }
    if (!all_f) d.f_ref_nT.clear();
    if (!all_lines) d.line.clear();
    return d;
}

CalibrationResult calibrate(const CalibrationData& data, const CalibrationOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    CalibrationResult res;
    try {
        std::string why;
        Status st;
        if (!options.isValid(&why))
            st = Status::error(StatusCode::BadInput, "options: " + why);
        else
            st = validateData(data, options);
        // --igrf: F from the model, then the fit runs as with a given F and says where F came from.
        CalibrationOptions o = options;
        const bool igrf = o.field_igrf && o.model != ModelKind::Paper;
        if (st.ok() && igrf) {
            const IgrfResult g = igrfField(*o.field_igrf);
            st = g.status;
            o.field_nT = g.total_nT;
        }
        if (!st.ok()) {
            res.status = st;
            res.outcome = CalibrationOutcome::Failed;
            res.model = options.model;
            res.pipeline_requested = options.pipeline;
            return res;
        }
        switch (o.model) {
            case ModelKind::Paper:
                res = detail::calibratePaper(data, o);
                break;
            case ModelKind::Scalar:
                res = detail::calibrateScalar(data, o);
                break;
            case ModelKind::Full:
                res = detail::calibrateFull(data, o);
                break;
        }
        if (igrf && res.field) {
            res.field->source = FieldSource::Igrf;
            res.field->igrf = options.field_igrf;
        }
        res.samples = static_cast<int>(data.measured_nT.size());
        if (options.model != ModelKind::Scalar) fillInvariantStats(data, res);
        detail::finishOutcome(res);
    } catch (const std::exception& e) {  // e.g. bad_alloc: never let it cross the API
        res.status =
            Status::error(StatusCode::BadInput, std::string("calibration failed: ") + e.what());
        res.outcome = CalibrationOutcome::Failed;
    }
    res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
}

}  // namespace tensorcal
