// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Import of another program's CSV (a magnetometer board, an IMU logger, a motion-capture
// export) as a tensorcal log: which columns hold the field, in which unit, and the time.
// Columns are found by name (mag_x_uT, mx, b1x, ...) unless named in the options; a unit is
// never guessed: it comes from a column suffix (_nT, _uT, _G, ...) or from the options.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/status.h"

namespace tensorcal {

struct CsvImportOptions {
    // One x,y,z column triple per sensor: 1 (layout single) or 4 (the cross, sensors 1..4).
    // Empty: found from the header (one triple per sensor, in header order).
    std::vector<std::array<std::string, 3>> field_columns;
    std::string field_unit;   // nT, uT, mT, T, G, mG; empty: from the columns' suffix
    std::string time_column;  // empty: t, t_s, time, time_s, timestamp when present
    // Seconds per unit of the time column (0.001 for ms); 0: from the column's name (t_ms,
    // stamp_us, time (s)), else seconds. A unit given here that contradicts the name is refused.
    double time_scale_s = 0.0;
    double rate_Hz = 0.0;  // no time column: t = row / rate_Hz (required then; finite, > 0)
    std::array<std::string, 4> attitude_columns;  // qw,qx,qy,qz; empty: no attitudes
    std::string temperature_column;               // degC; empty: none
    double baseline_m = 0.2;                      // four sensors: the cross's baseline
    bool skip_bad_rows = false;  // a row with a bad cell is skipped (counted), not an error
};

struct CsvImportResult {
    Status status;
    Dataset log;
    std::string mapping;  // what was read from where, e.g. "b1x <- mag_x_uT (uT x 1000), ..."
    std::int64_t rows = 0, skipped_rows = 0;
    std::string first_skipped;  // FILE:LINE: why, of the first skipped row
};

// nT per unit: 1 for nT, 1000 for uT, 1e5 for G, ...; 0 for an unknown unit.
double nanoteslaPerUnit(std::string_view unit);

CsvImportResult importCsv(const std::string& path, const CsvImportOptions& options = {});
CsvImportResult importCsvText(std::string_view text, const std::string& name,
                              const CsvImportOptions& options = {});

}  // namespace tensorcal
