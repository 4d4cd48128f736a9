// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The usual row of a log, every cell a plain decimal ([-]digits[.digits], no spaces), read in
// two steps: first every comma of the row at once (a bitmask, 16 bytes per SSE2 compare),
// then each cell converted on its own. numberCell() has to finish one cell's digits before it
// knows where the next cell starts; here no cell waits for another, so the core overlaps them.
// A row this cannot settle (another form, a zero, a bound it cannot decide, a cell count that
// differs) is declined as a whole, for the row parser's general path and its messages. The
// values are numberCell's, so from_chars' bit for bit (tests/core/io/test_log_numbers).
// plainRow() is portable; plainRowSsse3() (row_cells_ssse3.cpp) converts a cell of up to 16
// bytes with a few vector steps, and plainRowFast() picks it for rows of short cells when the
// processor has SSSE3.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "io/number_cell.h"
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tensorcal::rowcells {

inline constexpr std::size_t kMaxRowBytes = 256;  // longer rows: the general path
inline constexpr std::size_t kMaxCells = 32;
// Bytes past the row's end that may be loaded: the masks read whole blocks of 64, a cell 32.
inline constexpr std::size_t kReadPastBytes = 64;

namespace detail {

inline constexpr std::uint64_t kPow10U64[] = {1ULL,
                                              10ULL,
                                              100ULL,
                                              1000ULL,
                                              10000ULL,
                                              100000ULL,
                                              1000000ULL,
                                              10000000ULL,
                                              100000000ULL,
                                              1000000000ULL,
                                              10000000000ULL,
                                              100000000000ULL,
                                              1000000000000ULL,
                                              10000000000000ULL,
                                              100000000000000ULL,
                                              1000000000000000ULL,
                                              10000000000000000ULL,
                                              100000000000000000ULL,
                                              1000000000000000000ULL};

// Bit i set when p[i] == c, i < 64.
inline std::uint64_t equalMask64(const char* p, char c) {
#if defined(__SSE2__)
    const __m128i key = _mm_set1_epi8(c);
    std::uint64_t m = 0;
    for (int k = 0; k < 4; ++k) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * k));
        m |= std::uint64_t(std::uint32_t(_mm_movemask_epi8(_mm_cmpeq_epi8(v, key))) & 0xFFFFu)
             << (16 * k);
    }
    return m;
#else
    std::uint64_t m = 0;
    for (int i = 0; i < 64; ++i) m |= std::uint64_t(p[i] == c) << i;
    return m;
#endif
}

// Bit i set when p[i] is not an ASCII digit, i < 32.
[[gnu::always_inline]] inline std::uint32_t nonDigits32(const char* p) {
#if defined(__SSE2__)
    // Signed compares: bytes >= 0x80 are negative, so below '0' and not digits.
    const __m128i below = _mm_set1_epi8('0' - 1), above = _mm_set1_epi8('9' + 1);
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16));
    const __m128i da = _mm_and_si128(_mm_cmpgt_epi8(a, below), _mm_cmplt_epi8(a, above));
    const __m128i db = _mm_and_si128(_mm_cmpgt_epi8(b, below), _mm_cmplt_epi8(b, above));
    const std::uint32_t digits = (std::uint32_t(_mm_movemask_epi8(da)) & 0xFFFFu) |
                                 (std::uint32_t(_mm_movemask_epi8(db)) << 16);
    return ~digits;
#else
    std::uint32_t m = 0;
    for (int i = 0; i < 32; ++i) m |= std::uint32_t(static_cast<unsigned>(p[i] - '0') >= 10u) << i;
    return m;
#endif
}

// The value of n (1..19) digits at p, already checked to be digits; bytes up to p + 24 are
// loaded. Eight at a time, the last partial eight shifted to the top of the word (zeros before
// them), as numbers::detail::digits() does.
[[gnu::always_inline]] inline std::uint64_t digitsValue(const char* p, unsigned n) {
    using numbers::detail::load8;
    using numbers::detail::parse8Digits;
    constexpr std::uint64_t kZeros = 0x3030303030303030ULL;
    std::uint64_t m = 0;
    while (n > 8) {
        m = m * 100000000 + parse8Digits(load8(p) - kZeros);
        p += 8;
        n -= 8;
    }
    // Borrows from the bytes after the run only reach higher bytes: shifted out here.
    return m * numbers::detail::kPow10Int[n] + parse8Digits((load8(p) - kZeros) << (8 * (8 - n)));
}

