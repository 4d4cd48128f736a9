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
// noise of each sensor estimated without any model: the MAD of k-th differences of consecutive
// samples (readingNoise below: the smooth rotation cancels, dwell jumps are outliers to the
// MAD). The in-sample residual may lower it (an overfit hides noise) but never stands in for
// it: when the differences cannot resolve the noise the floor is unknown (NaN) and the verdict
// says so. A perfect correction leaves C_T with E[C_T^2] = 5 (sigma_x^2 + sigma_y^2),
// sigma_x^2 = (s1^2 + s3^2) / Lx^2 per tensor entry; | |B| - F | keeps the reading noise along
// the field, sigma.
#include <array>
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

// The attitude cell of each sample (numbered in order of first appearance) and their count.
std::vector<int> attitudeCells(const CalibrationData& data, int sensor, int* cells);

// Folds of attitude cells of `sensor`; folds = min(K, cells), 0 when fewer than 2 cells.
FoldPlan attitudeFolds(const CalibrationData& data, int sensor, int K);

// --balance cells: w_i = n / (C count(cell_i)) over the C attitude cells of `sensor`, so each
// cell weighs the same and the weights sum to n.
std::vector<double> balanceWeights(const CalibrationData& data, int sensor, int* cells);

// Reading noise of a sensor (nT per component, RMS over its 3 components) from the MAD of
// k-th differences of consecutive samples, k = 1..6, each scaled by sqrt(C(2k, k)) (the
// variance of a white-noise k-th difference); NaN where a log is too short for that order.
// A k-th difference removes a polynomial of degree < k: a rotation of step theta per sample
// leaves |B| (2 sin(theta / 2))^k of it, noise is left whole; dwells favour low orders.
constexpr int kMinNoiseOrder = 1, kNoiseOrders = 6;
std::array<double, kNoiseOrders> readingNoiseByOrder(const CalibrationData& data, int sensor);
// The estimate: the smaller of the first order on which the next no longer falls by
// kNoiseOrderFall (the signal is gone there) and that next one. NaN, the noise unknown, when every
// order still falls (the rotation too fast for the sample rate) or the estimate is not below
// kNoiseSpreadRatio of the readings' own spread (attitudes drawn afresh each sample).
constexpr double kNoiseOrderFall = 1.25, kNoiseSpreadRatio = 0.1;
double readingNoise(const CalibrationData& data, int sensor);

// The paper model's components fit: each fold refit by the weighted closed form (the final
// robust weights, the fold's samples left out). Samples in `outliers` are left out of the RMS.
// `balance`: the balance weights (empty: none) for the weighted RMS; w already includes them.
ValidationSummary validatePaperComponents(const CalibrationData& data, const PaperData& d,
                                          const PairWeights& w, const double* x,
                                          const std::vector<int>& outliers, int K,
                                          const std::vector<double>& balance = {});

// The held-out C_T a perfect correction would still show (see above): the smaller of the
// reading-noise and the in-sample estimates, NaN when the reading noise is unknown.
// inv_Lx, inv_Ly: 1 / pair distance (1/m).
double paperNoiseFloor(const CalibrationData& data, double inv_Lx, double inv_Ly,
                       double in_sample_rms);

// Generic K-fold bookkeeping for a model with p residual components per sample.
// fit_and_predict(train, e2) fits on the samples with train[i] != 0 and writes the squared
// residual norm of every other sample into e2[i]; false = the fold could not be fitted.
// With `weights` (balance), the RMS are weighted means over the samples.
using FoldFit = std::function<bool(const std::vector<char>& train, std::vector<double>& e2)>;
ValidationSummary kFold(const FoldPlan& plan, const std::vector<double>& in_sample_e2, int p,
                        const std::vector<int>& outliers, const FoldFit& fit_and_predict,
                        const std::vector<double>* weights = nullptr);

// The overfitting warning (held-out > 1.3 x in-sample) and, when held out above the floor, the
// model-error warning.
void warnValidation(CalibrationResult& r);

}  // namespace tensorcal::detail
