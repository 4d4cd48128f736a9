// SPDX-License-Identifier: GPL-3.0-or-later
// Log v1 reader and writer: round trip, accepted variants, precise error messages.
#include <gtest/gtest.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;
namespace fs = std::filesystem;

namespace {

const char* kHeader12 = "t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z\n";

std::string log12(const std::string& rows) {
    return std::string("# tensorcal-log v1\n# site=lab\n") + kHeader12 + rows;
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

fs::path tempDir() {
    fs::path d =
        fs::temp_directory_path() /
        ("tensorcal-test-log-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(d);
    return d;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST(LogIo, RoundTripIsBitIdentical) {
    SimulationOptions o = paperScenario();
    o.noise_nT = 0.37;  // full-precision, irregular digits
    o.log_f_ref = true;
    o.two_pass = true;
    o.orientations = 60;
    SimulationResult sim = simulate(o);
    Dataset& log = sim.log;
    log.setMeta("operator", "A. Tester");
    log.extra_names = {"humidity_pct"};
    log.extra_values = {{}};
    for (std::size_t i = 0; i < log.samples.size(); ++i) {
        log.samples[i].segment = log.segmentIndex(i % 2 ? "target" : "background");
        log.extra_values[0].push_back(i % 3 ? formatNumber(20.0 + 0.1 * double(i)) : "");
    }
    log.samples[3].t_s = 1e-300;
    log.samples[4].b_nT[0] = {5e-324, -0.0, 123456789.123456789};

    const fs::path dir = tempDir();
    ASSERT_TRUE(writeLog((dir / "a.csv").string(), log).ok());
    LogReadResult r = readLog((dir / "a.csv").string());
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_EQ(r.log.samples.size(), log.samples.size());
    for (std::size_t i = 0; i < log.samples.size(); ++i) {
        const Sample& a = log.samples[i];
        const Sample& b = r.log.samples[i];
        ASSERT_TRUE(sameBits(a.t_s, b.t_s)) << i;
        ASSERT_TRUE(sameBits(a.f_ref_nT, b.f_ref_nT)) << i;
        for (int s = 0; s < 4; ++s)
            for (int c = 0; c < 3; ++c) {
                if (std::isnan(a.b_nT[s](c))) {
                    ASSERT_TRUE(std::isnan(b.b_nT[s](c))) << i;
                } else {
                    ASSERT_TRUE(sameBits(a.b_nT[s](c), b.b_nT[s](c))) << i << " " << s << c;
                }
            }
        ASSERT_EQ(a.step, b.step);
        ASSERT_EQ(a.pass, b.pass);
        ASSERT_EQ(log.segment_names[a.segment], r.log.segment_names[b.segment]);
        ASSERT_EQ(log.extra_values[0][i], r.log.extra_values[0][i]);
    }
    EXPECT_EQ(r.log.extra_names, log.extra_names);
    EXPECT_TRUE(r.log.has_f_ref && r.log.has_step && r.log.has_pass);
    ASSERT_NE(r.log.meta("operator"), nullptr);
    EXPECT_EQ(*r.log.meta("operator"), "A. Tester");
    EXPECT_EQ(r.log.metadata.front().first, "tensorcal-log");
    // Written again, the bytes are the same: the format is a fixed point.
    ASSERT_TRUE(writeLog((dir / "b.csv").string(), r.log).ok());
    EXPECT_EQ(slurp(dir / "a.csv"), slurp(dir / "b.csv"));
    // Two-pass rows: pass A carries sensors 1 and 3 only.
    EXPECT_EQ(r.log.samples[0].pass, 'A');
    EXPECT_TRUE(r.log.samples[0].measured(0) && r.log.samples[0].measured(2));
    EXPECT_FALSE(r.log.samples[0].measured(1) || r.log.samples[0].measured(3));
    fs::remove_all(dir);
}

TEST(LogIo, FormatNumberIsShortest) {
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(47450.1), "47450.1");
    EXPECT_EQ(formatNumber(-28.992672), "-28.992672");
    EXPECT_EQ(formatNumber(1e22), "1e+22");
    EXPECT_EQ(formatNumber(kNotMeasured), "");
}

TEST(LogIo, ReadsValuesGeometryAndMetadata) {
    const std::string text =
        "\xEF\xBB\xBF# tensorcal-log v1\r\n# baseline_m=0.25\r\n# sensor1=FG-0017\r\n"
        "# a comment without equals sign\r\n"
        "t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,f_ref,step,note\r\n"
        "0.5, 1.5,-2,3e2,4,5,6,7,8,9,10,11,12,55000.25,7,hello world\r\n"
        "\r\n"
        "1,1,2,3,,,,7,8,9,,,,,,\r\n";
    LogReadResult r = parseLog(text, "x.csv");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_EQ(r.log.samples.size(), 2u);
    EXPECT_DOUBLE_EQ(r.log.geometry.baseline_m, 0.25);
    EXPECT_EQ(r.log.geometry.sensorCount(), 4);
    EXPECT_DOUBLE_EQ(r.log.geometry.positions_m[0].x(), 0.125);
    ASSERT_NE(r.log.meta("sensor1"), nullptr);
    EXPECT_EQ(*r.log.meta("sensor1"), "FG-0017");
    const Sample& s = r.log.samples[0];
    EXPECT_EQ(s.t_s, 0.5);
    EXPECT_EQ(s.b_nT[0], Eigen::Vector3d(1.5, -2, 300));
    EXPECT_EQ(s.b_nT[3], Eigen::Vector3d(10, 11, 12));
    EXPECT_EQ(s.f_ref_nT, 55000.25);
    EXPECT_EQ(s.step, 7);
    EXPECT_EQ(r.log.extra_names, std::vector<std::string>{"note"});
    EXPECT_EQ(r.log.extra_values[0][0], "hello world");
    const Sample& u = r.log.samples[1];
    EXPECT_TRUE(u.measured(0) && u.measured(2));
    EXPECT_FALSE(u.measured(1) || u.measured(3));
    EXPECT_TRUE(std::isnan(u.f_ref_nT));
    EXPECT_EQ(u.step, -1);
}

TEST(LogIo, AppendedSamplesKeepTheirExtraCells) {
    const std::string text = std::string("# tensorcal-log v1\n") +
                             "t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,humidity_pct,note\n"
                             "0,1,2,3,4,5,6,7,8,9,10,11,12,20.5,first\n"
                             "1,1,2,3,4,5,6,7,8,9,10,11,12,21.0,second\n";
    LogReadResult r = parseLog(text, "x.csv");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    Dataset& log = r.log;
    std::vector<Sample> more(2, log.samples[0]);
    more[0].t_s = 2.0;
    more[1].t_s = 3.0;
    log.append(more);
    ASSERT_EQ(log.samples.size(), 4u);
    ASSERT_EQ(log.extra_values.size(), 2u);
    // One cell per sample: the appended rows' cells are empty, the read ones unchanged.
    EXPECT_EQ(log.extra_values[0], (std::vector<std::string>{"20.5", "21.0", "", ""}));
    EXPECT_EQ(log.extra_values[1], (std::vector<std::string>{"first", "second", "", ""}));

    // Written and read back, each row keeps its own cells.
    std::string written = logHeaderText(log);
    for (std::size_t i = 0; i < log.samples.size(); ++i)
        written += logRowText(log, log.samples[i], i);
    const LogReadResult back = parseLog(written, "back.csv");
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    ASSERT_EQ(back.log.samples.size(), 4u);
    EXPECT_EQ(back.log.samples[3].t_s, 3.0);
    EXPECT_EQ(back.log.extra_values, log.extra_values);

    // A header with extra names but no cells yet (a live session's): columns are made.
    Dataset live;
    live.extra_names = {"humidity_pct"};
    live.append(more);
    live.append(more);
    ASSERT_EQ(live.extra_values.size(), 1u);
    EXPECT_EQ(live.extra_values[0].size(), 4u);
    live.samples.push_back(more[0]);  // by hand: padExtraColumns() realigns
    live.padExtraColumns();
    EXPECT_EQ(live.extra_values[0], std::vector<std::string>(5));
}

TEST(LogIo, SingleLayoutNeedsOnlySensorOne) {
    LogReadResult r =
        parseLog("# tensorcal-log v1\n# layout=single\nt,b1x,b1y,b1z\n0,1,2,3\n", "s");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.log.geometry.layout, Layout::Single);
    EXPECT_EQ(r.log.geometry.sensorCount(), 1);
    EXPECT_EQ(r.log.samples[0].b_nT[0], Eigen::Vector3d(1, 2, 3));
}

struct BadCase {
    const char* text;
    const char* message;
};

// The geometry keys are matched in any case on read and written in one spelling: a header
// whose layout key is "lAyout" (found by fuzz_header) is that layout, and writes back with
// the same metadata (a case variant beside a default "layout" line made one more key).
TEST(LogIo, GeometryKeysInAnyCaseRoundTrip) {
    const LogReadOptions header_only = [] {
        LogReadOptions o;
        o.allow_empty = true;
        return o;
    }();
    const LogReadResult single =
        parseLog("# tensorcal-log v1\n# lAyout=single\n# BASELINE_M=0.5\nt,b1x,b1y,b1z\n", "s.csv",
                 header_only);
    ASSERT_TRUE(single.status.ok()) << single.status.message;
    EXPECT_EQ(single.log.geometry.layout, Layout::Single);
    ASSERT_NE(single.log.meta("layout"), nullptr);
    EXPECT_EQ(*single.log.meta("layout"), "single");
    const LogReadResult cross = parseLog(
        "# tensorcal-log v1\n# Layout=cross\n# Baseline_M=0.5\n# site=lab 2\n# layout=cross\n" +
            std::string("t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z\n"),
        "c.csv", header_only);
    ASSERT_TRUE(cross.status.ok()) << cross.status.message;
    EXPECT_EQ(cross.log.geometry.baseline_m, 0.5);  // not the 0.2 m default
    // tensorcal-log, layout (twice: the later one overwrites), baseline_m, site.
    EXPECT_EQ(cross.log.metadata.size(), 4u);
    for (const LogReadResult* r : {&single, &cross}) {
        const LogReadResult back = parseLog(logHeaderText(r->log), "back.csv", header_only);
        ASSERT_TRUE(back.status.ok()) << back.status.message;
        EXPECT_EQ(back.log.metadata, r->log.metadata);
        EXPECT_EQ(back.log.geometry.layout, r->log.geometry.layout);
        EXPECT_EQ(back.log.geometry.baseline_m, r->log.geometry.baseline_m);
    }
    // A dataset made in code with a key in another case: the writer matches it as the reader
    // does, so the header holds one layout line, not a default one beside it.
    Dataset made;
    made.geometry = crossGeometry(0.2);
    made.metadata = {{"tensorcal-log", "v1"}, {"Layout", "cross"}, {"site", "x"}};
    const std::string text = logHeaderText(made);
    int layout_lines = 0;
    for (std::size_t at = 0; (at = text.find("\n# ", at)) != std::string::npos; ++at) {
        std::string key = text.substr(at + 3, 6);
        for (char& ch : key) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        layout_lines += key == "layout";
    }
    EXPECT_EQ(layout_lines, 1) << text;
}

TEST(LogIo, ErrorsNameFileLineColumn) {
    const BadCase cases[] = {
        {"", "f.csv: the file is empty (expected '# tensorcal-log v1')"},
        {"t,b1x\n1,2\n",
         "f.csv:1:1: not a tensorcal log: the first line must be '# tensorcal-log v1', found "
         "'t,b1x'; another program's CSV is converted with 'tensorcal-cli import' (columns, unit "
         "and time named there)"},
        {"# tensorcal-log v2\nt\n",
         "f.csv:1:1: unknown log version 'v2' (this TensorCal reads v1)"},
        {"# tensorcal-log v1\n# site=x\n",
         "f.csv:2: expected a header row (t,b1x,b1y,...) after the metadata, found the end of the "
         "file"},
        {"# tensorcal-log v1\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z\n",
         "f.csv: no data rows after the header"},
        {"# tensorcal-log v1\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,b1y\n0\n",
         "f.csv:2:51: duplicate column 'b1y' (columns 3 and 14)"},
        {"# tensorcal-log v1\nt,b1x,b1y,b1z\n0,1,2,3\n",
         "f.csv:2: the header has no column b2x (layout cross needs b1..b4 x,y,z)"},
        {"# tensorcal-log v1\n# layout=triangle\nt\n",
         "f.csv: metadata layout='triangle' is not 'cross' or 'single'"},
        {"# tensorcal-log v1\n# baseline_m=-1\nt\n",
         "f.csv: metadata baseline_m='-1' is not a positive number of metres"},
    };
    for (const BadCase& c : cases) {
        LogReadResult r = parseLog(c.text, "f.csv");
        EXPECT_EQ(r.status.code, StatusCode::BadInput) << c.text;
        EXPECT_EQ(r.status.message, c.message);
    }
    const BadCase rows[] = {
        {"0,1,2,3,4,abc,6,7,8,9,10,11,12\n",
         "f.csv:4:11: expected a number in column b2y, found 'abc'"},
        {"0,1,2,3,4,nan,6,7,8,9,10,11,12\n",
         "f.csv:4:11: NaN or infinity in column b2y (leave the cell empty for 'not measured')"},
        {"0,1,2,3,4,5,6,7,8,9,10,11,-inf\n",
         "f.csv:4:27: NaN or infinity in column b4z (leave the cell empty for 'not measured')"},
        {"0,1,2,3,4,5,6,7,8,9,10,11,1e308\n",
         "f.csv:4:27: value 1e308 in column b4z is beyond +-1e9 nT"},
        {"0,1,2,3,4,5,6,7,8,9,10,11,1e999\n",
         "f.csv:4:27: number out of range in column b4z, found '1e999'"},
        {"0,1,2,3,4,5,6,7,8,9,10,11\n", "f.csv:4:26: too few cells: expected 13 cells, found 12"},
        {"0,1,2,3,4,5,6,7,8,9,10,11,12,13\n", "f.csv:4:30: too many cells: expected 13, found 14"},
        {"0,1,2,3,4,5,6,7,8,9,10,11,12\n1,1,2,3,4,5",
         "f.csv:5:12: truncated last row: expected 13 cells, found 6"},
        {"0,1,,3,4,5,6,7,8,9,10,11,12\n",
         "f.csv:4:5: sensor 1 is only partly measured (fill b1x,y,z or leave all three empty)"},
        {",1,2,3,4,5,6,7,8,9,10,11,12\n",
         "f.csv:4:1: expected a time in column t, found an empty cell"},
    };
    for (const BadCase& c : rows) {
        LogReadResult r = parseLog(log12(c.text), "f.csv");
        EXPECT_EQ(r.status.code, StatusCode::BadInput) << c.text;
        EXPECT_EQ(r.status.message, c.message);
        EXPECT_TRUE(r.log.samples.empty());
    }
}

TEST(LogIo, SkipBadRowsCountsThem) {
    LogReadOptions o;
    o.skip_bad_rows = true;
    LogReadResult r = parseLog(log12("0,1,2,3,4,5,6,7,8,9,10,11,12\n1,x,2,3,4,5,6,7,8,9,10,11,12\n"
                                     "2,1,2,3,4,5,6,7,8,9,10,11,12\n3,1,2\n"),
                               "f.csv", o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.log.samples.size(), 2u);
    EXPECT_EQ(r.skipped_rows, 2);
    EXPECT_EQ(r.first_skipped, "f.csv:5:3: expected a number in column b1x, found 'x'");
    EXPECT_EQ(r.log.samples[1].t_s, 2.0);
}

TEST(LogIo, ReadLogReportsMissingFile) {
    LogReadResult r = readLog("/nonexistent/dir/log.csv");
    EXPECT_EQ(r.status.code, StatusCode::IoError);
    EXPECT_NE(r.status.message.find("/nonexistent/dir/log.csv: cannot open"), std::string::npos);
}

TEST(LogIo, ProgressCanCancel) {
    std::string rows;
    for (int i = 0; i < 70000; ++i) rows += std::to_string(i) + ",1,2,3,4,5,6,7,8,9,10,11,12\n";
    LogReadOptions o;
    int calls = 0;
    o.progress = [&](std::uint64_t done, std::uint64_t total) {
        ++calls;
        EXPECT_LE(done, total);
        return false;
    };
    LogReadResult r = parseLog(log12(rows), "big.csv", o);
    EXPECT_EQ(r.status.code, StatusCode::Cancelled);
    EXPECT_EQ(calls, 1);
}

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporary) {
    const fs::path dir = tempDir();
    const std::string path = (dir / "out.txt").string();
    ASSERT_TRUE(writeFileAtomically(path, "first").ok());
    ASSERT_TRUE(writeFileAtomically(path, "second").ok());
    EXPECT_EQ(slurp(path), "second");
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 1);
    {  // Abandoned writer: the old file stays, the temporary goes.
        AtomicFileWriter w(path);
        w.write("half");
    }
    EXPECT_EQ(slurp(path), "second");
    files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 1);
    Status s = writeFileAtomically((dir / "no" / "such" / "x").string(), "x");
    EXPECT_EQ(s.code, StatusCode::IoError);
    fs::remove_all(dir);
}

