// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Decimal text to double for the log reader's hot path. Results are from_chars' results bit
// for bit (tests/core/io/test_log_numbers).
//
// Log cells are nearly always plain decimals, [-]digits[.digits]: short ones from devices
// ("47450.1", "-28.9927"), 17 significant digits from the simulator. Those are scanned here
// once, the digits eight at a time (SWAR, as in simdjson and fast_float), and converted by
// fast_float's own steps (Debian's libfast-float-dev, the algorithm libstdc++'s from_chars
// uses). Everything else (exponents, '+', text) goes through fast_float::from_chars.
#include <fast_float/fast_float.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <system_error>

namespace tensorcal::numbers {

namespace detail {

inline constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                    1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                    1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Little-endian load of 8 bytes.
inline std::uint64_t load8(const char* p) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    return v;
}

// Number of leading bytes of v (little-endian) that are ASCII digits, 0..8.
inline int digitRun8(std::uint64_t v) {
    // A byte is a digit when it is in '0'..'9': (b - '0') < 10 without a borrow. Checked as
    // ((b + 0x46) | (b - 0x30)) & 0x80 == 0, which also rejects bytes >= 0x80.
    const std::uint64_t non_digit =
        ((v + 0x4646464646464646ULL) | (v - 0x3030303030303030ULL)) & 0x8080808080808080ULL;
    return non_digit ? __builtin_ctzll(non_digit) >> 3 : 8;
}

// The value of 8 digits (little-endian, first digit in the low byte), '0' already subtracted.
inline std::uint32_t parse8Digits(std::uint64_t v) {
    v = (v * 10) + (v >> 8);
    v = (((v & 0x000000FF000000FFULL) * 0x000F424000000064ULL) +
         (((v >> 16) & 0x000000FF000000FFULL) * 0x0000271000000001ULL)) >>
        32;
    return static_cast<std::uint32_t>(v);
}

inline constexpr std::uint64_t kPow10Int[] = {1,      10,      100,      1000,     10000,
                                              100000, 1000000, 10000000, 100000000};

// Digits starting at p into m; returns the end of the run. The run ends before e; bytes up to
// `limit` (>= e) may be loaded, so the byte at e must not be a digit when e < limit. Eight
// bytes at a time, a partial run (a short number's usual case) without a loop: its digits are
// shifted to the top of the word, zeros before them, and converted like eight.
inline const char* digits(const char* p, const char* e, const char* limit, std::uint64_t& m) {
    while (limit - p >= 8) {
        const std::uint64_t v = load8(p) - 0x3030303030303030ULL;
        const int run = digitRun8(v + 0x3030303030303030ULL);
        if (run == 8) {
            m = m * 100000000 + parse8Digits(v);
            p += 8;
            continue;
        }
        if (run == 0) return p;
        // Borrows from the bytes after the run only reach higher bytes: shifted out here.
        m = m * kPow10Int[run] + parse8Digits(v << (8 * (8 - run)));
        return p + run;
    }
    while (p != e && static_cast<unsigned>(*p - '0') < 10u) {
        m = m * 10 + static_cast<unsigned>(*p - '0');
        ++p;
    }
    return p;
}

// [-]D+[.D+] with at most 19 digits in all, ending at e or a ','; nullptr otherwise. The
// conversion is fast_float's own for such a number (Clinger's fast path, else Eisel-Lemire),
// so the bits are from_chars' bits; a number it cannot settle so goes back to from_chars.
// *int_digits: the digits before the point (the value is below 10 to that power).
inline const char* plainDecimal(const char* b, const char* e, const char* limit, double& value,
                                int* int_digits) {
    const char* p = b;
    const bool negative = p != e && *p == '-';
    p += negative;
    std::uint64_t m = 0;
    const char* int_end = digits(p, e, limit, m);
    if (int_end == p) return nullptr;  // ".5", "-", text: fast_float decides
    std::size_t n = static_cast<std::size_t>(int_end - p);
    *int_digits = static_cast<int>(n);
    int fraction = 0;
    const char* q = int_end;
    if (q != e && *q == '.') {
        const char* frac_begin = q + 1;
        q = digits(frac_begin, e, limit, m);
        fraction = static_cast<int>(q - frac_begin);
        if (fraction == 0) return nullptr;  // "5." is valid, but rare: fast_float
        n += static_cast<std::size_t>(fraction);
    }
    // 19 digits keep m below 10^19 < 2^64 (the check also catches an overflowed m).
    // Zero goes the slow way, like every zero (decided on m: no wait for the division).
    if (n > 19 || (q != e && *q != ',') || m == 0) return nullptr;
    if (m <= (std::uint64_t(1) << 53) && fraction <= 22) {
        const double v = static_cast<double>(m) / kPow10[fraction];  // exact / exact: rounds once
        value = negative ? -v : v;
        return q;
    }
    using Binary = fast_float::binary_format<double>;
    const fast_float::adjusted_mantissa am = fast_float::compute_float<Binary>(-fraction, m);
    if (am.power2 < 0) return nullptr;  // needs the long way round
    fast_float::to_float(negative, am, value);
    return q;
}

}  // namespace detail

// The finite number at the start of [b, e) when it ends at e or at a ','; nullptr otherwise
// (empty, text, inf or nan, out of range, zero, or beyond `bound` in magnitude when `bound`
// is positive), for the caller's slow path with its messages. Bytes up to `limit` may be read
// (see detail::digits). The bound is decided on the digits where it can, not on the value,
// so the caller need not wait for the division.
inline const char* numberCell(const char* b, const char* e, const char* limit, double bound,
                              double& value) {
    int int_digits = 0;
    if (const char* q = detail::plainDecimal(b, e, limit, value, &int_digits)) {
        // |value| < 10^int_digits; rounding keeps it at or under a bound at or above that.
        if (bound <= 0.0 || (int_digits <= 22 && detail::kPow10[int_digits] <= bound) ||
            std::fabs(value) <= bound)
            return q;
        return nullptr;
    }
    const fast_float::from_chars_result r = fast_float::from_chars(b, e, value);
    // Zero goes the slow way too: from_chars calls an underflow ("1e-400") out of range.
    if (r.ec != std::errc() || r.ptr == b || !std::isfinite(value) || value == 0.0) return nullptr;
    if (r.ptr != e && *r.ptr != ',') return nullptr;
    if (bound > 0.0 && !(std::fabs(value) <= bound)) return nullptr;
    return r.ptr;
}

inline const char* numberCell(const char* b, const char* e, double& value) {
    return numberCell(b, e, e, 0.0, value);
}

}  // namespace tensorcal::numbers
