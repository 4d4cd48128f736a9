// SPDX-License-Identifier: GPL-3.0-or-later
// plainRow() with the digits of a cell converted in one 16-byte vector: the cell's digits moved
// to the right end of the vector past its point (one shuffle), then combined pairwise, 2 -> 4
// -> 8 digits (three multiply-adds), as simdjson and the "SIMD atoi" write-ups do. Scalar
// work per cell is the masks' checks and the one division, which rounds as numberCell's does.
// Compiled for SSSE3 by function attribute, never by flag: no inline function of a shared
// header is emitted here with instructions other processors lack.
#include "io/row_cells.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

namespace tensorcal::rowcells {
namespace {

// Shuffle indices: for D digits, byte i of the vector takes digit i + D - 16 (none when
// negative: the top bit makes the shuffle write zero); the last f bytes take theirs from one
// byte further on, past the point.
struct ShuffleTables {
    alignas(16) signed char base[17][16];
    alignas(16) signed char past_point[17][16];
    constexpr ShuffleTables() : base{}, past_point{} {
        for (int d = 0; d <= 16; ++d)
            for (int i = 0; i < 16; ++i) {
                base[d][i] = static_cast<signed char>(i + d - 16 < 0 ? -128 : i + d - 16);
                past_point[d][i] = static_cast<signed char>(i >= 16 - d ? 1 : 0);
            }
    }
};
constexpr ShuffleTables kShuffle;

__attribute__((target("ssse3"), always_inline)) inline bool cell(const char* s, unsigned len,
                                                                 double bound, double& value) {
    const unsigned negative = *s == '-';
    const char* p = s + negative;
    const unsigned digits_and_point = len - negative;
    // Empty, or longer than a vector: the portable steps decide.
    if (digits_and_point - 1 > 15) return detail::cell(s, len, bound, value);
    const __m128i v =
        _mm_sub_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)), _mm_set1_epi8('0'));
    // Unsigned: a byte is a digit when (byte - '0') <= 9, so bytes >= 0x80 are not.
    const auto digit = static_cast<unsigned>(
        _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_min_epu8(v, _mm_set1_epi8(9)), v)));
    const auto point =
        static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_set1_epi8('.' - '0'))));
    const unsigned other = ~digit & ((1u << digits_and_point) - 1);
    if ((other & ~point) | (other & (other - 1))) return false;  // anything but one point
    unsigned int_digits = digits_and_point, fraction = 0;
    if (other) {
        int_digits = static_cast<unsigned>(__builtin_ctz(other));
        fraction = digits_and_point - int_digits - 1;
        if (int_digits == 0 || fraction == 0) return false;  // ".5", "5.": the long way
    }
    const __m128i index = _mm_add_epi8(
        _mm_load_si128(reinterpret_cast<const __m128i*>(kShuffle.base[int_digits + fraction])),
        _mm_load_si128(reinterpret_cast<const __m128i*>(kShuffle.past_point[fraction])));
    const __m128i d = _mm_shuffle_epi8(v, index);
    const __m128i two = _mm_maddubs_epi16(d, _mm_set1_epi16(0x010A));      // 10 a + b
    const __m128i four = _mm_madd_epi16(two, _mm_set1_epi32(0x00010064));  // 100 ab + cd
    const __m128i eight =
        _mm_madd_epi16(_mm_packs_epi32(four, four), _mm_set1_epi32(0x00012710));  // 10^4 x + y
    const auto halves = static_cast<std::uint64_t>(_mm_cvtsi128_si64(eight));
    const std::uint64_t m = (halves & 0xFFFFFFFFu) * 100000000u + (halves >> 32);
    if (m == 0) return false;  // zeros the long way, like numberCell
    // With a point, at most 15 digits: m < 2^53 and 10^fraction are exact, so the quotient
    // rounds once. Without one, 16 digits may pass 2^53, but then the conversion of m is the
    // only rounding (the division by 1 is exact).
    double v_out = static_cast<double>(m) / numbers::detail::kPow10[fraction];
    std::uint64_t bits;
    std::memcpy(&bits, &v_out, sizeof bits);
    bits |= std::uint64_t(negative) << 63;
    std::memcpy(&v_out, &bits, sizeof bits);
    if (bound > 0.0 && !(numbers::detail::kPow10[int_digits] <= bound) &&
        !(std::fabs(v_out) <= bound))
        return false;
    value = v_out;
    return true;
}

}  // namespace

__attribute__((target("ssse3"))) bool plainRowSsse3(const char* line, std::size_t len,
                                                    const char* limit, const double* bounds,
                                                    std::size_t n, double* values) {
    // plainRow()'s steps, with this file's cell(); a shared template would be compiled for
    // the caller's processor, so the loop is written out again.
    if (len > kMaxRowBytes || n == 0 || n > kMaxCells) return false;
    char padded[kMaxRowBytes + kReadPastBytes];
    if (static_cast<std::size_t>(limit - line) < len + kReadPastBytes) {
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
            if (k + 1 >= n) return false;
            if (!cell(line + start, static_cast<unsigned>(at - start), bounds[k], values[k]))
                return false;
            ++k;
            start = at + 1;
        }
    }
    if (k + 1 != n) return false;
    return cell(line + start, static_cast<unsigned>(len - start), bounds[k], values[k]);
}

bool ssse3Available() {
    return __builtin_cpu_supports("ssse3");
}

}  // namespace tensorcal::rowcells

#else

namespace tensorcal::rowcells {
bool plainRowSsse3(const char* line, std::size_t len, const char* limit, const double* bounds,
                   std::size_t n, double* values) {
    return plainRow(line, len, limit, bounds, n, values);
}
bool ssse3Available() {
    return false;
}
}  // namespace tensorcal::rowcells

#endif
