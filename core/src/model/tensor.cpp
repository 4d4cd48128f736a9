// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/tensor.h"

#include <Eigen/LU>  // determinant()

namespace tensorcal {

Eigen::Matrix3d gradientTensor(const ArrayGeometry& geometry, const Readings& b_nT) {
    Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
    bool measured[3] = {false, false, false};
    for (const GradientPair& p : geometry.pairs) {
        T.col(p.axis) = (b_nT[p.plus] - b_nT[p.minus]) / p.distance_m;
        measured[p.axis] = true;
    }
    if (!measured[2]) {  // curl-free and divergence-free completion
        T(0, 2) = T(2, 0);
        T(1, 2) = T(2, 1);
        T(2, 2) = -T(0, 0) - T(1, 1);
    }
    return T;
}

Invariants invariants(const Eigen::Matrix3d& T) {
    Invariants inv;
    inv.I0 = T.trace();
    inv.I1 = T(0, 0) * T(1, 1) - T(0, 1) * T(1, 0) + T(1, 1) * T(2, 2) - T(1, 2) * T(2, 1) +
             T(0, 0) * T(2, 2) - T(0, 2) * T(2, 0);
    inv.I2 = T.determinant();
    inv.CT_nT_m = T.norm();
    return inv;
}

Readings applyCorrection(const ArrayCorrection& correction, const Readings& measured_nT) {
    Readings out = measured_nT;
    const std::size_t n = std::min<std::size_t>(correction.sensors.size(), kMaxSensors);
    for (std::size_t i = 0; i < n; ++i) out[i] = correction.sensors[i].apply(measured_nT[i]);
    return out;
}

std::vector<Invariants> invariantSeries(const ArrayGeometry& geometry,
                                        const ArrayCorrection& correction,
                                        std::span<const Readings> measured_nT) {
    std::vector<Invariants> out;
    out.reserve(measured_nT.size());
    for (const Readings& r : measured_nT)
        out.push_back(invariants(gradientTensor(geometry, applyCorrection(correction, r))));
    return out;
}

Eigen::Vector3d centreField(const ArrayGeometry& geometry, const Readings& corrected_nT) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const int n = geometry.sensorCount();
    for (int i = 0; i < n; ++i) sum += corrected_nT[i];
    return n > 0 ? Eigen::Vector3d(sum / n) : sum;
}

}  // namespace tensorcal
