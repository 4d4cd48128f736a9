// SPDX-License-Identifier: GPL-3.0-or-later
// Import of other programs' CSVs: columns found by name, units never guessed, every bad cell
// named by file and line, and short decimals kept short (42.7047 uT is 42704.7 nT exactly).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "tensorcal/csv_import.h"
#include "tensorcal/log_io.h"

using namespace tensorcal;

namespace {

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace

TEST(CsvImport, UnitFromTheColumnSuffixAndShortDecimalsStayShort) {
    const std::string text =
        "t_s,mag_x_uT,mag_y_uT,mag_z_uT,acc_x_mps2,acc_y_mps2,acc_z_mps2\n"
        "0.00000,0.4058,16.1633,-42.7047,0.0870,0.1129,9.8503\n"
        "0.00350,-0.0391,16.4671,-42.1057,0.0870,0.1129,9.7836\n";
    const CsvImportResult r = importCsvText(text, "imu.csv");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.log.geometry.sensorCount(), 1);
    ASSERT_EQ(r.log.samples.size(), 2u);
    // The nearest double of each decimal, as if the device had sent nT.
    EXPECT_EQ(r.log.samples[0].b_nT[0].z(), -42704.7);
    EXPECT_EQ(r.log.samples[1].b_nT[0].x(), -39.1);
    EXPECT_EQ(r.log.samples[1].t_s, 0.0035);
    EXPECT_EQ(r.log.samples[1].line, 3);
    EXPECT_EQ(formatNumber(r.log.samples[0].b_nT[0].y()), "16163.3");
    EXPECT_TRUE(contains(r.mapping, "b1x <- mag_x_uT")) << r.mapping;
    EXPECT_FALSE(contains(r.mapping, "acc")) << r.mapping;
}

// Every short decimal of up to 15 digits, scaled by a power of ten, equals the nearest double
// of the shifted decimal (what from_chars reads from the nT text).
TEST(CsvImport, ScaledDecimalsMatchTheShiftedText) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<long> mantissa(-9999999, 9999999);
    std::uniform_int_distribution<int> decimals(3, 9);  // |value| < 1e4 G: within the log's range
    for (int k = 0; k < 2000; ++k) {
        const long m = mantissa(rng);
        const int d = decimals(rng);
        const std::string abs_digits = std::to_string(std::labs(m));
        // Zero-padded so there is a digit before the point (built by push_back and append:
        // GCC 12's -Wrestrict misfires on string insert and "..." + s).
        std::string digits(static_cast<std::size_t>(std::max(0, d + 1 - int(abs_digits.size()))),
                           '0');
        digits.append(abs_digits);
        auto withPoint = [&](const std::string& ds, int decimals) {
            std::string out;
            if (m < 0) out.push_back('-');
            for (std::size_t i = 0; i < ds.size(); ++i) {
                if (decimals > 0 && i == ds.size() - static_cast<std::size_t>(decimals))
                    out.push_back('.');
                out.push_back(ds[i]);
            }
            return out;
        };
        const std::string g = withPoint(digits, d);  // the value in G, with d decimals
        // In nT (x 1e5): the point moves five places right.
        const std::string nt = withPoint(digits + "00000", d);
        std::string text = "mx,my,mz\n";  // by append: GCC 12's -Wrestrict misfires on "..." + s
        text.append(g).append(",0,0\n");
        CsvImportOptions o;
        o.field_unit = "G";
        o.rate_Hz = 10.0;
        const CsvImportResult r = importCsvText(text, "board.csv", o);
        ASSERT_TRUE(r.status.ok()) << r.status.message;
        EXPECT_EQ(r.log.samples[0].b_nT[0].x(), std::stod(nt)) << g << " G";
    }
}

TEST(CsvImport, NoUnitNoTimeAndNoFieldAreNamed) {
    const std::string board = "ax,ay,az,mx,my,mz\n-0.09,0.14,-1.02,-0.13622,0.2737,-0.17024\n";
    CsvImportResult r = importCsvText(board, "board.csv");
    EXPECT_EQ(r.status.code, StatusCode::BadInput);
    EXPECT_TRUE(contains(r.status.message, "board.csv:1: the field's unit")) << r.status.message;
    EXPECT_TRUE(contains(r.status.message, "--unit")) << r.status.message;

    CsvImportOptions o;
    o.field_unit = "G";
    r = importCsvText(board, "board.csv", o);
    EXPECT_TRUE(contains(r.status.message, "no time column")) << r.status.message;
    EXPECT_TRUE(contains(r.status.message, "--rate-Hz")) << r.status.message;

    o.rate_Hz = 100.0;
    r = importCsvText(board, "board.csv", o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.log.samples[0].b_nT[0].x(), -13622.0);

    r = importCsvText("ax,ay,az\n0,0,1\n", "acc.csv", o);
    EXPECT_TRUE(contains(r.status.message, "found 0 x,y,z field column triples"))
        << r.status.message;
    EXPECT_TRUE(contains(r.status.message, "ax, ay, az")) << r.status.message;
}