// The plain decimal [s, s + len) (32 bytes from s loadable), within `bound` when positive;
// false for anything else, as numberCell() would decline it or take it the long way.
[[gnu::always_inline]] inline bool cell(const char* s, unsigned len, double bound, double& value) {
    if (len == 0 || len > 31) return false;
    const bool negative = *s == '-';
    // The byte at len (a comma, the line end, padding) ends the cell whatever it is.
    const std::uint32_t nd =
        (nonDigits32(s) & ~std::uint32_t(negative)) | (std::uint32_t(1) << len);
    const auto first = static_cast<unsigned>(__builtin_ctz(nd));
    const unsigned int_digits = first - negative;
    if (int_digits == 0) return false;  // "-", ".5", text
    unsigned fraction = 0;
    if (first != len) {
        if (s[first] != '.') return false;
        const auto second = static_cast<unsigned>(__builtin_ctz(nd & (nd - 1)));
        if (second != len) return false;
        fraction = len - first - 1;
        if (fraction == 0) return false;  // "5.": valid, rare, the long way
    }
    if (int_digits + fraction > 19) return false;  // keeps the mantissa below 10^19 < 2^64
    std::uint64_t m = digitsValue(s + negative, int_digits);
    if (fraction) m = m * kPow10U64[fraction] + digitsValue(s + first + 1, fraction);
    if (m == 0) return false;  // zeros the long way, like numberCell
    double v = 0.0;
    if (m <= (std::uint64_t(1) << 53)) {
        v = static_cast<double>(m) / numbers::detail::kPow10[fraction];  // exact / exact
        // The sign without a branch: it is as random as the data.
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        bits |= std::uint64_t(negative) << 63;
        std::memcpy(&v, &bits, sizeof bits);
    } else {
        using Binary = fast_float::binary_format<double>;
        const fast_float::adjusted_mantissa am =
            fast_float::compute_float<Binary>(-static_cast<int>(fraction), m);
        if (am.power2 < 0) return false;  // needs the long way round
        fast_float::to_float(negative, am, v);
    }
    // |v| < 10^int_digits; rounding keeps it at or under a bound at or above that.
    if (bound > 0.0 && !(numbers::detail::kPow10[int_digits] <= bound) && !(std::fabs(v) <= bound))
        return false;
    value = v;
    return true;
}

}  // namespace detail

// The n (1..kMaxCells) cells of the row [line, line + len) into values, cell k within
// bounds[k] when that is positive (0: no bound); false, values partly written, when the row
// is not n plain decimals. Bytes up to `limit` may be loaded.
inline bool plainRow(const char* line, std::size_t len, const char* limit, const double* bounds,
                     std::size_t n, double* values) {
    if (len > kMaxRowBytes || n == 0 || n > kMaxCells) return false;
    char padded[kMaxRowBytes + kReadPastBytes];
    if (static_cast<std::size_t>(limit - line) < len + kReadPastBytes) {  // the text's end
        std::memcpy(padded, line, len);
        std::memset(padded + len, 0, kReadPastBytes);
        line = padded;
    }
    std::size_t k = 0, start = 0;
    for (std::size_t block = 0; block < len; block += 64) {
        std::uint64_t commas = detail::equalMask64(line + block, ',');
        if (len - block < 64) commas &= (std::uint64_t(1) << (len - block)) - 1;
        while (commas) {
            const std::size_t at = block + static_cast<std::size_t>(__builtin_ctzll(commas));
            commas &= commas - 1;
            if (k + 1 >= n) return false;  // too many cells
            if (!detail::cell(line + start, static_cast<unsigned>(at - start), bounds[k],
                              values[k]))
                return false;
            ++k;
            start = at + 1;
        }
    }
    if (k + 1 != n) return false;  // too few cells
    return detail::cell(line + start, static_cast<unsigned>(len - start), bounds[k], values[k]);
}

// plainRow() with SSSE3 steps for cells of up to 16 bytes: the same rows taken, the same bits.
// Only to be called when ssse3Available().
bool plainRowSsse3(const char* line, std::size_t len, const char* limit, const double* bounds,
                   std::size_t n, double* values);
bool ssse3Available();

// plainRowSsse3() where the processor has SSSE3 and the row's cells are short on average,
// else plainRow(). Full-precision cells (17-20 bytes) take the portable steps in either, and
// where lengths straddle 16 the choice per cell is a branch the processor cannot predict:
// the full-precision rows of bench_log_reader's BM_PlainRows ran 5-20 % slower that way.
inline bool plainRowFast(const char* line, std::size_t len, const char* limit, const double* bounds,
                         std::size_t n, double* values) {
    static const bool simd = ssse3Available();
    return simd && len <= 15 * n ? plainRowSsse3(line, len, limit, bounds, n, values)
                                 : plainRow(line, len, limit, bounds, n, values);
}

}  // namespace tensorcal::rowcells
