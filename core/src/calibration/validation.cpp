// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/validation.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "calibration/calibration_internal.h"

namespace tensorcal::detail {
namespace {
constexpr double kOverfitRatio = 1.3;

std::vector<char> excluded(std::size_t n, const std::vector<int>& outliers) {
    std::vector<char> out(n, 0);
    for (int i : outliers)
        if (i >= 0 && std::size_t(i) < n) out[std::size_t(i)] = 1;
    return out;
}
}  // namespace

std::vector<int> attitudeCells(const CalibrationData& data, int sensor, int* cells) {
    const std::size_t n = data.measured_nT.size();
    std::map<long, int> cell_of;  // quantised direction -> cell, in order of first appearance
    std::vector<int> cell(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d b = data.measured_nT[i][sensor];
        const double norm = b.norm();
        const Eigen::Vector3d u = norm > 0 ? Eigen::Vector3d(b / norm) : Eigen::Vector3d::Zero();
        long key = 0;
        for (int k = 0; k < 3; ++k)
            key = key * 16 + std::clamp(long(std::floor((u(k) + 1.0) * 4.0)), 0L, 7L);
        const auto [it, added] = cell_of.emplace(key, int(cell_of.size()));
        cell[i] = it->second;
    }
    if (cells) *cells = int(cell_of.size());
    return cell;
}

FoldPlan attitudeFolds(const CalibrationData& data, int sensor, int K) {
    FoldPlan plan;
    const std::size_t n = data.measured_nT.size();
    const std::vector<int> cell = attitudeCells(data, sensor, &plan.cells);
    if (plan.cells < 2 || K < 2) return plan;
    plan.folds = std::min(K, plan.cells);
    plan.fold.resize(n);
    for (std::size_t i = 0; i < n; ++i) plan.fold[i] = cell[i] % plan.folds;
    return plan;
}

std::vector<double> balanceWeights(const CalibrationData& data, int sensor, int* cells) {
    int c = 0;
    const std::vector<int> cell = attitudeCells(data, sensor, &c);
    if (cells) *cells = c;
    std::vector<double> count(std::size_t(c), 0.0), w(cell.size());
    for (int k : cell) count[std::size_t(k)] += 1.0;
    // sum_i n / (C count(cell_i)) = n: the weights average 1 (noise scales keep their units).
    const double n = double(cell.size());
    for (std::size_t i = 0; i < cell.size(); ++i)
        w[i] = n / (double(c) * count[std::size_t(cell[i])]);
    return w;
}

namespace {
// 1.4826 median |d|, then again over the |d| within 4 times that: the jumps between dwells
// that a short dwell lets into more than a few % of the windows no longer lift the median.
double trimmedMadSigma(std::vector<double>& d) {
    if (d.empty()) return std::numeric_limits<double>::quiet_NaN();
    auto mid = d.begin() + long(d.size() / 2);
    std::nth_element(d.begin(), mid, d.end());
    const double first = 1.4826 * *mid;
    const auto kept =
        std::partition(d.begin(), d.end(), [&](double v) { return v <= 4.0 * first; });
    if (kept == d.begin()) return first;
    mid = d.begin() + (kept - d.begin()) / 2;
    std::nth_element(d.begin(), mid, kept);
    return 1.4826 * *mid;
}
}  // namespace

namespace {
// One sensor's component series, contiguous, and the noise estimate of one difference order.
struct NoiseSeries {
    std::vector<double> x[3];
    std::size_t n = 0, stride = 1;
    std::vector<double> dk;

