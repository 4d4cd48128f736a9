// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Array geometry as a value: sensor positions and which sensor pairs give which tensor column.
// Array frame: origin at the array centre, x from sensor 3 to sensor 1, y from 4 to 2, z up.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace tensorcal {

enum class Layout { Cross, Single };

// One finite difference: column `axis` (0 = x, 1 = y, 2 = z) of the gradient tensor is
// (B[plus] - B[minus]) / distance_m. Sensor indices are 0-based.
struct GradientPair {
    int axis = 0;
    int plus = 0;
    int minus = 0;
    double distance_m = 0.0;
};

struct ArrayGeometry {
    Layout layout = Layout::Cross;
    double baseline_m = 0.2;
    std::vector<Eigen::Vector3d> positions_m;  // one per sensor, array frame
    std::vector<GradientPair> pairs;           // measured tensor columns

    int sensorCount() const { return static_cast<int>(positions_m.size()); }
    bool hasTensor() const { return !pairs.empty(); }
    Eigen::Vector3d centre_m() const;
};

// Four sensors at (+-L/2, 0, 0), (0, +-L/2, 0): pairs (1,3) -> x column, (2,4) -> y column.
ArrayGeometry crossGeometry(double baseline_m = 0.2);
// One sensor at the origin: no tensor, scalar calibration only.
ArrayGeometry singleGeometry();

const char* toString(Layout layout);
bool parseLayout(const std::string& text, Layout* out);

}  // namespace tensorcal
