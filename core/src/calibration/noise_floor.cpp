// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/noise_floor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tensorcal::detail {
namespace {

constexpr std::size_t kProbeSamples = 2000;  // enough to see a step, cheap on any log
constexpr int kMaxDecimals = 9;

// Whether v is a whole multiple of 10^-k, to the precision its double carries.
bool onStep(double v, int k) {
    const double scaled = v * std::pow(10.0, k);
    const double tol =
        64.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(scaled));
    return std::abs(scaled - std::nearbyint(scaled)) <= tol;
}

// Widens `decimals` until v is on the step; false once past kMaxDecimals.
bool admit(double v, int* decimals, bool* any) {
    if (!std::isfinite(v)) return true;
    *any = true;
    while (*decimals <= kMaxDecimals && !onStep(v, *decimals)) ++*decimals;
    return *decimals <= kMaxDecimals;
}

}  // namespace

double readingQuantum_nT(const std::vector<Readings>& measured, int sensors) {
    int decimals = 0;
    bool any = false;
    const std::size_t n = std::min(measured.size(), kProbeSamples);
    for (std::size_t i = 0; i < n; ++i)
        for (int s = 0; s < sensors && s < kMaxSensors; ++s)
            for (int a = 0; a < 3; ++a)
                if (!admit(measured[i][static_cast<std::size_t>(s)](a), &decimals, &any))
                    return 0.0;
    return any ? std::pow(10.0, -decimals) : 0.0;
}

double readingQuantum_nT(const std::vector<Eigen::Vector3d>& readings) {
    int decimals = 0;
    bool any = false;
    const std::size_t n = std::min(readings.size(), kProbeSamples);
    for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a)
            if (!admit(readings[i](a), &decimals, &any)) return 0.0;
    return any ? std::pow(10.0, -decimals) : 0.0;
}

double readingFloorSigma_nT(double quantum_nT, double field_nT) {
    const double rounding = 8.0 * std::numeric_limits<double>::epsilon() * std::abs(field_nT);
    return std::max(quantum_nT / std::sqrt(12.0), rounding);
}

}  // namespace tensorcal::detail