    NoiseSeries(const CalibrationData& data, int sensor) : n(data.measured_nT.size()) {
        // At most ~20 000 evenly spaced differences: the median's relative error is then
        // ~1 %, and the cost stays flat on long logs.
        stride = std::max<std::size_t>(1, n / 20000);
        for (int k = 0; k < 3; ++k) {
            x[k].resize(n);
            for (std::size_t i = 0; i < n; ++i) x[k][i] = data.measured_nT[i][sensor](k);
        }
    }
    double order(int order) {
        if (n < std::size_t(order) + 10) return std::numeric_limits<double>::quiet_NaN();
        // (-1)^j C(order, j) and the variance factor sum C(order, j)^2 = C(2 order, order).
        std::vector<double> c(std::size_t(order) + 1, 1.0);
        for (int j = 1; j <= order; ++j)
            c[std::size_t(j)] = -c[std::size_t(j - 1)] * (order - j + 1) / j;
        double var_factor = 0.0;
        for (double v : c) var_factor += v * v;
        double var = 0.0;
        for (int k = 0; k < 3; ++k) {
            dk.clear();
            for (std::size_t i = 0; i + std::size_t(order) < n; i += stride) {
                double d = 0.0;
                for (int j = 0; j <= order; ++j) d += c[std::size_t(j)] * x[k][i + std::size_t(j)];
                dk.push_back(std::abs(d));
            }
            const double s = trimmedMadSigma(dk);
            var += s * s / (3.0 * var_factor);
        }
        return std::sqrt(var);
    }
    double spread() const {  // RMS about the mean per component
        double s2 = 0.0;
        for (int k = 0; k < 3; ++k) {
            double mean = 0.0;
            for (double v : x[k]) mean += v / double(n);
            for (double v : x[k]) s2 += (v - mean) * (v - mean) / (3.0 * double(n));
        }
        return std::sqrt(s2);
    }
};
}  // namespace

std::array<double, kNoiseOrders> readingNoiseByOrder(const CalibrationData& data, int sensor) {
    NoiseSeries series(data, sensor);
    std::array<double, kNoiseOrders> out;
    for (int k = 0; k < kNoiseOrders; ++k) out[std::size_t(k)] = series.order(kMinNoiseOrder + k);
    return out;
}

double readingNoise(const CalibrationData& data, int sensor) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (data.measured_nT.size() < 2) return nan;
    NoiseSeries series(data, sensor);
    // The lowest order after which the next no longer falls: the signal is gone there (the
    // orders are computed as needed). Still falling at the highest order: the signal leaks
    // into every order, no estimate.
    double prev = series.order(kMinNoiseOrder);
    for (int k = 1; k < kNoiseOrders; ++k) {
        const double next = series.order(kMinNoiseOrder + k);
        if (!std::isfinite(prev) || !std::isfinite(next)) return nan;
        if (next * kNoiseOrderFall >= prev) {
            // Consecutive samples must agree far better than the signal varies: on attitudes
            // drawn afresh each sample every difference is signal, whatever its order.
            const double best = std::min(prev, next);
            return best < kNoiseSpreadRatio * series.spread() ? best : nan;
        }
        prev = next;
    }
    return nan;
}

ValidationSummary kFold(const FoldPlan& plan, const std::vector<double>& in_e2, int p,
                        const std::vector<int>& outliers, const FoldFit& fit_and_predict,
                        const std::vector<double>* weights) {
    ValidationSummary v;
    const std::size_t n = in_e2.size();
    v.folds = plan.folds;
    v.cells = plan.cells;
    if (plan.folds < 2) return v;
    const std::vector<char> skip = excluded(n, outliers);
    std::vector<double> held(n, std::numeric_limits<double>::quiet_NaN());
    for (int f = 0; f < plan.folds; ++f) {
        std::vector<char> train(n);
        for (std::size_t i = 0; i < n; ++i) train[i] = plan.fold[i] != f;
        if (!fit_and_predict(train, held)) return ValidationSummary{};
    }
    double in_sum = 0.0, held_sum = 0.0, count = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (skip[i] || !std::isfinite(held[i])) continue;
        const double w = weights ? (*weights)[i] : 1.0;
        in_sum += w * in_e2[i];
        held_sum += w * held[i];
        count += w;
    }
    if (!(count > 0.0)) return ValidationSummary{};
    v.in_sample_rms = std::sqrt(in_sum / (count * p));
    v.held_out_rms = std::sqrt(held_sum / (count * p));
    return v;
}

