// SPDX-License-Identifier: GPL-3.0-or-later
// Ceres plumbing shared by every model: problem construction, LM, evaluation.
#include <chrono>

#include "calibration/calibration_internal.h"
#include "calibration/linear_compression.h"

namespace tensorcal::detail {
namespace {
// Ceres says which tolerance ended a converged run only in its text (the termination type is
// CONVERGENCE for all three): its message's fixed opening names it.
Message stopMessage(const ceres::Solver::Summary& summary, const LmOptions& lm, bool cancelled) {
    auto starts = [&](const char* prefix) { return summary.message.rfind(prefix, 0) == 0; };
    if (cancelled || summary.termination_type == ceres::USER_FAILURE)
        return makeMessage(MessageCode::CalCancelled);
    switch (summary.termination_type) {
        case ceres::NO_CONVERGENCE:
            return makeMessage(MessageCode::CalStopIterationLimit,
                               {MessageArg::count("max", lm.max_iterations)});
        case ceres::FAILURE:
            return makeMessage(MessageCode::CalStopSolverFailed);
        default:
            break;
    }
    if (starts("Function tolerance"))
        return makeMessage(MessageCode::CalStopCostSettled,
                           {MessageArg::num("tolerance", lm.function_tolerance)});
    if (starts("Parameter tolerance"))
        return makeMessage(MessageCode::CalStopStepsSmall,
                           {MessageArg::num("tolerance", lm.parameter_tolerance)});
    if (starts("Gradient tolerance"))
        return makeMessage(MessageCode::CalStopGradientSmall,
                           {MessageArg::num("tolerance", lm.gradient_tolerance)});
    if (starts("Minimum trust region radius")) return makeMessage(MessageCode::CalStopNoBetterStep);
    return makeMessage(MessageCode::CalStopConverged);
}
}  // namespace

namespace {
constexpr int kInvariantChunk = 64;
constexpr int kComponentsChunk = 256;

class LmCallback : public ceres::IterationCallback {
  public:
    LmCallback(ProgressSink& sink, int max_iterations, double cost_offset)
        : sink_(sink), max_(max_iterations), offset_(cost_offset) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
        const double frac = max_ > 0 ? std::min(1.0, double(s.iteration) / max_) : 0.0;
        if (!sink_.report("levenberg-marquardt", s.iteration, max_, s.cost + offset_, frac))
            return ceres::SOLVER_ABORT;
        return ceres::SOLVER_CONTINUE;
    }

  private:
    ProgressSink& sink_;
    int max_;
    double offset_;
};
}  // namespace

bool ProgressSink::report(const std::string& stage, int it, int its, double cost, double f) {
    if (stopped()) return false;
    if (o_.progress) {
        Progress p;
        p.stage = stage;
        p.iteration = it;
        p.iterations = its;
        p.best_cost = cost;
        p.fraction = begin_ + (end_ - begin_) * std::clamp(f, 0.0, 1.0);
        if (!o_.progress(p)) stopped_ = true;
    }
    return !stopped();
}

int LsProblem::paramCount() const {
    int n = 0;
    for (int s : sizes) n += s;
    return n;
}

PaperProblem::PaperProblem(const PaperData& data, Objective objective, bool with_c, bool analytic,
                           CtResidual ct_residual) {
    const int n = static_cast<int>(data.samples.size());
    blocks = {x, x + kSensorParams};
    sizes = {kSensorParams, kSensorParams};
    if (objective == Objective::Components) {
        for (int b = 0; b < n; b += kComponentsChunk) {
            const int e = std::min(n, b + kComponentsChunk);
            for (int pair = 0; pair < 2; ++pair) {
                ceres::CostFunction* cost = nullptr;
                if (analytic) {
                    cost = new ComponentsAnalyticCost(&data, b, e, pair);
                } else {
                    cost = new ceres::AutoDiffCostFunction<ComponentsChunkCost, ceres::DYNAMIC,
                                                           kSensorParams>(
                        new ComponentsChunkCost{&data, b, e, pair}, 3 * (e - b));
                }
                problem.AddResidualBlock(cost, nullptr, blocks[pair]);
            }
        }
        linear = true;
        setStructuredCompression(data, false);
        return;
    }
    if (objective == Objective::CT && !with_c && ct_residual == CtResidual::Entries) {
        for (int b = 0; b < n; b += kInvariantChunk) {
            const int e = std::min(n, b + kInvariantChunk);
            problem.AddResidualBlock(
                new ceres::AutoDiffCostFunction<CtSquaresChunkCost, ceres::DYNAMIC, kSensorParams,
                                                kSensorParams>(new CtSquaresChunkCost{&data, b, e},
                                                               7 * (e - b)),
                nullptr, blocks[0], blocks[1]);
        }
        linear = true;  // the 7 tensor entries are linear in P and Q
        setStructuredCompression(data, true);
        return;
    }
    if (with_c) {
        blocks.push_back(x + kPaperParams);
        sizes.push_back(1);
    }
    for (int b = 0; b < n; b += kInvariantChunk) {
        const int e = std::min(n, b + kInvariantChunk);
        if (analytic && objective == Objective::CT) {
            std::vector<double*> used(blocks.begin(), blocks.end());
            problem.AddResidualBlock(new CtPerSampleAnalyticCost(&data, b, e, with_c), nullptr,
                                     used);
            continue;
        }
        auto* functor = new InvariantChunkCost{&data, b, e, objective};
        if (with_c) {
            problem.AddResidualBlock(
                new ceres::AutoDiffCostFunction<InvariantChunkCost, ceres::DYNAMIC, kSensorParams,
                                                kSensorParams, 1>(functor, e - b),
                nullptr, blocks[0], blocks[1], blocks[2]);
        } else {
            problem.AddResidualBlock(
                new ceres::AutoDiffCostFunction<InvariantChunkCost, ceres::DYNAMIC, kSensorParams,
                                                kSensorParams>(functor, e - b),
                nullptr, blocks[0], blocks[1]);
        }
    }
}