TEST(CsvImport, FourSensorsMakeTheCrossSemicolonsAndMilliseconds) {
    std::string text = "# exported by a logger\ntime_ms;";
    for (int i = 1; i <= 4; ++i)
        for (const char* a : {"x", "y", "z"})
            text.append("b").append(std::to_string(i)).append(a).append("_nT;");
    text.pop_back();
    text += "\n1500;1;2;3;4;5;6;7;8;9;10;11;12\n";
    const CsvImportResult r = importCsvText(text, "cross.csv");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.log.geometry.layout, Layout::Cross);
    ASSERT_EQ(r.log.samples.size(), 1u);
    EXPECT_DOUBLE_EQ(r.log.samples[0].t_s, 1.5);
    EXPECT_EQ(r.log.samples[0].b_nT[3].z(), 12.0);
    EXPECT_EQ(r.log.samples[0].line, 3);
}

TEST(CsvImport, BadCellsNameTheLineOrAreSkipped) {
    const std::string text =
        "t,Bx [nT],By [nT],Bz [nT]\n"
        "0,1,2,3\n"
        "0.1,1,abc,3\n"
        "0.2,1,2\n"
        "0.3,1,2,inf\n"
        "0.4,4,5,6\n";
    CsvImportResult r = importCsvText(text, "run.csv");
    EXPECT_EQ(r.status.code, StatusCode::BadInput);
    EXPECT_TRUE(contains(r.status.message, "run.csv:3: 'abc' in column 3 is not a number"))
        << r.status.message;
    EXPECT_TRUE(r.log.samples.empty());
    CsvImportOptions o;
    o.skip_bad_rows = true;
    r = importCsvText(text, "run.csv", o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.skipped_rows, 3);
    EXPECT_EQ(r.log.samples.size(), 2u);
    EXPECT_EQ(r.log.samples[1].line, 6);
    EXPECT_TRUE(contains(r.first_skipped, "run.csv:3:")) << r.first_skipped;
}

TEST(CsvImport, AttitudesMustBeUnitQuaternionsOrEmpty) {
    const std::string head = "t,mx_nT,my_nT,mz_nT,qw,qx,qy,qz\n";
    CsvImportOptions o;
    o.attitude_columns = {"qw", "qx", "qy", "qz"};
    CsvImportResult r = importCsvText(head + "0,1,2,3,,,,\n0.1,1,2,3,1,0,0,0\n", "q.csv", o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_TRUE(r.log.has_attitude);
    EXPECT_FALSE(r.log.samples[0].hasAttitude());
    EXPECT_TRUE(r.log.samples[1].hasAttitude());
    r = importCsvText(head + "0,1,2,3,0.9,0,0,0\n", "q.csv", o);
    EXPECT_TRUE(contains(r.status.message, "q.csv:2: the quaternion's norm is 0.9"))
        << r.status.message;
    o.attitude_columns = {"qw", "qx", "qy", "nope"};
    r = importCsvText(head + "0,1,2,3,1,0,0,0\n", "q.csv", o);
    EXPECT_TRUE(contains(r.status.message, "no column 'nope'")) << r.status.message;
}

TEST(CsvImport, TheImportedLogReadsBackWithItsProvenance) {
    const std::string text = "t_s,mag_x_uT,mag_y_uT,mag_z_uT\n0,1.5,2.25,-3.125\n0.5,1,2,3\n";
    const CsvImportResult r = importCsvText(text, "/data/imu.csv");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    std::string written = logHeaderText(r.log);
    for (std::size_t i = 0; i < r.log.samples.size(); ++i)
        written += logRowText(r.log, r.log.samples[i], i);
    EXPECT_TRUE(contains(written, "# source=import of imu.csv")) << written;
    EXPECT_TRUE(contains(written, "\n0,1500,2250,-3125\n")) << written;
    const LogReadResult back = parseLog(written, "back.csv");
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    ASSERT_EQ(back.log.samples.size(), 2u);
    EXPECT_EQ(back.log.samples[1].b_nT[0].z(), 3000.0);
    EXPECT_EQ(*back.log.meta("import_sha256"), sha256(text));
}

TEST(CsvImport, EmptyHeaderOnlyAndTensorcalLogsAreRefused) {
    EXPECT_TRUE(contains(importCsvText("", "e.csv").status.message, "no header row"));
    EXPECT_TRUE(contains(importCsvText("# only\n\n", "e.csv").status.message, "no header row"));
    EXPECT_TRUE(
        contains(importCsvText("t,mx_nT,my_nT,mz_nT\n", "h.csv").status.message, "no data rows"));
    EXPECT_TRUE(contains(importCsvText("# tensorcal-log v1\nt,b1x\n", "l.csv").status.message,
                         "already a tensorcal log"));
    EXPECT_TRUE(contains(importCsvText("t,mx_nT,mx_nT,mz_nT\n", "d.csv").status.message,
                         "d.csv:1: column 'mx_nT' appears twice"));
}

TEST(CsvImport, FoldersDevicesAndMissingFilesAreRefusedAtOnce) {
    EXPECT_TRUE(contains(importCsv("/dev/zero").status.message, "/dev/zero: is a device"));
    EXPECT_TRUE(contains(importCsv("/tmp").status.message, "/tmp: is a folder"));
    const CsvImportResult missing = importCsv("/nonexistent/run.csv");
    EXPECT_EQ(missing.status.code, StatusCode::IoError);
    EXPECT_TRUE(contains(missing.status.message, "/nonexistent/run.csv: cannot open"));
}
