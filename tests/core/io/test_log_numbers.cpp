// SPDX-License-Identifier: GPL-3.0-or-later
// The log reader's number cells (core/src/number_cell.h, fast_float) against std::from_chars:
// the same bits for every cell it accepts, and it accepts only what from_chars reads whole.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "io/number_cell.h"
#include "io/row_cells.h"
#include "tensorcal/log_io.h"

using namespace tensorcal;

namespace {

// Cells seen, cells numberCell() must take (from_chars reads them whole to a finite non-zero
// double: the slow path is only for bad text, zeros and out-of-range values), and cells it took.
struct Tally {
    long cells = 0, must = 0, taken = 0;
};

// Returns "" when both agree, else what differs. A cell declined that had to be taken is a
// difference: "" for every decline would pass even with a fast path that took nothing.
std::string compare(const std::string& text, Tally* tally = nullptr) {
    double b = 12345.0;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    const auto y = std::from_chars(first, last, b);
    const bool one_cell = text.find(',') == std::string::npos;  // "1,5" is two cells in a row
    const bool must =
        one_cell && y.ec == std::errc() && y.ptr == last && std::isfinite(b) && b != 0.0;
    // In a row: numberCell() either declines or stops at the comma with from_chars' bits.
    const std::string row = text + ",7";
    double c = 0.0;
    const char* stop = numbers::numberCell(row.data(), row.data() + row.size(), c);
    if (tally) {
        ++tally->cells;
        tally->must += must;
        tally->taken += stop != nullptr && one_cell;
    }
    if (!stop && must) return text + ": declined a cell from_chars reads";
    if (stop && one_cell) {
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
    Tally t;
    for (const char* c : cases) EXPECT_EQ(compare(c, &t), "");
    // 35 of these are numbers from_chars reads whole to a finite non-zero double (all but
    // the four zeros, 1e309, 1e-400, "1.5e", "1.5e+", ".", "-", "", "12.34.56", "1,5",
    // the four nan/inf forms and 0x1p3): each one must be taken.
    EXPECT_EQ(t.taken, t.must);
    EXPECT_EQ(t.must, 35);
}

TEST(LogNumbers, RandomDoublesInEveryFormat) {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> ex(-70, 70);
    const char* formats[] = {"%.17g", "%.16g", "%.15g", "%.18g", "%.19g", "%.6f", "%.3e", "%.12e"};
    Tally t;
    int failures = 0;
    for (int k = 0; k < 300000 && failures < 10; ++k) {
        const double v = u(rng) * std::pow(10.0, ex(rng));
        for (const char* f : formats) {
            char buf[400];
            std::snprintf(buf, sizeof buf, f, v);
            for (const std::string& text : {std::string(buf), formatNumber(v)}) {
                const std::string d = compare(text, &t);
                if (!d.empty()) {
                    ADD_FAILURE() << d;
                    ++failures;
                }
            }
        }
    }
    // Only "%.6f" of |v| < 5e-7 prints a zero (the slow path's): exponents -70..-7, 64 of
    // 141, in 1 of the 16 cells per value, so about 3 % of the cells; every other must be taken.
    EXPECT_EQ(t.taken, t.must);
    EXPECT_GT(t.must, 0.95 * double(t.cells));
}

TEST(LogNumbers, RandomBitPatternsAndNeighbours) {
    // Any double's shortest and 17-digit forms, and the decimal halfway between two doubles
    // (the hardest rounding case), built from random bit patterns.
    std::mt19937_64 rng(23);
    Tally t;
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
            const std::string d = compare(text, &t);
            if (!d.empty()) {
                ADD_FAILURE() << d;
                ++failures;
            }
        }
    }
    // Finite random bit patterns are non-zero (2 of 2^64 are zeros): every cell must be taken.
    EXPECT_EQ(t.must, t.cells);
    EXPECT_EQ(t.taken, t.cells);
}

TEST(LogNumbers, MagnetometerScaleValues) {
    // What the logs hold: +-1e5 nT with 10..19 significant digits, and times.
    std::mt19937_64 rng(29);
    std::uniform_real_distribution<double> u(-1e5, 1e5);
    Tally t;
    int failures = 0;
    for (int k = 0; k < 500000 && failures < 10; ++k) {
        const double v = u(rng);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*g", 10 + k % 10, v);
        for (const std::string& text : {std::string(buf), formatNumber(v)}) {
            const std::string d = compare(text, &t);
            if (!d.empty()) {
                ADD_FAILURE() << d;
                ++failures;
            }
        }
    }
    // Values of +-1e5 nT with 10 or more significant digits are never printed as zero.
    EXPECT_EQ(t.must, t.cells);
    EXPECT_EQ(t.taken, t.cells);
}

