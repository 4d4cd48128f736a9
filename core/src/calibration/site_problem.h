// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The site fit's linear least-squares problem (site_gradient.h), shared by the closed form,
// its robust refit and its held-out validation. Each residual row (pair p, tensor row k)
// touches one block of m sensor unknowns, whose design u = (B/Fs, 1, [dT], [B/Fs dT]) is the
// same for the three rows of a pair, and the 5 gradient unknowns: the normal equations are
// assembled from those small blocks (~500 flops per sample). Optional weights per sample and
// pair (robust loss, folds) scale the three rows of that pair.
#include <Eigen/Eigenvalues>
#include <vector>

#include "tensorcal/site_gradient.h"

namespace tensorcal::detail {

constexpr int kSiteGradient = 5;  // G_lab: xx, yy, xy, xz, yz (zz = -xx - yy)
constexpr int kSitePairs = 2;

struct SiteUnknowns {
    bool offset = false, scale = false, gradient = false;
    int m() const { return 4 + (offset ? 1 : 0) + (scale ? 3 : 0); }  // per (pair, row) block
    int gBase() const { return kSitePairs * 3 * m(); }
    int count() const { return gBase() + (gradient ? kSiteGradient : 0); }
};

// Per-sample weights of the two pairs; empty = all 1.
struct SiteWeights {
    std::vector<double> w[kSitePairs];
    bool empty() const { return w[0].empty(); }
    double at(int p, std::size_t i) const { return empty() ? 1.0 : w[p][i]; }
};

// The basis of symmetric traceless matrices the 5 gradient unknowns weigh.
Eigen::Matrix3d siteGradientBasis(int j);

struct SiteProblem {
    const SiteData& data;
    SiteUnknowns unknowns;
    double inv_scale = 1.0 / 55000.0;
    double ref_C = 0.0;
    GradientPair pairs[kSitePairs];

    // Design of pair p at sample i (size m), and the pair's measured difference d (nT).
    void design(std::size_t i, int p, double* u, Eigen::Vector3d* d) const;
    // Normal equations N x = v of the (weighted) problem, and y^T W y.
    void normal(const SiteWeights& w, Eigen::MatrixXd* N, Eigen::VectorXd* v, double* yy) const;
    // J^T W r and 0.5 r^T W r at x, from the residuals themselves (full precision).
    double gradient(const SiteWeights& w, const Eigen::VectorXd& x, Eigen::VectorXd* g) const;
    // Residual tensor column of pair p at sample i (nT/m): measured minus modelled.
    Eigen::Vector3d residual(const Eigen::VectorXd& x, std::size_t i, int p) const;
    // Squared norm of each pair's residual per sample (p = 3 components), unweighted.
    void residual2(const Eigen::VectorXd& x, std::vector<double> e2[kSitePairs]) const;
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

// Closed form then one Gauss-Newton step from the exact residuals (the residual is linear:
// the step only removes the normal equations' rounding). cost0/cost1: before and after it;
// normal: the normal matrix at w (for the covariance and the folds).
Eigen::VectorXd solveSite(const SiteProblem& prob, const SiteWeights& w, double* cost0 = nullptr,
                          double* cost1 = nullptr, Eigen::MatrixXd* normal = nullptr);

// Robust refit (IRLS with the loss's weights, MAD scale per pair, as robust.h does for the
// plain components fit) from x, which it updates.
struct SiteRobust {
    SiteWeights weights;
    double sigma = 0.0;  // MAD scale of the tensor components, nT/m (pairs pooled)
    std::vector<int> outliers;
    StageSummary stage;
};
SiteRobust robustSiteRefit(const SiteProblem& prob, RobustLoss loss, Eigen::VectorXd* x);

// K-fold validation by attitude cell: each fold refit with the final weights, its samples
// left out, and predicted with their own attitude and temperature.
ValidationSummary validateSite(const SiteProblem& prob, const SiteWeights& w,
                               const Eigen::VectorXd& x, const std::vector<int>& outliers, int K);

}  // namespace tensorcal::detail
