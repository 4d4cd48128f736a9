// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Robust fitting: a MAD noise scale, Huber and Cauchy weights (the same rho as Ceres'
// HuberLoss / CauchyLoss), outliers, and the reweighted closed form of the components
// objective (iteratively reweighted least squares).
//
// A sample's residual is a p-vector (p = 3 per sensor pair of the paper model, 1 for |B| - F).
// With Gaussian noise of sd sigma per component its squared norm e^2 is sigma^2 chi^2_p, so
//   sigma = sqrt(median(e^2) / median(chi^2_p))       (for p = 1: 1.4826 median |r|, the MAD
//                                                       about zero of a zero-mean residual)
// Loss scale a (Ceres' parameter): Huber 1.345 sigma sqrt(p), Cauchy 2.385 sigma sqrt(p), the
// usual 95 %-efficiency constants. Weight of e^2 = s: Huber min(1, a / sqrt(s)), Cauchy
// 1 / (1 + s / a^2). Outlier: e^2 > sigma^2 chi^2_p(1 - alpha / n), alpha = 0.01, so that a
// whole clean Gaussian log of n samples raises a false alarm with probability about 1 %
// (a per-sample 1e-4 quantile flagged 1e-4 of every log: 100 on a million samples). For
// n = 360, p = 3: 5.0 sigma; for n = 1e6, p = 3: 6.3 sigma.
#include <ceres/loss_function.h>

#include <memory>
#include <span>
#include <vector>

#include "calibration/objectives.h"
#include "tensorcal/calibration.h"

namespace tensorcal::detail {

double chi2Median(int p);
// The upper quantile of chi^2_p at tail probability `tail` (in (0, 1)).
double chi2UpperQuantile(int p, double tail);
inline constexpr double kOutlierFamilyAlpha = 0.01;  // false alarm over a whole clean log

// The robust cost sum 0.5 rho(e2_i), rho scaled by lossScale(loss, sigma, p); 0.5 sum e2 for None.
// With weights (balance), sum 0.5 w_i rho(e2_i).
double robustCost(RobustLoss loss, std::span<const double> e2, double sigma, int p,
                  const std::vector<double>* weights = nullptr);

// sigma from per-sample squared residual norms of p components (0 when empty). With balance
// weights the median is the weighted one: the scale describes the population the balanced fit
// targets (each attitude cell equally), not a long dwell that holds most of the samples; the
// weights say how much a sample counts, not how noisy it is, so the outlier threshold below
// compares each sample's own, unweighted residual with that scale.
double madScale(std::span<const double> e2, int p, const std::vector<double>* weights = nullptr);
double lossScale(RobustLoss loss, double sigma, int p);
double robustWeight(RobustLoss loss, double s, double a);
// Ceres' loss of the same rho, or nullptr for None. Owned by the caller.
std::unique_ptr<ceres::LossFunction> makeLoss(RobustLoss loss, double a);
// e^2 / sigma^2 above which one of n samples is an outlier: chi^2_p(1 - alpha / n).
double outlierThreshold(int p, std::size_t n);
// Samples whose e^2 exceeds the outlier threshold for sigma and n = e2.size() (indices in
// order).
std::vector<int> outlierSamples(std::span<const double> e2, double sigma, int p);
// The MAD scale, never below `floor` (the data's rounding: noise_floor.h).
inline double flooredScale(double mad, double floor) {
    return mad > floor ? mad : floor;
}

// 1 for a sample whose four field magnitudes lie within kGrossMagnitudeMads robust sds (MAD,
// at least kMinMagnitudeSpread of the median) of each sensor's median |B|, else 0: a reading
// no sensor error explains. A wild reading (1e8 nT) is a leverage point that a least-squares
// fit follows so closely that its own residual looks small, and whose pull a bounded loss
// does not bound; its magnitude gives it away. The robust fits leave such samples out and
// count them as outliers.
inline constexpr double kGrossMagnitudeMads = 10.0;
inline constexpr double kMinMagnitudeSpread = 0.01;  // so never closer than 10 % of |B|
std::vector<double> plausibleReadings(const PaperData& d);

// Per-sample weights of the paper model's two sensor pairs (empty = all 1).
struct PairWeights {
    std::vector<double> w[2];
    bool empty() const { return w[0].empty(); }
};

// Squared norm of pair `pair`'s tensor column residual (nT/m)^2 per sample at x.
std::vector<double> componentsResidual2(const PaperData& d, const double* x, int pair);

// Weighted Gram [A | rhs]^T W [A | rhs] (7x7) of one pair's design, A = (b / Fs, 1),
// rhs = B_ref - B_est: one matrix per fold when `fold` (per sample, in [0, folds)) is given.
using Gram7 = Eigen::Matrix<double, 7, 7>;
std::vector<Gram7> pairGrams(const PaperData& d, const std::vector<double>* w, int pair,
                             const std::vector<int>* fold = nullptr, int folds = 1);
// One sensor's 12 parameters from its pair's Gram; false when the normal equations are too
// ill-conditioned (then solve by QR, as solveComponentsWeighted does).
bool solveFromGram(const Gram7& G, double xs[kSensorParams]);

// Weighted closed form of the components objective (solveComponentsLinear with weights).
// Returns false when a weighted design is rank deficient.
bool solveComponentsWeighted(const PaperData& d, const PairWeights& w, double x[kPaperParams]);

struct RobustRefit {
    PairWeights weights;
    double sigma = 0.0;  // MAD scale of the tensor components, nT/m (pairs pooled)
    double sigma_pair[2] = {0.0, 0.0};
    std::vector<int> outliers;  // samples an outlier in either pair
    StageSummary stage;
};

// IRLS from x: reweight, re-solve, until the parameters move less than 1e-6 (scaled nT) or
// 100 iterations (then stage.converged is false). x is updated. With balance weights (one per
// sample, empty = none) each weight is the loss's times the balance weight.
RobustRefit robustComponentsRefit(const PaperData& d, RobustLoss loss, double x[kPaperParams],
                                  const std::vector<double>& balance = {});

}  // namespace tensorcal::detail
