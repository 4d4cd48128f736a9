// SPDX-License-Identifier: GPL-3.0-or-later
// Least-squares dipole fit to the twelve sensor components (Ceres, Levenberg-Marquardt).
#include <ceres/ceres.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "positioning/positioning_internal.h"

namespace tensorcal::detail {
namespace {

constexpr int kResiduals = 3 * kMaxSensors;

// Residual model - data for every sensor component: background + dipole(position, moment).
struct DipoleResidual {
    const FitProblem* p;

    template <typename T>
    bool operator()(const T* pos, const T* m, const T* b, T* out) const {
        for (int i = 0; i < kMaxSensors; ++i) {
            const Eigen::Vector3d& s = p->sensors_m[static_cast<std::size_t>(i)];
            const T r[3] = {T(s.x()) - pos[0], T(s.y()) - pos[1], T(s.z()) - pos[2]};
            const T d2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
            if (!(d2 > T(1e-12))) return false;  // on a sensor: reject the step
            const T d = sqrt(d2);
            const T inv3 = T(kMu0Over4Pi_nT) / (d2 * d);
            const T mr = (m[0] * r[0] + m[1] * r[1] + m[2] * r[2]) / d2;
            for (int c = 0; c < 3; ++c)
                out[3 * i + c] = b[c] + inv3 * (T(3.0) * mr * r[c] - m[c]) - T(p->data_nT[i](c));
        }
        return true;
    }
};

using DipoleCost = ceres::AutoDiffCostFunction<DipoleResidual, kResiduals, 3, 3, 3>;

// Residuals and the Jacobian over the free blocks, straight from the cost function.
bool evaluate(const FitProblem& p, FitSolution* s) {
    DipoleCost cost(new DipoleResidual{&p});
    const double* params[3] = {s->position_m.data(), s->moment_Am2.data(), s->background_nT.data()};
    double jac[3][kResiduals * 3];
    double* jacs[3] = {jac[0], jac[1], jac[2]};
    Eigen::Matrix<double, kResiduals, 1> r;
    if (!cost.Evaluate(params, r.data(), jacs) || !r.allFinite()) return false;
    const int blocks = p.fit_background ? 3 : 2;
    s->jacobian.resize(kResiduals, 3 * blocks);
    for (int k = 0; k < blocks; ++k)
        for (int row = 0; row < kResiduals; ++row)
            for (int col = 0; col < 3; ++col) s->jacobian(row, 3 * k + col) = jac[k][row * 3 + col];
    s->residual_nT = r;
    s->cost = 0.5 * r.squaredNorm();
    return true;
}

}  // namespace

FitSolution linearAtPosition(const FitProblem& p, const Eigen::Vector3d& position_m) {
    FitSolution s;
    s.position_m = position_m;
    const int unknowns = p.fit_background ? 6 : 3;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(kResiduals, unknowns);
    Eigen::VectorXd y(kResiduals);
    for (int i = 0; i < kMaxSensors; ++i) {
        const Eigen::Vector3d r = p.sensors_m[static_cast<std::size_t>(i)] - position_m;
        const double d = r.norm();
        if (!(d > 1e-6)) return s;
        // Field per unit moment: (mu0/4pi)(3 u u^T - I) / d^3.
        const Eigen::Vector3d u = r / d;
        const Eigen::Matrix3d K = (kMu0Over4Pi_nT / (d * d * d)) *
                                  (3.0 * u * u.transpose() - Eigen::Matrix3d::Identity());
        A.block<3, 3>(3 * i, 0) = K;
        if (p.fit_background) A.block<3, 3>(3 * i, 3).setIdentity();
        y.segment<3>(3 * i) = p.data_nT[i];
    }
    const Eigen::VectorXd x = A.colPivHouseholderQr().solve(y);
    if (!x.allFinite()) return s;
    s.moment_Am2 = x.head<3>();
    if (p.fit_background) s.background_nT = x.segment<3>(3);
    s.ok = evaluate(p, &s);
    return s;
}

FitSolution refine(const FitProblem& p, const FitSolution& seed) {
    FitSolution s = seed;
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    problem.AddResidualBlock(new DipoleCost(new DipoleResidual{&p}), nullptr, s.position_m.data(),
                             s.moment_Am2.data(), s.background_nT.data());
    if (!p.fit_background) problem.SetParameterBlockConstant(s.background_nT.data());
    ceres::Solver::Options so;
    so.minimizer_type = ceres::TRUST_REGION;
    so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = std::max(1, p.max_iterations);
    so.function_tolerance = 1e-15;
    so.gradient_tolerance = 1e-15;
    so.parameter_tolerance = 1e-14;
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    so.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    s.ok = summary.IsSolutionUsable() && s.position_m.allFinite() && evaluate(p, &s);
    return s;
}

FitSolution fitDipole(const FitProblem& p, const std::vector<Eigen::Vector3d>& extra_seeds_m,
                      int restarts, double baseline_m, const std::atomic<bool>* cancel,
                      int* seeds_tried, FitSolution* mirror) {
    // Candidate positions: 26 directions (cube faces, edges, corners) x ranges 2L .. 40L.
    std::vector<FitSolution> grid;
    const double ranges[] = {2.0, 3.5, 6.0, 10.0, 17.0, 28.0, 40.0};
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
                if (dx == 0 && dy == 0 && dz == 0) continue;
                const Eigen::Vector3d u = Eigen::Vector3d(dx, dy, dz).normalized();
                for (double k : ranges) {
                    FitSolution s = linearAtPosition(p, u * (k * baseline_m));
                    if (s.ok) grid.push_back(std::move(s));
                }
            }
    std::sort(grid.begin(), grid.end(),
              [](const FitSolution& a, const FitSolution& b) { return a.cost < b.cost; });
    std::vector<FitSolution> seeds;
    for (const Eigen::Vector3d& x : extra_seeds_m) {
        FitSolution s = linearAtPosition(p, x);
        if (s.ok) seeds.push_back(std::move(s));
    }
    for (std::size_t k = 0; k < grid.size() && k < static_cast<std::size_t>(std::max(0, restarts));
         ++k)
        seeds.push_back(grid[k]);

    FitSolution best;
    int tried = 0;
    auto attempt = [&](const FitSolution& seed) {
        ++tried;
        FitSolution s = refine(p, seed);
        if (s.ok && (!best.ok || s.cost < best.cost)) best = s;
        return s;
    };
    for (const FitSolution& seed : seeds) {
        if (cancel && cancel->load()) break;
        attempt(seed);
    }
    // A planar array barely tells z from -z when the background is fitted too: the mirror
    // image of the best solution is a near-twin minimum, so it is always refined as well.
    if (best.ok && !(cancel && cancel->load())) {
        const FitSolution first = best;
        Eigen::Vector3d m = first.position_m;
        m.z() = -m.z();
        FitSolution s = linearAtPosition(p, m);
        if (s.ok) s = attempt(s);
        if (mirror) *mirror = (best.position_m - first.position_m).norm() < 1e-9 ? s : first;
    }
    if (seeds_tried) *seeds_tried = tried;
    return best;
}

}  // namespace tensorcal::detail
