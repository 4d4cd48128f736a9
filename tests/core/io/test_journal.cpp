// SPDX-License-Identifier: GPL-3.0-or-later
// The session journal: rows on disk as they arrive, flushed within a second, and recovery
// after a crash (a child process killed with SIGKILL, a truncated final row).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "tensorcal/journal.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;
namespace fs = std::filesystem;

namespace {

fs::path tempPath(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("tensorcal-journal-" + std::to_string(getpid()));
    fs::create_directories(dir);
    return dir / name;
}

Dataset simulated(int orientations) {
    SimulationOptions o = paperScenario();
    o.orientations = orientations;
    o.noise_nT = 0.7;
    o.log_f_ref = true;
    return simulate(o).log;
}

std::size_t countLines(const fs::path& p) {
    std::ifstream in(p);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
}

}  // namespace

TEST(Journal, RoundTripsEverySampleBitExact) {
    const Dataset log = simulated(360);
    const fs::path path = tempPath("roundtrip.journal.csv");
    JournalWriter w;
    ASSERT_TRUE(w.open(path.string(), log).ok());
    for (std::size_t i = 0; i < log.samples.size(); i += 17)
        w.append(
            std::span(log.samples).subspan(i, std::min<std::size_t>(17, log.samples.size() - i)));
    ASSERT_TRUE(w.close().ok());
    EXPECT_EQ(w.written(), 360u);
    const JournalRecovery r = recoverJournal(path.string());
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_FALSE(r.truncated_row_dropped);
    ASSERT_EQ(r.log.samples.size(), 360u);
    for (std::size_t k = 0; k < 360; ++k) {
        EXPECT_EQ(r.log.samples[k].t_s, log.samples[k].t_s);
        EXPECT_EQ(r.log.samples[k].step, log.samples[k].step);
        EXPECT_EQ(r.log.samples[k].f_ref_nT, log.samples[k].f_ref_nT);
        for (int i = 0; i < 4; ++i) EXPECT_EQ(r.log.samples[k].b_nT[i], log.samples[k].b_nT[i]);
    }
    EXPECT_NE(r.message.find("Recovered 360 samples"), std::string::npos) << r.message;
}

// The promise (journal.h): appended rows reach the file within a second, without close or
// flush(), and are fsynced. Defaults: a 0.25 s period, an fsync on the flush that completes
// a second of periods (the 4th, about 1.0 s after open). Deadlines: rows handed to the OS by
// 1.0 s (the promise itself; 4 periods of slack), the first fsync by 1.0 s plus one period
// (the flush that completes the second may start up to a period late on a loaded machine).
// A 2 s period misses the first, a missing fsync the second.
TEST(Journal, WriterThreadWritesWithinASecondAndSyncs) {
    const Dataset log = simulated(30);
    const fs::path path = tempPath("flush.journal.csv");
    JournalWriter w;
    ASSERT_TRUE(w.open(path.string(), log).ok());
    const std::size_t header_lines = countLines(path);
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    w.append(log.samples);
    double written_s = -1.0, synced_s = -1.0;
    for (;;) {
        const double t = std::chrono::duration<double>(clock::now() - t0).count();
        if (written_s < 0.0 && w.written() == 30u) written_s = t;
        if (synced_s < 0.0 && w.syncs() >= 1u) synced_s = t;
        if ((written_s >= 0.0 && synced_s >= 0.0) || t > 3.0) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_GE(written_s, 0.0) << "rows not written within 3 s";
    EXPECT_LE(written_s, 1.0);
    EXPECT_GE(synced_s, 0.0) << "no fsync within 3 s";
    EXPECT_LE(synced_s, 1.25);
    EXPECT_EQ(countLines(path), header_lines + 30);
    const std::uint64_t before_close = w.syncs();
    EXPECT_TRUE(w.close().ok());
    EXPECT_EQ(w.syncs(), before_close + 1) << "close() fsyncs";
}

// fsync = false: the rows are written, and nothing is synced.
TEST(Journal, NoSyncWhenFsyncIsOff) {
    const Dataset log = simulated(10);
    JournalWriter w;
    JournalOptions o;
    o.fsync = false;
    o.flush_interval_s = 0.05;
    ASSERT_TRUE(w.open(tempPath("nosync.journal.csv").string(), log, o).ok());
    const std::size_t n = log.samples.size();
    ASSERT_GT(n, 0u);
    w.append(log.samples);
    for (int k = 0; k < 60 && w.written() < n; ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // past a second of periods
    EXPECT_TRUE(w.close().ok());
    EXPECT_EQ(w.written(), n);
    EXPECT_EQ(w.syncs(), 0u);
}

// The period is bounded by the promise: 1 s is accepted, anything longer refused.
TEST(Journal, FlushIntervalAboveASecondIsRefused) {
    const Dataset log = simulated(10);
    JournalOptions o;
    o.flush_interval_s = 1.0;
    JournalWriter ok;
    EXPECT_TRUE(ok.open(tempPath("one_s.journal.csv").string(), log, o).ok());
    EXPECT_TRUE(ok.close().ok());
    o.flush_interval_s = 1.01;
    JournalWriter bad;
    EXPECT_FALSE(bad.open(tempPath("long.journal.csv").string(), log, o).ok());
    EXPECT_FALSE(bad.isOpen());
    EXPECT_GE(JournalOptions{}.flush_interval_s, 0.01);
    EXPECT_LE(JournalOptions{}.flush_interval_s, 0.5) << "the default leaves slack in a second";
}

TEST(Journal, RecoversAfterAKilledProcessAndDropsATruncatedRow) {
    const Dataset log = simulated(600);
    const fs::path path = tempPath("crash.journal.csv");
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        JournalWriter w;
        if (!w.open(path.string(), log).ok()) _exit(3);
        w.append(std::span(log.samples).first(500));
        while (w.written() < 500) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        kill(getpid(), SIGKILL);  // no close, no destructor: a crash
        _exit(4);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));
    const std::size_t lines = countLines(path);
    // A crash in the middle of a write leaves a partial final row.
    fs::resize_file(path, fs::file_size(path) - 9);
    const JournalRecovery r = recoverJournal(path.string());
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_TRUE(r.truncated_row_dropped);
    EXPECT_EQ(r.dropped_line, static_cast<std::int64_t>(lines));
    ASSERT_EQ(r.log.samples.size(), 499u);
    EXPECT_EQ(r.log.samples[498].b_nT[2], log.samples[498].b_nT[2]);
    EXPECT_NE(r.message.find("was dropped"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("line " + std::to_string(lines)), std::string::npos) << r.message;
}

TEST(Journal, ClearErrorsForMissingAndForeignFiles) {
    const JournalRecovery missing = recoverJournal(tempPath("nope.csv").string());
    EXPECT_FALSE(missing.status.ok());
    EXPECT_NE(missing.message.find("nope.csv"), std::string::npos);
    const fs::path foreign = tempPath("foreign.csv");
    std::ofstream(foreign) << "hello,world\n1,2\n";
    const JournalRecovery r = recoverJournal(foreign.string());
    EXPECT_FALSE(r.status.ok());
    EXPECT_NE(r.message.find("foreign.csv:1"), std::string::npos) << r.message;
    JournalWriter w;
    JournalOptions bad;
    bad.flush_interval_s = 5.0;
    EXPECT_FALSE(w.open(tempPath("bad.csv").string(), Dataset{}, bad).ok());
    EXPECT_FALSE(w.isOpen());
}
