#pragma once
// Small text helpers shared by the log reader, the writer and the protocol parser.
#include <string>
#include <string_view>

namespace tensorcal::logtext {

inline std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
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

}  // namespace tensorcal::logtext
