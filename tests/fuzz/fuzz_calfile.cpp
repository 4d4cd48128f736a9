// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz the calibration-file reader; what it accepts must write and read back.
#include <cstdint>
#include <string_view>

#include "tensorcal/calibration_file.h"

using namespace tensorcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const CalibrationFileResult r = parseCalibrationFile(text, "fuzz.json");
    if (!r.status.ok()) {
        if (r.status.message.empty()) __builtin_trap();
        return 0;
    }
    const CalibrationFileResult back = parseCalibrationFile(calibrationFileText(r.file), "again");
    if (!back.status.ok()) __builtin_trap();
    if (back.file.correction.sensors.size() != r.file.correction.sensors.size()) __builtin_trap();
    return 0;
}
