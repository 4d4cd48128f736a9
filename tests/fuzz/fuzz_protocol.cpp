// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz the serial parser in both modes with chunk sizes taken from the input.
#include <cstdint>
#include <string_view>
#include <vector>

#include "tensorcal/protocol.h"

using namespace tensorcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::size_t chunk = 1 + data[0] % 64;
    const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    for (LineMode mode : {LineMode::TCS, LineMode::CSV}) {
        StreamParser parser(mode, 1 + data[0] % 4, 64 + data[0]);
        std::vector<Sample> out;
        for (std::size_t i = 0; i < bytes.size(); i += chunk)
            parser.feed(bytes.substr(i, chunk), out);
        if (parser.counters().samples != out.size()) __builtin_trap();
        // Whole-buffer feeding must agree with chunked feeding.
        StreamParser whole(mode, 1 + data[0] % 4, 64 + data[0]);
        std::vector<Sample> all;
        whole.feed(bytes, all);
        if (all.size() != out.size()) __builtin_trap();
    }
    return 0;
}
