// SPDX-License-Identifier: GPL-3.0-or-later
// Serial protocol: encoder and incremental parser, fed in every way a serial port can.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "tensorcal/protocol.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;

namespace {

std::vector<Sample> feedAll(StreamParser& p, const std::string& bytes, std::size_t chunk) {
    std::vector<Sample> out;
    for (std::size_t i = 0; i < bytes.size(); i += chunk)
        p.feed(std::string_view(bytes).substr(i, chunk), out);
    return out;
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

std::string tcs(const std::string& body) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "*%02X\r\n", nmeaChecksum(body));
    return "$" + body + buf;
}

}  // namespace

TEST(Protocol, ChecksumIsXorBetweenDollarAndStar) {
    // NMEA 0183 example sentence with its published checksum.
    EXPECT_EQ(nmeaChecksum("GPGLL,5300.97914,N,00259.98174,E,125926,A"), 0x28);
    EXPECT_EQ(nmeaChecksum(""), 0);
    EXPECT_EQ(nmeaChecksum("A"), 0x41);
    Sample s;
    s.t_s = 0.5;
    for (int i = 0; i < 4; ++i) s.b_nT[i] = Eigen::Vector3d(i + 1.0, -2.5, 1e3);
    s.b_nT[1].setConstant(kNotMeasured);
    EXPECT_EQ(encodeTCS(7, s), tcs("TCS,7,0.5,1,-2.5,1000,,,,3,-2.5,1000,4,-2.5,1000"));
    EXPECT_EQ(encodeTCF(8, 0.5, 55000.25), tcs("TCF,8,0.5,55000.25"));
}

TEST(Protocol, EveryChunkingGivesTheSameSamplesBitForBit) {
    SimulationOptions o = paperScenario();
    o.noise_nT = 0.3;
    o.orientations = 90;
    o.two_pass = true;  // half the fields empty
    const Dataset log = simulate(o).log;
    std::string bytes;
    for (std::size_t i = 0; i < log.samples.size(); ++i) bytes += encodeTCS(i, log.samples[i]);
    for (std::size_t chunk : {std::size_t(1), std::size_t(2), std::size_t(3), std::size_t(17),
                              std::size_t(61), std::size_t(1 << 20)}) {
        StreamParser p;
        const std::vector<Sample> got = feedAll(p, bytes, chunk);
        ASSERT_EQ(got.size(), log.samples.size()) << chunk;
        for (std::size_t i = 0; i < got.size(); ++i) {
            ASSERT_TRUE(sameBits(got[i].t_s, log.samples[i].t_s));
            for (int s = 0; s < 4; ++s) {
                ASSERT_EQ(got[i].measured(s), log.samples[i].measured(s)) << i;
                if (!got[i].measured(s)) continue;
                for (int c = 0; c < 3; ++c) {
                    ASSERT_TRUE(sameBits(got[i].b_nT[s](c), log.samples[i].b_nT[s](c)));
                }
            }
        }
        EXPECT_EQ(p.counters().samples, log.samples.size());
        EXPECT_EQ(p.counters().malformed + p.counters().checksum_errors + p.counters().seq_gaps,
                  0u);
    }
}

