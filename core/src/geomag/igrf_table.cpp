// SPDX-License-Identifier: GPL-3.0-or-later
// The IGRF-14 table: the published IGRF14.shc compiled in and parsed once.
#include "geomag/igrf_table.h"

#include <charconv>
#include <cmath>

namespace tensorcal::geomag {
namespace {

constexpr std::string_view kShc =
#include "geomag/igrf14_coefficients.inc"
    ;

// Whitespace-separated numbers of one line.
std::vector<double> numbers(std::string_view line, bool* ok) {
    std::vector<double> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        if (i == line.size()) break;
        double v = 0.0;
        const auto r = std::from_chars(line.data() + i, line.data() + line.size(), v);
        if (r.ec != std::errc()) {
            *ok = false;
            return out;
        }
        out.push_back(v);
        i = static_cast<std::size_t>(r.ptr - line.data());
    }
    return out;
}

IgrfTable parse(std::string_view text) {
    IgrfTable t;
    const int rows = kIgrfMaxDegree * (kIgrfMaxDegree + 3) / 2;  // coefficients of m >= 0
    int line_no = 0, filled = 0;
    bool ok = true;
    while (!text.empty() && ok) {
        const std::size_t end = text.find('\n');
        const std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
        if (line.empty() || line[0] == '#') continue;
        ++line_no;
        std::vector<double> v = numbers(line, &ok);
        if (line_no == 1) continue;  // "1 13 27 2 1 1900.0 2030.0": the epochs line follows
        if (line_no == 2) {
            t.epochs = std::move(v);
            t.g.assign(static_cast<std::size_t>(rows), std::vector<double>(t.epochs.size(), 0.0));
            t.h = t.g;
            continue;
        }
        if (v.size() != t.epochs.size() + 2) return t;
        const int n = static_cast<int>(v[0]), m = static_cast<int>(v[1]);
        if (n < 1 || n > kIgrfMaxDegree || std::abs(m) > n) return t;
        auto& dst = m < 0 ? t.h : t.g;
        dst[static_cast<std::size_t>(IgrfTable::index(n, std::abs(m)))].assign(v.begin() + 2,
                                                                               v.end());
        ++filled;
    }
    t.ok = ok && t.epochs.size() >= 2 && filled == kIgrfMaxDegree * (kIgrfMaxDegree + 2);
    return t;
}

}  // namespace

std::string_view igrf14ShcText() {
    return kShc.substr(1);
}  // after the newline of R"shc(

const IgrfTable& igrf14Table() {
    static const IgrfTable table = parse(igrf14ShcText());
    return table;
}

bool igrfCoefficientsAt(double t, std::vector<double>* g, std::vector<double>* h) {
    const IgrfTable& tab = igrf14Table();
    if (!tab.ok || !(t >= tab.epochs.front() && t <= tab.epochs.back())) return false;
    std::size_t i = 0;
    while (i + 2 < tab.epochs.size() && t >= tab.epochs[i + 1]) ++i;
    // After 2025.0 the last column is 2025.0 + 5 x SV, so this is the secular variation.
    const double w = (t - tab.epochs[i]) / (tab.epochs[i + 1] - tab.epochs[i]);
    g->resize(tab.g.size());
    h->resize(tab.h.size());
    for (std::size_t k = 0; k < tab.g.size(); ++k) {
        (*g)[k] = tab.g[k][i] + w * (tab.g[k][i + 1] - tab.g[k][i]);
        (*h)[k] = tab.h[k][i] + w * (tab.h[k][i + 1] - tab.h[k][i]);
    }
    return true;
}

}  // namespace tensorcal::geomag
