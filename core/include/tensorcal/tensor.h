// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Gradient tensor from an array's corrected readings (paper eq. 3-6) and its invariants (eq. 5).
#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "tensorcal/geometry.h"
#include "tensorcal/model.h"

namespace tensorcal {

constexpr int kMaxSensors = 4;
using Readings = std::array<Eigen::Vector3d, kMaxSensors>;  // per sensor, nT

// Tensor T_ij = dB_i / dx_j in nT/m. Measured columns come from the geometry's pairs; the
// cross has no z pair, so column z is completed by curl and divergence: T_xz = T_zx,
// T_yz = T_zy, T_zz = -T_xx - T_yy. T_xy and T_yx are both measured and kept as measured.
Eigen::Matrix3d gradientTensor(const ArrayGeometry& geometry, const Readings& corrected_nT);

struct Invariants {
    double I0 = 0.0;       // trace, nT/m
    double I1 = 0.0;       // sum of principal 2x2 minors, (nT/m)^2
    double I2 = 0.0;       // determinant, (nT/m)^3
    double CT_nT_m = 0.0;  // Frobenius norm sqrt(sum T_ij^2), nT/m
};

Invariants invariants(const Eigen::Matrix3d& tensor_nT_m);

// Corrected readings of one sample.
Readings applyCorrection(const ArrayCorrection& correction, const Readings& measured_nT);

// Invariants of every sample after applying `correction` (identity = raw).
std::vector<Invariants> invariantSeries(const ArrayGeometry& geometry,
                                        const ArrayCorrection& correction,
                                        std::span<const Readings> measured_nT);

// Field at the array centre: the mean of the corrected sensor readings.
Eigen::Vector3d centreField(const ArrayGeometry& geometry, const Readings& corrected_nT);

}  // namespace tensorcal