TEST(Protocol, LineEndingsGarbageAndBadChecksums) {
    const std::string a = tcs("TCS,0,0,1,2,3,4,5,6,7,8,9,10,11,12");
    const std::string b = tcs("TCS,1,0.1,1,2,3,4,5,6,7,8,9,10,11,12");
    const std::string c = tcs("TCS,2,0.2,1,2,3,4,5,6,7,8,9,10,11,12");
    std::string bad = tcs("TCS,3,0.3,1,2,3,4,5,6,7,8,9,10,11,12");
    bad[bad.size() - 3] = bad[bad.size() - 3] == '0' ? '1' : '0';  // corrupt the checksum
    const std::string d = tcs("TCS,4,0.4,1,2,3,4,5,6,7,8,9,10,11,12");
    // CR only, LF only, CRLF; noise before a '$'; a junk line; a bad checksum.
    const std::string stream = a.substr(0, a.size() - 1) + "xx" + b.substr(0, b.size() - 2) + "\n" +
                               "\x01\x02junk\r\n" + c + bad + d;
    StreamParser p;
    const std::vector<Sample> got = feedAll(p, stream, 5);
    ASSERT_EQ(got.size(), 4u);
    EXPECT_EQ(got[3].t_s, 0.4);
    EXPECT_EQ(got[0].b_nT[3], Eigen::Vector3d(10, 11, 12));
    const ParserCounters& k = p.counters();
    EXPECT_EQ(k.checksum_errors, 1u);
    EXPECT_EQ(k.garbage_bytes, 2u + 6u);  // "xx" and "\x01\x02junk"
    EXPECT_EQ(k.seq_gaps, 1u);            // seq 3 was dropped
    EXPECT_EQ(k.seq_missing, 1u);
    EXPECT_EQ(k.samples, 4u);
}

TEST(Protocol, OverlongLinesAreCappedAndCounted) {
    StreamParser p(LineMode::TCS, 4, 100);
    const std::string ok = tcs("TCS,0,0,1,2,3,4,5,6,7,8,9,10,11,12");
    const std::string stream = std::string(5000, 'A') + "\n" + ok + std::string(300, '$') + ok;
    std::vector<Sample> out;
    for (std::size_t i = 0; i < stream.size(); i += 7)
        p.feed(std::string_view(stream).substr(i, 7), out);
    EXPECT_EQ(out.size(), 1u);  // the second ok line was glued to the run of '$'
    EXPECT_EQ(p.counters().overlong, 2u);
    EXPECT_EQ(p.lastError(), "line longer than 100 bytes dropped");
}

TEST(Protocol, MalformedSentencesAreCountedNotParsed) {
    StreamParser p;
    std::vector<Sample> out;
    const std::string lines = tcs("TCS,0,0,1,2,3") + tcs("TCS,x,0,1,2,3,4,5,6,7,8,9,10,11,12") +
                              tcs("TCS,1,0,1,,3,4,5,6,7,8,9,10,11,12") +
                              tcs("TCS,2,nan,1,2,3,4,5,6,7,8,9,10,11,12") + tcs("XYZ,1") +
                              "$TCS,3,0,1,2,3,4,5,6,7,8,9,10,11,12\r\n" + "$TCS*ZZ\r\n";
    p.feed(lines, out);
    EXPECT_TRUE(out.empty());
    EXPECT_EQ(p.counters().malformed, 7u);
    EXPECT_EQ(p.counters().lines, 7u);
    EXPECT_NE(p.lastError().find("checksum is not two hex digits"), std::string::npos);
}

TEST(Protocol, SeqRestartIsCountedApartFromGaps) {
    StreamParser p;
    std::vector<Sample> out;
    for (int seq : {5, 6, 9, 10, 0, 1})
        p.feed(tcs("TCS," + std::to_string(seq) + ",0,1,2,3,4,5,6,7,8,9,10,11,12"), out);
    EXPECT_EQ(out.size(), 6u);
    EXPECT_EQ(p.counters().seq_gaps, 1u);
    EXPECT_EQ(p.counters().seq_missing, 2u);
    EXPECT_EQ(p.counters().seq_restarts, 1u);
}

