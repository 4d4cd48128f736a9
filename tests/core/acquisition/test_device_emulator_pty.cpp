// SPDX-License-Identifier: GPL-3.0-or-later
// tensorcal-sim end to end without the GUI: start the program, open the pty it prints, read
// with core's StreamParser, and compare with the core simulator and the program's counters.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>
#include <cmath>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tensorcal/calibration_file.h"
#include "tensorcal/protocol.h"
#include "tensorcal/simulation.h"

extern char** environ;

namespace tensorcal {
namespace {
using Clock = std::chrono::steady_clock;

std::string tempPath(const std::string& name) {
    return ::testing::TempDir() + "tcsim_" + std::to_string(::getpid()) + "_" + name;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct Sim {
    pid_t pid = -1;
    int out_fd = -1;  // the program's stdout
    std::string slave, err_path;
    int status = -1;

    explicit Sim(const std::vector<std::string>& args) {
        err_path = tempPath("stderr.txt");
        int fds[2];
        if (::pipe(fds) != 0) return;
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
        posix_spawn_file_actions_addclose(&fa, fds[0]);
        posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
        const std::string exe = std::string(TENSORCAL_BIN_DIR) + "/tensorcal-sim";
        std::vector<char*> argv{const_cast<char*>(exe.c_str())};
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        if (posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ) != 0) pid = -1;
        posix_spawn_file_actions_destroy(&fa);
        ::close(fds[1]);
        out_fd = fds[0];
    }
    ~Sim() {
        if (pid > 0 && status < 0) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, nullptr, 0);
        }
        if (out_fd >= 0) ::close(out_fd);
    }
    // The first stdout line, within a timeout.
    bool readSlave(double timeout_s = 10.0) {
        const auto t0 = Clock::now();
        char c;
        while (std::chrono::duration<double>(Clock::now() - t0).count() < timeout_s) {
            pollfd p{out_fd, POLLIN, 0};
            if (::poll(&p, 1, 100) <= 0) continue;
            if (::read(out_fd, &c, 1) != 1) return false;
            if (c == '\n') return !slave.empty();
            slave.push_back(c);
        }
        return false;
    }
    int wait(double timeout_s = 20.0) {
        const auto t0 = Clock::now();
        while (std::chrono::duration<double>(Clock::now() - t0).count() < timeout_s) {
            int st = 0;
            if (::waitpid(pid, &st, WNOHANG) == pid) {
                status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
                return status;
            }
            ::usleep(10000);
        }
        return -1;
    }
    std::string stderrText() const { return slurp(err_path); }
};

int openRaw(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY);
    if (fd < 0) return fd;
    termios t{};
    ::tcgetattr(fd, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(fd, TCSANOW, &t);
    return fd;
}

// Reads until the device hangs up (EOF/EIO), `max_samples` arrive, or the timeout.
struct ReadResult {
    std::vector<Sample> samples;
    ParserCounters counters;
    bool hung_up = false;
};
ReadResult readPort(int fd, std::size_t max_samples = 0, double timeout_s = 20.0) {
    ReadResult r;
    StreamParser parser;
    char buf[4096];
    const auto t0 = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - t0).count() < timeout_s) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 100) == 0) continue;
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n <= 0) {
            if (n < 0 && errno == EINTR) continue;
            r.hung_up = true;
            break;
        }
        parser.feed(std::string_view(buf, static_cast<std::size_t>(n)), r.samples);
        if (max_samples > 0 && r.samples.size() >= max_samples) break;
    }
    r.counters = parser.counters();
    return r;
}

nlohmann::json readStats(const std::string& path) {
    return nlohmann::json::parse(slurp(path), nullptr, false);
}

TEST(SimPty, PaperScenarioArrivesIntactWithItsTruth) {
    const std::string truth = tempPath("truth.json"), stats = tempPath("stats.json");
    Sim sim({"--scenario", "paper", "--speed", "0", "--truth", truth, "--stats", stats});
    ASSERT_TRUE(sim.readSlave()) << sim.stderrText();
    const int fd = openRaw(sim.slave);
    ASSERT_GE(fd, 0);
    const ReadResult r = readPort(fd);
    ::close(fd);
    ASSERT_EQ(sim.wait(), 0) << sim.stderrText();
    EXPECT_TRUE(r.hung_up);
    ASSERT_EQ(r.samples.size(), 360u);
    EXPECT_EQ(r.counters.checksum_errors + r.counters.seq_gaps + r.counters.malformed, 0u);
    // Same readings as the core simulator's paper scenario (section 3.1), each component
    // rounded to the default 0.01 nT digitiser step.
    const SimulationResult expect = simulate(paperScenario());
    for (std::size_t i = 0; i < 360; ++i)
        for (int s = 0; s < 4; ++s)
            for (int a = 0; a < 3; ++a)
                ASSERT_LE(std::abs(r.samples[i].b_nT[s](a) - expect.log.samples[i].b_nT[s](a)),
                          0.005 + 1e-9)
                    << i;
    // The truth file holds Table 1's P3 and Q4.
    const CalibrationFileResult cal = readCalibrationFile(truth);
    ASSERT_TRUE(cal.status.ok()) << cal.status.message;
    ASSERT_EQ(cal.file.correction.sensors.size(), 4u);
    EXPECT_NEAR(cal.file.correction.sensors[2].P(0, 0), 1.005299, 1e-12);
    EXPECT_NEAR(cal.file.correction.sensors[2].P(0, 1), -0.001392, 1e-12);
    EXPECT_NEAR(cal.file.correction.sensors[3].Q_nT(1), 113.791501, 1e-9);
    // Correcting the received readings with the truth makes a uniform field uniform again.
    for (std::size_t i = 0; i < 360; i += 37) {
        const Eigen::Vector3d b1 = cal.file.correction.sensors[0].apply(r.samples[i].b_nT[0]);
        const Eigen::Vector3d b3 = cal.file.correction.sensors[2].apply(r.samples[i].b_nT[2]);
        EXPECT_LT((b1 - b3).norm(), 0.02) << i;  // two readings' rounding, at most 0.017 nT
    }
    const nlohmann::json st = readStats(stats);
    ASSERT_TRUE(st.is_object());
    EXPECT_EQ(st["samples_written"].get<std::uint64_t>(), 360u);
}

