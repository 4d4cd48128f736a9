// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// apply and invariants with a calibration's temperature terms: a row without a temperature
// (an empty temp_C cell) is corrected at temp_ref_C, without the terms. That is said, with the
// count and the first lines, never done silently.
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/site_model.h"

namespace tensorcal::cli {

struct MissingTemperature {
    static constexpr std::size_t kListed = 5;
    std::size_t rows = 0;
    std::vector<std::int64_t> lines;  // of the first kListed such rows (0: a paired sample)

    // Counts `s` when a measured sensor with temperature terms has no temperature.
    void add(const Sample& s, const TemperatureTerms& t, int sensors) {
        for (int i = 0; i < sensors; ++i)
            if (s.measured(i) && i < static_cast<int>(t.estimated.size()) && t.estimated[i] &&
                std::isnan(s.temperature(i))) {
                if (rows++ < kListed) lines.push_back(s.line);
                return;
            }
    }
    // Another part of the same log, later in the file.
    void merge(const MissingTemperature& later) {
        rows += later.rows;
        for (std::int64_t l : later.lines)
            if (lines.size() < kListed) lines.push_back(l);
    }
    // "COMMAND: warning: ..." on stderr when any row was counted.
    void warn(const char* command, const std::string& log, const TemperatureTerms& t) const {
        if (rows == 0) return;
        std::cerr << command << ": warning: " << rows << (rows == 1 ? " row" : " rows") << " of "
                  << log << " without a temperature (";
        std::string listed;
        for (std::int64_t l : lines)
            if (l > 0) listed += (listed.empty() ? "" : ", ") + std::to_string(l);
        std::cerr << (listed.empty() ? "paired samples" : "first lines " + listed)
                  << (rows > lines.size() ? ", ..." : "");
        std::cerr << "): corrected at temp_ref_C = " << t.ref_C
                  << " degC, without the temperature terms (warned, not refused)\n";
    }
};

}  // namespace tensorcal::cli
