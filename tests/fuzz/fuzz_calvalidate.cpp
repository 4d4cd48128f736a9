// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz the calibration-file validator: a correction it accepts turns every reading the log
// reader accepts into a finite one, and the file written with it reads back.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"

using namespace tensorcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    constexpr std::size_t kPerSensor = 12 * sizeof(double);
    if (size < kPerSensor) return 0;
    ArrayCorrection c;
    c.sensors.resize(4);
    for (std::size_t i = 0; i < 4; ++i) {
        double v[12];
        std::memcpy(v, data + (i * kPerSensor) % (size - kPerSensor + 1), sizeof v);
        for (int k = 0; k < 9; ++k) c.sensors[i].P(k / 3, k % 3) = v[k];
        for (int k = 0; k < 3; ++k) c.sensors[i].Q_nT(k) = v[9 + k];
    }
    if (!validateCorrection(c).ok()) return 0;
    for (const SensorCorrection& s : c.sensors)
        for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d b((corner & 1 ? 1 : -1) * kMaxLogValue,
                                    (corner & 2 ? 1 : -1) * kMaxLogValue,
                                    (corner & 4 ? 1 : -1) * kMaxLogValue);
            if (!s.apply(b).allFinite()) __builtin_trap();
        }
    const CalibrationFile f = makeTruthCalibrationFile(c, CalibrationProvenance{});
    const CalibrationFileResult back = parseCalibrationFile(calibrationFileText(f), "again");
    if (!back.status.ok()) __builtin_trap();
    return 0;
}
