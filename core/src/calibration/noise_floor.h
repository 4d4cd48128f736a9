// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The smallest noise the data can show. A device sends short decimals (47450.1 at a 0.1 nT
// step): the rounding is uniform noise of sd q / sqrt(12) per component, which a robust
// scale must never go below, or noise-free and quantised logs flag their rounding as
// outliers. Full-precision data still carry double rounding, a few ulps of the field.
#include <vector>

#include "tensorcal/tensor.h"

namespace tensorcal::detail {

// The decimal step every reading of the first samples is a multiple of (1e-k nT, k = 0..9);
// 0 when they carry more digits than that (full precision).
double readingQuantum_nT(const std::vector<Readings>& measured, int sensors);
double readingQuantum_nT(const std::vector<Eigen::Vector3d>& readings);

// One reading component's rounding sd: q / sqrt(12), and at least 8 ulps of field_nT.
double readingFloorSigma_nT(double quantum_nT, double field_nT);

}  // namespace tensorcal::detail
