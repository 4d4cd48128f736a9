// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/geometry.h"

namespace tensorcal {

Eigen::Vector3d ArrayGeometry::centre_m() const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& p : positions_m) sum += p;
    return positions_m.empty() ? sum : Eigen::Vector3d(sum / double(positions_m.size()));
}

ArrayGeometry crossGeometry(double baseline_m) {
    ArrayGeometry g;
    g.layout = Layout::Cross;
    g.baseline_m = baseline_m;
    const double h = baseline_m / 2.0;
    g.positions_m = {{h, 0, 0}, {0, h, 0}, {-h, 0, 0}, {0, -h, 0}};
    g.pairs = {{0, 0, 2, baseline_m}, {1, 1, 3, baseline_m}};
    return g;
}

ArrayGeometry singleGeometry() {
    ArrayGeometry g;
    g.layout = Layout::Single;
    g.baseline_m = 0.0;
    g.positions_m = {Eigen::Vector3d::Zero()};
    return g;
}

const char* toString(Layout layout) {
    return layout == Layout::Cross ? "cross" : "single";
}

bool parseLayout(const std::string& text, Layout* out) {
    if (text == "cross")
        *out = Layout::Cross;
    else if (text == "single")
        *out = Layout::Single;
    else
        return false;
    return true;
}

}  // namespace tensorcal
