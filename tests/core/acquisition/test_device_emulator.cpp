// SPDX-License-Identifier: GPL-3.0-or-later
// DeviceEmulator: the byte stream tensorcal-sim writes, checked by core's own StreamParser
// against the simulator's samples and the emulator's fault counters.
#include <gtest/gtest.h>

#include <cmath>

#include "tensorcal/device_emulator.h"
#include "tensorcal/protocol.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

struct Played {
    std::string bytes;
    std::vector<Emission> emissions;
    bool hangup = false;
};

Played play(DeviceEmulator& emu) {
    Played p;
    Emission e;
    while (emu.next(&e)) {
        p.bytes += e.bytes;
        p.emissions.push_back(e);
        if (e.hangup) p.hangup = true;
    }
    return p;
}

Dataset paperLog() {
    return simulate(paperScenario()).log;
}  // 360 samples at 10 Hz

std::vector<Sample> parse(const std::string& bytes, ParserCounters* counters = nullptr) {
    StreamParser parser;
    std::vector<Sample> out;
    // Odd chunk sizes: lines split across reads, as on a real port.
    for (std::size_t i = 0; i < bytes.size(); i += 61)
        parser.feed(std::string_view(bytes).substr(i, 61), out);
    if (counters) *counters = parser.counters();
    return out;
}

TEST(DeviceEmulator, CleanStreamCarriesEverySampleExactly) {
    const Dataset log = paperLog();
    DeviceEmulator emu(log, EmulatorOptions{});
    const Played p = play(emu);
    ASSERT_EQ(p.emissions.size(), 360u);
    EXPECT_FALSE(p.hangup);
    EXPECT_EQ(emu.counters().samples_sent, 360u);
    ParserCounters pc;
    const std::vector<Sample> got = parse(p.bytes, &pc);
    ASSERT_EQ(got.size(), 360u);
    EXPECT_EQ(pc.checksum_errors, 0u);
    EXPECT_EQ(pc.seq_gaps, 0u);
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_NEAR(got[i].t_s, 0.1 * static_cast<double>(i), 1e-9);
        EXPECT_NEAR(p.emissions[i].at_s, 0.1 * static_cast<double>(i), 1e-9);  // real time
        for (int s = 0; s < 4; ++s)
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(got[i].b_nT[s](c), log.samples[i].b_nT[s](c), 1e-6) << i;
    }
}

// A 0.01 nT digitiser: every reading goes out as a decimal with at most two places, within
// half a step of the simulated value, and reads back as exactly that decimal.
TEST(DeviceEmulator, ResolutionSendsShortNumbers) {
    const Dataset log = paperLog();
    EmulatorOptions o;
    o.resolution_nT = 0.01;
    DeviceEmulator emu(log, o);
    const Played p = play(emu);
    std::size_t tcs = 0;
    for (std::size_t start = 0; start < p.bytes.size();) {
        const std::size_t end = p.bytes.find("\r\n", start);
        const std::string line = p.bytes.substr(start, end - start);
        start = end + 2;
        if (line.rfind("$TCS,", 0) != 0) continue;
        ++tcs;
        const std::string body = line.substr(0, line.find('*'));
        std::size_t field = 0, from = 0;
        while (from <= body.size()) {
            std::size_t comma = body.find(',', from);
            if (comma == std::string::npos) comma = body.size();
            const std::string cell = body.substr(from, comma - from);
            if (field >= 3) {  // after $TCS, seq, t: the twelve readings
                const std::size_t point = cell.find('.');
                EXPECT_TRUE(point == std::string::npos || cell.size() - point - 1 <= 2) << cell;
            }
            ++field;
            from = comma + 1;
        }
        EXPECT_EQ(field, 15u) << line;
    }
    EXPECT_EQ(tcs, 360u);
    const std::vector<Sample> got = parse(p.bytes);
    ASSERT_EQ(got.size(), 360u);
    for (std::size_t i = 0; i < got.size(); ++i)
        for (int s = 0; s < 4; ++s)
            for (int a = 0; a < 3; ++a) {
                const double v = got[i].b_nT[s](a), truth = log.samples[i].b_nT[s](a);
                EXPECT_LE(std::abs(v - truth), 0.005 + 1e-9);
                EXPECT_EQ(v, std::round(v * 100.0) / 100.0);  // the decimal itself
            }
    o.resolution_nT = -1.0;
    EXPECT_FALSE(o.isValid(nullptr));
}

