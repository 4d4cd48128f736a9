// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The site fit's linear least-squares problem (site_gradient.h), shared by the closed form,
// its robust refit and its held-out validation. Each residual row (pair p, tensor row k)
// touches one block of m sensor unknowns, whose design u = (B/Fs, 1, [dT], [B/Fs dT]) is the
// same for the three rows of a pair, and the 5 gradient unknowns. Optional weights per sample
// and pair (robust loss, folds) scale the three rows of that pair.
//
// Speed (100 000 samples, bench_site_gradient): every pass over the samples works on blocks
// of a pair's features f = (u/L [m], h_0, h_1, h_2 [5 each, with the gradient], y_0..y_2),
// h_k the gradient unknowns' row k and y = d/L the measured tensor column. The Gram F^T W F of
// a block is one matrix product and holds every block of the normal equations (u u^T, u h_k^T,
// h_k h_k^T, u y_k, h_k y_k, y^T y); the residuals of a block are F times one small matrix.
#include <Eigen/Eigenvalues>
#include <functional>
#include <vector>

#include "calibration/validation.h"
#include "tensorcal/site_gradient.h"

namespace tensorcal::detail {

constexpr int kSiteGradient = 5;  // G_lab: xx, yy, xy, xz, yz (zz = -xx - yy)
constexpr int kSitePairs = 2;

struct SiteUnknowns {
    bool offset = false, scale = false, gradient = false;
    int m() const { return 4 + (offset ? 1 : 0) + (scale ? 3 : 0); }  // per (pair, row) block
    int gBase() const { return kSitePairs * 3 * m(); }
    int count() const { return gBase() + (gradient ? kSiteGradient : 0); }
    // Feature columns of one pair (see above).
    int hCol(int k) const { return m() + kSiteGradient * k; }
    int yCol(int k) const { return m() + (gradient ? 3 * kSiteGradient : 0) + k; }
    int width() const { return yCol(3); }
};

// Per-sample weights of the two pairs; empty = all 1.
struct SiteWeights {
    std::vector<double> w[kSitePairs];
    bool empty() const { return w[0].empty(); }
    double at(int p, std::size_t i) const { return empty() ? 1.0 : w[p][i]; }
};

// The basis of symmetric traceless matrices the 5 gradient unknowns weigh.
Eigen::Matrix3d siteGradientBasis(int j);

// The weighted Gram of each pair's features, F^T W F (lower triangle filled).
struct SiteGram {
    Eigen::MatrixXd G[kSitePairs];
    SiteGram& operator+=(const SiteGram& o);
};
// The sum of the Grams, leaving out the one at `except` (a fold's training Gram).
SiteGram sumGrams(const std::vector<SiteGram>& grams, int except = -1);

struct SiteProblem {
    const SiteData& data;
    SiteUnknowns unknowns;
    double inv_scale = 1.0 / 55000.0;
    double ref_C = 0.0;
    GradientPair pairs[kSitePairs];

