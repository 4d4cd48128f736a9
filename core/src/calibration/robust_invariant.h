// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The robust LM stage of the ct objective: Ceres' Huber or Cauchy loss on one residual block
// per sample, refit from the least-squares LM's solution (which keeps the --ct-residual form
// asked for; with a loss both forms give the same rho(C_T^2) per sample).
//
// Per-sample squared residual e^2 and its p (robust.h's MAD scale and outlier threshold):
//   c = 0:   e^2 = C_T^2, a quadratic form in the 6 measured tensor entries' noise, taken as
//            sigma^2 chi^2_6 (block: the 7 weighted entries, the same rho(C_T^2) as one C_T
//            residual, with a full-rank Gauss-Newton model);
//   c free:  e = C_T - c, p = 1.
// Sound: C_T is the norm of a linear function of the parameters plus symmetric noise, so any
// increasing rho keeps the true parameters at the minimum in expectation (Anderson's
// inequality); the loss only caps how far one sample can pull. The scale is re-estimated from
// the robust residuals until it settles (<= 5 runs), as the scalar model does.
//
// Not for i1: I1 is an indefinite quadratic form of the tensor, zero on a large set, so a
// spiked sample's I1 can be brought to 0 by moving the parameters while the loss caps what the
// good samples object. Measured (2000 random attitudes, 1 % spikes of 3000 nT): least squares
// on I1 from the plain closed form diverges, and Huber on I1 even from the reweighted closed
// form (C_T 0.7 nT/m) walked off to C_T 2300 nT/m. i1 stays least squares and warns.
#include <vector>

#include "calibration/calibration_internal.h"

namespace tensorcal::detail {

struct InvariantRefit {
    Status status;  // Ok, Cancelled or NotConverged (the last run's)
    StageSummary stage;
    double sigma = 0.0;               // MAD scale of e (nT/m; (nT/m)^2 for i1)
    std::vector<double> weights;      // per sample at the solution: the loss's times balance
    std::vector<double> fit_weights;  // the loss's alone (the data's costs add the balance)
    std::vector<int> outliers;        // samples past the outlier threshold
};

// objective: ct. x: kPaperParams values (+ c when with_c), updated to the robust solution.
InvariantRefit robustInvariantRefit(const PaperData& d, Objective objective, bool with_c, double* x,
                                    const CalibrationOptions& o, ProgressSink& sink);

}  // namespace tensorcal::detail
