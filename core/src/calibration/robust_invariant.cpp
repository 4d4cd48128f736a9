// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/robust_invariant.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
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

constexpr int kIrlsIterations = 100;
constexpr double kIrlsStep = 1e-6;  // scaled parameters (nT at the field), as the components'

// One weighted Gauss-Newton step of the entries residual, exact since it is linear in x.
bool entriesStep(const PaperData& d, const std::vector<double>& w, double* x, double* step) {
    long rows = 0;
    const Eigen::MatrixXd G = paperLinearGram(d, true, x, &rows, &w);
    constexpr int p = kPaperParams;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(G.topLeftCorner(p, p));
    Eigen::VectorXd dx = -ldlt.solve(G.col(p).head(p));
    if (ldlt.info() != Eigen::Success || !dx.allFinite())
        dx = -G.topLeftCorner(p, p).completeOrthogonalDecomposition().solve(G.col(p).head(p));
    if (!dx.allFinite()) return false;
    for (int k = 0; k < p; ++k) x[k] += dx(k);
    *step = dx.cwiseAbs().maxCoeff();
    return true;
}

// The 75 % of samples with the smallest e2 at x, then a fit to them: four concentration steps
// of least trimmed squares, so one wild reading cannot set the scale (robust.cpp does the
// same for the components).
void trimmedEntriesStart(const PaperData& d, double* x, const std::vector<double>& sane) {
    const std::size_t n = d.samples.size();
    if (n < 4 * kSensorParams) return;
    if (std::find(sane.begin(), sane.end(), 0.0) == sane.end()) {  // clean: nothing to trim
        const std::vector<double> e2 = sampleE2(d, Objective::CT, false, x);
        const std::vector<double>* bw = d.weight.empty() ? nullptr : &d.weight;
        if (outlierSamples(e2, flooredScale(madScale(e2, 6, bw), d.noise_floor_nT_m), 6).empty())
            return;
    }
    double step = 0.0;
    if (!entriesStep(d, sane, x, &step)) return;
    std::vector<double> w(n), sorted;
    for (int k = 0; k < 4; ++k) {
        const std::vector<double> e2 = sampleE2(d, Objective::CT, false, x);
        sorted = e2;
        const auto keep = sorted.begin() + long(0.75 * double(n));
        std::nth_element(sorted.begin(), keep, sorted.end());
        for (std::size_t i = 0; i < n; ++i) w[i] = e2[i] <= *keep ? sane[i] : 0.0;
        if (!entriesStep(d, w, x, &step)) return;
    }
}

// c = 0: C_T^2 is the sum of squared tensor entries, linear in P and Q, so each reweighted
// fit is one weighted solve on the structured Gram (objectives.h), O(n) per iteration: the
// same rho(C_T^2) minimum as a Ceres problem with one residual block per sample, at a small
// fraction of its cost. The MAD scale is re-estimated at every iteration.
InvariantRefit entriesIrls(const PaperData& d, double* x, const CalibrationOptions& o,
                           ProgressSink& sink) {
    const auto t0 = std::chrono::steady_clock::now();
    InvariantRefit out;
    constexpr int p = 6;
    const std::vector<double> sane = plausibleReadings(d);
    const std::vector<double>* bw = d.weight.empty() ? nullptr : &d.weight;  // balance
    trimmedEntriesStart(d, x, sane);
    std::vector<double> e2 = sampleE2(d, Objective::CT, false, x), w(e2.size());
    double step = 0.0, a = 0.0;
    int it = 0;
    for (; it < kIrlsIterations; ++it) {
        out.sigma = flooredScale(madScale(e2, p, bw), d.noise_floor_nT_m);
        a = lossScale(o.loss, out.sigma, p);
        for (std::size_t i = 0; i < e2.size(); ++i) w[i] = robustWeight(o.loss, e2[i], a) * sane[i];
        if (it == 0) out.stage.initial_cost = robustCost(o.loss, e2, out.sigma, p, bw);
        if (sink.stopped() || !entriesStep(d, w, x, &step)) break;
        e2 = sampleE2(d, Objective::CT, false, x);
        if (!sink.report("robust-refit", it + 1, kIrlsIterations,
                         0.5 * std::accumulate(e2.begin(), e2.end(), 0.0),
                         double(it + 1) / kIrlsIterations))
            break;
        if (step < kIrlsStep) break;
    }
    if (sink.stopped()) {
        out.status = Status::error(StatusCode::Cancelled, makeMessage(MessageCode::CalCancelled));
        return out;
    }
    out.sigma = flooredScale(madScale(e2, p, bw), d.noise_floor_nT_m);
    a = lossScale(o.loss, out.sigma, p);
    out.fit_weights.resize(e2.size());
    for (std::size_t i = 0; i < e2.size(); ++i)
        out.fit_weights[i] = robustWeight(o.loss, e2[i], a) * sane[i];
    out.weights = out.fit_weights;
    for (std::size_t i = 0; bw && i < e2.size(); ++i) out.weights[i] *= (*bw)[i];
    out.outliers = outlierSamples(e2, out.sigma, p);
    for (std::size_t i = 0; i < e2.size(); ++i)  // implausible readings are outliers too
        if (sane[i] == 0.0 && !std::binary_search(out.outliers.begin(), out.outliers.end(), int(i)))
            out.outliers.insert(std::lower_bound(out.outliers.begin(), out.outliers.end(), int(i)),
                                int(i));
    out.stage.stage = "robust-refit";
    out.stage.iterations = std::min(it + 1, kIrlsIterations);
    out.stage.evaluations = out.stage.iterations;
    out.stage.converged = step < kIrlsStep;
    out.stage.final_cost = robustCost(o.loss, e2, out.sigma, p, bw);
    out.stage.stop = out.stage.converged ? makeMessage(MessageCode::CalStopWeightsSettled,
                                                       {MessageArg::num("tolerance", kIrlsStep)})
                                         : makeMessage(MessageCode::CalStopIterationLimit,
                                                       {MessageArg::count("max", kIrlsIterations)});
    if (!out.stage.converged)
        out.status = Status::error(StatusCode::NotConverged,
                                   makeMessage(MessageCode::CalLmIterationLimit,
                                               {MessageArg::count("max", kIrlsIterations)}));
    std::ostringstream msg;
    msg << toString(o.loss) << " loss on ct per sample, scale " << a
        << " (MAD, re-estimated each iteration, from a trimmed start), reweighted closed form of "
           "the tensor entries; last step "
        << step << " (scaled nT)";
    out.stage.message = msg.str();
    out.stage.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace

InvariantRefit robustInvariantRefit(const PaperData& d, Objective objective, bool with_c, double* x,
                                    const CalibrationOptions& o, ProgressSink& sink) {
    if (ctSquares(objective, with_c) && o.uniform_field) return entriesIrls(d, x, o, sink);
    InvariantRefit out;
    const int np = kPaperParams + (with_c ? 1 : 0);
    const int p = ctSquares(objective, with_c) ? 6 : 1;
    double a = 0.0;
    int runs = 0;
    double seconds = 0.0;
    for (int run = 0; run < kRuns; ++run) {
        const double next = lossScale(
            o.loss,
            flooredScale(madScale(sampleE2(d, objective, with_c, x), p), d.noise_floor_nT_m), p);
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
    out.sigma = flooredScale(madScale(e2, p), d.noise_floor_nT_m);
    const double scale = lossScale(o.loss, out.sigma, p);
    out.weights.resize(e2.size());
    for (std::size_t i = 0; i < e2.size(); ++i) out.weights[i] = robustWeight(o.loss, e2[i], scale);
    out.fit_weights = out.weights;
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
