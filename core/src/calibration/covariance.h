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

// Null directions, relative to the data's precision. A unit step of a scaled parameter is 1 nT
// at the field scale Fs, so a step of the field's own size along direction k changes the
// residuals by s_k Fs (2-norm), an RMS of s_k Fs / sqrt(rows) per residual. The direction is
// structurally null when that RMS is below null_noise_factor times the residual noise sigma:
// the data spread along it no more than their noise does. A rotation about z only leaves the
// z component varying by its noise alone: RMS ~0.3 sigma for the paper model, ~0.5 sigma for
// the scalar one; a real but weakly covered direction (a hand-rotated sensor, condition 39)
// sits at ~2 sigma and is determined, with its (large) sd reported. Noise-free data fall back
// to relative_null (rounding). A determined parameter beyond imprecise_sd gets a warning that
// names it with its sd, never "not determined".
struct CovarianceLimits {
    double relative_null = 1e-10;  // s_k / s_max below this: null whatever the noise
    double null_noise_factor = 1.0;
    double field_scale_nT = 0.0;  // Fs of the scaled parameters; 0 = no noise-relative test
    // A determined parameter with an sd beyond this (scaled units: nT, so 100 nT = 0.18 % of P
    // at 55000 nT) is imprecise: an offset known to 100 nT is a 500 nT/m error on 0.2 m.
    double imprecise_sd = 100.0;
};

struct CovarianceReport {
    std::vector<double> sd;  // per parameter, scaled units; NaN when not determined
    std::vector<bool> determined;
    std::vector<bool> imprecise;    // determined, but sd > imprecise_sd
    double sigma = 0.0;             // sqrt(SSR / (N - p)): residual noise used for whitening
    double condition_number = 0.0;  // s_max / s_min (inf when singular)
    int rank = 0;                   // directions that are not null
};

CovarianceReport analyseCovariance(const RFactor& R, double ssr, long residual_count,
                                   const CovarianceLimits& limits = {});

// Full covariance sigma^2 (R^T R)^+ over the directions that are not null (scaled units), for
// propagating one fit's uncertainty into another (e.g. the full model's reference sensor).
Eigen::MatrixXd covarianceMatrix(const RFactor& R, double sigma, long residual_count,
                                 const CovarianceLimits& limits = {});

// Balanced fits (--balance cells): weights that say how much a sample counts, not how precise it
// is. With the noise the same in every sample, sigma^2 (J^T W J)^-1 then overstates the
// precision (a cell of 10 samples at weight 11 is counted as 110 samples); the sandwich
//   cov = sigma^2 (J^T W J)^+ (J^T M J) (J^T W J)^+,   M = diag(b_i w_i)
// (W = diag(w_i), the fit's weights: robust times balance b_i) does not, and equals the
// plain sigma^2 (J^T W J)^+ without balance (M = W). `R` is the R factor of sqrt(W) J (as
// given to analyseCovariance), `middle` that of sqrt(M) J; the null directions are R's.
// Replaces rep->sd (and imprecise) of the determined parameters.
void sandwichSd(const RFactor& R, const RFactor& middle, long rows, const CovarianceLimits& limits,
                CovarianceReport* rep);
Eigen::MatrixXd sandwichCovariance(const RFactor& R, const RFactor& middle, double sigma, long rows,
                                   const CovarianceLimits& limits = {});

// The verdict's clauses for the undetermined parameters (names in the same order as sd).
std::vector<Message> describeUndetermined(const std::vector<std::string>& names,
                                          const std::vector<bool>& determined);

}  // namespace tensorcal::detail
