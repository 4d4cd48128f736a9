// SPDX-License-Identifier: GPL-3.0-or-later
// Closed form of the components objective: in a uniform field every measured tensor column is
// zero, so P3 B3m + Q3 = B1m and P4 B4m + Q4 = B2m. Each row of [P | Q] is an independent
// 4-unknown linear least-squares problem sharing one design matrix per sensor.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "calibration/calibration_internal.h"
#include "calibration/noise_floor.h"

namespace tensorcal::detail {

PaperData makePaperData(const CalibrationData& data) {
    PaperData d;
    d.samples.reserve(data.measured_nT.size());
    std::vector<double> mags;
    mags.reserve(2 * data.measured_nT.size());
    for (const Readings& r : data.measured_nT) {
        d.samples.push_back({r[0] - r[2], r[1] - r[3], r[2], r[3]});
        mags.push_back(r[0].norm());
        mags.push_back(r[1].norm());
    }
    if (!mags.empty()) {
        std::nth_element(mags.begin(), mags.begin() + mags.size() / 2, mags.end());
        const double median = mags[mags.size() / 2];
        if (median > 0.0 && std::isfinite(median)) d.field_scale_nT = median;
    }
    d.inv_scale = 1.0 / d.field_scale_nT;
    for (const GradientPair& p : data.geometry.pairs) {
        if (p.axis == 0) d.inv_Lx = 1.0 / p.distance_m;
        if (p.axis == 1) d.inv_Ly = 1.0 / p.distance_m;
    }
    const double reading =
        readingFloorSigma_nT(readingQuantum_nT(data.measured_nT, kMaxSensors), d.field_scale_nT);
    d.noise_floor_nT_m = std::sqrt(2.0) * reading * std::max(d.inv_Lx, d.inv_Ly);
    return d;
}

void componentsRFactor(const PaperData& d, RFactor* rf, const PairWeights* w) {
    // The components Jacobian is block diagonal: for sensor s and row k, the 4 parameters
    // (dP row k, Q k) see the design -[B / Fs, 1] / L. Stacking each block's R factor gives
    // the R factor of the whole Jacobian without forming its 6N x 24 rows.
    const Eigen::Index n = static_cast<Eigen::Index>(d.samples.size());
    for (int pair = 0; pair < 2; ++pair) {
        RFactor block(4);
        Eigen::MatrixXd A(n, 4);
        const double inv_L = pair == 0 ? d.inv_Lx : d.inv_Ly;
        for (Eigen::Index i = 0; i < n; ++i) {
            const Eigen::Vector3d& b = pair == 0 ? d.samples[i].b3 : d.samples[i].b4;
            const double r = w && !w->empty() ? std::sqrt(w->w[pair][std::size_t(i)]) : 1.0;
            A.row(i) << -r * b.transpose() * d.inv_scale * inv_L, -r * inv_L;
        }
        block.addRows(A);
        for (int k = 0; k < 3; ++k) {
            Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(4, rf->params());
            const int base = pair * kSensorParams;
            rows.block(0, base + 3 * k, 4, 3) = block.R().leftCols(3);
            rows.col(base + 9 + k) = block.R().col(3);
            rf->addRows(rows);
        }
    }
}

bool solveComponentsLinear(const PaperData& d, double x[kPaperParams]) {
    const Eigen::Index n = static_cast<Eigen::Index>(d.samples.size());
    bool full_rank = true;
    for (int pair = 0; pair < 2; ++pair) {
        Eigen::MatrixXd A(n, 4);
        Eigen::MatrixXd rhs(n, 3);
        for (Eigen::Index i = 0; i < n; ++i) {
            const PaperSample& s = d.samples[i];
            const Eigen::Vector3d& b = pair == 0 ? s.b3 : s.b4;
            A.row(i) << b.transpose() * d.inv_scale, 1.0;
            rhs.row(i) = (pair == 0 ? s.d13 : s.d24).transpose();
        }
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
        cod.setThreshold(1e-12);
        if (cod.rank() < 4) full_rank = false;
        const Eigen::MatrixXd sol = cod.solve(rhs);  // 4 x 3: column k = row k of [dP | Q]
        double* xs = x + pair * kSensorParams;
        for (int k = 0; k < 3; ++k) {
            for (int j = 0; j < 3; ++j) xs[3 * k + j] = sol(j, k);
            xs[9 + k] = sol(3, k);
        }
    }
    return full_rank;
}

}  // namespace tensorcal::detail