TEST(DeviceEmulator, SpeedAndRateRetimeTheStream) {
    EmulatorOptions o;
    o.speed = 10.0;
    o.rate_Hz = 1000.0;
    DeviceEmulator emu(paperLog(), o);
    const Played p = play(emu);
    ASSERT_EQ(p.emissions.size(), 360u);
    EXPECT_NEAR(p.emissions[100].at_s, 100.0 / 1000.0 / 10.0, 1e-12);
    const std::vector<Sample> got = parse(p.bytes);
    ASSERT_EQ(got.size(), 360u);
    EXPECT_NEAR(got[359].t_s, 0.359, 1e-9);  // sample time is rate time, not wall time

    o.speed = 0.0;  // as fast as the reader takes
    DeviceEmulator fast(paperLog(), o);
    for (const Emission& e : play(fast).emissions) EXPECT_EQ(e.at_s, 0.0);
}

TEST(DeviceEmulator, DroppedLinesAreGapsTheParserCounts) {
    EmulatorOptions o;
    o.fault = FaultKind::Drop;
    o.fault_rate = 0.1;
    o.seed = 3;
    DeviceEmulator emu(paperLog(), o);
    const Played p = play(emu);
    const EmulatorCounters& c = emu.counters();
    EXPECT_GT(c.dropped, 10u);  // 10 % of 360, loosely
    EXPECT_LT(c.dropped, 70u);
    EXPECT_EQ(c.dropped + c.samples_sent, 360u);
    ParserCounters pc;
    const std::vector<Sample> got = parse(p.bytes, &pc);
    EXPECT_EQ(got.size(), c.samples_sent);
    // A drop at the very end shows no gap to the reader; all others do.
    EXPECT_LE(pc.seq_missing, c.dropped);
    EXPECT_GE(pc.seq_missing + 3, c.dropped);
}

TEST(DeviceEmulator, BadChecksumsAreRejectedAndCounted) {
    EmulatorOptions o;
    o.fault = FaultKind::Checksum;
    o.fault_rate = 0.05;
    DeviceEmulator emu(paperLog(), o);
    const Played p = play(emu);
    ParserCounters pc;
    const std::vector<Sample> got = parse(p.bytes, &pc);
    EXPECT_GT(emu.counters().bad_checksum, 0u);
    EXPECT_EQ(pc.checksum_errors, emu.counters().bad_checksum);
    EXPECT_EQ(got.size(), emu.counters().samples_sent);
}

TEST(DeviceEmulator, GarbageNeverCostsASample) {
    EmulatorOptions o;
    o.fault = FaultKind::Garbage;
    o.fault_rate = 0.2;
    o.garbage_bytes = 40;
    DeviceEmulator emu(paperLog(), o);
    const Played p = play(emu);
    ParserCounters pc;
    const std::vector<Sample> got = parse(p.bytes, &pc);
    EXPECT_GT(emu.counters().garbage_bursts, 20u);
    EXPECT_EQ(emu.counters().samples_sent, 360u);
    EXPECT_EQ(got.size(), 360u);
    EXPECT_GT(pc.malformed + pc.garbage_bytes, 0u);
}

TEST(DeviceEmulator, StallDelaysEverythingAfterIt) {
    EmulatorOptions o;
    o.fault = FaultKind::Stall;
    o.fault_at_s = 5.0;
    o.stall_s = 2.5;
    DeviceEmulator emu(paperLog(), o);
    const Played p = play(emu);
    ASSERT_EQ(p.emissions.size(), 360u);
    EXPECT_EQ(emu.counters().stalls, 1u);
    EXPECT_NEAR(p.emissions[49].at_s, 4.9, 1e-9);
    EXPECT_NEAR(p.emissions[50].at_s, 5.0 + 2.5, 1e-9);
    EXPECT_NEAR(p.emissions[359].at_s, 35.9 + 2.5, 1e-9);
    EXPECT_EQ(parse(p.bytes).size(), 360u);
}

