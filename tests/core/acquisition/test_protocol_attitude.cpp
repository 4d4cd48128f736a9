// SPDX-License-Identifier: GPL-3.0-or-later
// $TCA (attitude) and $TCT (temperature) sentences: encoded, parsed, attached to the samples
// that follow them like $TCF, and rejected when malformed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tensorcal/device_emulator.h"
#include "tensorcal/protocol.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;

namespace {

std::string sentence(const std::string& body) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "*%02X\r\n", nmeaChecksum(body));
    return "$" + body + buf;
}

Sample at(double t_s) {
    Sample s;
    s.t_s = t_s;
    for (int i = 0; i < 4; ++i) s.b_nT[i] = Eigen::Vector3d(1.0 + i, 2.0, 3.0);
    return s;
}

}  // namespace

TEST(ProtocolAttitude, EncodesWithChecksum) {
    EXPECT_EQ(encodeTCA(3, 1.5, {0.6, 0, 0.8, 0}), sentence("TCA,3,1.5,0.6,0,0.8,0"));
    const double one[] = {21.25};
    EXPECT_EQ(encodeTCT(4, 2, one), sentence("TCT,4,2,21.25"));
    const double four[] = {20, 20.5, 21, -1.5};
    EXPECT_EQ(encodeTCT(5, 2, four), sentence("TCT,5,2,20,20.5,21,-1.5"));
}

TEST(ProtocolAttitude, AttachesToFollowingSamplesAndRoundTrips) {
    const std::array<double, 4> q = {0.8775825618903728, 0.0, 0.0, 0.479425538604203};
    const double temps[] = {19.5, 20.25, 21.0, 22.125};
    std::string bytes = encodeTCS(0, at(0.0));  // before any $TCA/$TCT
    bytes += encodeTCA(1, 0.05, q);
    bytes += encodeTCT(1, 0.05, temps);
    bytes += encodeTCS(1, at(0.1));
    bytes += encodeTCS(2, at(10.0));  // 9.95 s later: still attached
    bytes += encodeTCS(3, at(10.1));  // beyond 10 s: not
    const double array_temp[] = {30.5};
    bytes += encodeTCT(2, 10.2, array_temp);  // one value: the array's temperature
    bytes += encodeTCS(4, at(10.3));
    // Fed one byte at a time: sentences split across chunks still parse.
    StreamParser p;
    std::vector<Sample> out;
    for (char c : bytes) p.feed(std::string_view(&c, 1), out);
    ASSERT_EQ(out.size(), 5u);
    EXPECT_EQ(p.counters().attitude, 1u);
    EXPECT_EQ(p.counters().temperature, 2u);
    EXPECT_EQ(p.counters().malformed, 0u);
    EXPECT_EQ(p.counters().seq_gaps, 0u);  // $TCA/$TCT are outside the $TCS sequence
    EXPECT_FALSE(out[0].hasAttitude());
    EXPECT_TRUE(std::isnan(out[0].temperature(0)));
    for (int k : {1, 2}) {
        ASSERT_TRUE(out[k].hasAttitude());
        EXPECT_EQ(out[k].q, q);  // shortest round-trip digits: bit-identical
        for (int i = 0; i < 4; ++i) EXPECT_EQ(out[k].temperature(i), temps[i]);
        EXPECT_TRUE(std::isnan(out[k].temp_C));
    }
    EXPECT_FALSE(out[3].hasAttitude());
    EXPECT_TRUE(std::isnan(out[3].temperature(2)));
    EXPECT_EQ(out[4].temp_C, 30.5);
    EXPECT_EQ(out[4].temperature(3), 30.5);
    EXPECT_TRUE(std::isnan(out[4].sensor_temp_C[3]));
}

TEST(ProtocolAttitude, MalformedSentencesAreDroppedAndCounted) {
    StreamParser p;
    std::vector<Sample> out;
    p.feed(sentence("TCA,1,0,1.01,0,0,0"), out);  // not unit
    EXPECT_EQ(p.counters().malformed, 1u);
    EXPECT_NE(p.lastError().find("not a unit quaternion"), std::string::npos);
    p.feed(sentence("TCA,1,0,1,0,0"), out);  // three components
    p.feed(sentence("TCA,1,0,nan,0,0,0"), out);
    p.feed(sentence("TCT,1,0,20,21"), out);  // two of four sensors
    p.feed(sentence("TCT,1,0,-400"), out);   // below absolute zero
    p.feed(sentence("TCT,1,0"), out);
    EXPECT_EQ(p.counters().malformed, 6u);
    EXPECT_EQ(p.counters().attitude, 0u);
    EXPECT_EQ(p.counters().temperature, 0u);
    p.feed(encodeTCS(0, at(0.0)), out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_FALSE(out[0].hasAttitude());
}

TEST(ProtocolAttitude, CsvLinesCarryTheColumns) {
    StreamParser p(LineMode::CSV);
    std::vector<Sample> out;
    // Per-sensor temperatures are all or none in the header (as in the log reader).
    p.feed(
        "t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,qw,qx,qy,qz,temp_C,temp1_C,temp2_C,"
        "temp3_C,temp4_C\n",
        out);
    p.feed("0,1,2,3,4,5,6,7,8,9,10,11,12,0,1,0,0,25.5,,26,,\n", out);
    p.feed("1,1,2,3,4,5,6,7,8,9,10,11,12,0,0.9,0,0,25.5,,,,\n", out);  // not unit
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(p.counters().malformed, 1u);
    EXPECT_EQ(out[0].q, (std::array<double, 4>{0, 1, 0, 0}));
    EXPECT_EQ(out[0].temperature(0), 25.5);
    EXPECT_EQ(out[0].temperature(1), 26.0);
}

TEST(ProtocolAttitude, EmulatorStreamKeepsAttitudeAndTemperature) {
    // tensorcal-sim's path: a simulated log with attitudes and a ramp, emitted as
    // $TCA/$TCT/$TCS and parsed back: every sample keeps its attitude and temperature.
    SimulationOptions o = paperScenario();
    o.orientations = 30;
    o.log_attitude = true;
    o.temp_start_C = 15.0;
    o.temp_end_C = 35.0;
    const Dataset log = simulate(o).log;
    EmulatorOptions eo;
    eo.speed = 0.0;
    DeviceEmulator emulator(log, eo);
    std::string bytes;
    Emission e;
    while (emulator.next(&e)) bytes += e.bytes;
    StreamParser p;
    std::vector<Sample> out;
    p.feed(bytes, out);
    ASSERT_EQ(out.size(), log.samples.size());
    EXPECT_EQ(p.counters().attitude, log.samples.size());
    EXPECT_EQ(p.counters().temperature, log.samples.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        EXPECT_EQ(out[i].q, log.samples[i].q) << i;
        EXPECT_EQ(out[i].temp_C, log.samples[i].temp_C) << i;
    }
}
