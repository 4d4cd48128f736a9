// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz the log's metadata and header parser: any bytes after the signature line end in a
// message or a header within the limits, and an accepted header writes and reads back with the
// same geometry, metadata (plus the geometry keys the writer states) and columns.
#include <cstdint>
#include <string>
#include <string_view>

#include "tensorcal/log_io.h"

using namespace tensorcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text = "# tensorcal-log v1\n";
    text.append(reinterpret_cast<const char*>(data), size);
    LogReadOptions options;
    options.allow_empty = true;  // the header alone is the subject
    const LogReadResult r = parseLog(text, "fuzz.csv", options);
    if (!r.status.ok()) {
        if (r.status.message.empty()) __builtin_trap();
        return 0;
    }
    if (r.log.extra_names.size() + 13 > kMaxColumns) __builtin_trap();
    const LogReadResult back = parseLog(logHeaderText(r.log), "again.csv", options);
    if (!back.status.ok()) __builtin_trap();
    if (back.log.extra_names != r.log.extra_names) __builtin_trap();
    if (back.log.geometry.sensorCount() != r.log.geometry.sensorCount()) __builtin_trap();
    if (back.log.geometry.layout != r.log.geometry.layout ||
        back.log.geometry.baseline_m != r.log.geometry.baseline_m)
        __builtin_trap();
    // The writer states the geometry even where the header left it to the defaults (a cross
    // without baseline_m gets "# baseline_m=0.2"): such a geometry key may be added, every
    // other key comes back (found with -seed=1: '# balnisee_m=0.2' beside no baseline_m).
    std::size_t added = 0;
    for (const char* key : {"layout", "baseline_m"})
        added += back.log.meta(key) != nullptr && r.log.meta(key) == nullptr;
    if (back.log.metadata.size() != r.log.metadata.size() + added) __builtin_trap();
    return 0;
}
