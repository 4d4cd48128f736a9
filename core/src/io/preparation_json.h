// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The calibration file's "preparation" object: the time window, each excluded range with its
// reason and sample count, the totals, and the rows the reader skipped (docs/formats.md,
// "Calibration file").
#include <nlohmann/json.hpp>
#include <string>

#include "tensorcal/data_preparation.h"
#include "tensorcal/log_io.h"

namespace tensorcal::detail {

nlohmann::ordered_json preparationJson(const PreparationSummary& s);
// False with `why` ("preparation.excluded[2].reason: ...") when the object is malformed.
bool preparationFromJson(const nlohmann::ordered_json& j, PreparationSummary* out,
                         std::string* why);

}  // namespace tensorcal::detail
