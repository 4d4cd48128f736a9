// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The IGRF-14 coefficient table, parsed once from the compiled-in IGRF14.shc text.
#include <array>
#include <string_view>
#include <vector>

namespace tensorcal::geomag {

inline constexpr int kIgrfMaxDegree = 13;

struct IgrfTable {
    std::vector<double> epochs;  // 1900.0, 1905.0, ..., 2025.0, 2030.0
    // g[k][i], h[k][i]: coefficient k = index(n, m) at epoch i (h of m = 0 stays 0).
    std::vector<std::vector<double>> g, h;
    bool ok = false;
    static int index(int n, int m) { return n * (n + 1) / 2 + m - 1; }  // n >= 1, 0 <= m <= n
};

// The embedded file, exactly as published (test_igrf hashes it).
std::string_view igrf14ShcText();
// Parsed on first use (thread-safe); ok is false only if the embedded text were broken.
const IgrfTable& igrf14Table();

// g and h for degrees 1..13 at a decimal year inside the table, linear between its epochs.
// Index with IgrfTable::index. False outside [first epoch, last epoch].
bool igrfCoefficientsAt(double decimal_year, std::vector<double>* g, std::vector<double>* h);

}  // namespace tensorcal::geomag
