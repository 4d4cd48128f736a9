// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Residuals of the paper model, templated on the scalar so Ceres can differentiate them.
// Parameter layout per estimated sensor (12, scaled units, every entry acts in nT):
//   x[0..8] = dP row-major, measured in nT at the field magnitude (P = I + dP / Fs),
//   x[9..11] = Q in nT.
// Sensors 3 and 4 (indices 2, 3) are estimated; sensors 1 and 2 are the references.
#include <ceres/ceres.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "tensorcal/calibration.h"

namespace tensorcal::detail {

constexpr int kSensorParams = 12;
constexpr int kPaperParams = 24;

// Per-sample differences that every paper residual needs (precomputed once).
struct PaperSample {
    Eigen::Vector3d d13, d24;  // B1m - B3m, B2m - B4m (nT): keeps the small difference exact
    Eigen::Vector3d b3, b4;    // measured readings of the estimated sensors (nT)
};

struct PaperData {
    std::vector<PaperSample> samples;
    double field_scale_nT = 55000.0;  // Fs of the scaled parameterisation
    double inv_scale = 1.0 / 55000.0;
    double inv_Lx = 5.0, inv_Ly = 5.0;  // 1 / pair distance (1/m)
    // The smallest sd of one tensor component the data can show (noise_floor.h): two
    // readings' rounding over the shorter pair distance, nT/m. Robust scales never go below it.
    double noise_floor_nT_m = 0.0;
    // Per-sample weight of every cost below (attitude balance; empty = all 1): sample i's
    // residuals are multiplied by root_w[i] = sqrt(w_i), so every solver (closed form, LM, the
    // exact trust region, DA's fitness) minimises the same weighted sum.
    std::vector<double> weight, root_w;
    double rootWeight(std::size_t i) const { return root_w.empty() ? 1.0 : root_w[i]; }
    double sampleWeight(std::size_t i) const { return weight.empty() ? 1.0 : weight[i]; }
    void setWeights(std::vector<double> w);
};

// (B_ref - corrected B_est) / L for one sensor pair: one measured tensor column (nT/m).
template <typename T>
inline void tensorColumn(const T* x, const Eigen::Vector3d& d, const Eigen::Vector3d& b,
                         double inv_scale, double inv_L, T out[3]) {
    for (int k = 0; k < 3; ++k) {
        const T corr =
            (x[3 * k] * b[0] + x[3 * k + 1] * b[1] + x[3 * k + 2] * b[2]) * inv_scale + x[9 + k];
        out[k] = (d[k] - corr) * inv_L;
    }
}

// C_T of the completed tensor: columns gx, gy measured, z column by symmetry and zero trace.
template <typename T>
inline T ctOf(const T gx[3], const T gy[3]) {
    const T zz = gx[0] + gy[1];
    const T s = gx[0] * gx[0] + gx[1] * gx[1] + T(2.0) * gx[2] * gx[2] + gy[0] * gy[0] +
                gy[1] * gy[1] + T(2.0) * gy[2] * gy[2] + zz * zz;
    // The tiny floor keeps the derivative finite at C_T = 0 (1e-15 nT/m, far below noise).
    using std::sqrt;
    return sqrt(s + T(1e-30));
}

// I1 (sum of principal 2x2 minors) of the measured, non-symmetric completed tensor.
template <typename T>
inline T i1Of(const T gx[3], const T gy[3]) {
    // T00 = gx0, T10 = gx1, T20 = gx2, T01 = gy0, T11 = gy1, T21 = gy2,
    // T02 = T20, T12 = T21, T22 = -T00 - T11.
    const T t22 = -(gx[0] + gy[1]);
    return gx[0] * gy[1] - gy[0] * gx[1] + gy[1] * t22 - gy[2] * gy[2] + gx[0] * t22 -
           gx[2] * gx[2];
}

template <typename T>
inline T invariantResidual(const PaperData& d, const PaperSample& s, Objective obj, const T* x3,
                           const T* x4, const T& c) {
    T gx[3], gy[3];
    tensorColumn(x3, s.d13, s.b3, d.inv_scale, d.inv_Lx, gx);
    tensorColumn(x4, s.d24, s.b4, d.inv_scale, d.inv_Ly, gy);
    return (obj == Objective::I1 ? i1Of(gx, gy) : ctOf(gx, gy)) - c;
}

// One residual per sample of [begin, end): f_i - c with f = C_T or I1.
struct InvariantChunkCost {
    const PaperData* data;
    int begin, end;
    Objective objective;

