// SPDX-License-Identifier: GPL-3.0-or-later
// parseLogRows: the rows handed over block by block must be parseLog's rows (every field, bit
// for bit, in order once the ranges are put end to end), with its status, messages and
// skipped rows; blocks stay small (memory O(block)); a sink can cancel.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "tensorcal/log_io.h"

using namespace tensorcal;

namespace {

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Keeps every block: per range its samples, with segment indices turned into names.
class Collect final : public LogRowSink {
  public:
    bool begin(const Dataset& header, std::span<const std::size_t> estimated_rows) override {
        ++begun;
        sensors = header.geometry.sensorCount();
        ranges.assign(estimated_rows.size(), {});
        names.assign(estimated_rows.size(), {});
        return begin_ok;
    }
    bool rows(const LogRowBlock& block) override {
        EXPECT_FALSE(block.samples.empty());
        largest = std::max(largest, block.samples.size());
        auto& r = ranges.at(static_cast<std::size_t>(block.range));
        auto& n = names.at(static_cast<std::size_t>(block.range));
        for (const Sample& s : block.samples) {
            r.push_back(s);
            n.push_back(s.segment < 0 ? std::string("-")
                                      : block.segment_names[static_cast<std::size_t>(s.segment)]);
        }
        return ++blocks != cancel_after;
    }
    bool needsLines() const override { return needs_lines; }
    std::vector<Sample> all() const {
        std::vector<Sample> out;
        for (const auto& r : ranges) out.insert(out.end(), r.begin(), r.end());
        return out;
    }
    std::vector<std::string> allNames() const {
        std::vector<std::string> out;
        for (const auto& n : names) out.insert(out.end(), n.begin(), n.end());
        return out;
    }

    bool begin_ok = true, needs_lines = true;
    int begun = 0, sensors = 0;
    std::size_t blocks = 0, largest = 0, cancel_after = 0;
    std::vector<std::vector<Sample>> ranges;
    std::vector<std::vector<std::string>> names;
};

LogReadOptions optionsFor(int threads, bool skip) {
    LogReadOptions o;
    o.threads = threads;
    o.skip_bad_rows = skip;
    return o;
}

// The sink's rows and the result against parseLog's (or readLog's) result.
void expectSame(const LogReadResult& ref, const LogReadResult& got, const Collect& sink,
                const std::string& what) {
    ASSERT_EQ(got.status.code, ref.status.code) << what;
    ASSERT_EQ(got.status.message, ref.status.message) << what;
    ASSERT_EQ(got.skipped_rows, ref.skipped_rows) << what;
    ASSERT_EQ(got.first_skipped, ref.first_skipped) << what;
    ASSERT_EQ(got.skipped_lines, ref.skipped_lines) << what;
    EXPECT_TRUE(got.log.samples.empty()) << what;
    if (!ref.status.ok()) return;  // rows already handed over are to be discarded
    EXPECT_EQ(got.log.metadata, ref.log.metadata) << what;
    EXPECT_EQ(got.log.has_pass, ref.log.has_pass) << what;
    const std::vector<Sample> rows = sink.all();
    const std::vector<std::string> names = sink.allNames();
    ASSERT_EQ(rows.size(), ref.log.samples.size()) << what;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Sample& x = rows[i];
        const Sample& y = ref.log.samples[i];
        ASSERT_TRUE(sameBits(x.t_s, y.t_s)) << what << " row " << i;
        ASSERT_TRUE(sameBits(x.f_ref_nT, y.f_ref_nT)) << what << " row " << i;
        for (int s = 0; s < kMaxSensors; ++s)
            for (int c = 0; c < 3; ++c)
                ASSERT_TRUE(sameBits(x.b_nT[s](c), y.b_nT[s](c))) << what << " row " << i;
        ASSERT_EQ(x.step, y.step) << what << " row " << i;
        ASSERT_EQ(x.pass, y.pass) << what << " row " << i;
        ASSERT_EQ(x.line, sink.needs_lines ? y.line : 0) << what << " row " << i;
        const std::string want =
            y.segment < 0 ? "-" : ref.log.segment_names[static_cast<std::size_t>(y.segment)];
        ASSERT_EQ(names[i], want) << what << " row " << i;
    }
}

// parseLogRows(text) against parseLog(text) with the same options.
void expectSameAsParseLog(const std::string& text, int threads, bool skip, const std::string& what,
                          bool lines = true) {
    const LogReadResult ref = parseLog(text, "big.csv", optionsFor(threads, skip));
    Collect sink;
    sink.needs_lines = lines;
    expectSame(ref, parseLogRows(text, "big.csv", optionsFor(threads, skip), sink), sink, what);
}