TEST(DeviceEmulator, HangupEndsTheStreamAtItsTime) {
    EmulatorOptions o;
    o.fault = FaultKind::Hangup;
    o.fault_at_s = 12.0;
    DeviceEmulator emu(paperLog(), o);
    const Played p = play(emu);
    ASSERT_TRUE(p.hangup);
    EXPECT_TRUE(p.emissions.back().hangup);
    EXPECT_TRUE(emu.counters().hung_up);
    EXPECT_EQ(emu.counters().samples_sent, 120u);  // t = 0.0 .. 11.9 s at 10 Hz
    EXPECT_EQ(parse(p.bytes).size(), 120u);
    Emission e;
    EXPECT_FALSE(emu.next(&e));
}

TEST(DeviceEmulator, LoopAndCountKeepSeqAndTimeIncreasing) {
    EmulatorOptions o;
    o.loop = true;
    o.count = 1000;
    DeviceEmulator emu(paperLog(), o);
    const Played p = play(emu);
    ParserCounters pc;
    const std::vector<Sample> got = parse(p.bytes, &pc);
    ASSERT_EQ(got.size(), 1000u);
    EXPECT_EQ(pc.seq_gaps, 0u);
    for (std::size_t i = 1; i < got.size(); ++i) ASSERT_GT(got[i].t_s, got[i - 1].t_s) << i;
    EXPECT_NEAR(got[360].t_s, 36.0, 1e-9);  // one loop = span + one interval
    // The second loop repeats the readings of the first.
    EXPECT_NEAR(got[365].b_nT[2].x(), got[5].b_nT[2].x(), 1e-9);
}

TEST(DeviceEmulator, FaultsAreDeterministicForASeed) {
    EmulatorOptions o;
    o.fault = FaultKind::Garbage;
    o.fault_rate = 0.1;
    o.seed = 11;
    DeviceEmulator a(paperLog(), o), b(paperLog(), o);
    const std::string first = play(a).bytes;
    EXPECT_EQ(first, play(b).bytes);
    o.seed = 12;
    DeviceEmulator c(paperLog(), o);
    EXPECT_NE(first, play(c).bytes);
}

TEST(DeviceEmulator, FRefGoesOutAsTcfLines) {
    SimulationOptions so = paperScenario();
    so.log_f_ref = true;
    const Dataset log = simulate(so).log;
    DeviceEmulator emu(log, EmulatorOptions{});
    const Played p = play(emu);
    ParserCounters pc;
    const std::vector<Sample> got = parse(p.bytes, &pc);
    ASSERT_EQ(got.size(), 360u);
    EXPECT_EQ(pc.scalar, 360u);
    EXPECT_NEAR(got[7].f_ref_nT, 55000.0, 1e-6);  // uniform field: |B| = F everywhere
}

TEST(DeviceEmulator, OptionsAreValidated) {
    std::string why;
    EmulatorOptions o;
    EXPECT_TRUE(o.isValid(&why));
    o.fault = FaultKind::Drop;
    EXPECT_FALSE(o.isValid(&why));
    EXPECT_NE(why.find("rate"), std::string::npos);
    o.fault = FaultKind::Hangup;
    o.fault_rate = 0.1;
    EXPECT_FALSE(o.isValid(&why));
    o = EmulatorOptions{};
    o.rate_Hz = 5000.0;
    EXPECT_FALSE(o.isValid(&why));
    o = EmulatorOptions{};
    o.speed = -1.0;
    EXPECT_FALSE(o.isValid(&why));
    FaultKind k;
    EXPECT_TRUE(parseFaultKind("stall", &k));
    EXPECT_EQ(k, FaultKind::Stall);
    EXPECT_FALSE(parseFaultKind("explode", &k));
}

TEST(DeviceEmulator, EmptyLogEndsAtOnce) {
    DeviceEmulator emu(Dataset{}, EmulatorOptions{});
    Emission e;
    EXPECT_FALSE(emu.next(&e));
}

}  // namespace
}  // namespace tensorcal