    // Design of pair p at sample i (size m), and the pair's measured difference d (nT).
    void design(std::size_t i, int p, double* u, Eigen::Vector3d* d) const;
    // Visits every stride-th sample of pair p in blocks: fn(first, F), row r of F being
    // sample first + r * stride.
    using BlockFn =
        std::function<void(std::size_t first, const Eigen::Ref<const Eigen::MatrixXd>& F)>;
    void forEachBlock(int p, const BlockFn& fn, std::size_t stride = 1) const;
    // One pass at x over every stride-th sample: the squared residual norm of each sample and
    // pair (e2, indexed by sample / stride), then, when weigh is given (stride 1), it fills
    // the rows' weights from them (weigh(p, first, e2 of the rows, w, rows)) and the pass
    // accumulates the weighted Grams (one per fold of `fold`, or one; grams is resized by the
    // caller), J^T W r (g) and 0.5 r^T W r (cost) at x. Null outputs are skipped.
    using WeighFn = std::function<void(int p, std::size_t first, const double* e2, double* w,
                                       Eigen::Index rows)>;
    void pass(const Eigen::VectorXd& x, const WeighFn& weigh, std::vector<double>* e2,
              std::vector<SiteGram>* grams, const std::vector<int>* fold, Eigen::VectorXd* g,
              double* cost, std::size_t stride = 1) const;
    // The weighted Grams; with a fold plan (fold per sample, in [0, folds)) one Gram per fold,
    // all from one pass over the samples.
    std::vector<SiteGram> grams(const SiteWeights& w, const std::vector<int>* fold = nullptr,
                                int folds = 1) const;
    // Normal equations N x = v and y^T W y from a Gram.
    void assemble(const SiteGram& g, Eigen::MatrixXd* N, Eigen::VectorXd* v, double* yy) const;
    // Normal equations N x = v of the (weighted) problem, and y^T W y.
    void normal(const SiteWeights& w, Eigen::MatrixXd* N, Eigen::VectorXd* v, double* yy) const;
    // The residual of pair p's features at x: F * coefficients(x, p), one column per row k.
    Eigen::MatrixXd coefficients(const Eigen::VectorXd& x, int p) const;
    // J^T W r and 0.5 r^T W r at x, from the residuals themselves (full precision).
    double gradient(const SiteWeights& w, const Eigen::VectorXd& x, Eigen::VectorXd* g) const;
    // Residual tensor column of pair p at sample i (nT/m): measured minus modelled.
    Eigen::Vector3d residual(const Eigen::VectorXd& x, std::size_t i, int p) const;
    // Squared norm of each pair's residual per sample (p = 3 components), unweighted; with a
    // stride, of every stride-th sample only.
    void residual2(const Eigen::VectorXd& x, std::vector<double> e2[kSitePairs],
                   std::size_t stride = 1) const;
};

// Pseudo-inverse solve on the equilibrated normal equations; also the matrix square root
// rows (for the covariance analysis shared with the other pipelines).
struct SiteNormalSolver {
    Eigen::VectorXd D;  // column scaling
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
    double floor = 0.0;

    explicit SiteNormalSolver(const Eigen::MatrixXd& N);
    Eigen::VectorXd solve(const Eigen::VectorXd& v) const;
    Eigen::MatrixXd root() const;  // rows S with S^T S = N
};

// Closed form then, with polish, one Gauss-Newton step from the exact residuals (the residual
// is linear: the step only removes the normal equations' rounding). cost0/cost1: before and
// after it (polish only); normal: the normal matrix at w (for the covariance); yy: y^T W y.
// With a fold plan (>= 2 folds), fold_grams gets the folds' Grams of the same pass.
Eigen::VectorXd solveSite(const SiteProblem& prob, const SiteWeights& w, double* cost0 = nullptr,
                          double* cost1 = nullptr, Eigen::MatrixXd* normal = nullptr,
                          double* yy = nullptr, bool polish = true, const FoldPlan* plan = nullptr,
                          std::vector<SiteGram>* fold_grams = nullptr);

// Robust refit (IRLS with the loss's weights, MAD scale per pair, as robust.h does for the
// plain components fit) from x, which it updates. With a fold plan (>= 2 folds), grams holds
// the folds' Grams at the final weights, else the one Gram of the whole problem.
struct SiteRobust {
    SiteWeights weights;                 // at the solution
    std::vector<double> e2[kSitePairs];  // squared residuals at the solution
    double weighted_cost = 0.0;          // 0.5 r^T W r at the solution
    double initial_ls_cost = 0.0;        // 0.5 r^T r at the starting point
    std::vector<SiteGram> grams;         // at the final weights (see above)
    double sigma = 0.0;                  // MAD scale of the tensor components, nT/m (pairs pooled)
    std::vector<int> outliers;
    StageSummary stage;
};
SiteRobust robustSiteRefit(const SiteProblem& prob, RobustLoss loss, Eigen::VectorXd* x,
                           const FoldPlan* plan = nullptr);

// K-fold validation by attitude cell: each fold refit with the final weights, its samples
// left out, and predicted with their own attitude and temperature. fold_grams: the Grams of
// prob.grams(w, &plan.fold, plan.folds) (a fold's training Gram is the sum of the others');
// e2: the squared residuals of the whole fit per pair.
ValidationSummary validateSite(const SiteProblem& prob, const FoldPlan& plan,
                               const std::vector<SiteGram>& fold_grams,
                               const std::vector<double> e2[kSitePairs],
                               const std::vector<int>& outliers);

}  // namespace tensorcal::detail
