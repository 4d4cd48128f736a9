// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The full model's alignment of one sensor to the corrected sensor 1 in a uniform field:
//   ref_i = (I + X^T_P / Fs) b_i + q,  unknowns X = [dP^T; q^T] (4 x 3), design A_i = (b_i / Fs,
//   1).
// Least squares is a closed form; with a robust loss it is iteratively reweighted: each
// sample's weight is the loss's weight of its squared 3-vector residual e^2, scaled by the MAD
// of e^2 with p = 3 (robust.h), re-solved until X moves less than 1e-6 nT (scaled units) or
// 100 iterations. The same M-estimate as Ceres' loss on the 3-row block per sample.
#include <Eigen/Core>
#include <vector>

#include "tensorcal/calibration.h"

namespace tensorcal::detail {

struct AlignmentFit {
    Eigen::Matrix<double, 4, 3> X = Eigen::Matrix<double, 4, 3>::Zero();
    std::vector<double> weights;  // per sample (all 1 without a loss or balance)
    std::vector<double> e2;       // squared residual norm per sample at X (nT^2)
    double sigma_nT = 0.0;        // MAD noise scale per component (0 without a loss)
    std::vector<int> outliers;    // samples past the outlier threshold (robust.h)
    int iterations = 1;
    bool converged = true;
    bool full_rank = true;
};

// ref, b: per sample (nT); scale: Fs of the design (nT). balance: per-sample balance weights
// (empty = none), multiplied into the weights (and the MAD's median, robust.h).
AlignmentFit alignSensor(const std::vector<Eigen::Vector3d>& ref,
                         const std::vector<Eigen::Vector3d>& b, double scale, RobustLoss loss,
                         const std::vector<double>& balance = {});

// The weighted design sqrt(w_i) (b_i / Fs, 1), n x 4.
Eigen::MatrixXd weightedDesign(const std::vector<Eigen::Vector3d>& b, double scale,
                               const std::vector<double>& w);

}  // namespace tensorcal::detail
