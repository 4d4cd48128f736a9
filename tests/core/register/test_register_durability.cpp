// SPDX-License-Identifier: GPL-3.0-or-later
// The register's schema migrations (from a version-0 database, from version 1 with rows) and
// its durability: a writer killed with SIGKILL in the middle of adds leaves a database that
// passes PRAGMA integrity_check and holds only whole calibrations.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "register_fixture.h"
#include "tensorcal/log_io.h"
#include "tensorcal/register.h"

namespace tensorcal {
namespace {

using test::calibrationBytes;
using test::CalSpec;
using test::ScratchDir;

void rawExec(const std::string& path, const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    char* err = nullptr;
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
    sqlite3_free(err);
    sqlite3_close(db);
}

// The first column of each row of a query. Read-write, as any SQLite client opens it: a hot
// journal left by a killed writer is rolled back by the first reader.
std::vector<std::string> rawQuery(const std::string& path, const std::string& sql) {
    std::vector<std::string> out;
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) return out;
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK)
        while (sqlite3_step(s) == SQLITE_ROW) {
            const unsigned char* t = sqlite3_column_text(s, 0);
            out.push_back(t ? reinterpret_cast<const char*>(t) : "NULL");
        }
    sqlite3_finalize(s);
    sqlite3_close(db);
    return out;
}

RegisterAddOptions instrument(const std::string& name) {
    RegisterAddOptions o;
    o.fallback.instrument = name;
    return o;
}

TEST(RegisterMigrations, FromVersionZero) {
    ScratchDir dir("reg-mig0");
    const std::string path = dir.file("r.sqlite");
    rawExec(path,
            "CREATE TABLE schema_version (version INTEGER NOT NULL);"
            "INSERT INTO schema_version VALUES (0);");
    RegisterOpenResult r = openRegister({path});
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.migrated_from, 0);
    EXPECT_EQ(r.reg->schemaVersion(), kRegisterSchemaVersion);
    EXPECT_EQ(rawQuery(path, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name"),
              (std::vector<std::string>{"calibrations", "limits", "parameters", "schema_version"}));
    EXPECT_EQ(rawQuery(path, "SELECT version FROM schema_version"),
              (std::vector<std::string>{std::to_string(kRegisterSchemaVersion)}));
    EXPECT_EQ(rawQuery(path, "PRAGMA journal_mode"), (std::vector<std::string>{"delete"}));
}

TEST(RegisterMigrations, FromVersionOneKeepsRows) {
    ScratchDir dir("reg-mig1");
    const std::string path = dir.file("r.sqlite");
    {
        RegisterOpenOptions o{path};
        o.target_version = 1;
        RegisterOpenResult r = openRegister(o);
        ASSERT_TRUE(r.status.ok()) << r.status.message;
        EXPECT_EQ(r.reg->schemaVersion(), 1);
        ASSERT_TRUE(r.reg->addBytes(calibrationBytes({}), "a.json", instrument("M")).status.ok());
        EXPECT_FALSE(r.reg->setLimits("M", R"({"change": {"z": 3}})", "l.json").ok());  // no table
    }
    RegisterOpenResult r = openRegister({path});
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.migrated_from, 1);
    EXPECT_EQ(r.reg->schemaVersion(), 2);
    EXPECT_EQ(r.reg->entries("M", false).entries.size(), 1u);
    EXPECT_TRUE(r.reg->setLimits("M", R"({"change": {"z": 3}})", "l.json").ok());
}

