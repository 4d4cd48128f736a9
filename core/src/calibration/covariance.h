// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Parameter covariance and identifiability from the final Jacobian, in scaled units.
// Rows are streamed into an R factor (QR), so a 600 000 x 24 Jacobian never sits in memory
// and the singular values keep full precision (no normal equations).
#include <ceres/crs_matrix.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tensorcal/message.h"

namespace tensorcal::detail {

class RFactor {
  public:
    explicit RFactor(int params);
    void addRows(const Eigen::MatrixXd& rows);  // appends Jacobian rows
    void addCrs(const ceres::CRSMatrix& J);     // all rows of a Ceres Jacobian
    const Eigen::MatrixXd& R() const { return R_; }
    int params() const { return p_; }

  private:
    void flush();
    int p_;
    Eigen::MatrixXd R_, pending_;
    int pending_rows_ = 0;
};

struct CovarianceLimits {
    // Singular values below this fraction of the largest are null directions.
    double relative_null = 1e-10;
    // A parameter whose standard deviation from noise-limited directions exceeds this (scaled
    // units: nT, so 100 nT = 0.18 % of P at 55000 nT) is not determined: an offset known to
    // 100 nT is a 500 nT/m tensor error on a 0.2 m baseline.
    double max_sd = 100.0;
};

struct CovarianceReport {
    std::vector<double> sd;  // per parameter, scaled units; NaN when not determined
    std::vector<bool> determined;
    double sigma = 0.0;             // sqrt(SSR / (N - p)): residual noise used for whitening
    double condition_number = 0.0;  // s_max / s_min (inf when singular)
    int rank = 0;                   // directions that count as determined
};

CovarianceReport analyseCovariance(const RFactor& R, double ssr, long residual_count,
                                   const CovarianceLimits& limits = {});

// Full covariance sigma^2 (R^T R)^+ over the directions that are not null (scaled units), for
// propagating one fit's uncertainty into another (e.g. the full model's reference sensor).
Eigen::MatrixXd covarianceMatrix(const RFactor& R, double sigma,
                                 const CovarianceLimits& limits = {});

// The verdict's clauses for the undetermined parameters (names in the same order as sd).
std::vector<Message> describeUndetermined(const std::vector<std::string>& names,
                                          const std::vector<bool>& determined);

}  // namespace tensorcal::detail
