// SPDX-License-Identifier: GPL-3.0-or-later
#include "positioning/array_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "calibration/noise_floor.h"
#include "calibration/validation.h"

namespace tensorcal::detail {
namespace {

constexpr double kNoiseSds = 10.0;   // a static log of a million samples stays well inside
constexpr double kMinTurn_nT = 1.0;  // below any turn of the table, above any drift of noise
constexpr double kRadToDeg = 57.29577951308232;

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    const auto mid = v.begin() + long(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

}  // namespace

std::optional<ArrayMotion> arrayMotion(const std::vector<Readings>& raw_nT) {
    const std::size_t n = raw_nT.size();
    if (n < 3) return std::nullopt;
    std::vector<double> comp[3];
    for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a) comp[a].push_back(raw_nT[i][0](a));
    const Eigen::Vector3d centre(median(comp[0]), median(comp[1]), median(comp[2]));
    const double field_nT = centre.norm();
    if (!(field_nT > 0.0)) return std::nullopt;
    std::vector<Eigen::Vector3d> one;
    for (const Readings& r : raw_nT) one.push_back(r[0]);
    const double floor_nT = readingFloorSigma_nT(readingQuantum_nT(one), field_nT);
    // The noise from k-th differences (validation.h), the smallest order's: a steady turn
    // inflates the first differences (3 deg per sample is ~2900 nT a step) but cancels in the
    // higher ones, which white noise passes whole.
    CalibrationData rows;
    rows.measured_nT = raw_nT;
    double sigma = floor_nT;
    double lowest = std::numeric_limits<double>::infinity();
    for (double s : readingNoiseByOrder(rows, 0))
        if (std::isfinite(s)) lowest = std::min(lowest, s);
    if (std::isfinite(lowest)) sigma = std::max(sigma, lowest);
    const double limit_rad = std::max(kNoiseSds * sigma, kMinTurn_nT) / field_nT;
    const Eigen::Vector3d u0 = centre / field_nT;
    ArrayMotion m;
    m.first = -1;
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double norm = raw_nT[i][0].norm();
        if (!(norm > 0.0)) continue;
        const double angle = std::acos(std::clamp(raw_nT[i][0].dot(u0) / norm, -1.0, 1.0));
        if (!(angle > limit_rad)) continue;
        if (m.first < 0) m.first = int(i);
        m.last = int(i);
        worst = std::max(worst, angle);
    }
    if (m.first < 0) return std::nullopt;
    m.angle_deg = worst * kRadToDeg;
    m.limit_deg = limit_rad * kRadToDeg;
    return m;
}

}  // namespace tensorcal::detail
