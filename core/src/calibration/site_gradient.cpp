// SPDX-License-Identifier: GPL-3.0-or-later
// Joint linear least squares of the paper model's sensor corrections with the site gradient
// G_lab (5 unknowns: symmetric, traceless) and per-sensor temperature terms (the problem in
// site_problem.h), then the robust refit and held-out validation every pipeline offers.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "calibration/calibration_internal.h"
#include "calibration/site_problem.h"
#include "calibration/validation.h"
#include "tensorcal/message.h"
#include "tensorcal/site_gradient.h"

namespace tensorcal {
namespace {

using detail::FoldPlan;
using detail::kSiteGradient;
using detail::kSitePairs;
using detail::SiteGram;

std::string entryName(const char* what, int sensor, int k, int j) {
    std::string n = what;
    n.insert(1, 1, static_cast<char>('1' + sensor));  // "P_temp" -> "P3_temp"
    n += '[';
    n += static_cast<char>('0' + k);
    if (j >= 0) {
        n += "][";
        n += static_cast<char>('0' + j);
    }
    n += ']';
    return n;
}

// The paper model's field scale Fs (makePaperData's): the median |B| of sensors 1 and 2.
double fieldScale(const CalibrationData& data) {
    std::vector<double> mags;
    mags.reserve(2 * data.measured_nT.size());
    for (const Readings& r : data.measured_nT) {
        mags.push_back(r[0].norm());
        mags.push_back(r[1].norm());
    }
    double scale = detail::PaperData{}.field_scale_nT;
    if (!mags.empty()) {
        std::nth_element(mags.begin(), mags.begin() + long(mags.size() / 2), mags.end());
        const double median = mags[mags.size() / 2];
        if (median > 0.0 && std::isfinite(median)) scale = median;
    }
    return scale;
}

}  // namespace

CalibrationResult calibrateSite(const SiteData& data, const CalibrationOptions& options,
                                const SiteFitOptions& site) {
    const auto t0 = std::chrono::steady_clock::now();
    CalibrationResult res;
    res.model = ModelKind::Paper;
    res.objective = Objective::Components;
    res.pipeline_requested = options.pipeline;
    res.pipeline_used = Pipeline::Linear;
    const CalibrationData& base = data.base;
    const int n_samples = static_cast<int>(base.measured_nT.size());
    res.samples = n_samples;
    if (options.model != ModelKind::Paper || base.geometry.layout != Layout::Cross) {
        res.status = Status::error(StatusCode::BadInput, makeMessage(MessageCode::SiteNeedsPaper));
        return res;
    }
    // The site terms are linear in the tensor components: an invariant objective would drop
    // them (a constant gradient has a constant C_T), so it is refused rather than ignored.
    if (options.objective && *options.objective != Objective::Components) {
        res.status = Status::error(
            StatusCode::BadInput,
            makeMessage(MessageCode::SiteNeedsComponents,
                        {MessageArg::str("objective", toString(*options.objective))}));
        return res;
    }
    if (options.balance != Balance::None) {  // refused rather than run unbalanced
        res.status = Status::error(StatusCode::BadInput, makeMessage(MessageCode::SiteNoBalance));
        return res;
    }
    if (site.site_gradient && data.R_array_to_lab.size() != base.measured_nT.size()) {
        res.status =
            Status::error(StatusCode::BadInput, "the site gradient needs one attitude per sample");
        return res;
    }
    const bool want_temp = site.temperature != TemperatureModel::None;
    if (want_temp && data.temp_C.size() != base.measured_nT.size()) {
        res.status = Status::error(StatusCode::BadInput,
                                   "the temperature terms need one temperature per sample");
        return res;
    }

    detail::SiteProblem prob{data, {}, 1.0, 0.0, {base.geometry.pairs[0], base.geometry.pairs[1]}};
    const double field_scale_nT = fieldScale(base);
    prob.inv_scale = 1.0 / field_scale_nT;
    std::vector<bool> estimated(4, false);
    for (const GradientPair& g : prob.pairs) estimated[static_cast<std::size_t>(g.minus)] = true;

    std::optional<TemperatureTerms> terms;
    if (want_temp) {
        TemperatureTerms t;
        t.scale = site.temperature == TemperatureModel::OffsetScale;
        double lo = INFINITY, hi = -INFINITY, sum = 0.0;
        long count = 0;
        for (const auto& temps : data.temp_C)
            for (const GradientPair& g : prob.pairs) {
                const double T = temps[static_cast<std::size_t>(g.minus)];
                lo = std::min(lo, T), hi = std::max(hi, T), sum += T, ++count;
            }
        t.ref_C = count ? sum / double(count) : 0.0;
        t.span_C = count ? hi - lo : 0.0;
        t.identifiable = t.span_C >= site.min_temp_span_C;
        t.estimated = estimated;
        t.Q_temp_nT_per_C.assign(4, Eigen::Vector3d::Zero());
        t.Q_temp_sd_nT_per_C.assign(4, Eigen::Vector3d::Constant(NAN));
        t.P_temp_per_C.assign(4, Eigen::Matrix3d::Zero());
        t.P_temp_sd_per_C.assign(4, Eigen::Matrix3d::Constant(NAN));
        if (!t.identifiable) {
            t.estimated.assign(4, false);  // too little span: the terms are left out of the fit
            for (auto& q : t.Q_temp_nT_per_C) q.setConstant(NAN);
            for (auto& p : t.P_temp_per_C) p.setConstant(NAN);
        }
        prob.ref_C = t.ref_C;
        prob.unknowns.offset = t.identifiable;
        prob.unknowns.scale = t.identifiable && t.scale;
        terms = t;
    }
    prob.unknowns.gradient = site.site_gradient;
    const detail::SiteUnknowns& U = prob.unknowns;
    const int n = U.count(), m = U.m();
    const long rows = 6L * n_samples;
    if (rows < n + 1) {
        res.identifiable = false;
        res.verdict = {makeMessage(MessageCode::CalTooFewSamples,
                                   {MessageArg::count("n", n_samples), MessageArg::count("p", n),
                                    MessageArg::count("min", (n + 1 + 5) / 6)})};
        res.status = detail::notIdentifiable(res.verdict);
        return res;
    }

    // Closed form, then one Gauss-Newton step from the exact residuals: the residual is
    // linear, so that is LM's step, and it removes the normal equations' rounding.
    auto t_stage = std::chrono::steady_clock::now();
    auto seconds = [](auto from) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
    };
    const detail::SiteWeights unit;
    const bool robust_fit = options.loss != RobustLoss::None;
    double cost0 = 0.0, cost1 = 0.0, yy = 0.0;
    Eigen::MatrixXd N;
    // With a robust refit to follow, the closed form's polish is left to it: each of its
    // steps is taken from the exact residuals, and the pass it would cost is saved.
    FoldPlan plan;  // validation's folds; their Grams come from the fit's own passes
    if (options.validation_folds >= 2)
        plan = detail::attitudeFolds(base, 0, options.validation_folds);
    std::vector<SiteGram> fold_grams;
    Eigen::VectorXd x = detail::solveSite(prob, unit, &cost0, &cost1, &N, &yy, !robust_fit,
                                          robust_fit ? nullptr : &plan, &fold_grams);
    StageSummary linear;
    linear.stage = "linear";
    linear.iterations = 1;
    linear.evaluations = 1;
    linear.initial_cost = 0.5 * yy;  // at x = 0: half the squared measured tensor columns
    linear.seconds = seconds(t_stage);
    linear.message = "closed form: normal equations of " + std::to_string(n) +
                     " unknowns (sensors 3, 4" + (U.gradient ? ", site gradient" : "") +
                     (U.offset ? ", temperature" : "") + ")" +
                     (robust_fit ? "" : ", then one Gauss-Newton step");
    if (options.cancel && options.cancel->load()) {
        res.status = Status::error(StatusCode::Cancelled, "calibration cancelled");
        return res;
    }

