// SPDX-License-Identifier: GPL-3.0-or-later
// residualStats selects order statistics instead of sorting: its percentiles must equal the
// textbook definition (linear interpolation between sorted |values|) for every size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tensorcal/calibration.h"

namespace tensorcal {
namespace {

double sortedPercentile(std::vector<double> a, double q) {
    for (double& v : a) v = std::abs(v);
    std::sort(a.begin(), a.end());
    const double pos = q * double(a.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(pos);
    const std::size_t hi = std::min(a.size() - 1, lo + 1);
    return a[lo] + (a[hi] - a[lo]) * (pos - double(lo));
}

TEST(ResidualStats, PercentilesMatchSortingForEverySize) {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> dev(0.0, 2.0);
    for (std::size_t n : {1u, 2u, 3u, 7u, 20u, 99u, 100u, 101u, 257u, 5000u}) {
        for (int trial = 0; trial < 5; ++trial) {
            std::vector<double> v(n);
            for (double& x : v) x = dev(rng);
            if (trial == 4)  // ties
                for (double& x : v) x = std::round(x);
            const ResidualStats s = residualStats(v);
            EXPECT_DOUBLE_EQ(s.p50, sortedPercentile(v, 0.50)) << n;
            EXPECT_DOUBLE_EQ(s.p95, sortedPercentile(v, 0.95)) << n;
            EXPECT_DOUBLE_EQ(s.p99, sortedPercentile(v, 0.99)) << n;
            double largest = 0.0, sq = 0.0;
            for (double x : v) largest = std::max(largest, std::abs(x)), sq += x * x;
            EXPECT_EQ(s.max, largest);
            EXPECT_NEAR(s.rms, std::sqrt(sq / double(n)), 1e-12 * s.rms);
        }
    }
}

TEST(ResidualStats, EmptyGivesZeros) {
    const ResidualStats s = residualStats({});
    EXPECT_EQ(s.max, 0.0);
    EXPECT_EQ(s.p99, 0.0);
}

}  // namespace
}  // namespace tensorcal
