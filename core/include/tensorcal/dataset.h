// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The in-memory form of a log: samples with per-sensor readings, in arrival order.
// A reading that was not measured (an empty log cell) is NaN in all three components.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tensorcal/geometry.h"
#include "tensorcal/tensor.h"

namespace tensorcal {

inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

// Every component NaN: no sensor measured.
inline Readings notMeasuredReadings() {
    Readings r;
    for (auto& v : r) v.setConstant(kNotMeasured);
    return r;
}

struct Sample {
    double t_s = 0.0;
    Readings b_nT = notMeasuredReadings();  // NaN components = sensor not measured in this row
    double f_ref_nT = kNotMeasured;         // scalar magnetometer, when logged
    int step = -1;                          // orientation index, -1 when absent
    char pass = 0;                          // 'A', 'B' or 0
    int segment = -1;                       // index into Dataset::segment_names, -1 when absent
    // Attitude (qw, qx, qy, qz): unit quaternion, Hamilton convention, rotating array-frame
    // vectors into the lab frame (B_lab = R(q) B_array). NaN when not logged.
    std::array<double, 4> q = {kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
    double temp_C = kNotMeasured;  // the array's temperature (column temp_C)
    // Per-sensor temperatures (columns temp1_C..temp4_C); NaN when not logged.
    std::array<double, kMaxSensors> sensor_temp_C = {kNotMeasured, kNotMeasured, kNotMeasured,
                                                     kNotMeasured};
    std::int64_t line = 0;  // 1-based line in the log file, 0 when not from one

    bool measured(int sensor) const { return !std::isnan(b_nT[sensor].x()); }
    bool hasAttitude() const { return !std::isnan(q[0]); }
    // Sensor `sensor`'s temperature: its own column, else the array's, else NaN.
    double temperature(int sensor) const {
        const double own = sensor_temp_C[static_cast<std::size_t>(sensor)];
        return std::isnan(own) ? temp_C : own;
    }
};

// A quaternion is accepted as a unit one when | |q| - 1 | is at most this.
inline constexpr double kUnitQuaternionTolerance = 1e-3;

struct Dataset {
    std::vector<std::pair<std::string, std::string>> metadata;  // in file order, unknown keys kept
    ArrayGeometry geometry = crossGeometry();
    std::vector<Sample> samples;
    std::vector<std::string> segment_names;
    bool has_f_ref = false, has_step = false, has_pass = false;
    bool has_attitude = false;     // columns qw,qx,qy,qz
    bool has_temp = false;         // column temp_C
    bool has_sensor_temp = false;  // columns temp1_C..temp<n>_C for every sensor of the layout
    // Extra named columns, kept verbatim: extra_values[column][row], one cell per sample once
    // padExtraColumns() or append() has run (a log reader's result always is).
    std::vector<std::string> extra_names;
    std::vector<std::vector<std::string>> extra_values;

    // Appends samples; each gets an empty cell in every extra column, so a row's cells stay
    // with its sample.
    void append(std::span<const Sample> rows);
    // One column per extra name and one cell per sample: short columns get empty cells.
    void padExtraColumns();
    const std::string* meta(const std::string& key) const;
    void setMeta(const std::string& key, const std::string& value);
    int segmentIndex(const std::string& name);  // adds the name when new
    bool allMeasured(const Sample& s) const;    // every sensor of the geometry measured
};

// Two-pass rigs (pass A: sensors 1 & 3, pass B: sensors 2 & 4): one sample per step holding
// the mean of pass A's rows for b1, b3 and pass B's rows for b2, b4. Steps seen in only one
// pass are dropped and counted in *unpaired_steps.
Dataset pairTwoPass(const Dataset& log, int* unpaired_steps = nullptr);

// The readings of the samples in which every sensor is measured (pairs two-pass logs first).
std::vector<Readings> completeReadings(const Dataset& log);

}  // namespace tensorcal
