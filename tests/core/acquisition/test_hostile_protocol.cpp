// SPDX-License-Identifier: GPL-3.0-or-later
// The serial parser is no looser than the log reader: a total field is > 0, a refused
// attitude or temperature ends the previous one, a sequence leap is a restart (no 1.8e19
// missing), and a CSV header names each column once with all per-sensor temperatures or none.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tensorcal/protocol.h"

using namespace tensorcal;

namespace {

Sample fourSensors(double t_s) {
    Sample s;
    s.t_s = t_s;
    for (auto& b : s.b_nT) b = Eigen::Vector3d(47450.1, 27395.4, 4793.6);
    return s;
}

std::vector<Sample> parse(StreamParser& p, const std::string& bytes) {
    std::vector<Sample> out;
    p.feed(bytes, out);
    return out;
}

}  // namespace

TEST(HostileProtocol, ATotalFieldIsPositive) {
    StreamParser p;
    const auto out = parse(p, encodeTCF(1, 0.0, -55000.0) + encodeTCS(2, fourSensors(0.0), 4));
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(std::isnan(out[0].f_ref_nT));
    EXPECT_EQ(p.counters().malformed, 1u);
    EXPECT_NE(p.lastError().find("$TCF total field is not > 0 nT"), std::string::npos);
    // A good one before a refused one is not carried past it.
    StreamParser q;
    const auto two = parse(q, encodeTCF(1, 0.0, 50000.0) + encodeTCS(2, fourSensors(0.0), 4) +
                                  encodeTCF(3, 0.1, 0.0) + encodeTCS(4, fourSensors(0.1), 4));
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[0].f_ref_nT, 50000.0);
    EXPECT_TRUE(std::isnan(two[1].f_ref_nT));
}

TEST(HostileProtocol, ARefusedAttitudeEndsThePreviousOne) {
    StreamParser p;
    const auto out =
        parse(p, encodeTCA(1, 0.0, {1, 0, 0, 0}) + encodeTCS(2, fourSensors(0.0), 4) +
                     encodeTCA(3, 0.1, {2, 0, 0, 0}) + encodeTCS(4, fourSensors(0.1), 4));
    ASSERT_EQ(out.size(), 2u);
    EXPECT_TRUE(out[0].hasAttitude());
    EXPECT_FALSE(out[1].hasAttitude());  // not the attitude of before the move
    EXPECT_EQ(p.counters().malformed, 1u);
    // A refused temperature likewise.
    StreamParser t;
    const double good[] = {25.0}, bad[] = {5000.0};
    const auto temps = parse(t, encodeTCT(1, 0.0, good) + encodeTCS(2, fourSensors(0.0), 4) +
                                    encodeTCT(3, 0.1, bad) + encodeTCS(4, fourSensors(0.1), 4));
    ASSERT_EQ(temps.size(), 2u);
    EXPECT_EQ(temps[0].temp_C, 25.0);
    EXPECT_TRUE(std::isnan(temps[1].temp_C));
}

TEST(HostileProtocol, ASequenceLeapIsARestartNotMissingSamples) {
    StreamParser p;
    const std::uint64_t top = ~std::uint64_t(0);
    parse(p, encodeTCS(5, fourSensors(0.0), 4) + encodeTCS(top, fourSensors(0.1), 4) +
                 encodeTCS(0, fourSensors(0.2), 4) + encodeTCS(10, fourSensors(0.3), 4));
    // 5 -> 2^64-1: a leap (restart); 2^64-1 -> 0: backwards (restart), not "+1" wrapped;
    // 0 -> 10: a gap of 9.
    EXPECT_EQ(p.counters().seq_restarts, 2u);
    EXPECT_EQ(p.counters().seq_gaps, 1u);
    EXPECT_EQ(p.counters().seq_missing, 9u);
    StreamParser q;
    parse(q,
          encodeTCS(1, fourSensors(0.0), 4) + encodeTCS(2 + kMaxSequenceGap, fourSensors(0.1), 4));
    EXPECT_EQ(q.counters().seq_missing, kMaxSequenceGap);  // the largest gap still counted
}

TEST(HostileProtocol, CsvHeadersAreCheckedLikeTheLogReader) {
    const std::string header = "t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z";
    const std::string row = "0,1,2,3,1,2,3,1,2,3,1,2,3";
    StreamParser dup(LineMode::CSV, 4);
    auto out = parse(dup, header + ",b1x\n");
    EXPECT_NE(dup.lastError().find("names a column twice"), std::string::npos) << dup.lastError();
    out = parse(dup, row + ",9\n");  // no header was taken
    EXPECT_TRUE(out.empty());
    StreamParser partial(LineMode::CSV, 4);
    out = parse(partial, header + ",temp1_C,temp2_C\n");
    EXPECT_NE(partial.lastError().find("some per-sensor temperatures"), std::string::npos);
    out = parse(partial, row + ",20,21\n");
    EXPECT_TRUE(out.empty());
    StreamParser all(LineMode::CSV, 4);
    out = parse(all, header + ",temp1_C,temp2_C,temp3_C,temp4_C,f_ref\n" + row +
                         ",20,21,22,23,50000\n" + row + ",20,21,22,23,-50000\n");
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].sensor_temp_C[3], 23.0);
    EXPECT_NE(all.lastError().find("f_ref is not a total field"), std::string::npos);
}