ValidationSummary validatePaperComponents(const CalibrationData& data, const PaperData& d,
                                          const PairWeights& w, const double* x,
                                          const std::vector<int>& outliers, int K,
                                          const std::vector<double>& balance) {
    const FoldPlan plan = attitudeFolds(data, 0, K);
    const std::size_t n = d.samples.size();
    std::vector<double> in_e2 = componentsResidual2(d, x, 0);
    const std::vector<double> e2y = componentsResidual2(d, x, 1);
    for (std::size_t i = 0; i < n; ++i) in_e2[i] += e2y[i];
    std::vector<double> held_ct(n, 0.0);
    // One pass gathers each fold's Gram; a fold's training Gram is the sum of the others'.
    const std::vector<double>* wp[2] = {w.empty() ? nullptr : &w.w[0],
                                        w.empty() ? nullptr : &w.w[1]};
    std::vector<Gram7> grams[2];
    if (plan.folds >= 2)
        for (int pair = 0; pair < 2; ++pair)
            grams[pair] = pairGrams(d, wp[pair], pair, &plan.fold, plan.folds);
    const FoldFit fit = [&](const std::vector<char>& train, std::vector<double>& e2) {
        const auto out = std::find(train.begin(), train.end(), 0);
        if (out == train.end()) return true;
        const int f = plan.fold[std::size_t(out - train.begin())];
        double xf[kPaperParams];
        std::copy(x, x + kPaperParams, xf);
        bool solved = true;
        for (int pair = 0; pair < 2 && solved; ++pair) {
            Gram7 G = Gram7::Zero();
            for (int g = 0; g < plan.folds; ++g)
                if (g != f) G += grams[pair][std::size_t(g)];
            solved = solveFromGram(G, xf + pair * kSensorParams);
        }
        if (!solved) {  // ill-conditioned fold: the weighted QR on the training samples
            PairWeights tw;
            for (int pair = 0; pair < 2; ++pair) {
                tw.w[pair].resize(n);
                for (std::size_t i = 0; i < n; ++i)
                    tw.w[pair][i] = train[i] ? (wp[pair] ? (*wp[pair])[i] : 1.0) : 0.0;
            }
            std::copy(x, x + kPaperParams, xf);
            if (!solveComponentsWeighted(d, tw, xf)) return false;
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (train[i]) continue;
            const PaperSample& s = d.samples[i];
            double gx[3], gy[3];
            tensorColumn(xf, s.d13, s.b3, d.inv_scale, d.inv_Lx, gx);
            tensorColumn(xf + kSensorParams, s.d24, s.b4, d.inv_scale, d.inv_Ly, gy);
            e2[i] = 0.0;
            for (int k = 0; k < 3; ++k) e2[i] += gx[k] * gx[k] + gy[k] * gy[k];
            held_ct[i] = ctOf(gx, gy);
        }
        return true;
    };
    const std::vector<double>* bw = balance.empty() ? nullptr : &balance;
    ValidationSummary v = kFold(plan, in_e2, 6, outliers, fit, bw);
    if (v.folds < 2) return v;
    v.method = "k-fold by attitude cell (" + std::to_string(plan.cells) +
               " cells of sensor 1's field direction), weighted closed form per fold";
    v.unit = "nT/m";
    v.quantity = "C_T";
    v.quantity_unit = "nT/m";
    const std::vector<char> skip = excluded(n, outliers);
    double ct2 = 0.0, count = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double wi = bw ? (*bw)[i] : 1.0;
        if (!skip[i]) ct2 += wi * held_ct[i] * held_ct[i], count += wi;
    }
    v.held_out_quantity_rms = count > 0.0 ? std::sqrt(ct2 / count) : 0.0;
    v.noise_floor = paperNoiseFloor(data, d.inv_Lx, d.inv_Ly, v.in_sample_rms);
    return v;
}

double paperNoiseFloor(const CalibrationData& data, double inv_Lx, double inv_Ly,
                       double in_sample_rms) {
    double s[4];
    for (int k = 0; k < 4; ++k) s[k] = readingNoise(data, k);
    const double sx2 = (s[0] * s[0] + s[2] * s[2]) * inv_Lx * inv_Lx;
    const double sy2 = (s[1] * s[1] + s[3] * s[3]) * inv_Ly * inv_Ly;
    const double from_diff = std::sqrt(5.0 * (sx2 + sy2));
    const double from_fit = std::sqrt(10.0) * in_sample_rms;
    // The fit's own residual only ever lowers the floor (an overfit can hide noise); alone it
    // would call any model "at the floor" of its own misfit, so without the model-free
    // estimate the floor is unknown.
    return std::isfinite(from_diff) ? std::min(from_diff, from_fit)
                                    : std::numeric_limits<double>::quiet_NaN();
}

void warnValidation(CalibrationResult& r) {
    if (!r.validation || r.validation->folds < 2) return;
    const ValidationSummary& v = *r.validation;
    if (v.held_out_rms > kOverfitRatio * v.in_sample_rms)
        addWarning(r,
                   makeMessage(MessageCode::CalOverfitting,
                               {MessageArg::num("held_out", v.held_out_rms),
                                MessageArg::num("in_sample", v.in_sample_rms),
                                MessageArg::num("ratio", v.held_out_rms / v.in_sample_rms, "", 2),
                                MessageArg::str("unit", v.unit)}));
    const Message floor = noiseFloorMessage(v);
    if (floor.code == MessageCode::CalAboveNoiseFloor) addWarning(r, floor);
}

}  // namespace tensorcal::detail

namespace tensorcal {

Message noiseFloorMessage(const ValidationSummary& v) {
    if (!(v.noise_floor > 0.0))  // NaN: no model-free noise estimate (validation.h)
        return makeMessage(MessageCode::CalNoiseFloorUnknown,
                           {MessageArg::str("quantity", v.quantity),
                            MessageArg::num("held_out", v.held_out_quantity_rms),
                            MessageArg::str("unit", v.quantity_unit)});
    const double ratio = v.held_out_quantity_rms / v.noise_floor;
    std::vector<MessageArg> args = {MessageArg::str("quantity", v.quantity),
                                    MessageArg::num("held_out", v.held_out_quantity_rms),
                                    MessageArg::num("floor", v.noise_floor),
                                    MessageArg::str("unit", v.quantity_unit)};
    if (ratio <= 1.5) return makeMessage(MessageCode::CalNoiseFloor, std::move(args));
    args.push_back(MessageArg::num("ratio", ratio, "", 2));
    return makeMessage(MessageCode::CalAboveNoiseFloor, std::move(args));
}

}  // namespace tensorcal
