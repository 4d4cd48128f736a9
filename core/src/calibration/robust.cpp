// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/robust.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <boost/math/distributions/chi_squared.hpp>
#include <chrono>
#include <cmath>
#include <iterator>
#include <sstream>
#include <utility>

namespace tensorcal::detail {
namespace {

// The 7-entry row of one sample's pair design: [A | rhs], A = (b / Fs, 1), rhs = B_ref - B_est.
inline void pairRow(const PaperData& d, const PaperSample& s, int pair, double row[7]) {
    const Eigen::Vector3d& b = pair == 0 ? s.b3 : s.b4;
    const Eigen::Vector3d& rhs = pair == 0 ? s.d13 : s.d24;
    for (int k = 0; k < 3; ++k) row[k] = b(k) * d.inv_scale, row[4 + k] = rhs(k);
    row[3] = 1.0;
}

// Lower triangle, row-major packed: 28 entries. Plain loops: Eigen's rankUpdate of a fixed
// 7-vector is an out-of-line call per sample, several times slower on 1e5 samples.
constexpr int kPacked = 28;
inline void addOuter(double acc[kPacked], const double row[7], double w) {
    int k = 0;
    for (int r = 0; r < 7; ++r) {
        const double wr = w * row[r];
        for (int c = 0; c <= r; ++c) acc[k++] += wr * row[c];
    }
}
Gram7 unpack(const double acc[kPacked]) {
    Gram7 G;
    int k = 0;
    for (int r = 0; r < 7; ++r)
        for (int c = 0; c <= r; ++c) G(r, c) = G(c, r) = acc[k++];
    return G;
}

}  // namespace

std::vector<Gram7> pairGrams(const PaperData& d, const std::vector<double>* w, int pair,
                             const std::vector<int>* fold, int folds) {
    std::vector<double> acc(std::size_t(std::max(folds, 1)) * kPacked, 0.0);
    double row[7];
    for (std::size_t i = 0; i < d.samples.size(); ++i) {
        const double wi = w ? (*w)[i] : 1.0;
        if (wi == 0.0) continue;
        pairRow(d, d.samples[i], pair, row);
        addOuter(acc.data() + (fold ? std::size_t((*fold)[i]) * kPacked : 0), row, wi);
    }
    std::vector<Gram7> out;
    for (int f = 0; f < std::max(folds, 1); ++f) out.push_back(unpack(acc.data() + f * kPacked));
    return out;
}

bool solveFromGram(const Gram7& G, double xs[kSensorParams]) {
    const Eigen::Matrix4d N = G.topLeftCorner<4, 4>();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(N, Eigen::EigenvaluesOnly);
    const double lo = es.eigenvalues()(0), hi = es.eigenvalues()(3);
    // The normal equations square the condition number: fine up to cond(A) ~ 1e4 (the
    // rotations of a calibration), else the caller takes the weighted QR.
    if (!(lo > hi * 1e-8)) return false;
    const Eigen::Matrix<double, 4, 3> sol = N.ldlt().solve(G.topRightCorner<4, 3>());
    for (int k = 0; k < 3; ++k) {
        for (int j = 0; j < 3; ++j) xs[3 * k + j] = sol(j, k);
        xs[9 + k] = sol(3, k);
    }
    return true;
}

double chi2Median(int p) {
    switch (p) {
        case 1:
            return 0.454936;
        case 2:
            return 1.386294;
        case 3:
            return 2.365974;
        case 6:
            return 5.348121;
        default:
            return p * std::pow(1.0 - 2.0 / (9.0 * p), 3.0);  // Wilson-Hilferty
    }
}

double chi2UpperQuantile(int p, double tail) {
    const boost::math::chi_squared_distribution<double> chi2(std::max(p, 1));
    return boost::math::quantile(boost::math::complement(chi2, std::clamp(tail, 1e-300, 0.5)));
}

double outlierThreshold(int p, std::size_t n) {
    return chi2UpperQuantile(p, kOutlierFamilyAlpha / double(std::max<std::size_t>(n, 1)));
}

double madScale(std::span<const double> e2, int p, const std::vector<double>* weights) {
    if (e2.empty()) return 0.0;
    if (weights && weights->size() == e2.size()) {
        // The weighted median: the smallest e2 at which the weight at or below reaches half,
        // by selection (O(n); a sort was most of a balanced 100 000-sample fit's extra cost).
        std::vector<std::pair<double, double>> v(e2.size());
        double need = 0.0;
        for (std::size_t i = 0; i < e2.size(); ++i) {
            v[i] = {e2[i], (*weights)[i]};
            need += 0.5 * (*weights)[i];
        }
        auto first = v.begin(), last = v.end();
        while (last - first > 1) {
            const auto mid = first + (last - first) / 2;
            std::nth_element(first, mid, last);
            double below = 0.0;
            for (auto it = first; it != mid; ++it) below += it->second;
            if (below >= need) {
                last = mid;
            } else if (below + mid->second >= need) {
                return std::sqrt(std::max(0.0, mid->first) / chi2Median(p));
            } else {
                need -= below + mid->second;
                first = mid + 1;
            }
        }
        // One element left (or none, by rounding of the weight sums: the last one passed).
        const double value = (first != last ? first : std::prev(first))->first;
        return std::sqrt(std::max(0.0, value) / chi2Median(p));
    }
    std::vector<double> v(e2.begin(), e2.end());
    const auto mid = v.begin() + long(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return std::sqrt(std::max(0.0, *mid) / chi2Median(p));
}

double lossScale(RobustLoss loss, double sigma, int p) {
    const double root_p = std::sqrt(double(p));
    return (loss == RobustLoss::Cauchy ? 2.385 : 1.345) * sigma * root_p;
}

double robustWeight(RobustLoss loss, double s, double a) {
    if (loss == RobustLoss::None || !(a > 0.0)) return 1.0;
    if (loss == RobustLoss::Huber) return s <= a * a ? 1.0 : a / std::sqrt(s);
    return 1.0 / (1.0 + s / (a * a));
}

std::unique_ptr<ceres::LossFunction> makeLoss(RobustLoss loss, double a) {
    if (loss == RobustLoss::Huber) return std::make_unique<ceres::HuberLoss>(a);
    if (loss == RobustLoss::Cauchy) return std::make_unique<ceres::CauchyLoss>(a);
    return nullptr;
}

double robustCost(RobustLoss loss, std::span<const double> e2, double sigma, int p,
                  const std::vector<double>* weights) {
    const auto rho = makeLoss(loss, lossScale(loss, sigma, p));
    double c = 0.0;
    for (std::size_t i = 0; i < e2.size(); ++i) {
        double r[3] = {e2[i], 1.0, 0.0};
        if (rho) rho->Evaluate(e2[i], r);
        c += 0.5 * r[0] * (weights ? (*weights)[i] : 1.0);
    }
    return c;
}

std::vector<int> outlierSamples(std::span<const double> e2, double sigma, int p) {
    std::vector<int> out;
    const double limit = sigma * sigma * outlierThreshold(p, e2.size());
    if (!(sigma > 0.0)) return out;
    for (std::size_t i = 0; i < e2.size(); ++i)
        if (e2[i] > limit) out.push_back(int(i));
    return out;
}

std::vector<double> componentsResidual2(const PaperData& d, const double* x, int pair) {
    std::vector<double> e2(d.samples.size());
    const double* xs = x + pair * kSensorParams;
    for (std::size_t i = 0; i < d.samples.size(); ++i) {
        const PaperSample& s = d.samples[i];
        double g[3];
        if (pair == 0)
            tensorColumn(xs, s.d13, s.b3, d.inv_scale, d.inv_Lx, g);
        else
            tensorColumn(xs, s.d24, s.b4, d.inv_scale, d.inv_Ly, g);
        e2[i] = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    }
    return e2;
}

bool solveComponentsWeighted(const PaperData& d, const PairWeights& w, double x[kPaperParams]) {
    bool full_rank = true;
    for (int pair = 0; pair < 2; ++pair) {
        const std::vector<double>* wp = w.empty() ? nullptr : &w.w[pair];
        double* xs = x + pair * kSensorParams;
        if (solveFromGram(pairGrams(d, wp, pair).front(), xs)) continue;
        const Eigen::Index n = Eigen::Index(d.samples.size());
        Eigen::MatrixXd A(n, 4), rhs(n, 3);
        for (Eigen::Index i = 0; i < n; ++i) {
            const PaperSample& s = d.samples[std::size_t(i)];
            const double r = std::sqrt(wp ? (*wp)[std::size_t(i)] : 1.0);
            const Eigen::Vector3d& b = pair == 0 ? s.b3 : s.b4;
            A.row(i) << r * b.transpose() * d.inv_scale, r;
            rhs.row(i) = r * (pair == 0 ? s.d13 : s.d24).transpose();
        }
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
        cod.setThreshold(1e-12);
        if (cod.rank() < 4) full_rank = false;
        const Eigen::Matrix<double, 4, 3> sol = cod.solve(rhs);
        for (int k = 0; k < 3; ++k) {
            for (int j = 0; j < 3; ++j) xs[3 * k + j] = sol(j, k);
            xs[9 + k] = sol(3, k);
        }
    }
    return full_rank;
}

std::vector<double> plausibleReadings(const PaperData& d) {
    const std::size_t n = d.samples.size();
    std::vector<double> keep(n, 1.0);
    std::array<std::vector<double>, 4> mag;
    for (auto& m : mag) m.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const PaperSample& s = d.samples[i];
        mag[0][i] = (s.d13 + s.b3).norm(), mag[1][i] = (s.d24 + s.b4).norm();
        mag[2][i] = s.b3.norm(), mag[3][i] = s.b4.norm();
    }
    std::vector<double> tmp;
    for (const auto& m : mag) {
        tmp = m;
        std::nth_element(tmp.begin(), tmp.begin() + long(n / 2), tmp.end());
        const double median = tmp[n / 2];
        for (double& v : tmp) v = std::abs(v - median);
        std::nth_element(tmp.begin(), tmp.begin() + long(n / 2), tmp.end());
        const double mad = std::max(1.4826 * tmp[n / 2], kMinMagnitudeSpread * median);
        for (std::size_t i = 0; i < n; ++i)
            if (!(std::abs(m[i] - median) <= kGrossMagnitudeMads * mad)) keep[i] = 0.0;
    }
    return keep;
}

namespace {

constexpr int kTrimSteps = 4;       // concentration steps: each can only lower the trimmed sum
constexpr double kTrimKeep = 0.75;  // of the samples, the best-fitting; breakdown 25 %

// A start no wild cell can pull: concentration steps of least trimmed squares (Rousseeuw and
// Van Driessen), per pair a least-squares fit to the 75 % of samples that fit the previous
// one best. From the plain closed form one reading of 1e8 nT among 360 swamps every
// residual, and the MAD scale with it (6.5e4 nT/m against 0.7): the loss then never bites.
void trimmedStart(const PaperData& d, double x[kPaperParams], const std::vector<double>* bw,
                  const std::vector<double>& sane) {
    const std::size_t n = d.samples.size();
    if (n < 4 * kSensorParams) return;  // too few to leave a quarter out
    // A clean start needs no trimming: every reading plausible and no residual past the
    // outlier threshold (most logs; the trimming would cost five more passes over them).
    bool clean = std::find(sane.begin(), sane.end(), 0.0) == sane.end();
    for (int pair = 0; clean && pair < 2; ++pair) {
        const std::vector<double> e2 = componentsResidual2(d, x, pair);
        const double sigma = flooredScale(madScale(e2, 3, bw), d.noise_floor_nT_m);
        clean = outlierSamples(e2, sigma, 3).empty();
    }
    if (clean) return;
    PairWeights w;
    for (int pair = 0; pair < 2; ++pair) {
        w.w[pair] = sane;
        if (bw)
            for (std::size_t i = 0; i < n; ++i) w.w[pair][i] *= (*bw)[i];
    }
    solveComponentsWeighted(d, w, x);
    std::vector<double> sorted;
    for (int step = 0; step < kTrimSteps; ++step) {
        for (int pair = 0; pair < 2; ++pair) {
            const std::vector<double> e2 = componentsResidual2(d, x, pair);
            sorted = e2;
            const auto keep = sorted.begin() + long(kTrimKeep * double(n));
            std::nth_element(sorted.begin(), keep, sorted.end());
            w.w[pair].resize(n);
            for (std::size_t i = 0; i < n; ++i)
                w.w[pair][i] = (e2[i] <= *keep ? sane[i] : 0.0) * (bw ? (*bw)[i] : 1.0);
        }
        solveComponentsWeighted(d, w, x);
    }
}

}  // namespace

RobustRefit robustComponentsRefit(const PaperData& d, RobustLoss loss, double x[kPaperParams],
                                  const std::vector<double>& balance) {
    const std::vector<double>* bw = balance.empty() ? nullptr : &balance;
    const auto t0 = std::chrono::steady_clock::now();
    RobustRefit out;
    out.stage.stage = "robust-refit";
    const std::size_t n = d.samples.size();
    std::vector<double> e2[2];
    auto measure = [&] {
        for (int pair = 0; pair < 2; ++pair) {
            e2[pair] = componentsResidual2(d, x, pair);
            out.sigma_pair[pair] = flooredScale(madScale(e2[pair], 3, bw), d.noise_floor_nT_m);
        }
    };
    auto cost = [&] {  // the robust cost at the current weights' scale
        double c = 0.0;
        for (int pair = 0; pair < 2; ++pair) {
            c += robustCost(loss, e2[pair], out.sigma_pair[pair], 3, bw);
        }
        return c;
    };
    // Implausible readings stay out (weight 0): Huber bounds a residual's pull, not a
    // leverage point's, and a 1e8 nT reading is one.
    const std::vector<double> sane = plausibleReadings(d);
    trimmedStart(d, x, bw, sane);
    measure();
    out.stage.initial_cost = cost();
    double step = 0.0;
    int it = 0;
    const int max_iterations = 100;
    for (; it < max_iterations; ++it) {
        for (int pair = 0; pair < 2; ++pair) {
            const double a = lossScale(loss, out.sigma_pair[pair], 3);
            out.weights.w[pair].resize(n);
            for (std::size_t i = 0; i < n; ++i)
                out.weights.w[pair][i] =
                    robustWeight(loss, e2[pair][i], a) * (bw ? balance[i] : 1.0) * sane[i];
        }
        double next[kPaperParams];
        std::copy(x, x + kPaperParams, next);
        solveComponentsWeighted(d, out.weights, next);
        step = 0.0;
        for (int k = 0; k < kPaperParams; ++k) step = std::max(step, std::abs(next[k] - x[k]));
        std::copy(next, next + kPaperParams, x);
        measure();
        if (step < 1e-6) break;
    }
    out.stage.iterations = std::min(it + 1, max_iterations);
    out.stage.evaluations = out.stage.iterations;
    out.stage.converged = step < 1e-6;
    out.stage.final_cost = cost();
    for (int pair = 0; pair < 2; ++pair) {  // the weights at the solution
        const double a = lossScale(loss, out.sigma_pair[pair], 3);
        for (std::size_t i = 0; i < n; ++i)
            out.weights.w[pair][i] =
                robustWeight(loss, e2[pair][i], a) * (bw ? balance[i] : 1.0) * sane[i];
    }
    out.sigma = std::sqrt(
        0.5 * (out.sigma_pair[0] * out.sigma_pair[0] + out.sigma_pair[1] * out.sigma_pair[1]));
    std::vector<char> flagged(n, 0);
    for (std::size_t i = 0; i < n; ++i) flagged[i] = sane[i] == 0.0;
    for (int pair = 0; pair < 2; ++pair)
        for (int i : outlierSamples(e2[pair], out.sigma_pair[pair], 3)) flagged[std::size_t(i)] = 1;
    for (std::size_t i = 0; i < n; ++i)
        if (flagged[i]) out.outliers.push_back(int(i));
    std::ostringstream msg;
    msg << toString(loss) << " loss scaled by the MAD noise (" << out.sigma_pair[0] << ", "
        << out.sigma_pair[1] << " nT/m per component), reweighted closed form; last step " << step
        << " (scaled nT)" << (out.stage.converged ? "" : ": iteration limit");
    out.stage.message = msg.str();
    out.stage.stop = out.stage.converged ? makeMessage(MessageCode::CalStopWeightsSettled,
                                                       {MessageArg::num("tolerance", 1e-6)})
                                         : makeMessage(MessageCode::CalStopIterationLimit,
                                                       {MessageArg::count("max", max_iterations)});
    out.stage.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace tensorcal::detail