// --resolution 0: every double in full, the simulator's readings to the last bit.
TEST(SimPty, ResolutionZeroSendsFullPrecision) {
    Sim sim({"--scenario", "paper", "--speed", "0", "--resolution", "0", "--count", "40"});
    ASSERT_TRUE(sim.readSlave()) << sim.stderrText();
    const int fd = openRaw(sim.slave);
    ASSERT_GE(fd, 0);
    const ReadResult r = readPort(fd);
    ::close(fd);
    ASSERT_EQ(sim.wait(), 0) << sim.stderrText();
    ASSERT_EQ(r.samples.size(), 40u);
    const SimulationResult expect = simulate(paperScenario());
    for (std::size_t i = 0; i < r.samples.size(); ++i)
        for (int s = 0; s < 4; ++s) EXPECT_EQ(r.samples[i].b_nT[s], expect.log.samples[i].b_nT[s]);
}

TEST(SimPty, HangupMidStreamDeliversEveryWrittenSample) {
    const std::string stats = tempPath("hangup.json");
    Sim sim({"--scenario", "turntable", "--dwell", "1", "--rate", "200", "--speed", "0", "--fault",
             "hangup", "--fault-at", "20", "--stats", stats});
    ASSERT_TRUE(sim.readSlave()) << sim.stderrText();
    const int fd = openRaw(sim.slave);
    ASSERT_GE(fd, 0);
    const ReadResult r = readPort(fd);
    ::close(fd);
    ASSERT_EQ(sim.wait(), 0) << sim.stderrText();
    EXPECT_TRUE(r.hung_up);
    const nlohmann::json st = readStats(stats);
    ASSERT_TRUE(st.is_object()) << sim.stderrText();
    EXPECT_TRUE(st["hung_up"].get<bool>());
    EXPECT_EQ(st["samples_written"].get<std::uint64_t>(), 4000u);  // 20 s at 200 Hz
    EXPECT_EQ(r.samples.size(), 4000u);
    EXPECT_EQ(r.counters.seq_gaps, 0u);
    EXPECT_NE(sim.stderrText().find("hang-up"), std::string::npos);
}

TEST(SimPty, RealTimePacingAndSigtermStopCleanly) {
    const std::string stats = tempPath("sigterm.json");
    const auto t0 = Clock::now();
    Sim sim({"--scenario", "paper", "--rate", "100", "--loop", "--stats", stats});
    ASSERT_TRUE(sim.readSlave()) << sim.stderrText();
    const int fd = openRaw(sim.slave);
    ASSERT_GE(fd, 0);
    ReadResult first = readPort(fd, 50);
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    ASSERT_GE(first.samples.size(), 50u);
    // 50 samples at 100 Hz cannot arrive in less than ~0.49 s of real time (a lower bound).
    EXPECT_GE(elapsed, 0.45);
    ::kill(sim.pid, SIGTERM);
    const ReadResult rest = readPort(fd);
    ::close(fd);
    ASSERT_EQ(sim.wait(), 0) << sim.stderrText();
    const nlohmann::json st = readStats(stats);
    ASSERT_TRUE(st.is_object());
    EXPECT_EQ(st["stopped"].get<std::string>(), "stopped by signal");
    EXPECT_EQ(first.samples.size() + rest.samples.size(),
              st["samples_written"].get<std::uint64_t>());
}

TEST(SimPty, WaitsForAReaderAndGivesUpWhenAsked) {
    Sim sim({"--scenario", "paper", "--reader-timeout", "0.3"});
    ASSERT_TRUE(sim.readSlave());
    EXPECT_EQ(sim.slave.rfind("/dev/pts/", 0), 0u) << sim.slave;
    EXPECT_EQ(sim.wait(), 4);
    EXPECT_NE(sim.stderrText().find("no reader"), std::string::npos) << sim.stderrText();
}

TEST(SimPty, BadOptionsAreUsageOrInputErrors) {
    Sim bad_scenario({"--scenario", "moon"});
    EXPECT_EQ(bad_scenario.wait(), 1);  // a bad option value is a usage error, as --rate
    EXPECT_NE(bad_scenario.stderrText().find("paper, random or turntable"), std::string::npos);
    Sim no_rate({"--fault", "drop"});
    EXPECT_EQ(no_rate.wait(), 1);
    EXPECT_NE(no_rate.stderrText().find("--fault-rate"), std::string::npos);
    Sim missing({"--replay", "/nonexistent/run.csv"});
    EXPECT_EQ(missing.wait(), 2);
    EXPECT_NE(missing.stderrText().find("/nonexistent/run.csv"), std::string::npos);
}

}  // namespace
}  // namespace tensorcal
