// SPDX-License-Identifier: GPL-3.0-or-later
// The paper model: P3, Q3, P4, Q4 relative to sensors 1 and 2 (plus c for a non-uniform field).
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

#include "calibration/calibration_internal.h"
#include "calibration/robust.h"
#include "calibration/robust_invariant.h"
#include "calibration/trust_region.h"
#include "calibration/validation.h"
#include "tensorcal/dragonfly.h"

namespace tensorcal::detail {
namespace {

// Fraction of sum C_T^2 a Gauss-Newton step may still remove at a converged invariant fit: with
// noise the I1 and C_T minima differ by ~p / N (a few %); a stall leaves nearly all of it.
constexpr double kStalledReduction = 0.5;

struct Plan {
    Objective objective = Objective::Components;
    Pipeline pipeline = Pipeline::Linear;
    bool polish = false;  // Default, uniform field: LM after the closed form
    std::optional<Message> reason;
};

Status makePlan(const CalibrationOptions& o, Plan* plan) {
    const bool uniform = o.uniform_field;
    if (o.objective == Objective::Scalar)
        return Status::error(StatusCode::BadInput,
                             "objective 'scalar' belongs to the scalar and full models");
    if (o.objective == Objective::Components && !uniform)
        return Status::error(StatusCode::BadInput,
                             "objective 'components' needs a uniform field (every tensor component "
                             "is 0 only there); use 'ct' for a non-uniform field");
    switch (o.pipeline) {
        case Pipeline::Default:
            if (uniform) {
                plan->objective = o.objective.value_or(Objective::Components);
                plan->pipeline = Pipeline::Linear;
                plan->polish = true;
                plan->reason =
                    makeMessage(MessageCode::CalReasonUniform,
                                {MessageArg::str("objective", toString(plan->objective))});
            } else {
                plan->objective = o.objective.value_or(Objective::CT);
                plan->pipeline = Pipeline::DALM;
                plan->reason =
                    makeMessage(MessageCode::CalReasonNonUniform,
                                {MessageArg::str("objective", toString(plan->objective))});
            }
            return Status::success();
        case Pipeline::Linear:
            if (!uniform)
                return Status::error(StatusCode::BadInput,
                                     "the linear pipeline needs a uniform field (--uniform)");
            if (o.objective && *o.objective != Objective::Components)
                return Status::error(StatusCode::BadInput,
                                     "the linear pipeline solves the components objective only");
            plan->objective = Objective::Components;
            plan->pipeline = Pipeline::Linear;
            plan->reason = makeMessage(MessageCode::CalReasonLinear);
            return Status::success();
        case Pipeline::LM:
        case Pipeline::DALM:
            plan->objective = o.objective.value_or(
                uniform && o.pipeline == Pipeline::LM ? Objective::Components : Objective::CT);
            plan->pipeline = o.pipeline;
            plan->reason = makeMessage(MessageCode::CalReasonRequested,
                                       {MessageArg::str("pipeline", toString(o.pipeline))});
            return Status::success();
    }
    return Status::success();
}

// The DA search box in scaled units, from the physical bounds.
void daBox(const PaperData& d, const CalibrationOptions& o, Objective obj, bool with_c,
           std::vector<double>* lb, std::vector<double>* ub) {
    for (int s = 0; s < 2; ++s) {
        for (int k = 0; k < 9; ++k) lb->push_back(-o.da.p_bound * d.field_scale_nT);
        for (int k = 0; k < 3; ++k) lb->push_back(-o.da.q_bound_nT);
    }
    for (double v : *lb) ub->push_back(-v);
    if (!with_c) return;
    double lo = 0.0, hi = o.da.c_bound;
    if (hi <= 0.0) {  // from the raw data: the constant sits below the raw invariant's extreme
        const double zero[kPaperParams] = {};
        for (const PaperSample& s : d.samples) {
            const double f = invariantResidual(d, s, obj, zero, zero + kSensorParams, 0.0);
            lo = std::min(lo, f);
            hi = std::max(hi, f);
        }
        if (hi <= lo) hi = lo + 1.0;
    } else if (obj == Objective::I1) {
        lo = -o.da.c_bound;
    }
    lb->push_back(lo);
    ub->push_back(hi);
}

std::string boundName(int k) {
    if (k == kPaperParams) return "c";
    const int sensor = k / kSensorParams + 3, j = k % kSensorParams;
    std::ostringstream n;
    if (j < 9)
        n << "P" << sensor << "[" << j / 3 << "][" << j % 3 << "]";
    else
        n << "Q" << sensor << "[" << j - 9 << "]";
    return n.str();
}

}  // namespace

}  // namespace tensorcal::detail