    // Robust refit with the same loss and MAD scale as the plain components fit.
    detail::SiteRobust robust;
    if (robust_fit) {
        robust = detail::robustSiteRefit(prob, options.loss, &x, &plan);
        cost0 = cost1 = robust.initial_ls_cost;
        res.loss = options.loss;
        res.robust_scale = robust.sigma;
        res.outliers = robust.outliers;
    }
    linear.final_cost = cost0;
    res.stages.push_back(linear);
    StageSummary polish;
    polish.stage = "levenberg-marquardt";
    polish.iterations = robust_fit ? 0 : 1;
    polish.evaluations = robust_fit ? 0 : 2;
    polish.initial_cost = cost0;
    polish.final_cost = cost1;
    polish.message = robust_fit ? "linear residual: no step here; the robust refit's steps are "
                                  "Gauss-Newton steps from the exact residuals"
                                : "linear residual: one Gauss-Newton step from the closed form";
    res.stages.push_back(polish);
    if (robust_fit) res.stages.push_back(robust.stage);
    res.final_cost = robust_fit ? robust.weighted_cost : cost1;

    // Covariance and identifiability, as the other pipelines judge them (robust weights in
    // the Jacobian and the residual, as calibratePaper does): at the weights of the solution,
    // from the Grams the fit's last pass left (per fold with validation; summed here).
    if (robust_fit) {
        fold_grams = std::move(robust.grams);
        Eigen::VectorXd v;
        double y2 = 0.0;
        prob.assemble(detail::sumGrams(fold_grams), &N, &v, &y2);
        if (plan.folds < 2) fold_grams.clear();
    }
    detail::RFactor rf(n);
    rf.addRows(detail::SiteNormalSolver(N).root());
    // The noise-relative null test, as calibratePaper applies it: the root of the normal
    // equations resolves singular values to ~1e-8 of the largest only, so a direction the
    // data cannot see (z-only turns) is judged against the noise, not against rounding.
    detail::CovarianceLimits limits;
    limits.field_scale_nT = field_scale_nT;
    const detail::CovarianceReport cov =
        detail::analyseCovariance(rf, 2.0 * res.final_cost, rows, limits);
    res.noise_sigma = cov.sigma;
    res.condition_number = cov.condition_number;
    res.rank = cov.rank;