    template <typename T>
    bool operator()(const T* x3, const T* x4, T* residuals) const {
        for (int i = begin; i < end; ++i)
            residuals[i - begin] =
                invariantResidual(*data, data->samples[i], objective, x3, x4, T(0.0)) *
                data->rootWeight(std::size_t(i));
        return true;
    }
    template <typename T>
    bool operator()(const T* x3, const T* x4, const T* c, T* residuals) const {
        for (int i = begin; i < end; ++i)
            residuals[i - begin] =
                invariantResidual(*data, data->samples[i], objective, x3, x4, c[0]) *
                data->rootWeight(std::size_t(i));
        return true;
    }
};

// The ct cost with c = 0 factored as a sum of squares: C_T^2 is the sum of the squared entries
// of the completed tensor, so 7 residuals per sample (T00, T10, sqrt2 T20, T01, T11, sqrt2 T21,
// T00 + T11) give exactly 0.5 sum C_T^2. Same cost and minimiser, but a full-rank Gauss-Newton
// model: the per-sample C_T residual's Jacobian has rank <= 9 at any point of a uniform field
// (each row is a quadratic form in the 4-vector (B, 1) on a sphere): Ceres' LM crawls on it,
// and the per-sample option needs the exact trust-region LM of trust_region.h.
struct CtSquaresChunkCost {
    const PaperData* data;
    int begin, end;

    template <typename T>
    bool operator()(const T* x3, const T* x4, T* r) const {
        const double root2 = std::sqrt(2.0);
        for (int i = begin; i < end; ++i) {
            const PaperSample& s = data->samples[i];
            T gx[3], gy[3];
            tensorColumn(x3, s.d13, s.b3, data->inv_scale, data->inv_Lx, gx);
            tensorColumn(x4, s.d24, s.b4, data->inv_scale, data->inv_Ly, gy);
            T* o = r + 7 * (i - begin);
            o[0] = gx[0];
            o[1] = gx[1];
            o[2] = root2 * gx[2];
            o[3] = gy[0];
            o[4] = gy[1];
            o[5] = root2 * gy[2];
            o[6] = gx[0] + gy[1];
            const double rw = data->rootWeight(std::size_t(i));
            if (rw != 1.0)
                for (int k = 0; k < 7; ++k) o[k] *= rw;
        }
        return true;
    }
};

// Three residuals per sample: one measured tensor column (pair 0: x column, 1: y column).
struct ComponentsChunkCost {
    const PaperData* data;
    int begin, end, pair;

    template <typename T>
    bool operator()(const T* x, T* residuals) const {
        for (int i = begin; i < end; ++i) {
            const PaperSample& s = data->samples[i];
            if (pair == 0)
                tensorColumn(x, s.d13, s.b3, data->inv_scale, data->inv_Lx,
                             residuals + 3 * (i - begin));
            else
                tensorColumn(x, s.d24, s.b4, data->inv_scale, data->inv_Ly,
                             residuals + 3 * (i - begin));
            const double rw = data->rootWeight(std::size_t(i));
            if (rw != 1.0)
                for (int k = 0; k < 3; ++k) residuals[3 * (i - begin) + k] *= rw;
        }
        return true;
    }
};

// The same residual with its (constant) analytic Jacobian.
class ComponentsAnalyticCost : public ceres::CostFunction {
  public:
    ComponentsAnalyticCost(const PaperData* data, int begin, int end, int pair)
        : functor_{data, begin, end, pair} {
        set_num_residuals(3 * (end - begin));
        mutable_parameter_block_sizes()->push_back(kSensorParams);
    }
    bool Evaluate(double const* const* parameters, double* residuals,
                  double** jacobians) const override;

  private:
    ComponentsChunkCost functor_;
};

// The per-sample C_T,i - c of InvariantChunkCost (objective ct) with its analytic Jacobian:
// dC/dg = (entry weights * g) / C, chained through the linear tensor columns. Parameter blocks
// x3, x4 and, when with_c, c.
class CtPerSampleAnalyticCost : public ceres::CostFunction {
  public:
    CtPerSampleAnalyticCost(const PaperData* data, int begin, int end, bool with_c)
        : data_(data), begin_(begin), end_(end), with_c_(with_c) {
        set_num_residuals(end - begin);
        mutable_parameter_block_sizes()->push_back(kSensorParams);
        mutable_parameter_block_sizes()->push_back(kSensorParams);
        if (with_c) mutable_parameter_block_sizes()->push_back(1);
    }
    bool Evaluate(double const* const* parameters, double* residuals,
                  double** jacobians) const override;

  private:
    const PaperData* data_;
    int begin_, end_;
    bool with_c_;
};

// [J r]^T [J r] (25 x 25) of a linear paper residual at x: components (6 per sample) or, with
// `entries`, the ct objective's 7 weighted tensor entries. Every row of J is a fixed weighting
// W of -u3 = -(b3 / Fs, 1) / Lx in one 4-block of x3 or -u4 in one of x4, so J^T J is
// assembled from the 4 x 4 sums of u3 u3^T, u4 u4^T, u3 u4^T weighted by M = W^T W:
// O(16 n) work instead of the O(625 n) of a generic Gram matrix. `rows` gets the row count.
// Each sample's rows count w_i times, w_i its sampleWeight() times `weights`[i] when given
// (the reweighted problem of IRLS).
Eigen::MatrixXd paperLinearGram(const PaperData& data, bool entries, const double* x, long* rows,
                                const std::vector<double>* weights = nullptr);

// 0.5 * sum of w_i times sample i's squared residuals at x (24 values, plus c when with_c).
double paperCost(const PaperData& data, Objective objective, const double* x, bool with_c);

}  // namespace tensorcal::detail
