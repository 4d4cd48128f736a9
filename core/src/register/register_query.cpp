// SPDX-License-Identifier: GPL-3.0-or-later
// Reading the register: calibrations, their parameters, a parameter's trend, the limits.
#include <cmath>
#include <ctime>
#include <nlohmann/json.hpp>

#include "register/sqlite_db.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/register.h"

namespace tensorcal {
namespace {

using reg::Statement;

constexpr const char* kEntryColumns =
    "SELECT id, instrument, serials, operator, site, acquired_utc, added_utc, created_utc, "
    "file_name, file_sha256, outcome, model, sensors, validation_json, site_terms_json "
    "FROM calibrations ";

RegisterEntry entryFromRow(const Statement& s) {
    RegisterEntry e;
    e.id = s.integer(0);
    e.meta = {s.text(1), s.text(2), s.text(3), s.text(4), s.text(5)};
    e.added_utc = s.text(6);
    e.created_utc = s.text(7);
    e.file_name = s.text(8);
    e.file_sha256 = s.text(9);
    e.outcome = s.text(10);
    e.model = s.text(11);
    e.sensors = static_cast<int>(s.integer(12));
    e.held_out_rms = e.noise_floor = NAN;
    const auto v = nlohmann::json::parse(s.text(13), nullptr, false);
    if (v.is_object()) {
        e.validation_quantity = v.value("quantity", "");
        e.validation_unit = v.value("quantity_unit", "");
        if (v.contains("held_out_quantity_rms") && v["held_out_quantity_rms"].is_number())
            e.held_out_rms = v["held_out_quantity_rms"].get<double>();
        if (v.contains("noise_floor") && v["noise_floor"].is_number())
            e.noise_floor = v["noise_floor"].get<double>();
    }
    const auto t = nlohmann::json::parse(s.text(14), nullptr, false);
    e.has_site_gradient = t.is_object() && t.contains("site_gradient_ct_nT_m");
    e.has_temperature = t.is_object() && t.contains("temperature");
    return e;
}

std::vector<RegisterParameter> parametersFor(sqlite3* db, std::int64_t id) {
    std::vector<RegisterParameter> out;
    Statement s(db, "SELECT name, kind, value, sd FROM parameters WHERE calibration_id = ?");
    s.bind(1, id);
    while (s.step()) out.push_back({s.text(0), s.text(1), s.real(2), s.real(3)});
    return out;
}

// Seconds since 1970 of "YYYY-MM-DDTHH:MM:SS..." (UTC); NaN when it does not read so.
double epochSeconds(const std::string& iso) {
    std::tm tm{};
    if (std::sscanf(iso.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                    &tm.tm_hour, &tm.tm_min, &tm.tm_sec) < 3)
        return NAN;
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    return static_cast<double>(timegm(&tm));
}

// Least-squares slope of value against days and its sd from the scatter about the line.
void fitSlope(RegisterTrend& t) {
    t.slope_per_day = t.slope_sd_per_day = NAN;
    const std::size_t n = t.points.size();
    if (n < 2) return;
    std::vector<double> x(n);
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = epochSeconds(t.points[i].acquired_utc) / 86400.0;
        if (!std::isfinite(x[i])) return;
        mx += x[i] / static_cast<double>(n);
        my += t.points[i].value / static_cast<double>(n);
    }
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (t.points[i].value - my);
    }
    if (sxx <= 0) return;
    t.slope_per_day = sxy / sxx;
    if (n < 3) return;
    double ss = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double e = t.points[i].value - my - t.slope_per_day * (x[i] - mx);
        ss += e * e;
    }
    t.slope_sd_per_day = std::sqrt(ss / static_cast<double>(n - 2) / sxx);
}

}  // namespace

RegisterEntriesResult Register::entries(const std::string& instrument, bool with_parameters) const {
    RegisterEntriesResult r;
    Statement s(db_, std::string(kEntryColumns) +
                         "WHERE ?1 = '' OR instrument = ?1 ORDER BY acquired_utc, id");
    s.bind(1, instrument);
    while (s.step()) r.entries.push_back(entryFromRow(s));
    if (!s.error().empty()) r.status = reg::dbError(path_, s.error());
    if (with_parameters)
        for (RegisterEntry& e : r.entries) e.parameters = parametersFor(db_, e.id);
    return r;
}

RegisterEntryResult Register::entry(std::int64_t id) const {
    RegisterEntryResult r;
    Statement s(db_, std::string(kEntryColumns) + "WHERE id = ?");
    s.bind(1, id);
    if (!s.step()) {
        r.status = s.error().empty() ? Status::error(StatusCode::BadInput,
                                                     makeMessage(MessageCode::RegNoCalibration,
                                                                 {MessageArg::count("id", id)}))
                                     : reg::dbError(path_, s.error());
        return r;
    }
    r.entry = entryFromRow(s);
    r.entry.parameters = parametersFor(db_, id);
    return r;
}

Status Register::fileBytes(std::int64_t id, std::string* out) const {
    Statement s(db_, "SELECT file_bytes FROM calibrations WHERE id = ?");
    s.bind(1, id);
    if (!s.step())
        return s.error().empty()
                   ? Status::error(StatusCode::BadInput, makeMessage(MessageCode::RegNoCalibration,
                                                                     {MessageArg::count("id", id)}))
                   : reg::dbError(path_, s.error());
    *out = s.blob(0);
    return Status::success();
}

