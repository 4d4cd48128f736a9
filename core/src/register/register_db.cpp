// SPDX-License-Identifier: GPL-3.0-or-later
// Opening the register: the file, its pragmas (rollback journal, synchronous=FULL, foreign
// keys) and the versioned migrations, each applied in a transaction with its version.
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iterator>

#include "register/sqlite_db.h"
#include "tensorcal/register.h"

namespace tensorcal {
namespace {

using reg::exec;
using reg::Statement;

// Migration v creates what version v adds. Never edit a shipped one: add the next.
const char* const kMigrations[] = {
    // 1: calibrations and their parameters.
    "CREATE TABLE calibrations ("
    " id INTEGER PRIMARY KEY,"
    " instrument TEXT NOT NULL, serials TEXT NOT NULL DEFAULT '',"
    " operator TEXT NOT NULL DEFAULT '', site TEXT NOT NULL DEFAULT '',"
    " acquired_utc TEXT NOT NULL, added_utc TEXT NOT NULL, created_utc TEXT NOT NULL DEFAULT '',"
    " file_name TEXT NOT NULL, file_sha256 TEXT NOT NULL, file_bytes BLOB NOT NULL,"
    " outcome TEXT NOT NULL, model TEXT NOT NULL, sensors INTEGER NOT NULL,"
    " validation_json TEXT, site_terms_json TEXT, parameter_count INTEGER NOT NULL,"
    " UNIQUE (instrument, file_sha256));"
    "CREATE INDEX calibrations_by_time ON calibrations (instrument, acquired_utc, id);"
    "CREATE TABLE parameters ("
    " calibration_id INTEGER NOT NULL REFERENCES calibrations (id) ON DELETE CASCADE,"
    " name TEXT NOT NULL, kind TEXT NOT NULL, value REAL NOT NULL, sd REAL,"
    " PRIMARY KEY (calibration_id, name)) WITHOUT ROWID;",
    // 2: pass/fail limits per instrument.
    "CREATE TABLE limits (instrument TEXT PRIMARY KEY, limits_json TEXT NOT NULL,"
    " set_utc TEXT NOT NULL);",
};
static_assert(std::size(kMigrations) == kRegisterSchemaVersion);

bool makeFolders(const std::string& file) {
    for (std::size_t i = 1; i < file.size(); ++i) {
        if (file[i] != '/') continue;
        const std::string dir = file.substr(0, i);
        if (mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) return false;
    }
    return true;
}

bool hasTable(sqlite3* db, const char* name) {
    Statement s(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
    s.bind(1, std::string_view(name));
    return s.step();
}

// The version found: 0 for an empty database or a schema_version table holding 0; -1 when
// the database holds other tables (not a register).
int foundVersion(sqlite3* db) {
    if (!hasTable(db, "schema_version")) {
        Statement any(db, "SELECT count(*) FROM sqlite_master");
        return any.step() && any.integer(0) == 0 ? 0 : -1;
    }
    Statement s(db, "SELECT max(version) FROM schema_version");
    return s.step() ? static_cast<int>(s.integer(0)) : 0;
}

// Empty when the file reads as an SQLite database ("file is not a database" otherwise).
std::string probeDatabase(sqlite3* db) {
    Statement probe(db, "SELECT count(*) FROM sqlite_master");
    if (!probe.ok()) return sqlite3_errmsg(db);
    if (!probe.step()) return probe.error().empty() ? "no answer" : probe.error();
    return {};
}

std::string applyMigration(sqlite3* db, int version) {
    reg::Transaction t(db);
    if (!t.begun()) return t.error();
    std::string e =
        exec(db, "CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)");
    if (e.empty()) e = exec(db, kMigrations[version - 1]);
    if (e.empty()) e = exec(db, "DELETE FROM schema_version");
    if (e.empty())
        e = exec(db,
                 "INSERT INTO schema_version (version) VALUES (" + std::to_string(version) + ")");
    if (e.empty()) e = t.commit();
    return e;
}

Status configure(sqlite3* db, const std::string& path) {
    // A rollback journal with a full sync at each commit: a crash or power loss leaves the last
    // committed state. (WAL would need the -wal file kept beside the register.)
    for (const char* pragma : {"PRAGMA journal_mode = DELETE", "PRAGMA synchronous = FULL",
                               "PRAGMA foreign_keys = ON"}) {
        Statement s(db, pragma);
        s.step();
        if (!s.error().empty()) return reg::dbError(path, s.error());
    }
    sqlite3_busy_timeout(db, 5000);
    return Status::success();
}

Status migrate(sqlite3* db, const std::string& path, int target, int* found) {
    *found = foundVersion(db);
    if (*found < 0)
        return Status::error(
            StatusCode::BadInput,
            makeMessage(MessageCode::RegNotARegister, {MessageArg::str("path", path),
                                                       MessageArg::str("reason",
                                                                       "it has no schema_version "
                                                                       "table but other tables")}));
    if (*found > kRegisterSchemaVersion)
        return Status::error(
            StatusCode::BadInput,
            makeMessage(MessageCode::RegNewerSchema,
                        {MessageArg::str("path", path), MessageArg::count("found", *found),
                         MessageArg::count("known", kRegisterSchemaVersion)}));
    for (int v = *found + 1; v <= target; ++v)
        if (std::string e = applyMigration(db, v); !e.empty())
            return reg::dbError(path, "migration to version " + std::to_string(v) + ": " + e);
    return Status::success();
}

}  // namespace

std::string defaultRegisterPath() {
    const char* xdg = std::getenv("XDG_DATA_HOME");
    if (xdg && xdg[0] == '/') return std::string(xdg) + "/tensorcal/register.sqlite";
    const char* home = std::getenv("HOME");
    if (home && home[0]) return std::string(home) + "/.local/share/tensorcal/register.sqlite";
    return {};
}

Register::~Register() {
    sqlite3_close(db_);
}

Register::Register(Register&& o) noexcept : db_(o.db_), path_(std::move(o.path_)) {
    o.db_ = nullptr;
}

Register& Register::operator=(Register&& o) noexcept {
    if (this != &o) {
        sqlite3_close(db_);
        db_ = o.db_;
        path_ = std::move(o.path_);
        o.db_ = nullptr;
    }
    return *this;
}

int Register::schemaVersion() const {
    return foundVersion(db_);
}

RegisterOpenResult openRegister(const RegisterOpenOptions& options) {
    RegisterOpenResult r;
    Register reg;
    reg.path_ = options.path.empty() ? defaultRegisterPath() : options.path;
    if (reg.path_.empty()) {
        r.status = reg::dbError("(default)", "neither XDG_DATA_HOME nor HOME is set: give --db");
        return r;
    }
    if (options.create && !makeFolders(reg.path_)) {
        r.status = reg::dbError(reg.path_,
                                std::string("cannot create its folder: ") + std::strerror(errno));
        return r;
    }
    const int flags = SQLITE_OPEN_READWRITE | (options.create ? SQLITE_OPEN_CREATE : 0);
    if (sqlite3_open_v2(reg.path_.c_str(), &reg.db_, flags, nullptr) != SQLITE_OK) {
        r.status = reg::dbError(reg.path_, reg.db_ ? sqlite3_errmsg(reg.db_) : "out of memory");
        return r;
    }
    if (std::string why = probeDatabase(reg.db_); !why.empty()) {
        r.status = Status::error(
            StatusCode::BadInput,
            makeMessage(MessageCode::RegNotARegister,
                        {MessageArg::str("path", reg.path_), MessageArg::str("reason", why)}));
        return r;
    }
    if (Status s = configure(reg.db_, reg.path_); !s.ok()) {
        r.status = s;
        return r;
    }
    const int target = std::clamp(options.target_version, 0, kRegisterSchemaVersion);
    if (Status s = migrate(reg.db_, reg.path_, target, &r.migrated_from); !s.ok()) {
        r.status = s;
        return r;
    }
    r.reg.emplace(std::move(reg));
    return r;
}

}  // namespace tensorcal
