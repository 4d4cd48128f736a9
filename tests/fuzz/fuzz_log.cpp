// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz the log reader; what it accepts must survive write + read with the same samples.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "tensorcal/log_io.h"

using namespace tensorcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    LogReadOptions options;
    options.skip_bad_rows = size > 0 && (data[0] & 1);
    options.allow_empty = size > 0 && (data[0] & 2);
    const LogReadResult r = parseLog(text, "fuzz.csv", options);
    if (!r.status.ok()) {
        if (r.status.message.empty()) __builtin_trap();
        return 0;
    }
    std::string again = logHeaderText(r.log);
    for (std::size_t i = 0; i < r.log.samples.size(); ++i)
        again += logRowText(r.log, r.log.samples[i], i);
    LogReadOptions keep;
    keep.allow_empty = true;
    const LogReadResult back = parseLog(again, "again.csv", keep);
    if (!back.status.ok() || back.log.samples.size() != r.log.samples.size()) __builtin_trap();
    for (std::size_t i = 0; i < r.log.samples.size(); ++i) {
        const double a = r.log.samples[i].t_s, b = back.log.samples[i].t_s;
        if (std::memcmp(&a, &b, sizeof a) != 0) __builtin_trap();
    }
    return 0;
}
