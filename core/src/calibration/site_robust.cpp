// SPDX-License-Identifier: GPL-3.0-or-later
// The site fit with the robust loss and held-out validation (site_problem.h): the residual is
// linear, so the robust M-estimate is the reweighted closed form, as for the plain components
// fit (robust.h), and each validation fold is one more weighted closed form.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "calibration/objectives.h"
#include "calibration/robust.h"
#include "calibration/site_problem.h"
#include "calibration/validation.h"

namespace tensorcal::detail {

SiteRobust robustSiteRefit(const SiteProblem& prob, RobustLoss loss, Eigen::VectorXd* x) {
    const auto t0 = std::chrono::steady_clock::now();
    SiteRobust out;
    out.stage.stage = "robust-refit";
    const std::size_t n = prob.data.base.measured_nT.size();
    std::vector<double> e2[kSitePairs];
    double sigma_pair[kSitePairs] = {0.0, 0.0};
    auto measure = [&] {
        prob.residual2(*x, e2);
        for (int p = 0; p < kSitePairs; ++p) sigma_pair[p] = madScale(e2[p], 3);
    };
    auto reweight = [&] {
        for (int p = 0; p < kSitePairs; ++p) {
            const double a = lossScale(loss, sigma_pair[p], 3);
            out.weights.w[p].resize(n);
            for (std::size_t i = 0; i < n; ++i)
                out.weights.w[p][i] = robustWeight(loss, e2[p][i], a);
        }
    };
    auto cost = [&] {  // the robust cost at the current scale
        double c = 0.0;
        for (int p = 0; p < kSitePairs; ++p) c += robustCost(loss, e2[p], sigma_pair[p], 3);
        return c;
    };
    measure();
    out.stage.initial_cost = cost();
    double step = 0.0;
    int it = 0;
    const int max_iterations = 100;
    for (; it < max_iterations; ++it) {
        reweight();
        // The normal equations alone per iteration; the polish once, at the end.
        Eigen::MatrixXd N;
        Eigen::VectorXd v;
        double yy = 0.0;
        prob.normal(out.weights, &N, &v, &yy);
        const Eigen::VectorXd next = SiteNormalSolver(N).solve(v);
        step = (next - *x).cwiseAbs().maxCoeff();
        *x = next;
        measure();
        if (step < 1e-6) break;
    }
    *x = solveSite(prob, out.weights);  // the polish, once, at the final weights
    measure();
    out.stage.iterations = std::min(it + 1, max_iterations);
    out.stage.evaluations = out.stage.iterations;
    out.stage.converged = step < 1e-6;
    out.stage.final_cost = cost();
    reweight();  // the weights at the solution
    out.sigma = std::sqrt(0.5 * (sigma_pair[0] * sigma_pair[0] + sigma_pair[1] * sigma_pair[1]));
    std::vector<char> flagged(n, 0);
    for (int p = 0; p < kSitePairs; ++p)
        for (int i : outlierSamples(e2[p], sigma_pair[p], 3)) flagged[std::size_t(i)] = 1;
    for (std::size_t i = 0; i < n; ++i)
        if (flagged[i]) out.outliers.push_back(int(i));
    std::ostringstream msg;
    msg << toString(loss) << " loss scaled by the MAD noise (" << sigma_pair[0] << ", "
        << sigma_pair[1] << " nT/m per component), reweighted closed form with the site terms; "
        << "last step " << step << " (scaled nT)"
        << (out.stage.converged ? "" : ": iteration limit");
    out.stage.message = msg.str();
    out.stage.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

ValidationSummary validateSite(const SiteProblem& prob, const SiteWeights& w,
                               const Eigen::VectorXd& x, const std::vector<int>& outliers, int K) {
    const CalibrationData& data = prob.data.base;
    const FoldPlan plan = attitudeFolds(data, 0, K);
    const std::size_t n = data.measured_nT.size();
    std::vector<double> e2[kSitePairs];
    prob.residual2(x, e2);
    std::vector<double> in_e2(n);
    for (std::size_t i = 0; i < n; ++i) in_e2[i] = e2[0][i] + e2[1][i];
    std::vector<double> held_ct(n, 0.0);
    // The columns of the residual tensor: ctOf takes the x column, then the y column.
    const int x_pair = prob.pairs[0].axis == 0 ? 0 : 1;
    // Each fold's own normal equations (one pass over the samples in all): a fold's fit is
    // the whole problem's minus its own, solved without a polish (prediction needs no more).
    Eigen::MatrixXd N_all;
    Eigen::VectorXd v_all;
    double yy = 0.0;
    prob.normal(w, &N_all, &v_all, &yy);
    const FoldFit fit = [&](const std::vector<char>& train, std::vector<double>& out) {
        SiteWeights held;
        for (int p = 0; p < kSitePairs; ++p) {
            held.w[p].resize(n);
            for (std::size_t i = 0; i < n; ++i) held.w[p][i] = train[i] ? 0.0 : w.at(p, i);
        }
        Eigen::MatrixXd N_f;
        Eigen::VectorXd v_f;
        prob.normal(held, &N_f, &v_f, &yy);
        const Eigen::VectorXd xf = SiteNormalSolver(N_all - N_f).solve(v_all - v_f);
        if (!xf.allFinite()) return false;
        for (std::size_t i = 0; i < n; ++i) {
            if (train[i]) continue;
            const Eigen::Vector3d gx = prob.residual(xf, i, x_pair);
            const Eigen::Vector3d gy = prob.residual(xf, i, 1 - x_pair);
            out[i] = gx.squaredNorm() + gy.squaredNorm();
            held_ct[i] = ctOf(gx.data(), gy.data());
        }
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
