// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/robust_invariant.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tensorcal::detail {
namespace {

constexpr int kRuns = 5;

bool ctSquares(Objective obj, bool with_c) {
    return obj == Objective::CT && !with_c;
}

class InvariantLossProblem : public LsProblem {
  public:
    InvariantLossProblem(const PaperData& d, Objective obj, bool with_c, ceres::LossFunction* loss,
                         const double* x0)
        : LsProblem(options()) {
        const int p = kPaperParams + (with_c ? 1 : 0);
        std::copy(x0, x0 + p, x);
        blocks = {x, x + kSensorParams};
        sizes = {kSensorParams, kSensorParams};
        if (with_c) blocks.push_back(x + kPaperParams), sizes.push_back(1);
        const int n = int(d.samples.size());
        for (int i = 0; i < n; ++i) {
            if (ctSquares(obj, with_c)) {
                problem.AddResidualBlock(
                    new ceres::AutoDiffCostFunction<CtSquaresChunkCost, 7, kSensorParams,
                                                    kSensorParams>(
                        new CtSquaresChunkCost{&d, i, i + 1}),
                    loss, blocks[0], blocks[1]);
            } else if (with_c) {
                problem.AddResidualBlock(
                    new ceres::AutoDiffCostFunction<InvariantChunkCost, 1, kSensorParams,
                                                    kSensorParams, 1>(
                        new InvariantChunkCost{&d, i, i + 1, obj}),
                    loss, blocks[0], blocks[1], blocks[2]);
            } else {
                problem.AddResidualBlock(
                    new ceres::AutoDiffCostFunction<InvariantChunkCost, 1, kSensorParams,
                                                    kSensorParams>(
                        new InvariantChunkCost{&d, i, i + 1, obj}),
                    loss, blocks[0], blocks[1]);
            }
        }
    }
    double x[kPaperParams + 1] = {};

  private:
    static ceres::Problem::Options options() {
        ceres::Problem::Options po;
        po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
        return po;
    }
};

std::vector<double> sampleE2(const PaperData& d, Objective obj, bool with_c, const double* x) {
    std::vector<double> e2(d.samples.size());
    const double c = with_c ? x[kPaperParams] : 0.0;
    for (std::size_t i = 0; i < e2.size(); ++i) {
        const double e = invariantResidual(d, d.samples[i], obj, x, x + kSensorParams, c);
        e2[i] = e * e;
    }
    return e2;
}

}  // namespace

InvariantRefit robustInvariantRefit(const PaperData& d, Objective objective, bool with_c, double* x,
                                    const CalibrationOptions& o, ProgressSink& sink) {
    InvariantRefit out;
    const int np = kPaperParams + (with_c ? 1 : 0);
    const int p = ctSquares(objective, with_c) ? 6 : 1;
    double a = 0.0;
    int runs = 0;
    double seconds = 0.0;
    for (int run = 0; run < kRuns; ++run) {
        const double next = lossScale(o.loss, madScale(sampleE2(d, objective, with_c, x), p), p);
        if (run > 0 && std::abs(next - a) <= 0.05 * a) break;
        a = next;
        const std::unique_ptr<ceres::LossFunction> loss = makeLoss(o.loss, a);
        InvariantLossProblem prob(d, objective, with_c, loss.get(), x);
        const LmOutcome lm = runLm(prob, o, sink);
        seconds += lm.stage.seconds;
        out.status = lm.status;
        if (run == 0) out.stage.initial_cost = lm.stage.initial_cost;
        out.stage.iterations += lm.stage.iterations;
        out.stage.evaluations += lm.stage.evaluations;
        out.stage.final_cost = lm.stage.final_cost;
        out.stage.converged = lm.stage.converged;
        out.stage.message = lm.stage.message;
        out.stage.stop = lm.stage.stop;
        ++runs;
        if (lm.status.code == StatusCode::Cancelled || lm.status.code == StatusCode::BadInput)
            return out;
        std::copy(prob.x, prob.x + np, x);
    }
    const std::vector<double> e2 = sampleE2(d, objective, with_c, x);
    out.sigma = madScale(e2, p);
    const double scale = lossScale(o.loss, out.sigma, p);
    out.weights.resize(e2.size());
    for (std::size_t i = 0; i < e2.size(); ++i) out.weights[i] = robustWeight(o.loss, e2[i], scale);
    out.outliers = outlierSamples(e2, out.sigma, p);
    out.stage.stage = "robust-refit";
    out.stage.seconds = seconds;
    std::ostringstream msg;
    msg << toString(o.loss) << " loss on " << toString(objective) << " per sample, scale " << a
        << " (MAD, " << runs << " run" << (runs > 1 ? "s" : "") << "); " << out.stage.message;
    out.stage.message = msg.str();
    return out;
}

}  // namespace tensorcal::detail