// readLogRows(file) against readLog(file): over 16 MiB, the file is read window by window.
void expectFileSameAsReadLog(const std::string& text, int threads, bool skip,
                             const std::string& what, bool lines = true) {
    // ctest runs each test as its own process, side by side: one file per test and process.
    const std::string path = testing::TempDir() + "/tensorcal_row_sink_" +
                             std::to_string(::getpid()) + "_" +
                             testing::UnitTest::GetInstance()->current_test_info()->name() + ".csv";
    {
        std::ofstream out(path, std::ios::binary);
        out << text;
    }
    const LogReadResult ref = readLog(path, optionsFor(threads, skip));
    Collect sink;
    sink.needs_lines = lines;
    expectSame(ref, readLogRows(path, optionsFor(threads, skip), sink), sink, what);
    std::remove(path.c_str());
}

// Two-pass rows with every optional column; segment names first appear late; CRLF in a third.
std::string bigLog(int rows) {
    std::string text =
        "# tensorcal-log v1\n# layout=cross\n# site=lab\n"
        "t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,f_ref,step,pass,segment,tag\n";
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n(0.0, 3000.0);
    const char* segments[] = {"background", "target", "zeta", "alpha"};
    for (int r = 0; r < rows; ++r) {
        const bool pass_a = (r / 7) % 2 == 0;
        text += formatNumber(r * 0.01);
        for (int s = 0; s < 4; ++s)
            for (int c = 0; c < 3; ++c) {
                text += ',';
                if ((s % 2 == 0) == pass_a) text += formatNumber(40000.0 + n(rng));
            }
        text += ',';
        if (r % 5) text += formatNumber(50000.0 + n(rng));
        text += ',' + std::to_string(r / 14) + (pass_a ? ",A," : ",B,");
        if (r > rows / 3) text += segments[(r * 7 / rows + r % 3) % 4];
        text += r % 4 == 0 ? ",t" + std::to_string(r % 97) : ",";
        text += r % 3 == 0 ? "\r\n" : "\n";
    }
    return text;
}

}  // namespace

TEST(LogRowSink, BlocksAreParseLogsRowsInAnyThreadCount) {
    const std::string text = bigLog(20000);
    for (int threads : {1, 2, 3, 0})
        expectSameAsParseLog(text, threads, false, std::to_string(threads) + " threads");
    // 20 000 rows in blocks of at most 2048 (256 today): memory per range O(block), not O(rows).
    Collect sink;
    ASSERT_TRUE(parseLogRows(text, "big.csv", optionsFor(2, false), sink).status.ok());
    EXPECT_EQ(sink.begun, 1);
    EXPECT_EQ(sink.ranges.size(), 2u);
    EXPECT_LE(sink.largest, 2048u);
    EXPECT_GE(sink.blocks, 20000u / 2048u);
}

TEST(LogRowSink, BadRowsGiveParseLogsMessagesAndSkips) {
    const std::string good = bigLog(20000);
    const std::string bad_row = "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,A,x,oops,extra";
    // Rows 5000 and 15000 (one in each half), replaced.
    std::string bad = good;
    for (int row : {15000, 5000}) {
        std::size_t at = 0;
        for (int k = 0; k < 4 + row; ++k) at = bad.find('\n', at) + 1;
        bad.replace(at, bad.find('\n', at) - at, bad_row);
    }
    for (int threads : {1, 2, 3})
        for (bool skip : {false, true})
            expectSameAsParseLog(bad, threads, skip, "bad " + std::to_string(threads));
    const LogReadResult skipped = parseLog(bad, "big.csv", optionsFor(2, true));
    EXPECT_EQ(skipped.skipped_rows, 2);
    // Damaged anywhere (bytes flipped, cut, doubled): parseLog's verdict every time.
    std::mt19937 rng(7);
    const std::string small = bigLog(400);
    for (int k = 0; k < 150; ++k) {
        std::string t = small;
        const std::size_t at = std::uniform_int_distribution<std::size_t>(0, t.size() - 1)(rng);
        if (k % 2)
            t.erase(at, 1 + rng() % 60);
        else
            t[at] = ",\n#x-e"[rng() % 5];
        for (bool skip : {false, true})
            expectSameAsParseLog(t, 1 + k % 3, skip, "damaged " + std::to_string(k));
    }
    // No rows, and a header only with allow_empty: parseLog's answers.
    const std::string header = good.substr(0, good.find('\n', good.find("t,b1x")) + 1);
    expectSameAsParseLog(header, 2, false, "header only");
    expectSameAsParseLog(header + "\n# c\n", 1, true, "comments only");
}

TEST(LogRowSink, SinkCancels) {
    const std::string text = bigLog(20000);
    Collect refuse;
    refuse.begin_ok = false;
    const LogReadResult r1 = parseLogRows(text, "big.csv", optionsFor(1, false), refuse);
    EXPECT_EQ(r1.status.code, StatusCode::Cancelled);
    EXPECT_EQ(refuse.blocks, 0u);
    Collect stop;
    stop.cancel_after = 2;
    const LogReadResult r2 = parseLogRows(text, "big.csv", optionsFor(1, false), stop);
    EXPECT_EQ(r2.status.code, StatusCode::Cancelled);
    EXPECT_EQ(r2.status.message, "big.csv: reading cancelled");
    EXPECT_EQ(stop.blocks, 2u);  // nothing handed over after the refusal
}

