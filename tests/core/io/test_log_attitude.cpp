// SPDX-License-Identifier: GPL-3.0-or-later
// Log v1 attitude (qw,qx,qy,qz) and temperature (temp_C, temp1_C..temp4_C) columns: round
// trip through writer and reader, and bad cells rejected with FILE:LINE:COL.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "tensorcal/log_io.h"

using namespace tensorcal;

namespace {

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

const char* kHead =
    "# tensorcal-log v1\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,qw,qx,qy,qz,temp_C\n";

std::string row(const std::string& q, const std::string& temp = "20") {
    return "0,1,2,3,4,5,6,7,8,9,10,11,12," + q + "," + temp + "\n";
}

}  // namespace

TEST(LogAttitude, ColumnsRoundTripBitIdentical) {
    Dataset log;
    log.has_attitude = log.has_temp = log.has_sensor_temp = true;
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int k = 0; k < 50; ++k) {
        Sample s;
        s.t_s = 0.1 * k;
        for (auto& b : s.b_nT) b = Eigen::Vector3d(n(rng), n(rng), n(rng)) * 3e4;
        if (k % 7 != 3) {  // some rows without an attitude: empty cells
            double q[4] = {n(rng), n(rng), n(rng), n(rng)};
            const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            for (int a = 0; a < 4; ++a) s.q[static_cast<std::size_t>(a)] = q[a] / norm;
        }
        if (k % 5) s.temp_C = 15.0 + 20.0 * k / 49.0 + 1e-3 * n(rng);
        for (int i = 0; i < 4; ++i)
            if ((k + i) % 4) s.sensor_temp_C[static_cast<std::size_t>(i)] = 25.0 + n(rng);
        log.samples.push_back(s);
    }
    std::string text = logHeaderText(log);
    for (std::size_t i = 0; i < log.samples.size(); ++i) text += logRowText(log, log.samples[i], i);
    EXPECT_NE(text.find(",qw,qx,qy,qz,temp_C,temp1_C,temp2_C,temp3_C,temp4_C\n"),
              std::string::npos);
    const LogReadResult r = parseLog(text, "att.csv");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_TRUE(r.log.has_attitude && r.log.has_temp && r.log.has_sensor_temp);
    EXPECT_TRUE(r.log.extra_names.empty());
    ASSERT_EQ(r.log.samples.size(), log.samples.size());
    for (std::size_t k = 0; k < log.samples.size(); ++k) {
        const Sample& a = log.samples[k];
        const Sample& b = r.log.samples[k];
        EXPECT_EQ(a.hasAttitude(), b.hasAttitude()) << k;
        for (std::size_t c = 0; c < 4; ++c) {
            if (a.hasAttitude()) {
                EXPECT_TRUE(sameBits(a.q[c], b.q[c])) << k;
            }
            const double ta = a.sensor_temp_C[c], tb = b.sensor_temp_C[c];
            EXPECT_TRUE(std::isnan(ta) ? std::isnan(tb) : sameBits(ta, tb)) << k << " " << c;
        }
        EXPECT_TRUE(std::isnan(a.temp_C) ? std::isnan(b.temp_C) : sameBits(a.temp_C, b.temp_C));
    }
    // A sensor without its own temperature reads the array's.
    const Sample& s4 = r.log.samples[4];  // (4 + 0) % 4 == 0: sensor 1 has none
    EXPECT_TRUE(std::isnan(s4.sensor_temp_C[0]));
    EXPECT_EQ(s4.temperature(0), s4.temp_C);
    EXPECT_EQ(s4.temperature(1), s4.sensor_temp_C[1]);
}

TEST(LogAttitude, PairedTwoPassStepsKeepAttitudeAndTemperature) {
    const std::string text = std::string(
                                 "# tensorcal-log v1\n"
                                 "t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,step,pass,"
                                 "qw,qx,qy,qz,temp_C\n") +
                             "0,1,2,3,,,,7,8,9,,,,0,A,0.6,0,0.8,0,20\n"
                             "1,,,,4,5,6,,,,10,11,12,0,B,,,,,22\n";
    const LogReadResult r = parseLog(text, "two.csv");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const Dataset p = pairTwoPass(r.log);
    ASSERT_EQ(p.samples.size(), 1u);
    EXPECT_EQ(p.samples[0].q[0], 0.6);
    EXPECT_EQ(p.samples[0].q[2], 0.8);
    EXPECT_EQ(p.samples[0].temp_C, 21.0);
    EXPECT_TRUE(p.has_attitude && p.has_temp);
}

TEST(LogAttitude, BadAttitudeCellsNameFileLineColumn) {
    struct Case {
        std::string text, message;
    };
    // Column of qw: "0,1,2,3,4,5,6,7,8,9,10,11,12," is 29 characters, so qw starts at 30.
    const Case cases[] = {
        {std::string(kHead) + row("1,0,0,0") + row("1.01,0,0,0"),
         "bad.csv:4:30: the attitude qw,qx,qy,qz is not a unit quaternion (norm 1.01, expected 1 "
         "to within 1e-3)"},
        {std::string(kHead) + row("0.5,0.5,0.5,0.4"),  // sqrt(0.91)
         "bad.csv:3:30: the attitude qw,qx,qy,qz is not a unit quaternion (norm "
         "0.9539392014169457, "
         "expected 1 to within 1e-3)"},
        {std::string(kHead) + row("nan,0,0,0"),
         "bad.csv:3:30: NaN or infinity in column qw (leave the cell empty for 'not measured')"},
        {std::string(kHead) + row("1,0,,0"),
         "bad.csv:3:34: the attitude is only partly given (fill qw,qx,qy,qz or leave all four "
         "empty)"},
        {std::string(kHead) + row("1,0,x,0"),
         "bad.csv:3:34: expected a number in column qy, found 'x'"},
        {std::string(kHead) + row("1,0,0,0", "-300"),
         "bad.csv:3:38: temperature -300 in column temp_C is outside -273.15..1000 degC"},
        {"# tensorcal-log v1\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,qw,qx,qy\n",
         "bad.csv:2: the header has attitude columns but no qz (an attitude needs qw,qx,qy,qz)"},
        {"# tensorcal-log v1\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,temp1_C,temp2_C\n",
         "bad.csv:2: the header has per-sensor temperatures but no temp3_C (give "
         "temp1_C..temp4_C, or temp_C)"},
    };
    for (const Case& c : cases) {
        const LogReadResult r = parseLog(c.text, "bad.csv");
        EXPECT_EQ(r.status.code, StatusCode::BadInput) << c.text;
        EXPECT_EQ(r.status.message, c.message);
    }
    // Within the tolerance, accepted as written (not renormalised: the file is the record).
    const LogReadResult ok = parseLog(std::string(kHead) + row("1.0009,0,0,0"), "ok.csv");
    ASSERT_TRUE(ok.status.ok()) << ok.status.message;
    EXPECT_EQ(ok.log.samples[0].q[0], 1.0009);
    // --skip-bad-rows skips and counts a bad attitude like any bad row.
    LogReadOptions skip;
    skip.skip_bad_rows = true;
    const LogReadResult s = parseLog(
        std::string(kHead) + row("1,0,0,0") + row("2,0,0,0") + row("0,1,0,0"), "s.csv", skip);
    ASSERT_TRUE(s.status.ok());
    EXPECT_EQ(s.skipped_rows, 1);
    EXPECT_EQ(s.log.samples.size(), 2u);
}