TEST(Sha256, KnownVectors) {
    // FIPS 180-2 examples.
    EXPECT_EQ(sha256("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    const fs::path dir = tempDir();
    ASSERT_TRUE(writeFileAtomically((dir / "m").string(), std::string(1000000, 'a')).ok());
    EXPECT_EQ(sha256File((dir / "m").string()),
              "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    EXPECT_EQ(sha256File((dir / "missing").string()), "");
    fs::remove_all(dir);
}

TEST(LogIo, FastNumberPathMatchesFromChars) {
    // The reader's fast path must give the same bits as std::from_chars for every form.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> ex(-30, 30);
    const char* formats[] = {"%.17g", "%.6f", "%.3e", "%.15g", "%g", "%.0f", "%.1f"};
    int checked = 0;
    for (int k = 0; k < 20000; ++k) {
        const double v = u(rng) * std::pow(10.0, ex(rng));
        for (const char* f : formats) {
            char buf[64];
            std::snprintf(buf, sizeof buf, f, v);
            const std::string cells[] = {buf, formatNumber(v)};
            for (const std::string& cell : cells) {
                const std::string text = log12("0," + cell + ",2,3,4,5,6,7,8,9,10,11,12\n");
                LogReadResult r = parseLog(text, "n");
                double expected = 0.0;
                const char* b = cell.data() + (cell[0] == '+' ? 1 : 0);
                std::from_chars(b, cell.data() + cell.size(), expected);
                if (std::fabs(expected) > kMaxLogValue) {
                    EXPECT_FALSE(r.status.ok());
                    continue;
                }
                ASSERT_TRUE(r.status.ok()) << cell << ": " << r.status.message;
                ASSERT_TRUE(sameBits(r.log.samples[0].b_nT[0].x(), expected)) << cell;
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 150000);
}

// Regression (fuzz_log): a CR before a metadata key was kept as part of an unknown key
// "\r layout", which the writer wrote as " layout" and the next read took for the real key.
// Both reads must now see the same key.
TEST(LogIo, CarriageReturnBeforeAKeyReadsLikeTheWrittenFile) {
    const std::string head = "# tensorcal-log v1\n#\r layout=0ross\nt,b1x,b1y,b1z\n0,1,2,3\n";
    const LogReadResult r = parseLog(head, "cr.csv");
    ASSERT_FALSE(r.status.ok());
    EXPECT_NE(r.status.message.find("layout='0ross'"), std::string::npos) << r.status.message;
    const LogReadResult ok =
        parseLog("# tensorcal-log v1\n#\r layout=single\n#\r\tnote=\r x\nt,b1x,b1y,b1z\n0,1,2,3\n",
                 "cr.csv");
    ASSERT_TRUE(ok.status.ok()) << ok.status.message;
    EXPECT_EQ(ok.log.geometry.layout, Layout::Single);
    ASSERT_TRUE(ok.log.meta("note"));
    EXPECT_EQ(*ok.log.meta("note"), "x");
    const LogReadResult again = parseLog(logHeaderText(ok.log) + "0,1,2,3\n", "again.csv");
    ASSERT_TRUE(again.status.ok()) << again.status.message;
    EXPECT_EQ(*again.log.meta("note"), "x");
}
