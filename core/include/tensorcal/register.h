// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The instrument register: every calibration of an instrument in one SQLite database, so that
// a lab sees what changed since the last calibration and whether an instrument drifts. Each
// calibration keeps the calibration file's bytes, its SHA-256, who/where/when, the outcome,
// every parameter with its sd and the validation. Writes are transactions with
// synchronous=FULL and a rollback journal: a crash never leaves half a calibration.
// See docs/cli.md "history" and docs/formats.md "Instrument register".
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tensorcal/status.h"

struct sqlite3;

namespace tensorcal {

// Migrations 1..kRegisterSchemaVersion; a database at a newer version is refused.
inline constexpr int kRegisterSchemaVersion = 2;

// $XDG_DATA_HOME/tensorcal/register.sqlite, else ~/.local/share/tensorcal/register.sqlite
// (empty when neither XDG_DATA_HOME nor HOME is set).
std::string defaultRegisterPath();

struct RegisterOpenOptions {
    std::string path;                             // empty: defaultRegisterPath()
    bool create = true;                           // create the file (and its folder) if missing
    int target_version = kRegisterSchemaVersion;  // migrate up to this version (tests)
};

// Who, where, with what and when. From the calibration file's "session" when it has one;
// the add options' fields fill what it lacks.
struct RegisterMetadata {
    std::string instrument, serials, operator_name, site, acquired_utc;
};

struct RegisterAddOptions {
    RegisterMetadata fallback;
    std::string file_name;  // shown in the list (default: the path's base name)
};

// One number of a calibration. kind: "correction" (P, Q), "temperature" (P_temp, Q_temp),
// "site" (G_lab), "physical" (decompose(): scale, nonorthogonality_deg, misalignment_deg,
// offset_nT; no sd). Names as in the calibration file: "P3[0][1]", "Q3[0]", "Q_temp3[2]",
// "P_temp3[0][0]", "G_lab[0][1]", "scale3[0]", "offset_nT3[1]" (sensor ids 1-based, indices
// 0-based).
struct RegisterParameter {
    std::string name, kind;
    double value = 0.0;
    double sd = 0.0;  // NaN: not determined or not estimated
};

struct RegisterEntry {
    std::int64_t id = 0;
    RegisterMetadata meta;
    std::string added_utc, created_utc;  // added to the register; written by calibrate
    std::string file_name, file_sha256;
    std::string outcome, model;
    int sensors = 0;
    // The validation's held-out quantity (C_T or |B| - F) and its noise floor; NaN when the
    // validation did not run.
    std::string validation_quantity, validation_unit;
    double held_out_rms = 0.0, noise_floor = 0.0;
    bool has_site_gradient = false, has_temperature = false;
    std::vector<RegisterParameter> parameters;  // filled by entry() and entries()
};

// Pass/fail limits of an instrument (a JSON file, docs/formats.md "Register limits").
// "absolute": limits on each calibration's values; "change": on the change since the
// previous one. Per physical error (scale in ppm of |scale - 1| or of the change, angles in
// degrees, offsets in nT, any axis) or per named parameter; "z": the largest |change| / sd.
struct RegisterLimitSet {
    std::optional<double> scale_ppm, nonorthogonality_deg, misalignment_deg, offset_nT, z;
    std::vector<std::pair<std::string, double>> parameters;  // name, largest |value|
    bool empty() const;
};
struct RegisterLimits {
    RegisterLimitSet absolute, change;
    bool empty() const { return absolute.empty() && change.empty(); }
};
struct RegisterLimitsResult {
    Status status;
    RegisterLimits limits;
    std::string text;  // the JSON as stored
};
RegisterLimitsResult parseRegisterLimits(std::string_view text, const std::string& name);

// A value checked against a limit: value and limit in the limit's unit.
struct LimitCheck {
    std::string name;  // "scale3[0]", "Q3[0]", "z"
    double value = 0.0, limit = 0.0;
    bool pass = true;
};
// The absolute limits of one calibration (physical errors, named parameters).
std::vector<LimitCheck> checkLimits(const RegisterEntry& entry, const RegisterLimitSet& limits);

struct ParameterChange {
    std::string name, kind;
    double before = 0.0, after = 0.0, change = 0.0;
    double z = 0.0;  // change / sqrt(sd_before^2 + sd_after^2); NaN when an sd is unknown
    std::optional<LimitCheck> check;  // with change limits
};
struct RegisterDiff {
    Status status;
    RegisterEntry before, after;
    std::vector<ParameterChange> changes;  // P, Q, temperature and site terms: largest |z| first
    std::vector<LimitCheck> checks;        // change limits (physical errors, parameters, z)
    bool pass() const;
};
// The change from `before` to `after` (both with parameters), checked against `limits`.
RegisterDiff diffEntries(const RegisterEntry& before, const RegisterEntry& after,
                         const RegisterLimitSet* change_limits = nullptr);

struct TrendPoint {
    std::int64_t id = 0;
    std::string acquired_utc;
    double value = 0.0, sd = 0.0;
};
struct RegisterTrend {
    Status status;
    std::string instrument, name;
    std::vector<TrendPoint> points;  // by acquisition time
    // Least-squares line through the points against time (days): slope per day and its sd
    // (from the scatter about the line; NaN under 3 points).
    double slope_per_day = 0.0, slope_sd_per_day = 0.0;
};

struct RegisterAddResult {
    Status status;
    std::int64_t id = 0;
    RegisterEntry entry;
};
struct RegisterEntriesResult {
    Status status;
    std::vector<RegisterEntry> entries;  // by acquisition time, then id
};
struct RegisterEntryResult {
    Status status;
    RegisterEntry entry;
};

// The entry a calibration file would get (metadata, parameters), without adding it: for a
// report comparing a file with the register.
RegisterEntryResult registerEntryOf(std::string_view bytes, const std::string& name,
                                    const RegisterAddOptions& options);

class Register {
  public:
    ~Register();
    Register(Register&&) noexcept;
    Register& operator=(Register&&) noexcept;

