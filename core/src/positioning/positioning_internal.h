// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared between the positioning sources; not part of the public API.
#include <Eigen/Core>
#include <atomic>
#include <vector>

#include "tensorcal/geometry.h"
#include "tensorcal/tensor.h"

namespace tensorcal::detail {

constexpr double kMu0Over4Pi_nT = 100.0;  // mu0/4pi = 1e-7 T m/A = 100 nT m^3 / (A m^2)
// |dx_src| ~ kEulerFdFactor (L/r)^2 r: leading-order truncation error of the closed form for
// a dipole (G column error (L^2/24) 60 B/r^3 ~ (5/6)(L/r)^2 |G|, centre-field error
// (L^2/16) 2 * 12 B / r^2 = (3/2)(L/r)^2 |B|, |G^-1| ~ r / 3B: (r/3)(4.5 + 2.5)(L/r)^2).
constexpr double kEulerFdFactor = 7.0 / 3.0;

struct FitProblem {
    std::vector<Eigen::Vector3d> sensors_m;  // four sensor positions
    Readings data_nT;                        // averaged, corrected (background subtracted)
    bool fit_background = false;
    int max_iterations = 200;
};

struct FitSolution {
    bool ok = false;
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d moment_Am2 = Eigen::Vector3d::Zero();
    Eigen::Vector3d background_nT = Eigen::Vector3d::Zero();
    double cost = 0.0;         // 0.5 * sum of squared residuals, nT^2
    Eigen::MatrixXd jacobian;  // 12 x (6 or 9) at the solution
    Eigen::VectorXd residual_nT;
};

// Linear least squares for moment (and background) at a fixed position: the seed generator.
FitSolution linearAtPosition(const FitProblem& p, const Eigen::Vector3d& position_m);
// Ceres Levenberg-Marquardt from a seed.
FitSolution refine(const FitProblem& p, const FitSolution& seed);
// Seeds from a direction x range grid plus `extra`, the best `restarts` refined; best kept.
// *mirror receives the best solution of the other z sign (ok = false when none).
FitSolution fitDipole(const FitProblem& p, const std::vector<Eigen::Vector3d>& extra_seeds_m,
                      int restarts, double baseline_m, const std::atomic<bool>* cancel,
                      int* seeds_tried, FitSolution* mirror);

}  // namespace tensorcal::detail