TEST(RegisterMigrations, RefusesOtherDatabasesAndNewerVersions) {
    ScratchDir dir("reg-mig-bad");
    const std::string other = dir.file("other.sqlite");
    rawExec(other, "CREATE TABLE notes (x TEXT)");
    RegisterOpenResult r = openRegister({other});
    EXPECT_EQ(r.status.code, StatusCode::BadInput);
    EXPECT_NE(r.status.message.find("is not a TensorCal register"), std::string::npos);
    EXPECT_EQ(rawQuery(other, "SELECT name FROM sqlite_master"),
              (std::vector<std::string>{"notes"}));

    const std::string newer = dir.file("newer.sqlite");
    rawExec(newer,
            "CREATE TABLE schema_version (version INTEGER NOT NULL);"
            "INSERT INTO schema_version VALUES (99);");
    r = openRegister({newer});
    EXPECT_EQ(r.status.code, StatusCode::BadInput);
    EXPECT_NE(r.status.message.find("schema version 99"), std::string::npos);

    const std::string text = dir.file("text.sqlite");
    std::ofstream(text) << "this is not a database, only some words long enough to look like one\n";
    r = openRegister({text});
    EXPECT_EQ(r.status.code, StatusCode::BadInput);
    EXPECT_NE(r.status.message.find(text), std::string::npos);

    RegisterOpenOptions no_create{dir.file("absent.sqlite")};
    no_create.create = false;
    EXPECT_EQ(openRegister(no_create).status.code, StatusCode::IoError);
}

// Adds distinct calibrations until killed.
[[noreturn]] void addForever(const std::string& path, int round) {
    RegisterOpenResult r = openRegister({path});
    if (!r.status.ok()) _exit(3);
    for (int k = 0;; ++k) {
        CalSpec s;
        s.Q3 = {0.001 * k, static_cast<double>(round), -0.5};
        if (!r.reg->addBytes(calibrationBytes(s), "c.json", instrument("K")).status.ok()) _exit(4);
    }
}

// Every calibration is whole: its parameters all there, its bytes those it was added with.
void expectWhole(const std::string& path, std::size_t* count) {
    EXPECT_EQ(rawQuery(path, "PRAGMA integrity_check"), (std::vector<std::string>{"ok"}));
    EXPECT_TRUE(rawQuery(path, "PRAGMA foreign_key_check").empty());
    RegisterOpenResult r = openRegister({path});
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const RegisterEntriesResult all = r.reg->entries("K", true);
    ASSERT_TRUE(all.status.ok());
    *count = all.entries.size();
    const auto counts = rawQuery(path, "SELECT parameter_count FROM calibrations ORDER BY id");
    ASSERT_EQ(counts.size(), all.entries.size());
    for (std::size_t i = 0; i < all.entries.size(); ++i) {
        const RegisterEntry& e = all.entries[i];
        EXPECT_EQ(std::to_string(e.parameters.size()), counts[i]) << "calibration " << e.id;
        EXPECT_EQ(e.parameters.size(), 4u * 24u);
        std::string bytes;
        ASSERT_TRUE(r.reg->fileBytes(e.id, &bytes).ok());
        EXPECT_EQ(sha256(bytes), e.file_sha256);
        EXPECT_TRUE(parseCalibrationFile(bytes, "stored").status.ok());
    }
    EXPECT_TRUE(rawQuery(path,
                         "SELECT calibration_id FROM parameters WHERE calibration_id NOT "
                         "IN (SELECT id FROM calibrations)")
                    .empty());
}

TEST(RegisterDurability, KillNineDuringAddLeavesWholeCalibrations) {
    ScratchDir dir("reg-kill");
    const std::string path = dir.file("r.sqlite");
    std::size_t before = 0;
    int hot_journals = 0;  // kills inside a transaction (timing: reported, not required)
    for (int round = 0; round < 6; ++round) {
        const pid_t child = fork();
        ASSERT_GE(child, 0);
        if (child == 0) addForever(path, round);
        // Different moments of the add cycle each round.
        std::this_thread::sleep_for(std::chrono::milliseconds(150 + 37 * round));
        ASSERT_EQ(kill(child, SIGKILL), 0);
        int status = 0;
        ASSERT_EQ(waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped by itself: " << status;
        EXPECT_EQ(WTERMSIG(status), SIGKILL);
        hot_journals += std::filesystem::exists(path + "-journal") ? 1 : 0;
        std::size_t count = 0;
        expectWhole(path, &count);
        EXPECT_GE(count, before);  // committed calibrations stay
        before = count;
    }
    EXPECT_GT(before, 0u) << "no add committed: the kill proved nothing";
    std::printf("%zu calibrations committed; %d of 6 kills left a hot journal\n", before,
                hot_journals);
}

}  // namespace
}  // namespace tensorcal
