// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Locating a dipole needs the array and the target still: a rotating array turns the Earth's
// field through sensor 1 by thousands of nT, which the dipole fit then explains as a target
// (a rotating log once came out "located" with an sd of 4.5e5 m). The test: sensor 1's field
// direction, against its median, turns by more than the noise explains.
#include <optional>
#include <vector>

#include "tensorcal/tensor.h"

namespace tensorcal::detail {

struct ArrayMotion {
    int first = 0, last = 0;  // samples (0-based) whose direction is off by more than the limit
    double angle_deg = 0.0;   // the largest turn from the median direction
    double limit_deg = 0.0;   // what the noise explains
};

// Sensor 1's noise from the MAD of k-th differences (the lowest order's, at least the
// readings' rounding); the limit is 10 such sds, and at least 1 nT, over the median |B|.
std::optional<ArrayMotion> arrayMotion(const std::vector<Readings>& raw_nT);

}  // namespace tensorcal::detail
