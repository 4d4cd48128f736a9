// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Held-out validation by attitude: K folds of attitude cells, never of single samples, so the
// repeats of one dwell never sit on both sides of a fold.
//
// Attitude cell: the direction of one sensor's reading (the field as that sensor sees it), each
// unit-vector component cut into 8 bins of 0.25 (cells ~15 deg wide). Cells go to folds round
// robin in order of first appearance, so each fold spans the whole rotation.
//
// Noise floor: the held-out residual a perfect correction would still show, from the reading
// noise of each sensor. That noise is the smaller of two estimates: the MAD of consecutive-sample
// second differences (x[i-1] - 2 x[i] + x[i+1] has variance 6 sigma^2 for white noise; slow
// rotation cancels, jumps between dwells are outliers to the MAD), and the in-sample residual
// itself (an upper bound when attitudes change every sample). A perfect correction leaves C_T
// with E[C_T^2] = 5 (sigma_x^2 + sigma_y^2), sigma_x^2 = (s1^2 + s3^2) / Lx^2 per tensor entry;
// | |B| - F | keeps the reading noise along the field, sigma.
#include <functional>
#include <vector>

#include "calibration/robust.h"
#include "tensorcal/calibration.h"

namespace tensorcal::detail {

struct FoldPlan {
    std::vector<int> fold;  // per sample, in [0, folds)
    int folds = 0;
    int cells = 0;
};

// Folds of attitude cells of `sensor`; folds = min(K, cells), 0 when fewer than 2 cells.
FoldPlan attitudeFolds(const CalibrationData& data, int sensor, int K);

// Reading noise of a sensor (nT per component) from second differences; NaN below 10 samples.
double readingNoise(const CalibrationData& data, int sensor);

// The paper model's components fit: each fold refit by the weighted closed form (the final
// robust weights, the fold's samples left out). Samples in `outliers` are left out of the RMS.
ValidationSummary validatePaperComponents(const CalibrationData& data, const PaperData& d,
                                          const PairWeights& w, const double* x,
                                          const std::vector<int>& outliers, int K);

// The held-out C_T a perfect correction would still show (see above): the smaller of the
// reading-noise and the in-sample estimates. inv_Lx, inv_Ly: 1 / pair distance (1/m).
double paperNoiseFloor(const CalibrationData& data, double inv_Lx, double inv_Ly,
                       double in_sample_rms);

// Generic K-fold bookkeeping for a model with p residual components per sample.
// fit_and_predict(train, e2) fits on the samples with train[i] != 0 and writes the squared
// residual norm of every other sample into e2[i]; false = the fold could not be fitted.
using FoldFit = std::function<bool(const std::vector<char>& train, std::vector<double>& e2)>;
ValidationSummary kFold(const FoldPlan& plan, const std::vector<double>& in_sample_e2, int p,
                        const std::vector<int>& outliers, const FoldFit& fit_and_predict);

// The overfitting warning (held-out > 1.3 x in-sample) and, when held out above the floor, the
// model-error warning.
void warnValidation(CalibrationResult& r);

}  // namespace tensorcal::detail
