// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz import's CSV dialects (delimiters, BOM, CR/CRLF/LF, unit suffixes, time units, quoted
// names): whatever it accepts is a log the writer writes and the reader reads back, row for
// row; whatever it refuses has a message.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "tensorcal/csv_import.h"
#include "tensorcal/log_io.h"

using namespace tensorcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    // The first byte picks the options; the rest is the file.
    const std::uint8_t pick = data[0];
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    CsvImportOptions o;
    o.skip_bad_rows = pick & 1;
    if (pick & 2) o.rate_Hz = 10.0;
    if (pick & 4) o.field_unit = "uT";
    o.time_scale_s = (pick >> 3 & 3) == 1 ? 1.0 : (pick >> 3 & 3) == 2 ? 1e-3 : 0.0;
    if (pick & 32) o.temperature_column = "temp";
    const CsvImportResult r = importCsvText(text, "fuzz.csv", o);
    if (!r.status.ok()) {
        if (r.status.message.empty()) __builtin_trap();
        return 0;
    }
    if (r.log.samples.empty() || r.rows != static_cast<std::int64_t>(r.log.samples.size()))
        __builtin_trap();
    // Every row is one the log reader takes, and the log reads back with the same readings.
    std::string again = logHeaderText(r.log);
    for (std::size_t i = 0; i < r.log.samples.size(); ++i) {
        if (!checkLogRow(r.log, r.log.samples[i], i).ok()) __builtin_trap();
        again += logRowText(r.log, r.log.samples[i], i);
    }
    const LogReadResult back = parseLog(again, "again.csv");
    if (!back.status.ok() || back.log.samples.size() != r.log.samples.size()) __builtin_trap();
    for (std::size_t i = 0; i < r.log.samples.size(); ++i)
        for (int s = 0; s < r.log.geometry.sensorCount(); ++s)
            if (!(back.log.samples[i].b_nT[s] == r.log.samples[i].b_nT[s])) __builtin_trap();
    return 0;
}
