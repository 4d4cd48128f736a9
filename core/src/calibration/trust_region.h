// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Levenberg-Marquardt with an exact trust-region subproblem (More 1978; the method of MINPACK
// and of SciPy's least_squares): the step solves min |J p + r| subject to |D p| <= Delta, with
// Delta grown and shrunk by the model's success, D the Jacobian's column norms.
//
// Why not Ceres' LM for the per-sample C_T residual: in a uniform field every row of that
// residual's Jacobian is a quadratic form in (B, 1) with |B| = F, so J has rank <= 9 of 24 at
// every point (exactly, without noise), and the Gauss-Newton model misses the tangential
// curvature of |G|. Ceres' LM damps with mu = 1 / radius and halves the radius ever faster on
// failed steps but grows it by < x3 on good ones; on this problem the radius collapses to
// ~1e-4 within 20 iterations and the solve crawls (max C_T ~407 nT/m after 200 iterations,
// ~405 after 5000). Bounding the step length itself, as here, converges in ~70 iterations
// with noise, ~145 without. Residuals and Jacobians come from the Ceres problem's cost
// functions, called directly (analytic for the per-sample C_T, objectives.h).
#include "calibration/calibration_internal.h"

namespace tensorcal::detail {

LmOutcome runTrustRegionLm(LsProblem& ls, const CalibrationOptions& options, ProgressSink& sink);

}  // namespace tensorcal::detail