namespace tensorcal {

const char* toString(CtResidual r) {
    return r == CtResidual::PerSample ? "per-sample" : "entries";
}

bool parseCtResidual(const std::string& t, CtResidual* out) {
    if (t == "entries")
        *out = CtResidual::Entries;
    else if (t == "per-sample")
        *out = CtResidual::PerSample;
    else
        return false;
    return true;
}

}  // namespace tensorcal

namespace tensorcal::detail {

std::vector<std::string> sensorParamNames(int sensor) {
    std::vector<std::string> names;
    const char digit = static_cast<char>('1' + sensor);
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) {
            std::string n = "P";
            n += digit;
            n += '[';
            n += static_cast<char>('0' + k);
            n += "][";
            n += static_cast<char>('0' + j);
            n += ']';
            names.push_back(n);
        }
    for (int k = 0; k < 3; ++k) {
        std::string n = "Q";
        n += digit;
        n += '[';
        n += static_cast<char>('0' + k);
        n += ']';
        names.push_back(n);
    }
    return names;
}

CalibrationResult calibratePaper(const CalibrationData& data, const CalibrationOptions& o) {
    CalibrationResult res;
    res.model = ModelKind::Paper;
    res.pipeline_requested = o.pipeline;
    res.seed = o.da.seed;
    Plan plan;
    if (Status st = makePlan(o, &plan); !st.ok()) {
        res.status = st;
        return res;
    }
    res.objective = plan.objective;
    res.pipeline_used = plan.pipeline;
    res.pipeline_reason = plan.reason;
    const bool with_c = !o.uniform_field && plan.objective != Objective::Components;
    const int p = kPaperParams + (with_c ? 1 : 0);
    const int n = static_cast<int>(data.measured_nT.size());
    // The rule counts equations: each pair's 12 parameters see 3 per sample in the components
    // (and 6 tensor entries per sample bind all 24 in ct's entries form); a per-sample C_T or
    // I1 is one equation per sample.
    const bool one_per_sample =
        plan.objective == Objective::I1 ||
        (plan.objective == Objective::CT && (with_c || o.ct_residual == CtResidual::PerSample));
    const int min_samples = one_per_sample ? p : (kSensorParams + 2) / 3;
    if (n < min_samples) {
        res.status =
            Status::error(StatusCode::NotIdentifiable,
                          makeMessage(MessageCode::CalTooFewSamples,
                                      {MessageArg::count("n", n), MessageArg::count("p", p),
                                       MessageArg::count("min", min_samples)}));
        res.identifiable = false;
        res.verdict = {*res.status.detail};
        res.too_few_samples = SampleShortfall{n, p, min_samples};
        res.correction = ArrayCorrection::identity(4);
        res.correction_sd = ArrayCorrection::identity(4);
        for (int s = 2; s < 4; ++s) {
            res.correction_sd.sensors[s].P.setConstant(std::nan(""));
            res.correction_sd.sensors[s].Q_nT.setConstant(std::nan(""));
        }
        return res;
    }
    if (plan.objective == Objective::I1)
        res.warnings.push_back(makeMessage(MessageCode::CalI1SpuriousMinima));

    // With c free the residual is C_T,i - c per sample whatever was asked; with c = 0 the
    // option picks the factorisation.
    const bool per_sample =
        plan.objective == Objective::CT && (with_c || o.ct_residual == CtResidual::PerSample);
    if (plan.objective == Objective::CT)
        res.ct_residual = per_sample ? CtResidual::PerSample : CtResidual::Entries;
    PaperData weighted_data = makePaperData(data);
    // --balance cells: every cost of the paper data carries the weights (objectives.h), so
    // each solver minimises the balanced sum; the weighted closed form is the weighted minimum
    // itself, so the default pipeline's LM polish is left out.
    std::vector<double> balance;
    if (o.balance == Balance::Cells) {
        balance = balanceWeights(data, 0, &res.balance_cells);
        res.balance = Balance::Cells;
        plan.polish = false;
        weighted_data.setWeights(balance);
    }
    const PaperData& d = weighted_data;
    PaperProblem prob(d, plan.objective, with_c, o.lm.analytic,
                      per_sample ? CtResidual::PerSample : CtResidual::Entries);
    ProgressSink sink(o);
    const bool run_lm = plan.pipeline != Pipeline::Linear || plan.polish;
    // ct takes the loss in its LM stage; i1 keeps least squares (robust_invariant.h says why).
    const bool robust_invariant =
        run_lm && o.loss != RobustLoss::None && plan.objective == Objective::CT;

    if (plan.pipeline == Pipeline::Linear) {
        sink.setSpan(0.0, run_lm ? 0.2 : 0.9);
        const auto t0 = std::chrono::steady_clock::now();
        StageSummary st;
        st.stage = "linear";
        st.initial_cost = paperCost(d, Objective::Components, prob.x, false);
        const bool full_rank =
            balance.empty() ? solveComponentsLinear(d, prob.x)
                            : solveComponentsWeighted(d, PairWeights{{balance, balance}}, prob.x);
        st.final_cost = paperCost(d, Objective::Components, prob.x, false);
        st.iterations = 1;
        st.evaluations = 2;
        st.message = full_rank ? "closed form (QR)" : "closed form: design matrix rank deficient";
        if (!balance.empty())
            st.message += "; weighted by attitude balance (" + std::to_string(res.balance_cells) +
                          " cells of sensor 1's field direction, costs unweighted)";
        st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        res.stages.push_back(st);
        sink.report("linear", 1, 1, st.final_cost, 1.0);
    } else if (plan.pipeline == Pipeline::DALM) {
        sink.setSpan(0.0, 0.8);
        DragonflyProblem dp;
        daBox(d, o, plan.objective, with_c, &dp.lower, &dp.upper);
        dp.fitness = [&d, &plan, with_c](const double* x) {
            return paperCost(d, plan.objective, x, with_c);
        };
        DragonflySettings ds;
        ds.population = o.da.population;
        ds.iterations = o.da.iterations;
        ds.seed = o.da.seed;
        ds.threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
        ds.cancel = o.cancel;
        ds.progress = [&sink](int it, int its, double best) {
            return sink.report("dragonfly", it, its, best, double(it) / its);
        };
        const auto t0 = std::chrono::steady_clock::now();
        const DragonflyResult dr = dragonfly(dp, ds);
        StageSummary st;
        st.stage = "dragonfly";
        st.iterations = dr.iterations;
        st.evaluations = static_cast<int>(dr.evaluations);
        st.initial_cost = paperCost(d, plan.objective, prob.x, with_c);
        st.final_cost = dr.best_fitness;
        st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::ostringstream msg;
        msg << "population " << ds.population << ", iterations " << ds.iterations << ", seed "
            << ds.seed << "; bounds P +-" << o.da.p_bound << ", Q +-" << o.da.q_bound_nT << " nT";
        if (with_c) msg << ", c [" << dp.lower.back() << ", " << dp.upper.back() << "]";
        st.message = msg.str();
        res.stages.push_back(st);
        if (!dr.status.ok()) {
            res.status = dr.status;
            return res;
        }
        for (std::size_t k = 0; k < dr.best.size(); ++k) {
            prob.x[k] = dr.best[k];
            const double margin = 1e-3 * (dp.upper[k] - dp.lower[k]);
            if (dr.best[k] <= dp.lower[k] + margin || dr.best[k] >= dp.upper[k] - margin)
                res.warnings.push_back(makeMessage(MessageCode::CalDaAtBound,
                                                   {MessageArg::str("parameter", boundName(int(k))),
                                                    MessageArg::fixed("lower", dp.lower[k]),
                                                    MessageArg::fixed("upper", dp.upper[k])}));
        }
    }
    if (sink.stopped()) {
        res.status = Status::error(StatusCode::Cancelled, makeMessage(MessageCode::CalCancelled));
        return res;
    }
    InvariantRefit inv;
    if (run_lm) {
        sink.setSpan(plan.pipeline == Pipeline::DALM ? 0.8 : 0.2, 0.95);
        // The literal per-sample C_T with c = 0 has a rank-9 Jacobian on which Ceres' LM
        // crawls (see trust_region.h); with c free Ceres' LM is kept.
        const bool trust_region = per_sample && !with_c;
        const LmOutcome lm = trust_region ? runTrustRegionLm(prob, o, sink) : runLm(prob, o, sink);
        res.stages.push_back(lm.stage);
        if (plan.objective == Objective::CT && !with_c && !per_sample)
            res.stages.back().message +=
                " (ct residual 'entries': c = 0 solved as the equivalent sum of squared tensor "
                "entries, same cost, full-rank Gauss-Newton model)";
        else if (plan.objective == Objective::CT)
            res.stages.back().message +=
                with_c ? " (ct residual 'per-sample': C_T,i - c, one per sample, c estimated)"
                       : " (ct residual 'per-sample': the paper's C_T,i, one per sample)";
        if (lm.status.code == StatusCode::Cancelled || lm.status.code == StatusCode::BadInput) {
            res.status = lm.status;
            return res;
        }
        if (!lm.status.ok()) res.warnings.push_back(messageOf(lm.status));
        if (robust_invariant) {
            // ct's LM stage again with the loss, from the least-squares solution
            // (robust_invariant.h); the stall check below judges where it ended.
            inv = robustInvariantRefit(d, plan.objective, with_c, prob.x, o, sink);
            res.stages.push_back(inv.stage);
            if (inv.status.code == StatusCode::Cancelled ||
                inv.status.code == StatusCode::BadInput) {
                res.status = inv.status;
                return res;
            }
            if (!inv.status.ok()) res.warnings.push_back(messageOf(inv.status));
            res.loss = o.loss;
            res.robust_scale = inv.sigma;
            res.outliers = inv.outliers;
        }
        // An invariant objective can converge in its own terms where C_T, the quantity the
        // user sees, is far from its minimum (I1 = 0 on a large set): that is not converged.
        if (o.uniform_field && !with_c && plan.objective != Objective::Components) {
            const double reduction = ctGaussNewtonReduction(
                d, prob.x, inv.fit_weights.empty() ? nullptr : &inv.fit_weights);
            const double zero[kPaperParams] = {};
            const double raw = paperCost(d, Objective::CT, zero, false);
            const double now = paperCost(d, Objective::CT, prob.x, false);
            // Relative to the raw cost too: at the rounding floor any fraction is noise.
            if (reduction > kStalledReduction && reduction * now > 1e-6 * raw) {
                StageSummary& st = res.stages.back();
                st.converged = false;
                std::ostringstream why;
                why << "C_T is not at a minimum: one Gauss-Newton step on sum C_T^2 would remove "
                    << 100.0 * reduction << " % of it";
                st.message += "; " + why.str();
            }
        }
    }

    // Robust refit: the components residual is linear, so the robust M-estimate is the
    // reweighted closed form (the same rho as Ceres' losses). Invariant objectives had theirs
    // above; their weights per sample carry into the covariance of both pairs.
    RobustRefit robust;
    const bool robust_fit = o.loss != RobustLoss::None && plan.objective == Objective::Components;
    if (robust_fit) {
        robust = robustComponentsRefit(d, o.loss, prob.x, balance);
        res.stages.push_back(robust.stage);
        res.loss = o.loss;
        res.robust_scale = robust.sigma;
        res.outliers = robust.outliers;
    } else if (!inv.weights.empty()) {
        robust.weights.w[0] = robust.weights.w[1] = inv.weights;
        robust.sigma = inv.sigma;
    } else if (o.loss != RobustLoss::None) {
        addWarning(res, makeMessage(MessageCode::CalRobustNotApplied,
                                    {MessageArg::str("objective", toString(plan.objective))}));
    }
    if (!robust_fit && inv.weights.empty() && !balance.empty())
        robust.weights.w[0] = robust.weights.w[1] = balance;
    const bool weighted = robust_fit || !inv.weights.empty() || !balance.empty();

    // Covariance and identifiability at the solution.
    sink.setSpan(0.95, 1.0);
    sink.report("covariance", 0, 1, 0.0, 0.0);
    RFactor rf(p);
    res.final_cost = paperCost(d, plan.objective, prob.x, with_c);
    Evaluation ev;
    if (o.uniform_field) {
        // Components: R from the block-diagonal structure. Invariants: at C_T = 0 their
        // residuals have no useful Jacobian (a norm's kink, I1's quadratic zero); in a uniform
        // field every component is 0 there, so the components residual carries the same
        // information smoothly.
        componentsRFactor(d, &rf, weighted ? &robust.weights : nullptr);
        ev.ssr = 0.0;
        // A sample past the outlier threshold counts as one at it: a few spikes the loss
        // already holds down cannot inflate the noise the sds and the identifiability test
        // take (with a loss; least squares keeps every e^2). Below the threshold (every
        // sample of a clean log) w e^2 as before.
        for (int pair = 0; pair < 2; ++pair) {
            const std::vector<double> e2 = componentsResidual2(d, prob.x, pair);
            const double sigma = flooredScale(madScale(e2, 3), d.noise_floor_nT_m);
            const double cap = sigma * sigma * outlierThreshold(3, e2.size());
            for (std::size_t i = 0; i < e2.size(); ++i)
                ev.ssr += (weighted ? robust.weights.w[pair][i] : 1.0) *
                          (o.loss == RobustLoss::None ? e2[i] : std::min(e2[i], cap));
        }
        ev.residuals = 6L * static_cast<long>(d.samples.size());
    } else {
        ev = evaluate(prob, &rf);
    }
    if (o.uniform_field && plan.objective != Objective::Components) {
        res.warnings.push_back(makeMessage(MessageCode::CalSdFromComponents));
    }
    CovarianceLimits limits;
    limits.field_scale_nT = d.field_scale_nT;
    CovarianceReport cov = analyseCovariance(rf, ev.ssr, ev.residuals, limits);
    if (!balance.empty() && o.uniform_field) {  // the sandwich (covariance.h)
        PairWeights middle = robust.weights;
        for (int pair = 0; pair < 2; ++pair)
            for (std::size_t i = 0; i < balance.size(); ++i) middle.w[pair][i] *= balance[i];
        RFactor rm(p);
        componentsRFactor(d, &rm, &middle);
        sandwichSd(rf, rm, ev.residuals, limits, &cov);
    }
    res.noise_sigma = cov.sigma;
    res.condition_number = cov.condition_number;
    res.rank = cov.rank;

    std::vector<std::string> names = sensorParamNames(2);
    for (const std::string& s : sensorParamNames(3)) names.push_back(s);
    if (with_c) names.push_back("c");
    res.correction = ArrayCorrection::identity(4);
    res.correction_sd = ArrayCorrection::identity(4);
    for (auto& s : res.correction_sd.sensors) s.P.setZero();
    for (int s = 0; s < 2; ++s) {
        SensorCorrection& c = res.correction.sensors[2 + s];
        SensorCorrection& sd = res.correction_sd.sensors[2 + s];
        const double* x = prob.x + s * kSensorParams;
        const double* xsd = cov.sd.data() + s * kSensorParams;
        for (int k = 0; k < 3; ++k) {
            for (int j = 0; j < 3; ++j) {
                c.P(k, j) += x[3 * k + j] * d.inv_scale;
                sd.P(k, j) = xsd[3 * k + j] * d.inv_scale;
            }
            c.Q_nT(k) = x[9 + k];
            sd.Q_nT(k) = xsd[9 + k];
        }
    }
    for (int j = 0; j < p; ++j) {
        Parameter par;
        par.name = names[j];
        par.sensor = j < kPaperParams ? 2 + j / kSensorParams : -1;
        const bool is_p = j < kPaperParams && j % kSensorParams < 9;
        const double unit = is_p ? d.inv_scale : 1.0;
        par.value = (is_p && (j % kSensorParams) % 4 == 0 ? 1.0 : 0.0) + prob.x[j] * unit;
        par.sd = cov.sd[j] * unit;
        par.determined = cov.determined[j];
        res.parameters.push_back(par);
        if (!par.determined) res.identifiable = false;
    }
    if (with_c) res.invariant_constant = prob.x[kPaperParams];
    if (res.identifiable) {
        res.verdict = {makeMessage(MessageCode::CalAllDetermined,
                                   {MessageArg::count("p", p), MessageArg::count("rank", cov.rank),
                                    MessageArg::num("condition", cov.condition_number, "", 6)})};
    } else {
        res.verdict = describeUndetermined(names, cov.determined);
        res.verdict.push_back(
            makeMessage(MessageCode::CalRank,
                        {MessageArg::count("rank", cov.rank), MessageArg::count("p", p)}));
        res.status = notIdentifiable(res.verdict);
    }
    warnImprecise(res, res.parameters, cov.imprecise);
    warnOutliers(res, data, robust.sigma, "nT/m");
    if (o.validation_folds >= 2 && plan.objective == Objective::Components && res.identifiable) {
        ValidationSummary v = validatePaperComponents(data, d, robust.weights, prob.x, res.outliers,
                                                      o.validation_folds, balance);
        if (v.folds >= 2) res.validation = std::move(v);
        warnValidation(res);
    }
    return res;
}

}  // namespace tensorcal::detail
