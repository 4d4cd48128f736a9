// SPDX-License-Identifier: GPL-3.0-or-later
// The log reader's number cells (core/src/number_cell.h, fast_float) against std::from_chars:
// the same bits for every cell it accepts, and it accepts only what from_chars reads whole.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "io/number_cell.h"
#include "tensorcal/log_io.h"

using namespace tensorcal;

namespace {

// Returns "" when both agree, else what differs.
std::string compare(const std::string& text) {
    double b = 12345.0;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    const auto y = std::from_chars(first, last, b);
    // In a row: numberCell() either declines or stops at the comma with from_chars' bits.
    const std::string row = text + ",7";
    double c = 0.0;
    const char* stop = numbers::numberCell(row.data(), row.data() + row.size(), c);
    if (stop && text.find(',') == std::string::npos) {  // "1,5" is two cells in a row
        if (stop != row.data() + text.size()) return text + ": cell end differs";
        if (y.ec != std::errc() || y.ptr != last) return text + ": accepted a bad cell";
        if (std::bit_cast<std::uint64_t>(c) != std::bit_cast<std::uint64_t>(b))
            return text + ": cell value differs";
    }
    return "";
}

}  // namespace

TEST(LogNumbers, HandPickedForms) {
    const char* cases[] = {
        "0",
        "-0",
        "0.0",
        "-0.000",
        "1",
        "-1",
        "0.1",
        "47450.1",
        "-28.992672",
        "1e22",
        "1e23",
        "9007199254740993",
        "9007199254740992.5",
        "27051.302461726456",
        "-41917.27428341628",
        "-2184.9722861054406",
        "2.2250738585072014e-308",
        "4.9e-324",
        "1.7976931348623157e308",
        "1e309",
        "1e-400",
        "123456789012345678901234567890",
        "0.000000000000000000001234",
        "1.5e",
        "1.5e+",
        "1.5e-3",
        "1.5E3",
        ".5",
        "5.",
        ".",
        "-",
        "",
        "-.5e-2",
        "1e0000",
        "1e00001",
        "12.34.56",
        "1,5",
        "nan",
        "inf",
        "-inf",
        "infinity",
        "0x1p3",
        "1e-64",
        "9.999999999999999e63",
        "1e64",
        "1e65",
        "1e-65",
        "00000000000000000000001",
        "1.00000000000000011102230246251565404236316680908203125",  // halfway 1 + 2^-53
        "1.00000000000000011102230246251565404236316680908203124",
        "9007199254740993e-3",
        "18014398509481985e-4",
        "4503599627370497.5"};
    for (const char* c : cases) EXPECT_EQ(compare(c), "");
}

TEST(LogNumbers, RandomDoublesInEveryFormat) {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> ex(-70, 70);
    const char* formats[] = {"%.17g", "%.16g", "%.15g", "%.18g", "%.19g", "%.6f", "%.3e", "%.12e"};
    int failures = 0;
    for (int k = 0; k < 300000 && failures < 10; ++k) {
        const double v = u(rng) * std::pow(10.0, ex(rng));
        for (const char* f : formats) {
            char buf[400];
            std::snprintf(buf, sizeof buf, f, v);
            for (const std::string& text : {std::string(buf), formatNumber(v)}) {
                const std::string d = compare(text);
                if (!d.empty()) {
                    ADD_FAILURE() << d;
                    ++failures;
                }
            }
        }
    }
}

TEST(LogNumbers, RandomBitPatternsAndNeighbours) {
    // Any double's shortest and 17-digit forms, and the decimal halfway between two doubles
    // (the hardest rounding case), built from random bit patterns.
    std::mt19937_64 rng(23);
    int failures = 0;
    for (int k = 0; k < 300000 && failures < 10; ++k) {
        const std::uint64_t bits = rng();
        const double v = std::bit_cast<double>(bits);
        if (!std::isfinite(v)) continue;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        const double next = std::nextafter(v, INFINITY);
        char mid[128];
        std::snprintf(mid, sizeof mid, "%.40Lg", (static_cast<long double>(v) + next) / 2);
        for (const std::string& text : {std::string(buf), formatNumber(v), std::string(mid)}) {
            const std::string d = compare(text);
            if (!d.empty()) {
                ADD_FAILURE() << d;
                ++failures;
            }
        }
    }
}

TEST(LogNumbers, MagnetometerScaleValues) {
    // What the logs hold: +-1e5 nT with 10..19 significant digits, and times.
    std::mt19937_64 rng(29);
    std::uniform_real_distribution<double> u(-1e5, 1e5);
    int failures = 0;
    for (int k = 0; k < 500000 && failures < 10; ++k) {
        const double v = u(rng);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*g", 10 + k % 10, v);
        for (const std::string& text : {std::string(buf), formatNumber(v)}) {
            const std::string d = compare(text);
            if (!d.empty()) {
                ADD_FAILURE() << d;
                ++failures;
            }
        }
    }
}
