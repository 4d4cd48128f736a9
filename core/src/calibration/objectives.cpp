// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/objectives.h"

namespace tensorcal::detail {

bool ComponentsAnalyticCost::Evaluate(double const* const* parameters, double* residuals,
                                      double** jacobians) const {
    functor_(parameters[0], residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    const PaperData& d = *functor_.data;
    const double inv_L = functor_.pair == 0 ? d.inv_Lx : d.inv_Ly;
    double* J = jacobians[0];
    const int rows = 3 * (functor_.end - functor_.begin);
    std::fill(J, J + rows * kSensorParams, 0.0);
    for (int i = functor_.begin; i < functor_.end; ++i) {
        const PaperSample& s = d.samples[i];
        const Eigen::Vector3d& b = functor_.pair == 0 ? s.b3 : s.b4;
        const double a = inv_L * d.rootWeight(std::size_t(i));
        for (int k = 0; k < 3; ++k) {
            double* row = J + (3 * (i - functor_.begin) + k) * kSensorParams;
            for (int j = 0; j < 3; ++j) row[3 * k + j] = -b[j] * d.inv_scale * a;
            row[9 + k] = -a;
        }
    }
    return true;
}

bool CtPerSampleAnalyticCost::Evaluate(double const* const* parameters, double* residuals,
                                       double** jacobians) const {
    const PaperData& d = *data_;
    const double* x3 = parameters[0];
    const double* x4 = parameters[1];
    const double c = with_c_ ? parameters[2][0] : 0.0;
    double* J3 = jacobians ? jacobians[0] : nullptr;
    double* J4 = jacobians ? jacobians[1] : nullptr;
    double* Jc = jacobians && with_c_ ? jacobians[2] : nullptr;
    for (int i = begin_; i < end_; ++i) {
        const PaperSample& s = d.samples[i];
        double gx[3], gy[3];
        tensorColumn(x3, s.d13, s.b3, d.inv_scale, d.inv_Lx, gx);
        tensorColumn(x4, s.d24, s.b4, d.inv_scale, d.inv_Ly, gy);
        const double ct = ctOf(gx, gy);
        const int row = i - begin_;
        const double rw = d.rootWeight(std::size_t(i));
        residuals[row] = (ct - c) * rw;
        if (Jc) Jc[row] = -rw;
        if (!J3 && !J4) continue;
        // dC/dgx and dC/dgy, then dg/dx = -(b / Fs, 1) / L per column entry.
        const double zz = gx[0] + gy[1];
        const double wx[3] = {rw * (gx[0] + zz) / ct, rw * gx[1] / ct, rw * 2.0 * gx[2] / ct};
        const double wy[3] = {rw * gy[0] / ct, rw * (gy[1] + zz) / ct, rw * 2.0 * gy[2] / ct};
        auto fill = [&d](double* out, const double w[3], const Eigen::Vector3d& b, double inv_L) {
            for (int k = 0; k < 3; ++k) {
                const double a = -w[k] * inv_L;
                for (int j = 0; j < 3; ++j) out[3 * k + j] = a * b[j] * d.inv_scale;
                out[9 + k] = a;
            }
        };
        if (J3) fill(J3 + row * kSensorParams, wx, s.b3, d.inv_Lx);
        if (J4) fill(J4 + row * kSensorParams, wy, s.b4, d.inv_Ly);
    }
    return true;
}

Eigen::MatrixXd paperLinearGram(const PaperData& d, bool entries, const double* x, long* rows,
                                const std::vector<double>* weights) {
    // M = W^T W over g = (gx0, gx1, gx2, gy0, gy1, gy2).
    Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Identity();
    if (entries) {
        Eigen::Matrix<double, 7, 6> W = Eigen::Matrix<double, 7, 6>::Zero();
        const double root2 = std::sqrt(2.0);
        const double diag[6] = {1.0, 1.0, root2, 1.0, 1.0, root2};
        for (int a = 0; a < 6; ++a) W(a, a) = diag[a];
        W(6, 0) = W(6, 4) = 1.0;  // Bzz = -(Bxx + Byy)
        M = W.transpose() * W;
    }
    Eigen::Matrix4d S33 = Eigen::Matrix4d::Zero(), S44 = S33, S34 = S33;
    Eigen::Matrix<double, 4, 6> T = Eigen::Matrix<double, 4, 6>::Zero();  // sums of u (M g)_a
    double rr = 0.0;
    for (std::size_t i = 0; i < d.samples.size(); ++i) {
        const PaperSample& s = d.samples[i];
        const double w = (weights ? (*weights)[i] : 1.0) * d.sampleWeight(i);
        if (w == 0.0) continue;
        Eigen::Matrix<double, 6, 1> g;
        tensorColumn(x, s.d13, s.b3, d.inv_scale, d.inv_Lx, g.data());
        tensorColumn(x + kSensorParams, s.d24, s.b4, d.inv_scale, d.inv_Ly, g.data() + 3);
        const Eigen::Vector4d u3(s.b3[0] * d.inv_scale * d.inv_Lx, s.b3[1] * d.inv_scale * d.inv_Lx,
                                 s.b3[2] * d.inv_scale * d.inv_Lx, d.inv_Lx);
        const Eigen::Vector4d u4(s.b4[0] * d.inv_scale * d.inv_Ly, s.b4[1] * d.inv_scale * d.inv_Ly,
                                 s.b4[2] * d.inv_scale * d.inv_Ly, d.inv_Ly);
        const Eigen::Matrix<double, 6, 1> h = w * (M * g);
        const Eigen::Vector4d wu3 = w * u3;
        rr += g.dot(h);
        S33.noalias() += wu3 * u3.transpose();
        S44.noalias() += (w * u4) * u4.transpose();
        S34.noalias() += wu3 * u4.transpose();
        T.leftCols<3>().noalias() += u3 * h.head<3>().transpose();
        T.rightCols<3>().noalias() += u4 * h.tail<3>().transpose();
    }
    // The 4 parameters g_a depends on: (3k, 3k+1, 3k+2, 9+k) of x3 (a = k) or x4 (a = 3 + k).
    auto index = [](int a, int i) {
        const int k = a % 3, base = a < 3 ? 0 : kSensorParams;
        return base + (i < 3 ? 3 * k + i : 9 + k);
    };
    constexpr int p = kPaperParams;
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(p + 1, p + 1);
    for (int a = 0; a < 6; ++a) {
        for (int b = 0; b < 6; ++b) {
            if (M(a, b) == 0.0) continue;
            const Eigen::Matrix4d S =
                a < 3 ? (b < 3 ? S33 : S34) : (b < 3 ? Eigen::Matrix4d(S34.transpose()) : S44);
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) gram(index(a, i), index(b, j)) += M(a, b) * S(i, j);
        }
        for (int i = 0; i < 4; ++i) {
            gram(index(a, i), p) = -T(i, a);
            gram(p, index(a, i)) = -T(i, a);
        }
    }
    gram(p, p) = rr;
    *rows = long(d.samples.size()) * (entries ? 7 : 6);
    return gram;
}

double paperCost(const PaperData& data, Objective objective, const double* x, bool with_c) {
    double sum = 0.0;
    const double c = with_c ? x[kPaperParams] : 0.0;
    for (std::size_t i = 0; i < data.samples.size(); ++i) {
        const PaperSample& s = data.samples[i];
        double e2 = 0.0;
        if (objective == Objective::Components) {
            double gx[3], gy[3];
            tensorColumn(x, s.d13, s.b3, data.inv_scale, data.inv_Lx, gx);
            tensorColumn(x + kSensorParams, s.d24, s.b4, data.inv_scale, data.inv_Ly, gy);
            for (int k = 0; k < 3; ++k) e2 += gx[k] * gx[k] + gy[k] * gy[k];
        } else {
            const double r = invariantResidual(data, s, objective, x, x + kSensorParams, c);
            e2 = r * r;
        }
        sum += data.sampleWeight(i) * e2;
    }
    return 0.5 * sum;
}

void PaperData::setWeights(std::vector<double> w) {
    weight = std::move(w);
    root_w.resize(weight.size());
    for (std::size_t i = 0; i < weight.size(); ++i) root_w[i] = std::sqrt(weight[i]);
}

}  // namespace tensorcal::detail