    // Unpack: block (pair p, row k) = dP row k (3), Q_k, [Kq_k], [Kp row k (3)].
    res.correction = ArrayCorrection::identity(4);
    res.correction_sd = ArrayCorrection::identity(4);
    for (auto& s : res.correction_sd.sensors) s.P.setZero();
    std::vector<std::string> names(static_cast<std::size_t>(n));
    std::vector<double> values(static_cast<std::size_t>(n)), units(static_cast<std::size_t>(n));
    std::vector<int> sensor_of(static_cast<std::size_t>(n), -1);
    for (int p = 0; p < kSitePairs; ++p) {
        const int s = prob.pairs[p].minus;
        SensorCorrection& c = res.correction.sensors[static_cast<std::size_t>(s)];
        SensorCorrection& sd = res.correction_sd.sensors[static_cast<std::size_t>(s)];
        for (int k = 0; k < 3; ++k) {
            const int b = (p * 3 + k) * m;
            auto put = [&](int j, std::string name, double unit, double offset) {
                const auto uj = static_cast<std::size_t>(b + j);
                names[uj] = std::move(name);
                values[uj] = offset + x(b + j) * unit;
                units[uj] = unit;
                sensor_of[uj] = s;
            };
            for (int j = 0; j < 3; ++j) {
                c.P(k, j) += x(b + j) * prob.inv_scale;
                sd.P(k, j) = cov.sd[static_cast<std::size_t>(b + j)] * prob.inv_scale;
                put(j, entryName("P", s, k, j), prob.inv_scale, k == j ? 1.0 : 0.0);
            }
            c.Q_nT(k) = x(b + 3);
            sd.Q_nT(k) = cov.sd[static_cast<std::size_t>(b + 3)];
            put(3, entryName("Q", s, k, -1), 1.0, 0.0);
            int j = 4;
            if (U.offset) {
                terms->Q_temp_nT_per_C[static_cast<std::size_t>(s)](k) = x(b + j);
                terms->Q_temp_sd_nT_per_C[static_cast<std::size_t>(s)](k) =
                    cov.sd[static_cast<std::size_t>(b + j)];
                put(j, entryName("Q_temp", s, k, -1), 1.0, 0.0);
                ++j;
            }
            if (U.scale)
                for (int a = 0; a < 3; ++a, ++j) {
                    terms->P_temp_per_C[static_cast<std::size_t>(s)](k, a) =
                        x(b + j) * prob.inv_scale;
                    terms->P_temp_sd_per_C[static_cast<std::size_t>(s)](k, a) =
                        cov.sd[static_cast<std::size_t>(b + j)] * prob.inv_scale;
                    put(j, entryName("P_temp", s, k, a), prob.inv_scale, 0.0);
                }
        }
    }
    if (terms && terms->identifiable && !terms->scale)
        for (auto& p : terms->P_temp_per_C) p.setZero();
    if (U.gradient) {
        const char* gnames[kSiteGradient] = {"G_lab[xx]", "G_lab[yy]", "G_lab[xy]", "G_lab[xz]",
                                             "G_lab[yz]"};
        SiteGradient sg;
        // Covariance of the 5 unknowns, for the sds of all 9 entries (zz = -xx - yy).
        const Eigen::MatrixXd full = detail::covarianceMatrix(rf, cov.sigma, rows, limits);
        const Eigen::MatrixXd Cg = full.block(U.gBase(), U.gBase(), kSiteGradient, kSiteGradient);
        for (int j = 0; j < kSiteGradient; ++j) {
            const auto uj = static_cast<std::size_t>(U.gBase() + j);
            names[uj] = gnames[j];
            values[uj] = x(U.gBase() + j);
            units[uj] = 1.0;
            sg.G_lab_nT_m += x(U.gBase() + j) * detail::siteGradientBasis(j);
        }
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                Eigen::Matrix<double, kSiteGradient, 1> e;
                for (int j = 0; j < kSiteGradient; ++j) e(j) = detail::siteGradientBasis(j)(a, b);
                sg.sd_nT_m(a, b) = std::sqrt(std::max(0.0, e.dot(Cg * e)));
            }
        bool g_determined = true;
        for (int j = 0; j < kSiteGradient; ++j)
            g_determined = g_determined && cov.determined[static_cast<std::size_t>(U.gBase() + j)];
        if (!g_determined) sg.sd_nT_m.setConstant(NAN);
        sg.ct_nT_m = sg.G_lab_nT_m.norm();
        res.site_gradient = sg;
    }
    for (int j = 0; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        Parameter par;
        par.name = names[uj];
        par.sensor = sensor_of[uj];
        par.value = values[uj];
        par.sd = cov.sd[uj] * units[uj];
        par.determined = cov.determined[uj];
        res.parameters.push_back(par);
        if (!par.determined) res.identifiable = false;
    }
    res.temperature = terms;

    // C_T before (raw) and after: the corrected tensor minus the modelled site gradient.
    const TemperatureTerms* tt = terms && terms->identifiable ? &*terms : nullptr;
    res.before.reserve(base.measured_nT.size());
    res.after.reserve(base.measured_nT.size());
    std::vector<double> ct_b, ct_a;
    ct_b.reserve(base.measured_nT.size());
    ct_a.reserve(base.measured_nT.size());
    for (std::size_t i = 0; i < base.measured_nT.size(); ++i) {
        res.before.push_back(invariants(gradientTensor(base.geometry, base.measured_nT[i])));
        Sample s;
        s.b_nT = base.measured_nT[i];
        if (!data.temp_C.empty()) s.sensor_temp_C = data.temp_C[i];
        Eigen::Matrix3d T = gradientTensor(base.geometry, applyCorrection(res.correction, tt, s));
        if (res.site_gradient) {
            const Eigen::Matrix3d& R = data.R_array_to_lab[i];
            T -= R.transpose() * res.site_gradient->G_lab_nT_m * R;
        }
        res.after.push_back(invariants(T));
        ct_b.push_back(res.before.back().CT_nT_m);
        ct_a.push_back(res.after.back().CT_nT_m);
    }
    res.ct_before = residualStats(ct_b);
    res.ct_after = residualStats(ct_a);

    if (!data.temp_C.empty()) {
        res.sample_temp_C.reserve(data.temp_C.size());
        for (const auto& t : data.temp_C)
            res.sample_temp_C.push_back(meanTemperature(t, base.geometry.sensorCount()));
    }

    const MessageArg attitude = MessageArg::str("attitude", toString(data.attitude_used));
    const MessageArg model = MessageArg::str("model", toString(site.temperature));
    res.pipeline_reason = U.gradient && want_temp
                              ? makeMessage(MessageCode::SiteReasonBoth, {attitude, model})
                          : U.gradient ? makeMessage(MessageCode::SiteReasonGradient, {attitude})
                                       : makeMessage(MessageCode::SiteReasonTemperature, {model});
    if (res.identifiable) {
        res.verdict = {makeMessage(MessageCode::CalAllDetermined,
                                   {MessageArg::count("p", n), MessageArg::count("rank", cov.rank),
                                    MessageArg::num("condition", cov.condition_number, "", 6)})};
    } else {
        res.verdict = detail::describeUndetermined(names, cov.determined);
        res.verdict.push_back(
            makeMessage(MessageCode::CalRank,
                        {MessageArg::count("rank", cov.rank), MessageArg::count("p", n)}));
    }
    if (terms && !terms->identifiable) {
        res.identifiable = false;
        res.verdict.push_back(
            makeMessage(MessageCode::SiteTempSpanTooSmall,
                        {MessageArg::num("span_C", terms->span_C, "degC"),
                         MessageArg::num("min_C", site.min_temp_span_C, "degC")}));
    }
    if (!res.identifiable) res.status = detail::notIdentifiable(res.verdict);
    detail::warnOutliers(res, base, robust.sigma, "nT/m");
    if (plan.folds >= 2 && res.identifiable) {
        if (!robust_fit) prob.residual2(x, robust.e2);
        ValidationSummary val =
            detail::validateSite(prob, plan, fold_grams, robust.e2, res.outliers);
        if (val.folds >= 2) res.validation = std::move(val);
        detail::warnValidation(res);
    }
    detail::finishOutcome(res);  // the same outcome rules as every other pipeline
    res.wall_seconds = seconds(t0);
    return res;
}

}  // namespace tensorcal
