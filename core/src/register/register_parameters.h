// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A calibration's numbers as named parameters (register.h RegisterParameter).
#include <vector>

#include "tensorcal/calibration_file.h"
#include "tensorcal/register.h"

namespace tensorcal::reg {

std::vector<RegisterParameter> parametersOf(const CalibrationFile& file);

}  // namespace tensorcal::reg