TEST(Protocol, TcfAttachesToFollowingSamplesWithinItsAge) {
    StreamParser p;
    std::vector<Sample> out;
    p.feed(tcs("TCS,0,0,1,2,3,4,5,6,7,8,9,10,11,12"), out);  // before any $TCF
    p.feed(tcs("TCF,1,1.0,55000.5"), out);
    p.feed(tcs("TCS,1,1.0,1,2,3,4,5,6,7,8,9,10,11,12"), out);
    p.feed(tcs("TCS,2,5.0,1,2,3,4,5,6,7,8,9,10,11,12"), out);
    p.feed(tcs("TCS,3,11.5,1,2,3,4,5,6,7,8,9,10,11,12"), out);  // 10.5 s later: stale
    ASSERT_EQ(out.size(), 4u);
    EXPECT_TRUE(std::isnan(out[0].f_ref_nT));
    EXPECT_EQ(out[1].f_ref_nT, 55000.5);
    EXPECT_EQ(out[2].f_ref_nT, 55000.5);
    EXPECT_TRUE(std::isnan(out[3].f_ref_nT));
    EXPECT_EQ(p.counters().scalar, 1u);
    EXPECT_EQ(p.counters().seq_gaps, 0u);  // $TCF seq is not part of the sample sequence
}

TEST(Protocol, CsvModeNeedsAHeaderAndKeepsColumnsByName) {
    StreamParser p(LineMode::CSV, 4);
    std::vector<Sample> out;
    const std::string text =
        "0,1,2,3,4,5,6,7,8,9,10,11,12\r\n"
        "t,step,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,f_ref,pass,extra\r\n"
        "0.5,3,1,2,3,,,,7,8,9,,,,55000,A,zz\r\n"
        "# a comment\n"
        "0.6,4,1,2,3,4,5,6,7,8,9,10,11,12,,B,\n"
        "0.7,5,1,2\n";
    for (std::size_t i = 0; i < text.size(); i += 3)
        p.feed(std::string_view(text).substr(i, 3), out);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].t_s, 0.5);
    EXPECT_EQ(out[0].step, 3);
    EXPECT_EQ(out[0].pass, 'A');
    EXPECT_EQ(out[0].f_ref_nT, 55000.0);
    EXPECT_FALSE(out[0].measured(1));
    EXPECT_EQ(out[0].b_nT[2], Eigen::Vector3d(7, 8, 9));
    EXPECT_EQ(out[1].b_nT[3], Eigen::Vector3d(10, 11, 12));
    EXPECT_EQ(out[1].pass, 'B');
    EXPECT_EQ(p.counters().malformed, 2u);  // data before the header, and the short row
}

TEST(Protocol, RandomBytesNeverCrashAndResetClears) {
    std::mt19937_64 rng(9);
    std::string noise(200000, '\0');
    for (char& c : noise) c = static_cast<char>(rng() & 0xFF);
    StreamParser p(LineMode::TCS, 4, 256);
    std::vector<Sample> out;
    for (std::size_t i = 0; i < noise.size(); i += 1000)
        p.feed(std::string_view(noise).substr(i, 1000), out);
    // The counts worked out from the bytes: lines end at '\n' or '\r'; an ended line of 1..256
    // bytes is parsed, one longer than 256 bytes (ended or not) is dropped as over-long once.
    std::uint64_t want_lines = 0, want_overlong = 0;
    std::size_t run = 0;
    for (char c : noise) {
        if (c == '\n' || c == '\r') {
            want_lines += run >= 1 && run <= 256;
            want_overlong += run > 256;
            run = 0;
        } else {
            ++run;
        }
    }
    want_overlong += run > 256;
    ASSERT_GT(want_lines, 100u);  // about 200000 / 128 line ends, most of them short
    EXPECT_EQ(p.counters().lines, want_lines);
    EXPECT_EQ(p.counters().overlong, want_overlong);
    // No random line passes the checksum and every field check: no sample from noise.
    EXPECT_EQ(p.counters().samples, 0u);
    EXPECT_TRUE(out.empty());
    p.reset();
    EXPECT_EQ(p.counters().lines, 0u);
    p.feed(tcs("TCS,0,0,1,2,3,4,5,6,7,8,9,10,11,12"), out);
    EXPECT_EQ(p.counters().samples, 1u);
}