    const std::string& path() const { return path_; }
    int schemaVersion() const;

    // Reads the calibration file (readCalibrationFile's checks) and stores it in one
    // transaction. BadInput when it names no instrument and the fallback none, or when the
    // same bytes are already registered for that instrument.
    RegisterAddResult add(const std::string& calibration_path, const RegisterAddOptions& options);
    RegisterAddResult addBytes(std::string_view bytes, const std::string& name,
                               const RegisterAddOptions& options);

    // Without parameters unless with_parameters; instrument empty = all.
    RegisterEntriesResult entries(const std::string& instrument, bool with_parameters) const;
    RegisterEntryResult entry(std::int64_t id) const;  // with parameters
    // The stored calibration file's bytes.
    Status fileBytes(std::int64_t id, std::string* out) const;
    std::vector<std::string> instruments() const;

    // The last two calibrations of an instrument (before, after), or ids a and b.
    RegisterDiff diff(const std::string& instrument, std::optional<std::int64_t> a = {},
                      std::optional<std::int64_t> b = {}) const;
    RegisterTrend trend(const std::string& instrument, const std::string& name) const;
    // From the last calibrated calibration of current's instrument acquired before it (other
    // bytes than current's) to current; BadInput when there is none.
    RegisterDiff changeSincePrevious(const RegisterEntry& current) const;

    Status setLimits(const std::string& instrument, std::string_view json_text,
                     const std::string& name);
    RegisterLimitsResult limits(const std::string& instrument) const;  // empty when unset

  private:
    friend struct RegisterOpenResult openRegister(const RegisterOpenOptions& options);
    Register() = default;
    sqlite3* db_ = nullptr;
    std::string path_;
};

struct RegisterOpenResult {
    Status status;
    std::optional<Register> reg;
    int migrated_from = 0;  // the schema version found (0: a new or empty database)
};
// Opens (creating when allowed) and migrates the register; IoError when it cannot be opened,
// BadInput when it is not a register or is newer than this program.
RegisterOpenResult openRegister(const RegisterOpenOptions& options);

}  // namespace tensorcal
