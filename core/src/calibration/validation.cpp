// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/validation.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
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

FoldPlan attitudeFolds(const CalibrationData& data, int sensor, int K) {
    FoldPlan plan;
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
    plan.cells = int(cell_of.size());
    if (plan.cells < 2 || K < 2) return plan;
    plan.folds = std::min(K, plan.cells);
    plan.fold.resize(n);
    for (std::size_t i = 0; i < n; ++i) plan.fold[i] = cell[i] % plan.folds;
    return plan;
}

double readingNoise(const CalibrationData& data, int sensor) {
    const std::size_t n = data.measured_nT.size();
    if (n < 10) return std::numeric_limits<double>::quiet_NaN();
    // At most ~20 000 evenly spaced differences: the median's relative error is then ~1 %,
    // and the cost stays flat on long logs.
    const std::size_t stride = std::max<std::size_t>(1, (n - 2) / 20000);
    std::vector<double> d2;
    d2.reserve((n - 2) / stride + 1);
    double var = 0.0;
    for (int k = 0; k < 3; ++k) {
        d2.clear();
        for (std::size_t i = 1; i + 1 < n; i += stride)
            d2.push_back(std::abs(data.measured_nT[i - 1][sensor](k) -
                                  2.0 * data.measured_nT[i][sensor](k) +
                                  data.measured_nT[i + 1][sensor](k)));
        const auto mid = d2.begin() + long(d2.size() / 2);
        std::nth_element(d2.begin(), mid, d2.end());
        const double s = 1.4826 * *mid / std::sqrt(6.0);
        var += s * s / 3.0;
    }
    return std::sqrt(var);
}

ValidationSummary kFold(const FoldPlan& plan, const std::vector<double>& in_e2, int p,
                        const std::vector<int>& outliers, const FoldFit& fit_and_predict) {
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
    double in_sum = 0.0, held_sum = 0.0;
    long count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (skip[i] || !std::isfinite(held[i])) continue;
        in_sum += in_e2[i];
        held_sum += held[i];
        ++count;
    }
    if (count == 0) return ValidationSummary{};
    v.in_sample_rms = std::sqrt(in_sum / double(count * p));
    v.held_out_rms = std::sqrt(held_sum / double(count * p));
    return v;
}

ValidationSummary validatePaperComponents(const CalibrationData& data, const PaperData& d,
                                          const PairWeights& w, const double* x,
                                          const std::vector<int>& outliers, int K) {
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
    ValidationSummary v = kFold(plan, in_e2, 6, outliers, fit);
    if (v.folds < 2) return v;
    v.method = "k-fold by attitude cell (" + std::to_string(plan.cells) +
               " cells of sensor 1's field direction), weighted closed form per fold";
    v.unit = "nT/m";
    v.quantity = "C_T";
    v.quantity_unit = "nT/m";
    const std::vector<char> skip = excluded(n, outliers);
    double ct2 = 0.0;
    long count = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (!skip[i]) ct2 += held_ct[i] * held_ct[i], ++count;
    v.held_out_quantity_rms = count ? std::sqrt(ct2 / double(count)) : 0.0;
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
    return std::isfinite(from_diff) ? std::min(from_diff, from_fit) : from_fit;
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
    const double ratio = v.noise_floor > 0 ? v.held_out_quantity_rms / v.noise_floor : 0.0;
    std::vector<MessageArg> args = {MessageArg::str("quantity", v.quantity),
                                    MessageArg::num("held_out", v.held_out_quantity_rms),
                                    MessageArg::num("floor", v.noise_floor),
                                    MessageArg::str("unit", v.quantity_unit)};
    if (ratio <= 1.5) return makeMessage(MessageCode::CalNoiseFloor, std::move(args));
    args.push_back(MessageArg::num("ratio", ratio, "", 2));
    return makeMessage(MessageCode::CalAboveNoiseFloor, std::move(args));
}

}  // namespace tensorcal