void PaperProblem::setStructuredCompression(const PaperData& data, bool entries) {
    compress = [this, d = &data, entries](LinearCompression* c) {
        c->sizes = sizes;
        c->x0 = Eigen::Map<const Eigen::VectorXd>(x, kPaperParams);
        if (!compressFromGram(paperLinearGram(*d, entries, x, &c->rows), c)) return false;
        c->method = "structured Gram";
        return true;
    };
}

LmOutcome runLm(LsProblem& ls, const CalibrationOptions& o, ProgressSink& sink) {
    LmOutcome out;
    ceres::Solver::Options so;
    so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    const auto t0 = std::chrono::steady_clock::now();  // includes the compression
    ceres::Problem* target = &ls.problem;
    ceres::Problem compressed;
    double cost_offset = 0.0;
    long rows = ls.problem.NumResiduals();
    double initial_cost = 0.0;
    std::string method;
    if (ls.linear) {
        LinearCompression c;
        if (!ls.compress || !ls.compress(&c)) c = compressLinear(ls.problem, ls.blocks, ls.sizes);
        cost_offset = 0.5 * c.ssr_rest;
        initial_cost = 0.5 * c.ssr_initial;
        rows = c.rows;
        method = c.method;
        compressed.AddResidualBlock(new CompressedLinearCost(std::move(c)), nullptr, ls.blocks);
        target = &compressed;
    }
    // QR keeps full precision; past ~100k residual rows the normal equations are several times
    // faster and, near the optimum of these well-scaled problems, just as accurate.
    so.linear_solver_type =
        target->NumResiduals() > 100000 ? ceres::DENSE_NORMAL_CHOLESKY : ceres::DENSE_QR;
    so.max_num_iterations = o.lm.max_iterations;
    so.function_tolerance = o.lm.function_tolerance;
    so.gradient_tolerance = o.lm.gradient_tolerance;
    so.parameter_tolerance = o.lm.parameter_tolerance;
    so.num_threads = 1;  // one thread: sums in a fixed order, so results never depend on cores
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    LmCallback callback(sink, o.lm.max_iterations, cost_offset);
    so.callbacks.push_back(&callback);
    std::string why;
    if (!so.IsValid(&why)) {
        out.status = Status::error(StatusCode::BadInput, "LM options: " + why);
        return out;
    }
    ceres::Solver::Summary summary;
    ceres::Solve(so, target, &summary);
    out.stage.stage = "levenberg-marquardt";
    out.stage.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.stage.iterations = static_cast<int>(summary.iterations.size()) - 1;
    out.stage.evaluations = summary.num_residual_evaluations;
    out.stage.initial_cost = summary.initial_cost;
    out.stage.final_cost = summary.final_cost;
    if (ls.linear) {  // the costs of the problem itself, not of its compressed form
        out.stage.initial_cost = initial_cost;
        ceres::Problem::EvaluateOptions eo;
        eo.num_threads = 1;
        ls.problem.Evaluate(eo, &out.stage.final_cost, nullptr, nullptr, nullptr);
    }
    out.stage.message = ceres::TerminationTypeToString(summary.termination_type) +
                        std::string(": ") + summary.message;
    if (ls.linear)
        out.stage.message += " (linear residual: LM on its compressed form (" + method + "), " +
                             std::to_string(rows) + " rows to " +
                             std::to_string(target->NumResiduals()) + ")";
    out.stage.converged = summary.termination_type == ceres::CONVERGENCE ||
                          summary.termination_type == ceres::USER_SUCCESS;
    out.stage.stop = stopMessage(summary, o.lm, sink.stopped());
    if (summary.termination_type == ceres::USER_FAILURE || sink.stopped())
        out.status = Status::error(StatusCode::Cancelled, makeMessage(MessageCode::CalCancelled));
    else if (summary.termination_type == ceres::FAILURE)
        out.status = Status::error(
            StatusCode::NotConverged,
            makeMessage(MessageCode::CalLmFailed, {MessageArg::str("reason", summary.message)}));
    else if (summary.termination_type == ceres::NO_CONVERGENCE)
        out.status = Status::error(StatusCode::NotConverged,
                                   makeMessage(MessageCode::CalLmIterationLimit,
                                               {MessageArg::count("max", o.lm.max_iterations)}));
    return out;
}

Evaluation evaluate(LsProblem& ls, RFactor* jacobian) {
    Evaluation ev;
    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks = ls.blocks;
    eo.apply_loss_function = false;
    double cost = 0.0;
    ceres::CRSMatrix J;
    ls.problem.Evaluate(eo, &cost, &ev.values, nullptr, jacobian ? &J : nullptr);
    ev.ssr = 2.0 * cost;
    ev.residuals = static_cast<long>(ev.values.size());
    if (jacobian) jacobian->addCrs(J);
    return ev;
}

}  // namespace tensorcal::detail
