#include "objectives.h"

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
        for (int k = 0; k < 3; ++k) {
            double* row = J + (3 * (i - functor_.begin) + k) * kSensorParams;
            for (int j = 0; j < 3; ++j) row[3 * k + j] = -b[j] * d.inv_scale * inv_L;
            row[9 + k] = -inv_L;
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
        residuals[row] = ct - c;
        if (Jc) Jc[row] = -1.0;
        if (!J3 && !J4) continue;
        // dC/dgx and dC/dgy, then dg/dx = -(b / Fs, 1) / L per column entry.
        const double zz = gx[0] + gy[1];
        const double wx[3] = {(gx[0] + zz) / ct, gx[1] / ct, 2.0 * gx[2] / ct};
        const double wy[3] = {gy[0] / ct, (gy[1] + zz) / ct, 2.0 * gy[2] / ct};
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

double paperCost(const PaperData& data, Objective objective, const double* x, bool with_c) {
    double sum = 0.0;
    if (objective == Objective::Components) {
        for (const PaperSample& s : data.samples) {
            double gx[3], gy[3];
            tensorColumn(x, s.d13, s.b3, data.inv_scale, data.inv_Lx, gx);
            tensorColumn(x + kSensorParams, s.d24, s.b4, data.inv_scale, data.inv_Ly, gy);
            for (int k = 0; k < 3; ++k) sum += gx[k] * gx[k] + gy[k] * gy[k];
        }
        return 0.5 * sum;
    }
    const double c = with_c ? x[kPaperParams] : 0.0;
    for (const PaperSample& s : data.samples) {
        const double r = invariantResidual(data, s, objective, x, x + kSensorParams, c);
        sum += r * r;
    }
    return 0.5 * sum;
}

}  // namespace tensorcal::detail