namespace {

// The row parser's call: the cell ends at a line end ('\n' or "\r\n") with more text after
// it, which the parser may load (limit past e). Returns "" when it agrees with strtod and
// from_chars bit for bit, and with the bound as from_chars' value decides it.
std::string compareInLine(const std::string& text, const char* terminator, double bound) {
    const std::string line = text + terminator + "12345678,-9.87654321\n";
    const char* e = line.data() + text.size();
    double c = 0.0;
    const char* stop = numbers::numberCell(line.data(), e, line.data() + line.size(), bound, c);
    double f = 0.0;
    const auto y = std::from_chars(text.data(), text.data() + text.size(), f);
    const double s = std::strtod(text.c_str(), nullptr);
    const bool whole = y.ec == std::errc() && y.ptr == text.data() + text.size();
    if (whole && std::bit_cast<std::uint64_t>(f) != std::bit_cast<std::uint64_t>(s))
        return text + ": from_chars and strtod differ";  // the reference itself
    if (!stop) {
        // Declining is right only for what the slow path must see: bad text, zero, beyond
        // the bound; every plain short decimal within the bound must be taken here.
        const bool plain = text.find_first_not_of("-0123456789.") == std::string::npos;
        if (whole && plain && f != 0.0 && std::fabs(f) <= bound && text.size() < 20)
            return text + ": declined a plain number";
        return "";
    }
    if (stop != e) return text + ": cell end differs";
    if (!whole) return text + ": accepted a bad cell";
    if (std::bit_cast<std::uint64_t>(c) != std::bit_cast<std::uint64_t>(s))
        return text + ": value differs from strtod";
    if (bound > 0.0 && !(std::fabs(s) <= bound)) return text + ": accepted beyond the bound";
    return "";
}

}  // namespace

TEST(LogNumbers, ShortDecimalsAsDevicesSendThem) {
    // "%.Nf" with 0..8 decimals over the magnitudes logs hold, and their long neighbours, at
    // a line end (LF and CRLF) with digits after it: strtod's bits, and the +-1e9 nT bound.
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> ex(-3, 10);
    int failures = 0;
    for (int k = 0; k < 400000 && failures < 10; ++k) {
        const double v = u(rng) * std::pow(10.0, ex(rng));
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*f", k % 9, v);
        for (const std::string& text : {std::string(buf), formatNumber(v)})
            for (const char* terminator : {"\n", "\r\n", ","}) {
                const std::string d = compareInLine(text, terminator, k % 2 ? kMaxLogValue : 0.0);
                if (!d.empty()) {
                    ADD_FAILURE() << d;
                    ++failures;
                }
            }
    }
}

TEST(LogNumbers, BoundIsDecidedExactly) {
    // Around 1e9: the bound accepts what is at most 1e9 after rounding, declines the rest
    // (left to the slow path's message).
    const char* cases[] = {"999999999",
                           "999999999.9999999999",
                           "1000000000",
                           "1000000000.0",
                           "1000000000.0000001",
                           "-1000000000",
                           "-1000000000.00001",
                           "0999999999.5",
                           "00000000001000000001",
                           "1e9",
                           "1.0000000001e9"};
    for (const char* c : cases)
        for (const char* terminator : {"\n", ","})
            EXPECT_EQ(compareInLine(c, terminator, kMaxLogValue), "") << c;
    double v = 0.0;
    const std::string over = "1000000000.5\n";
    EXPECT_EQ(numbers::numberCell(over.data(), over.data() + 12, over.data() + over.size(),
                                  kMaxLogValue, v),
              nullptr);
    const std::string at = "1000000000\n";
    EXPECT_EQ(
        numbers::numberCell(at.data(), at.data() + 10, at.data() + at.size(), kMaxLogValue, v),
        at.data() + 10);
    EXPECT_EQ(v, 1e9);
}

