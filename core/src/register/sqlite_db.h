// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Thin RAII over the SQLite C API for the register: prepared statements and transactions.
#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "tensorcal/status.h"

namespace tensorcal::reg {

// A prepared statement; ok() false when it did not compile (error() says why).
class Statement {
  public:
    Statement(sqlite3* db, std::string_view sql);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    bool ok() const { return stmt_ != nullptr; }
    std::string error() const;
    Statement& bind(int i, std::string_view text);
    Statement& bind(int i, std::int64_t v);
    Statement& bind(int i, double v);  // NaN stored as NULL
    Statement& bindBlob(int i, std::string_view bytes);
    void reset();  // for the next row: bindings kept until rebound
    bool step();   // true: a row; false: done or error (then error() non-empty)
    bool done() const { return rc_ == SQLITE_DONE; }
    std::string text(int col) const;
    std::int64_t integer(int col) const;
    double real(int col) const;  // NULL reads as NaN
    std::string blob(int col) const;

  private:
    sqlite3* db_;
    sqlite3_stmt* stmt_ = nullptr;
    int rc_ = SQLITE_OK;
};

// Runs SQL without results; empty string on success, else SQLite's message.
std::string exec(sqlite3* db, const std::string& sql);

// BEGIN IMMEDIATE on construction, ROLLBACK unless commit() succeeded.
class Transaction {
  public:
    explicit Transaction(sqlite3* db);
    ~Transaction();
    bool begun() const { return begun_; }
    std::string commit();  // empty on success
    const std::string& error() const { return error_; }

  private:
    sqlite3* db_;
    bool begun_ = false, done_ = false;
    std::string error_;
};

// A database error as a Status naming the register's file.
Status dbError(const std::string& path, const std::string& what);

}  // namespace tensorcal::reg
