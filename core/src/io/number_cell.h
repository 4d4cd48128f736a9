// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Decimal text to double for the log reader's hot path: fast_float (Debian's libfast-float-dev,
// the algorithm libstdc++'s from_chars uses) finds the number and where it stops, so each cell
// is scanned once. Results are from_chars' results bit for bit (tests/core/test_log_numbers).
#include <fast_float/fast_float.h>

#include <cmath>
#include <system_error>

namespace tensorcal::numbers {

// The finite number at the start of [b, e) when it ends at e or at a ','; nullptr otherwise
// (empty, text, inf or nan, out of range, zero), for the caller's slow path with its messages.
inline const char* numberCell(const char* b, const char* e, double& value) {
    const fast_float::from_chars_result r = fast_float::from_chars(b, e, value);
    // Zero goes the slow way too: from_chars calls an underflow ("1e-400") out of range.
    if (r.ec != std::errc() || r.ptr == b || !std::isfinite(value) || value == 0.0) return nullptr;
    if (r.ptr != e && *r.ptr != ',') return nullptr;
    return r.ptr;
}

}  // namespace tensorcal::numbers