TEST(LogRowSink, LargeFilesReadInWindowsGiveReadLogsResult) {
    // ~20 MB: over the 16 MiB from which readLogRows reads window by window.
    const std::string good = bigLog(190000);
    ASSERT_GT(good.size(), std::size_t(17) << 20);
    for (int threads : {1, 3}) expectFileSameAsReadLog(good, threads, false, "good");
    // Bad rows early and late (in the first and the last range), failing or skipped.
    std::string bad = good;
    for (std::size_t at : {bad.size() - 5000, bad.size() / 3}) {
        at = bad.find('\n', at) + 1;
        bad.insert(at, "1,2,3\n");
    }
    for (int threads : {1, 2})
        for (bool skip : {false, true}) expectFileSameAsReadLog(bad, threads, skip, "bad rows");
    // A line over the 1 MiB limit in the middle of the second range, and a cut last row.
    std::string long_line = good;
    long_line.insert(long_line.find('\n', long_line.size() * 3 / 4) + 1,
                     std::string(std::size_t(3) << 19, '7') + "\n");
    expectFileSameAsReadLog(long_line, 2, true, "long line");
    expectFileSameAsReadLog(good.substr(0, good.size() - 30), 2, false, "cut last row");
    // The header 5 MB down, past the first bytes read: readLog's own path, the same answer.
    const std::size_t header = good.find("t,b1x");
    std::string low = good;
    low.insert(header, std::string(std::size_t(5) << 20, '\n'));
    expectFileSameAsReadLog(low, 2, false, "header far down");
}

// Device logs: t and the twelve components only, short decimals (the plain-row path), with
// CRLF rows, zeros, integers and a spaced cell among them (the general path).
std::string plainLog(int rows) {
    std::string text =
        "# tensorcal-log v1\n# layout=cross\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z\n";
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0.0, 30000.0);
    char buf[64];
    for (int r = 0; r < rows; ++r) {
        std::snprintf(buf, sizeof buf, "%.1f", r * 0.1);
        text += buf;
        for (int c = 0; c < 12; ++c) {
            if (r % 997 == 5 && c == 3)
                std::snprintf(buf, sizeof buf, ",0.0000");
            else if (r % 991 == 7 && c == 4)
                std::snprintf(buf, sizeof buf, ", %.4f", n(rng));
            else if (r % 983 == 9 && c == 5)
                std::snprintf(buf, sizeof buf, ",%d", static_cast<int>(n(rng)));
            else
                std::snprintf(buf, sizeof buf, ",%.4f", n(rng));
            text += buf;
        }
        text += r % 7 == 3 ? "\r\n" : "\n";
    }
    return text;
}

TEST(LogRowSink, SinkWithoutLinesGetsTheSameRowsAndMessages) {
    // Ranges after the first start without counting the lines before them: rows carry line
    // 0, yet every message and skipped line names the file's line, as readLog's do.
    const std::string good = plainLog(150000);
    ASSERT_GT(good.size(), std::size_t(17) << 20);
    std::string bad = good;
    for (std::size_t at : {bad.size() - 5000, bad.size() * 2 / 3, bad.size() / 3}) {
        at = bad.find('\n', at) + 1;
        bad.insert(at, "1,2,3\n");
    }
    for (int threads : {1, 2, 3}) {
        expectFileSameAsReadLog(good, threads, false, "good", false);
        expectSameAsParseLog(good, threads, false, "good in memory", false);
        for (bool skip : {false, true}) {
            expectFileSameAsReadLog(bad, threads, skip, "bad rows", false);
            expectSameAsParseLog(bad, threads, skip, "bad rows in memory", false);
        }
    }
    std::string long_line = good;
    long_line.insert(long_line.find('\n', long_line.size() * 3 / 4) + 1,
                     std::string(std::size_t(3) << 19, '7') + "\n");
    expectFileSameAsReadLog(long_line, 2, true, "long line", false);
    const std::string mixed = bigLog(190000);  // every optional column: the general path
    std::string mixed_bad = mixed;
    mixed_bad.insert(mixed_bad.find('\n', mixed_bad.size() * 3 / 4) + 1, "1,2,3\n");
    for (bool skip : {false, true}) expectFileSameAsReadLog(mixed_bad, 2, skip, "mixed", false);
    // The header read from the first 64 KiB, or, when 60 KiB of comments push the header row
    // past them, from the first 4 MiB: the same answer either way.
    std::string commented = good;
    std::string comments;
    while (comments.size() < (std::size_t(60) << 10))
        comments += "# a comment line of about a hundred bytes, repeated to push the header on\n";
    commented.insert(commented.find("t,b1x"), comments);
    for (bool lines : {false, true})
        expectFileSameAsReadLog(commented, 2, false, "commented", lines);
}
