// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/full_alignment.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "calibration/noise_floor.h"
#include "calibration/robust.h"

namespace tensorcal::detail {
namespace {

constexpr int kMaxIterations = 100;
constexpr double kStep_nT = 1e-6;

// Weighted least squares: X minimising sum w_i |rhs_i - A_i X|^2, by QR of sqrt(w) A.
bool solveWeighted(const std::vector<Eigen::Vector3d>& ref, const std::vector<Eigen::Vector3d>& b,
                   double scale, const std::vector<double>& w, Eigen::Matrix<double, 4, 3>* X) {
    const Eigen::Index n = Eigen::Index(b.size());
    const Eigen::MatrixXd A = weightedDesign(b, scale, w);
    Eigen::MatrixXd rhs(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
        const std::size_t u = std::size_t(i);
        rhs.row(i) = std::sqrt(w[u]) * (ref[u] - b[u]).transpose();
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
    *X = cod.solve(rhs);
    return cod.rank() == 4;
}

void residuals(const std::vector<Eigen::Vector3d>& ref, const std::vector<Eigen::Vector3d>& b,
               double scale, const Eigen::Matrix<double, 4, 3>& X, std::vector<double>* e2) {
    e2->resize(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) {
        const Eigen::Vector3d pred =
            b[i] + X.topRows<3>().transpose() * (b[i] / scale) + X.row(3).transpose();
        (*e2)[i] = (ref[i] - pred).squaredNorm();
    }
}

}  // namespace

Eigen::MatrixXd weightedDesign(const std::vector<Eigen::Vector3d>& b, double scale,
                               const std::vector<double>& w) {
    const Eigen::Index n = Eigen::Index(b.size());
    Eigen::MatrixXd A(n, 4);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double r = std::sqrt(w[std::size_t(i)]);
        A.row(i) << r * b[std::size_t(i)].transpose() / scale, r;
    }
    return A;
}

AlignmentFit alignSensor(const std::vector<Eigen::Vector3d>& ref,
                         const std::vector<Eigen::Vector3d>& b, double scale, RobustLoss loss,
                         const std::vector<double>& balance) {
    AlignmentFit fit;
    const std::vector<double>* bw = balance.empty() ? nullptr : &balance;
    if (bw)
        fit.weights = balance;
    else
        fit.weights.assign(b.size(), 1.0);
    fit.full_rank = solveWeighted(ref, b, scale, fit.weights, &fit.X);
    residuals(ref, b, scale, fit.X, &fit.e2);
    if (loss == RobustLoss::None) return fit;
    // Two readings' rounding per component: the scale's floor (noise_floor.h).
    const double floor_nT = std::sqrt(2.0) * readingFloorSigma_nT(readingQuantum_nT(b), scale);
    double step = 0.0;
    int it = 0;
    for (; it < kMaxIterations; ++it) {
        fit.sigma_nT = flooredScale(madScale(fit.e2, 3, bw), floor_nT);
        const double a = lossScale(loss, fit.sigma_nT, 3);
        for (std::size_t i = 0; i < b.size(); ++i)
            fit.weights[i] = robustWeight(loss, fit.e2[i], a) * (bw ? balance[i] : 1.0);
        Eigen::Matrix<double, 4, 3> next;
        fit.full_rank = solveWeighted(ref, b, scale, fit.weights, &next);
        step = (next - fit.X).cwiseAbs().maxCoeff();  // every entry acts in nT
        fit.X = next;
        residuals(ref, b, scale, fit.X, &fit.e2);
        if (step < kStep_nT) break;
    }
    fit.iterations = std::min(it + 1, kMaxIterations) + 1;
    fit.converged = step < kStep_nT;
    // The weights and scale at the solution.
    fit.sigma_nT = flooredScale(madScale(fit.e2, 3, bw), floor_nT);
    const double a = lossScale(loss, fit.sigma_nT, 3);
    for (std::size_t i = 0; i < b.size(); ++i)
        fit.weights[i] = robustWeight(loss, fit.e2[i], a) * (bw ? balance[i] : 1.0);
    fit.outliers = outlierSamples(fit.e2, fit.sigma_nT, 3);
    return fit;
}

}  // namespace tensorcal::detail