std::vector<std::string> Register::instruments() const {
    std::vector<std::string> out;
    Statement s(db_, "SELECT DISTINCT instrument FROM calibrations ORDER BY instrument");
    while (s.step()) out.push_back(s.text(0));
    return out;
}

RegisterDiff Register::diff(const std::string& instrument, std::optional<std::int64_t> a,
                            std::optional<std::int64_t> b) const {
    RegisterDiff d;
    if (a && b) {
        RegisterEntryResult ea = entry(*a), eb = entry(*b);
        if (!ea.status.ok() || !eb.status.ok()) {
            d.status = ea.status.ok() ? eb.status : ea.status;
            return d;
        }
        const RegisterLimitsResult lim = limits(eb.entry.meta.instrument);
        return diffEntries(ea.entry, eb.entry,
                           lim.limits.change.empty() ? nullptr : &lim.limits.change);
    }
    RegisterEntriesResult all = entries(instrument, false);
    // By default the last two that calibrated: a failed attempt is listed, not compared.
    std::erase_if(all.entries, [](const RegisterEntry& e) { return e.outcome != "calibrated"; });
    if (!all.status.ok() || all.entries.size() < 2) {
        d.status =
            all.status.ok()
                ? Status::error(
                      StatusCode::BadInput,
                      makeMessage(
                          MessageCode::RegTooFewCalibrations,
                          {MessageArg::str("instrument", instrument),
                           MessageArg::count("n", static_cast<std::int64_t>(all.entries.size()))}))
                : all.status;
        return d;
    }
    const std::size_t n = all.entries.size();
    return diff(instrument, all.entries[n - 2].id, all.entries[n - 1].id);
}

RegisterDiff Register::changeSincePrevious(const RegisterEntry& current) const {
    RegisterEntriesResult all = entries(current.meta.instrument, false);
    if (!all.status.ok()) {
        RegisterDiff d;
        d.status = all.status;
        return d;
    }
    const RegisterEntry* previous = nullptr;
    for (const RegisterEntry& e : all.entries)  // by acquisition time: the last one before
        if (e.outcome == "calibrated" && e.file_sha256 != current.file_sha256 &&
            e.meta.acquired_utc < current.meta.acquired_utc)
            previous = &e;
    if (!previous) {
        RegisterDiff d;
        d.status =
            Status::error(StatusCode::BadInput,
                          makeMessage(MessageCode::RegNoPrevious,
                                      {MessageArg::str("instrument", current.meta.instrument)}));
        return d;
    }
    RegisterEntryResult before = entry(previous->id);
    if (!before.status.ok()) {
        RegisterDiff d;
        d.status = before.status;
        return d;
    }
    const RegisterLimitsResult lim = limits(current.meta.instrument);
    return diffEntries(before.entry, current,
                       lim.limits.change.empty() ? nullptr : &lim.limits.change);
}

RegisterTrend Register::trend(const std::string& instrument, const std::string& name) const {
    RegisterTrend t;
    t.instrument = instrument;
    t.name = name;
    Statement s(db_,
                "SELECT c.id, c.acquired_utc, p.value, p.sd FROM calibrations c JOIN parameters p "
                "ON p.calibration_id = c.id WHERE c.instrument = ? AND p.name = ? "
                "ORDER BY c.acquired_utc, c.id");
    s.bind(1, instrument).bind(2, name);
    while (s.step()) t.points.push_back({s.integer(0), s.text(1), s.real(2), s.real(3)});
    if (!s.error().empty()) {
        t.status = reg::dbError(path_, s.error());
        return t;
    }
    if (t.points.empty()) {
        t.status = Status::error(StatusCode::BadInput,
                                 makeMessage(MessageCode::RegUnknownParameter,
                                             {MessageArg::str("name", name),
                                              MessageArg::str("instrument", instrument)}));
        return t;
    }
    fitSlope(t);
    return t;
}

Status Register::setLimits(const std::string& instrument, std::string_view json_text,
                           const std::string& name) {
    const RegisterLimitsResult parsed = parseRegisterLimits(json_text, name);
    if (!parsed.status.ok()) return parsed.status;
    Statement s(db_,
                "INSERT INTO limits (instrument, limits_json, set_utc) VALUES (?, ?, ?) "
                "ON CONFLICT (instrument) DO UPDATE SET limits_json = excluded.limits_json, "
                "set_utc = excluded.set_utc");
    s.bind(1, instrument).bind(2, json_text).bind(3, utcNowIso8601());
    s.step();
    if (!s.done()) return reg::dbError(path_, s.error());
    return Status::success();
}

RegisterLimitsResult Register::limits(const std::string& instrument) const {
    RegisterLimitsResult r;
    Statement s(db_, "SELECT limits_json FROM limits WHERE instrument = ?");
    s.bind(1, instrument);
    if (!s.step()) {
        if (!s.error().empty()) r.status = reg::dbError(path_, s.error());
        return r;
    }
    r = parseRegisterLimits(s.text(0), path_ + " (limits of " + instrument + ")");
    return r;
}

}  // namespace tensorcal
