// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small text helpers shared by the log reader, the writer and the protocol parser.
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

namespace tensorcal::logtext {

inline std::string_view trim(std::string_view s) {
    // '\r' at both ends: the writer turns a stray CR into a space, so a key read as "\r x"
    // must already read as "x" (found by fuzz_log).
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

// The metadata keys the reader interprets (the geometry), matched without regard to ASCII case
// on read and on write and kept in this spelling: "# Layout=single" is the layout, not a
// second key beside the default the writer adds (found by fuzz_header). Empty for other keys.
inline std::string_view geometryKey(std::string_view key) {
    for (std::string_view known : {std::string_view("layout"), std::string_view("baseline_m")}) {
        if (key.size() != known.size()) continue;
        bool same = true;
        for (std::size_t i = 0; i < key.size() && same; ++i) {
            const char c = key[i] >= 'A' && key[i] <= 'Z' ? char(key[i] - 'A' + 'a') : key[i];
            same = c == known[i];
        }
        if (same) return known;
    }
    return {};
}

// A metadata key as the reader stores it: a geometry key in its own spelling, others as given.
inline std::string_view canonicalKey(std::string_view key) {
    const std::string_view g = geometryKey(key);
    return g.empty() ? key : g;
}

// For messages: at most 40 bytes, non-printable bytes as \xNN, so binary input stays readable.
inline std::string quote(std::string_view s) {
    static const char* kHex = "0123456789ABCDEF";
    std::string out;
    const std::size_t n = s.size() < 40 ? s.size() : 40;
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
        } else {
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    if (s.size() > n) out += "...";
    return out;
}

// Decimal text to double, bit-identical to std::from_chars. Fast path (Clinger): a mantissa of
// at most 2^53 and a power of ten of at most 22 are both exact doubles, so one multiplication
// or division rounds correctly. Everything else goes to std::from_chars.
inline std::from_chars_result parseDouble(const char* b, const char* e, double& value) {
    static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char* p = b;
    const bool negative = p != e && *p == '-';
    if (negative) ++p;
    std::uint64_t m = 0;
    int digits = 0, scale = 0;
    const char* int_start = p;
    while (p != e && static_cast<unsigned>(*p - '0') < 10u) {
        m = m * 10 + static_cast<unsigned>(*p - '0');
        ++p;
        ++digits;
    }
    bool any = p != int_start;
    if (p != e && *p == '.') {
        ++p;
        const char* frac = p;
        while (p != e && static_cast<unsigned>(*p - '0') < 10u) {
            m = m * 10 + static_cast<unsigned>(*p - '0');
            ++p;
            ++digits;
        }
        scale = -static_cast<int>(p - frac);
        any = any || p != frac;
    }
    if (any && digits <= 19 && m <= (std::uint64_t(1) << 53)) {
        int exp10 = 0;
        bool ok = true;
        if (p != e && (*p == 'e' || *p == 'E')) {
            const char* q = p + 1;
            bool eneg = false;
            if (q != e && (*q == '-' || *q == '+')) eneg = *q++ == '-';
            const char* estart = q;
            while (q != e && static_cast<unsigned>(*q - '0') < 10u && q - estart < 4)
                exp10 = exp10 * 10 + (*q++ - '0');
            ok = q != estart && (q == e || static_cast<unsigned>(*q - '0') >= 10u);
            if (eneg) exp10 = -exp10;
            p = q;
        }
        const int total = exp10 + scale;
        if (ok && p == e && total >= -22 && total <= 22) {
            double v = static_cast<double>(m);
            v = total < 0 ? v / kPow10[-total] : v * kPow10[total];
            value = negative ? -v : v;
            return {p, std::errc()};
        }
    }
    return std::from_chars(b, e, value);
}

}  // namespace tensorcal::logtext