namespace {

// A cell the plain-row path must take: [-]digits[.digits], not zero, within the bound, at
// most 19 digits, no fraction-less point.
bool mustTake(const std::string& cell, double bound) {
    if (cell.empty() || cell.find_first_not_of("-0123456789.") != std::string::npos) return false;
    const std::size_t digits_from = cell[0] == '-' ? 1 : 0;
    const std::string body = cell.substr(digits_from);
    if (body.empty() || body.find('-') != std::string::npos) return false;
    const std::size_t dot = body.find('.');
    if (dot == 0 || dot + 1 == body.size()) return false;
    if (dot != std::string::npos && body.find('.', dot + 1) != std::string::npos) return false;
    if (body.size() - (dot != std::string::npos) > 19) return false;
    const double v = std::strtod(cell.c_str(), nullptr);
    return v != 0.0 && (bound <= 0.0 || std::fabs(v) <= bound);
}

std::string randomCell(std::mt19937_64& rng) {
    std::uniform_int_distribution<int> kind(0, 19);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> ex(-3, 10);
    const double v = u(rng) * std::pow(10.0, ex(rng));
    char buf[64];
    switch (kind(rng)) {
        case 0:
            return formatNumber(v);
        case 1:
            return "0.0000";
        case 2:
            return "-0";
        case 3: {
            std::string spaced = " ";  // appended: GCC 12 warns on " " + std::string
            spaced += formatNumber(v);
            return spaced;
        }
        case 4:
            return "+1.5";
        case 5:
            return "1e5";
        case 6:
            return ".5";
        case 7:
            return "5.";
        case 8:
            return "";
        case 9:
            return "1.2.3";
        case 10:
            return "--1";
        case 11:
            return "12345678901234567890.5";
        case 12:
            return "1000000000.5";
        case 13:
            return "1000000000";
        case 14:
            return "x";
        default:
            std::snprintf(buf, sizeof buf, "%.*f", kind(rng) % 9, v);
            return buf;
    }
}

using PlainRowFn = bool (*)(const char*, std::size_t, const char*, const double*, std::size_t,
                            double*);

// Around the SSSE3 path's limits: 1 to 17 bytes a cell, 15 to 17 digits, 2^53 = 9007199254740992.
std::string edgeCell(std::mt19937_64& rng) {
    static const char* const fixed[] = {"9007199254740992",
                                        "9007199254740993",
                                        "-9007199254740993",
                                        "1234567890123456",
                                        "123456789012345.6",
                                        "-123456789012345.6",
                                        "99999999999999.99",
                                        "0.000000000000001",
                                        "4\xff.5",
                                        "1.5\x80",
                                        "-0.0000",
                                        "00012.50",
                                        "7"};
    std::uniform_int_distribution<int> pick(0, 2 * static_cast<int>(std::size(fixed)));
    const int k = pick(rng);
    if (k < static_cast<int>(std::size(fixed))) return fixed[k];
    std::uniform_int_distribution<int> decimals(0, 12), magnitude(0, 16);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals(rng), u(rng) * std::pow(10.0, magnitude(rng)));
    return buf;
}

// Rows of 13 cells (t unbounded, 12 within +-1e9 nT), most of them plain, a few cells of
// every other kind: `plain_row` takes a row exactly when every cell is plain (strtod's
// bits in every cell), and declines any other row whole, for the general path.
void expectPlainRowsAreTheCells(PlainRowFn plain_row) {
    std::mt19937_64 rng(37);
    std::uniform_int_distribution<int> odd(0, 5);
    double bounds[13] = {0.0};
    for (int k = 1; k < 13; ++k) bounds[k] = kMaxLogValue;
    int failures = 0, taken = 0;
    for (int r = 0; r < 200000 && failures < 10; ++r) {
        std::vector<std::string> cells;
        const int n = r % 50 == 0 ? 12 + 2 * (r % 100 == 0) : 13;  // wrong cell counts too
        for (int k = 0; k < n; ++k) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.4f", 30000.0 * std::sin(r * 13.0 + k));
            const int kind = odd(rng);
            cells.push_back(kind == 0   ? randomCell(rng)
                            : kind == 1 ? edgeCell(rng)
                                        : std::string(buf));
        }
        std::string line;
        bool take = n == 13;
        for (int k = 0; k < n; ++k) {
            if (k) line += ',';
            line += cells[static_cast<std::size_t>(k)];
            take = take && k < 13 && mustTake(cells[static_cast<std::size_t>(k)], bounds[k]);
        }
        // At the end of the text (the padded copy) or with a next row to load past.
        const std::string text = r % 3 ? line + "\n12345,678\n" : line;
        double values[32];
        const bool got =
            plain_row(text.data(), line.size(), text.data() + text.size(), bounds, 13, values);
        taken += got;
        if (got != take) {
            ADD_FAILURE() << (got ? "took " : "declined ") << line;
            ++failures;
            continue;
        }
        for (int k = 0; got && k < 13; ++k) {
            const double s = std::strtod(cells[static_cast<std::size_t>(k)].c_str(), nullptr);
            if (std::bit_cast<std::uint64_t>(values[k]) != std::bit_cast<std::uint64_t>(s)) {
                ADD_FAILURE() << "cell " << k << " of " << line << " differs from strtod";
                ++failures;
            }
        }
    }
    EXPECT_GT(taken, 1000);  // the plain rows were taken, not all declined
}

}  // namespace

TEST(LogNumbers, PlainRowsAreTheCellsBitForBit) {
    expectPlainRowsAreTheCells(rowcells::plainRow);
}

TEST(LogNumbers, Ssse3PlainRowsAreThePortableOnes) {
    if (!rowcells::ssse3Available()) GTEST_SKIP() << "this processor has no SSSE3";
    expectPlainRowsAreTheCells(rowcells::plainRowSsse3);
}

TEST(LogNumbers, TheReadersChoicePerRowIsThePortableOne) {
    expectPlainRowsAreTheCells(rowcells::plainRowFast);
}
