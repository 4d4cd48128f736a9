// SPDX-License-Identifier: GPL-3.0-or-later
// Adding a calibration: the file is read with the calibration reader's checks, its numbers
// flattened into named parameters, and the whole stored in one transaction.
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "register/register_parameters.h"
#include "register/sqlite_db.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/register.h"

namespace tensorcal {
namespace {

using json = nlohmann::json;

std::string baseName(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The "session" object (who, where, with what, when) when the file has one; absent, not an
// object or not text: nothing from it.
RegisterMetadata sessionOf(std::string_view bytes) {
    RegisterMetadata m;
    const json j = json::parse(bytes, nullptr, false);
    if (!j.is_object() || !j.contains("session") || !j["session"].is_object()) return m;
    const json& s = j["session"];
    auto text = [&](const char* key, std::string* out) {
        if (s.contains(key) && s[key].is_string()) *out = s[key].get<std::string>();
    };
    text("instrument", &m.instrument);
    text("array_serials", &m.serials);
    text("operator", &m.operator_name);
    text("site", &m.site);
    text("acquisition_start_utc", &m.acquired_utc);
    return m;
}

RegisterMetadata mergedMetadata(const RegisterMetadata& file, const RegisterMetadata& fallback,
                                const std::string& created_utc) {
    RegisterMetadata m = file;
    auto fill = [](std::string& v, const std::string& other) {
        if (v.empty()) v = other;
    };
    fill(m.instrument, fallback.instrument);
    fill(m.serials, fallback.serials);
    fill(m.operator_name, fallback.operator_name);
    fill(m.site, fallback.site);
    fill(m.acquired_utc, fallback.acquired_utc);
    fill(m.acquired_utc, created_utc);
    return m;
}

json validationJson(const CalibrationFile& f) {
    if (!f.validation) return nullptr;
    const ValidationSummary& v = *f.validation;
    return {{"method", v.method},
            {"folds", v.folds},
            {"cells", v.cells},
            {"in_sample_rms", v.in_sample_rms},
            {"held_out_rms", v.held_out_rms},
            {"unit", v.unit},
            {"quantity", v.quantity},
            {"held_out_quantity_rms", v.held_out_quantity_rms},
            {"noise_floor", std::isfinite(v.noise_floor) ? json(v.noise_floor) : json(nullptr)},
            {"quantity_unit", v.quantity_unit}};
}

json siteTermsJson(const CalibrationFile& f) {
    json j = json::object();
    if (f.site_gradient) j["site_gradient_ct_nT_m"] = f.site_gradient->ct_nT_m;
    if (f.temperature)
        j["temperature"] = {{"scale", f.temperature->scale},
                            {"ref_C", f.temperature->ref_C},
                            {"span_C", f.temperature->span_C},
                            {"identifiable", f.temperature->identifiable}};
    return j;
}

RegisterEntry entryOf(const CalibrationFile& f, const RegisterMetadata& meta,
                      const std::string& name, const std::string& sha) {
    RegisterEntry e;
    e.meta = meta;
    e.added_utc = utcNowIso8601();
    e.created_utc = f.created_utc;
    e.file_name = name;
    e.file_sha256 = sha;
    e.outcome = toString(f.outcome);
    e.model = toString(f.model);
    e.sensors = static_cast<int>(f.correction.sensors.size());
    e.held_out_rms = e.noise_floor = NAN;
    if (f.validation) {
        e.validation_quantity = f.validation->quantity;
        e.validation_unit = f.validation->quantity_unit;
        e.held_out_rms = f.validation->held_out_quantity_rms;
        e.noise_floor = f.validation->noise_floor;
    }
    e.has_site_gradient = f.site_gradient.has_value();
    e.has_temperature = f.temperature.has_value();
    e.parameters = reg::parametersOf(f);
    return e;
}

Status duplicateStatus(sqlite3* db, const RegisterEntry& e, const std::string& name) {
    reg::Statement s(db, "SELECT id FROM calibrations WHERE instrument = ? AND file_sha256 = ?");
    s.bind(1, e.meta.instrument).bind(2, e.file_sha256);
    if (!s.step()) return Status::success();
    return Status::error(
        StatusCode::BadInput,
        makeMessage(MessageCode::RegDuplicate,
                    {MessageArg::str("file", name), MessageArg::count("id", s.integer(0)),
                     MessageArg::str("instrument", e.meta.instrument)}));
}

std::string insertCalibration(sqlite3* db, const RegisterEntry& e, std::string_view bytes,
                              const std::string& validation, const std::string& site_terms,
                              std::int64_t* id) {
    reg::Statement s(db,
                     "INSERT INTO calibrations (instrument, serials, operator, site, "
                     "acquired_utc, added_utc, created_utc, file_name, file_sha256, file_bytes, "
                     "outcome, model, sensors, validation_json, site_terms_json, "
                     "parameter_count) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    s.bind(1, e.meta.instrument).bind(2, e.meta.serials).bind(3, e.meta.operator_name);
    s.bind(4, e.meta.site).bind(5, e.meta.acquired_utc).bind(6, e.added_utc);
    s.bind(7, e.created_utc).bind(8, e.file_name).bind(9, e.file_sha256).bindBlob(10, bytes);
    s.bind(11, e.outcome).bind(12, e.model).bind(13, std::int64_t(e.sensors));
    s.bind(14, validation).bind(15, site_terms);
    s.bind(16, static_cast<std::int64_t>(e.parameters.size()));
    s.step();
    if (!s.done()) return s.error();
    *id = sqlite3_last_insert_rowid(db);
    reg::Statement p(db,
                     "INSERT INTO parameters (calibration_id, name, kind, value, sd) "
                     "VALUES (?,?,?,?,?)");
    for (const RegisterParameter& q : e.parameters) {
        p.reset();
        p.bind(1, *id).bind(2, q.name).bind(3, q.kind).bind(4, q.value).bind(5, q.sd);
        p.step();
        if (!p.done()) return p.error();
    }
    return {};
}

// The entry of a calibration file, and its validation and site terms as stored (JSON).
Status makeEntry(std::string_view bytes, const std::string& name, const RegisterAddOptions& options,
                 RegisterEntry* entry, std::string* validation, std::string* site_terms) {
    CalibrationFileResult cal = parseCalibrationFile(bytes, name);
    if (!cal.status.ok()) return cal.status;
    const RegisterMetadata meta =
        mergedMetadata(sessionOf(bytes), options.fallback, cal.file.created_utc);
    if (meta.instrument.empty())
        return Status::error(StatusCode::BadInput, makeMessage(MessageCode::RegNoInstrument,
                                                               {MessageArg::str("file", name)}));
    const std::string shown = options.file_name.empty() ? baseName(name) : options.file_name;
    *entry = entryOf(cal.file, meta, shown, sha256(bytes));
    *validation = validationJson(cal.file).dump();
    *site_terms = siteTermsJson(cal.file).dump();
    return Status::success();
}

}  // namespace

RegisterEntryResult registerEntryOf(std::string_view bytes, const std::string& name,
                                    const RegisterAddOptions& options) {
    RegisterEntryResult r;
    std::string validation, site_terms;
    r.status = makeEntry(bytes, name, options, &r.entry, &validation, &site_terms);
    return r;
}

RegisterAddResult Register::addBytes(std::string_view bytes, const std::string& name,
                                     const RegisterAddOptions& options) {
    RegisterAddResult r;
    std::string validation, site_terms;
    r.status = makeEntry(bytes, name, options, &r.entry, &validation, &site_terms);
    if (!r.status.ok()) return r;
    reg::Transaction t(db_);
    if (!t.begun()) {
        r.status = reg::dbError(path_, t.error());
        return r;
    }
    if (r.status = duplicateStatus(db_, r.entry, name); !r.status.ok()) return r;
    if (std::string e = insertCalibration(db_, r.entry, bytes, validation, site_terms, &r.id);
        !e.empty()) {
        r.status = reg::dbError(path_, e);
        return r;
    }
    if (std::string e = t.commit(); !e.empty()) {
        r.status = reg::dbError(path_, e);
        return r;
    }
    r.entry.id = r.id;
    return r;
}

RegisterAddResult Register::add(const std::string& calibration_path,
                                const RegisterAddOptions& options) {
    std::ifstream in(calibration_path, std::ios::binary);
    if (!in) {
        // The reader's own message for a file it cannot open.
        RegisterAddResult r;
        r.status = readCalibrationFile(calibration_path).status;
        if (r.status.ok()) r.status = Status::error(StatusCode::IoError, calibration_path);
        return r;
    }
    std::string bytes;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        bytes.append(buf, static_cast<std::size_t>(in.gcount()));
        if (bytes.size() > kMaxCalibrationFileBytes) break;  // the parser names the limit
    }
    return addBytes(bytes, calibration_path, options);
}

}  // namespace tensorcal
