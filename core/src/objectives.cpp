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
