// SPDX-License-Identifier: GPL-3.0-or-later
#include "register/sqlite_db.h"

#include <cmath>

namespace tensorcal::reg {

Statement::Statement(sqlite3* db, std::string_view sql) : db_(db) {
    rc_ = sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr);
    if (rc_ != SQLITE_OK) {
        sqlite3_finalize(stmt_);
        stmt_ = nullptr;
    }
}

Statement::~Statement() {
    sqlite3_finalize(stmt_);
}

std::string Statement::error() const {
    if (rc_ == SQLITE_OK || rc_ == SQLITE_ROW || rc_ == SQLITE_DONE) return {};
    return sqlite3_errmsg(db_);
}

Statement& Statement::bind(int i, std::string_view text) {
    if (stmt_)
        sqlite3_bind_text(stmt_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
    return *this;
}

Statement& Statement::bind(int i, std::int64_t v) {
    if (stmt_) sqlite3_bind_int64(stmt_, i, v);
    return *this;
}

Statement& Statement::bind(int i, double v) {
    if (!stmt_) return *this;
    if (std::isnan(v))
        sqlite3_bind_null(stmt_, i);
    else
        sqlite3_bind_double(stmt_, i, v);
    return *this;
}

Statement& Statement::bindBlob(int i, std::string_view bytes) {
    if (stmt_)
        sqlite3_bind_blob(stmt_, i, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
    return *this;
}

void Statement::reset() {
    if (stmt_) sqlite3_reset(stmt_);
    rc_ = SQLITE_OK;
}

bool Statement::step() {
    if (!stmt_) return false;
    rc_ = sqlite3_step(stmt_);
    return rc_ == SQLITE_ROW;
}

std::string Statement::text(int col) const {
    const unsigned char* t = sqlite3_column_text(stmt_, col);
    if (!t) return {};
    return std::string(reinterpret_cast<const char*>(t),
                       static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)));
}

std::int64_t Statement::integer(int col) const {
    return sqlite3_column_int64(stmt_, col);
}

double Statement::real(int col) const {
    if (sqlite3_column_type(stmt_, col) == SQLITE_NULL) return NAN;
    return sqlite3_column_double(stmt_, col);
}

std::string Statement::blob(int col) const {
    const void* p = sqlite3_column_blob(stmt_, col);
    if (!p) return {};
    return std::string(static_cast<const char*>(p),
                       static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)));
}

std::string exec(sqlite3* db, const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) == SQLITE_OK) return {};
    std::string message = err ? err : sqlite3_errmsg(db);
    sqlite3_free(err);
    return message;
}

Transaction::Transaction(sqlite3* db) : db_(db) {
    error_ = exec(db, "BEGIN IMMEDIATE");
    begun_ = error_.empty();
}

Transaction::~Transaction() {
    if (begun_ && !done_) exec(db_, "ROLLBACK");
}

std::string Transaction::commit() {
    if (!begun_) return error_;
    error_ = exec(db_, "COMMIT");
    if (error_.empty()) done_ = true;
    return error_;
}

Status dbError(const std::string& path, const std::string& what) {
    return Status::error(StatusCode::IoError, makeMessage(MessageCode::RegDatabaseError,
                                                          {MessageArg::str("path", path),
                                                           MessageArg::str("reason", what)}));
}

}  // namespace tensorcal::reg
