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

TEST(Journal, WriterThreadFlushesWithoutClose) {
    const Dataset log = simulated(30);
    const fs::path path = tempPath("flush.journal.csv");
    JournalWriter w;
    ASSERT_TRUE(w.open(path.string(), log).ok());
    const std::size_t header_lines = countLines(path);
    w.append(log.samples);
    // The writer thread flushes at least once a second: wait for it (no close, no flush()).
    for (int k = 0; k < 40 && w.written() < 30; ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(w.written(), 30u);
    EXPECT_EQ(countLines(path), header_lines + 30);
    EXPECT_TRUE(w.close().ok());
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
