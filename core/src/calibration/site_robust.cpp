// SPDX-License-Identifier: GPL-3.0-or-later
// The site fit with the robust loss and held-out validation (site_problem.h): the residual is
// linear, so the robust M-estimate is the reweighted closed form, as for the plain components
// fit (robust.h), and each validation fold is one more weighted closed form.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "calibration/objectives.h"
#include "calibration/robust.h"
#include "calibration/site_problem.h"
#include "calibration/validation.h"

namespace tensorcal::detail {
namespace {
constexpr std::size_t kMadSamples = 20000;
}  // namespace

SiteRobust robustSiteRefit(const SiteProblem& prob, RobustLoss loss, Eigen::VectorXd* x,
                           const FoldPlan* plan) {
    const auto t0 = std::chrono::steady_clock::now();
    SiteRobust out;
    out.stage.stage = "robust-refit";
    const std::size_t n = prob.data.base.measured_nT.size();
    // The MAD scale from at most ~20 000 evenly spaced samples (all of them below 40 000): the
    // median's relative error is then ~1 %, and a long log costs one cheap pass per scale.
    const std::size_t stride = std::max<std::size_t>(1, n / kMadSamples);
    std::vector<double>* e2 = out.e2;
    double sigma_pair[kSitePairs] = {0.0, 0.0}, a[kSitePairs] = {0.0, 0.0};
    auto scale = [&] {  // at x; below kMadSamples * 2 samples it also leaves e2 at x
        std::vector<double> sub[kSitePairs];
        prob.residual2(*x, stride > 1 ? sub : e2, stride);
        for (int p = 0; p < kSitePairs; ++p) {
            sigma_pair[p] = madScale(stride > 1 ? sub[p] : e2[p], 3);
            a[p] = lossScale(loss, sigma_pair[p], 3);
        }
    };
    const SiteProblem::WeighFn weigh = [&](int p, std::size_t, const double* e, double* w,
                                           Eigen::Index rows) {
        for (Eigen::Index r = 0; r < rows; ++r) w[r] = robustWeight(loss, e[r], a[p]);
    };
    auto cost = [&] {  // the robust cost at the current scale
        double c = 0.0;
        for (int p = 0; p < kSitePairs; ++p) c += robustCost(loss, e2[p], sigma_pair[p], 3);
        return c;
    };
    scale();
    // Each iteration is one pass at x: the residuals, the weights they give, the weighted
    // normal equations and J^T W r; the step N^-1 J^T W r from the exact residuals is the
    // reweighted closed form's, and the last one is the polish.
    // The steps N^-1 J^T W r come from the exact residuals at the current weights, so the
    // fixed point is the reweighted closed form's whatever N is: N is that of the latest
    // Gram pass, refreshed only when the steps stop shrinking fast (the weights moved), and
    // an iteration in between is a residual-and-gradient pass at a third of the cost.
    double step = 0.0, last_step = INFINITY;
    int it = 0, gram_passes = 0;
    const int max_iterations = 100;
    std::optional<SiteNormalSolver> solver;
    Eigen::MatrixXd N;
    Eigen::VectorXd v, g;
    double yy = 0.0;
    std::vector<SiteGram> gram(1);
    bool refresh = true;
    for (; it < max_iterations; ++it) {
        prob.pass(*x, weigh, e2, refresh ? &gram : nullptr, nullptr, &g, nullptr);
        if (it == 0) {
            out.stage.initial_cost = cost();
            for (int p = 0; p < kSitePairs; ++p)
                for (double e : e2[p]) out.initial_ls_cost += 0.5 * e;
        }
        if (refresh) {
            prob.assemble(gram.front(), &N, &v, &yy);
            solver.emplace(N);
            ++gram_passes;
        }
        const Eigen::VectorXd delta = solver->solve(g);
        step = delta.cwiseAbs().maxCoeff();
        *x += delta;
        if (!(step >= 1e-6)) break;  // NaN ends it too
        refresh = !(step < 0.1 * last_step);
        last_step = step;
        scale();
    }
    // At the solution: its scale, then in one pass its residuals, weights and Grams (per fold
    // for the validation; their sum is the covariance's).
    scale();
    const bool folds = plan && plan->folds >= 2;
    out.grams.resize(folds ? std::size_t(plan->folds) : 1);
    prob.pass(*x, weigh, e2, &out.grams, folds ? &plan->fold : nullptr, nullptr, nullptr);
    out.stage.iterations = std::min(it + 1, max_iterations);
    out.stage.evaluations = out.stage.iterations;
    out.stage.converged = step < 1e-6;
    out.stage.final_cost = cost();
    out.weighted_cost = 0.0;
    for (int p = 0; p < kSitePairs; ++p) {
        out.weights.w[p].resize(n);
        weigh(p, 0, e2[p].data(), out.weights.w[p].data(), Eigen::Index(n));
        for (std::size_t i = 0; i < n; ++i)
            out.weighted_cost += 0.5 * out.weights.w[p][i] * e2[p][i];
    }
    out.sigma = std::sqrt(0.5 * (sigma_pair[0] * sigma_pair[0] + sigma_pair[1] * sigma_pair[1]));
    std::vector<char> flagged(n, 0);
    for (int p = 0; p < kSitePairs; ++p)
        for (int i : outlierSamples(e2[p], sigma_pair[p], 3)) flagged[std::size_t(i)] = 1;
    for (std::size_t i = 0; i < n; ++i)
        if (flagged[i]) out.outliers.push_back(int(i));
    std::ostringstream msg;
    msg << toString(loss) << " loss scaled by the MAD noise (" << sigma_pair[0] << ", "
        << sigma_pair[1] << " nT/m per component), reweighted closed form with the site terms; "
        << "normal matrices: " << gram_passes << " for " << std::min(it + 1, max_iterations)
        << " steps; last step " << step << " (scaled nT)"
        << (out.stage.converged ? "" : ": iteration limit");
    out.stage.message = msg.str();
    out.stage.stop = out.stage.converged ? makeMessage(MessageCode::CalStopWeightsSettled,
                                                       {MessageArg::num("tolerance", 1e-6)})
                                         : makeMessage(MessageCode::CalStopIterationLimit,
                                                       {MessageArg::count("max", max_iterations)});
    out.stage.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

ValidationSummary validateSite(const SiteProblem& prob, const FoldPlan& plan,
                               const std::vector<SiteGram>& fold_grams,
                               const std::vector<double> e2[kSitePairs],
                               const std::vector<int>& outliers) {
    const CalibrationData& data = prob.data.base;
    const std::size_t n = data.measured_nT.size();
    if (plan.folds < 2 || fold_grams.size() != std::size_t(plan.folds)) return {};
    std::vector<double> in_e2(n);
    for (std::size_t i = 0; i < n; ++i) in_e2[i] = e2[0][i] + e2[1][i];
    // Each fold's fit from the others' Grams, without a polish (prediction needs no more).
    const auto folds = std::size_t(plan.folds);
    // Per pair, the folds' residual coefficients side by side: one product per block.
    Eigen::MatrixXd X[kSitePairs];
    for (auto& Xp : X) Xp.resize(prob.unknowns.width(), 3 * Eigen::Index(folds));
    std::vector<char> solved(folds, 0);
    for (std::size_t f = 0; f < folds; ++f) {
        const SiteGram train = sumGrams(fold_grams, int(f));
        Eigen::MatrixXd N;
        Eigen::VectorXd v;
        double yy = 0.0;
        prob.assemble(train, &N, &v, &yy);
        const Eigen::VectorXd xf = SiteNormalSolver(N).solve(v);
        solved[f] = xf.allFinite();
        for (int p = 0; p < kSitePairs; ++p)
            X[p].middleCols(3 * Eigen::Index(f), 3) = prob.coefficients(xf, p);
    }
    // Every sample predicted by its own fold's fit, in one pass per pair.
    const int x_pair = prob.pairs[0].axis == 0 ? 0 : 1;  // ctOf takes the x column first
    std::vector<double> held_e2(n, 0.0), held_ct(n, 0.0);
    std::vector<Eigen::Vector3d> col_x(n);
    for (int q = 0; q < kSitePairs; ++q) {
        const int p = q == 0 ? x_pair : 1 - x_pair;
        Eigen::MatrixXd R;
        prob.forEachBlock(p, [&](std::size_t first, const Eigen::Ref<const Eigen::MatrixXd>& F) {
            R.noalias() = F * X[p];
            for (Eigen::Index r = 0; r < F.rows(); ++r) {
                const std::size_t i = first + std::size_t(r);
                const Eigen::Index c = 3 * Eigen::Index(plan.fold[i]);
                const Eigen::Vector3d g(R(r, c), R(r, c + 1), R(r, c + 2));
                held_e2[i] += g.squaredNorm();
                if (q == 0)
                    col_x[i] = g;
                else
                    held_ct[i] = ctOf(col_x[i].data(), g.data());
            }
        });
    }
    const FoldFit fit = [&](const std::vector<char>& train, std::vector<double>& out) {
        const auto held = std::find(train.begin(), train.end(), 0);
        if (held == train.end()) return true;
        if (!solved[std::size_t(plan.fold[std::size_t(held - train.begin())])]) return false;
        for (std::size_t i = 0; i < n; ++i)
            if (!train[i]) out[i] = held_e2[i];
        return true;
    };
    ValidationSummary v = kFold(plan, in_e2, 6, outliers, fit);
    if (v.folds < 2) return v;
    v.method = "k-fold by attitude cell (" + std::to_string(plan.cells) +
               " cells of sensor 1's field direction), weighted closed form with the site "
               "terms per fold";
    v.unit = "nT/m";
    v.quantity = "C_T";
    v.quantity_unit = "nT/m";
    std::vector<char> skip(n, 0);
    for (int i : outliers)
        if (i >= 0 && std::size_t(i) < n) skip[std::size_t(i)] = 1;
    double ct2 = 0.0;
    long count = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (!skip[i]) ct2 += held_ct[i] * held_ct[i], ++count;
    v.held_out_quantity_rms = count ? std::sqrt(ct2 / double(count)) : 0.0;
    v.noise_floor = paperNoiseFloor(data, 1.0 / prob.pairs[x_pair].distance_m,
                                    1.0 / prob.pairs[1 - x_pair].distance_m, v.in_sample_rms);
    return v;
}

}  // namespace tensorcal::detail
