// SPDX-License-Identifier: GPL-3.0-or-later
// The log reader's multi-thread path: the text split at line starts and parsed in chunks must
// give the one-thread result bit for bit, and name the right line for a bad row in any chunk.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "tensorcal/log_io.h"

using namespace tensorcal;

namespace {

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every field of every sample, segment names and extra cells equal, NaN bits included.
void expectSameResult(const LogReadResult& a, const LogReadResult& b, const std::string& what) {
    ASSERT_EQ(a.status.code, b.status.code) << what;
    ASSERT_EQ(a.status.message, b.status.message) << what;
    ASSERT_EQ(a.skipped_rows, b.skipped_rows) << what;
    ASSERT_EQ(a.first_skipped, b.first_skipped) << what;
    ASSERT_EQ(a.log.samples.size(), b.log.samples.size()) << what;
    for (std::size_t i = 0; i < a.log.samples.size(); ++i) {
        const Sample& x = a.log.samples[i];
        const Sample& y = b.log.samples[i];
        ASSERT_TRUE(sameBits(x.t_s, y.t_s)) << what << " row " << i;
        ASSERT_TRUE(sameBits(x.f_ref_nT, y.f_ref_nT)) << what << " row " << i;
        for (int s = 0; s < kMaxSensors; ++s)
            for (int c = 0; c < 3; ++c)
                ASSERT_TRUE(sameBits(x.b_nT[s](c), y.b_nT[s](c))) << what << " row " << i;
        ASSERT_EQ(x.step, y.step) << what << " row " << i;
        ASSERT_EQ(x.pass, y.pass) << what << " row " << i;
        ASSERT_EQ(x.segment, y.segment) << what << " row " << i;
        ASSERT_EQ(x.line, y.line) << what << " row " << i;
    }
    EXPECT_EQ(a.log.segment_names, b.log.segment_names) << what;
    EXPECT_EQ(a.log.extra_names, b.log.extra_names) << what;
    EXPECT_EQ(a.log.extra_values, b.log.extra_values) << what;
}

LogReadResult parseWith(const std::string& text, int threads, bool skip = false) {
    LogReadOptions o;
    o.threads = threads;
    o.skip_bad_rows = skip;
    return parseLog(text, "big.csv", o);
}

constexpr int kHeaderLines = 4;  // version, layout, site, header row

// `rows` rows of a two-pass log with every optional column; row r sits on line
// kHeaderLines + 1 + r. Segment names first appear late (so chunks see them in another
// order), and a third of the rows are CRLF-terminated.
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
        for (int s = 0; s < 4; ++s) {
            const bool measured = (s % 2 == 0) == pass_a;
            for (int c = 0; c < 3; ++c) {
                text += ',';
                if (measured) text += formatNumber(40000.0 + n(rng));
            }
        }
        text += ',';
        if (r % 5) text += formatNumber(50000.0 + n(rng));
        text += ',';
        text += std::to_string(r / 14);
        text += pass_a ? ",A," : ",B,";
        if (r > rows / 3) text += segments[(r * 7 / rows + r % 3) % 4];
        text += ',';
        if (r % 4 == 0) {
            text += 't';
            text += std::to_string(r % 97);
        }
        text += r % 3 == 0 ? "\r\n" : "\n";
    }
    return text;
}

// Line l (1-based) replaced by `replacement`.
std::string withLine(const std::string& text, int l, const std::string& replacement) {
    std::size_t begin = 0;
    for (int k = 1; k < l; ++k) begin = text.find('\n', begin) + 1;
    const std::size_t end = text.find('\n', begin);
    return text.substr(0, begin) + replacement + text.substr(end);
}

const std::string kBadRow = "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,A,x,oops,extra";

}  // namespace

TEST(LogThreads, ChunksGiveTheOneThreadResultBitForBit) {
    const std::string text = bigLog(20000);
    const LogReadResult one = parseWith(text, 1);
    ASSERT_TRUE(one.status.ok()) << one.status.message;
    ASSERT_EQ(one.log.samples.size(), 20000u);
    EXPECT_EQ(one.log.segment_names.size(), 4u);
    for (int threads : {2, 3, 4, 7})
        expectSameResult(one, parseWith(text, threads), std::to_string(threads) + " threads");
    expectSameResult(one, parseWith(text, 0), "auto");
}

TEST(LogThreads, BadRowInTheSecondHalfNamesItsLine) {
    const int rows = 20000;
    const std::string good = bigLog(rows);
    const int line = kHeaderLines + 1 + rows * 3 / 4;  // in the second of two chunks
    const std::string bad = withLine(good, line, kBadRow);
    const std::string expected = "big.csv:" + std::to_string(line) + ":" +
                                 std::to_string(kBadRow.rfind(',') + 2) +
                                 ": too many cells: expected 18, found 19";
    for (int threads : {1, 2, 3}) {
        const LogReadResult r = parseWith(bad, threads);
        EXPECT_EQ(r.status.code, StatusCode::BadInput) << threads;
        EXPECT_EQ(r.status.message, expected) << threads;
        EXPECT_TRUE(r.log.samples.empty());
    }
    // Skipped instead: the count, the first message and the rows kept agree as well.
    const LogReadResult one = parseWith(bad, 1, true);
    ASSERT_TRUE(one.status.ok()) << one.status.message;
    EXPECT_EQ(one.skipped_rows, 1);
    EXPECT_EQ(one.first_skipped, expected);
    EXPECT_EQ(one.log.samples.size(), std::size_t(rows - 1));
    for (int threads : {2, 3, 5}) expectSameResult(one, parseWith(bad, threads, true), "skip");
}

TEST(LogThreads, FirstBadRowWinsAcrossChunks) {
    const int rows = 20000;
    std::string bad = bigLog(rows);
    const int early = kHeaderLines + 1 + rows / 3, late = kHeaderLines + 1 + rows * 9 / 10;
    bad = withLine(bad, late, "1,2,3");
    std::string row = "2,abc";
    row.append(16, ',');
    bad = withLine(bad, early, row);
    const std::string first =
        "big.csv:" + std::to_string(early) + ":3: expected a number in column b1x, found 'abc'";
    for (int threads : {1, 2, 4}) {
        EXPECT_EQ(parseWith(bad, threads).status.message, first) << threads;
        const LogReadResult skip = parseWith(bad, threads, true);
        EXPECT_EQ(skip.skipped_rows, 2) << threads;
        EXPECT_EQ(skip.first_skipped, first) << threads;
    }
}

TEST(LogThreads, TruncatedLastRowAndEdgeSplits) {
    const std::string good = bigLog(300);
    // Cut inside the last row: only the last chunk sees an unterminated line.
    const std::string cut = good.substr(0, good.size() - 20);
    const LogReadResult one = parseWith(cut, 1);
    EXPECT_NE(one.status.message.find("truncated last row"), std::string::npos)
        << one.status.message;
    for (int threads : {2, 3, 64}) expectSameResult(one, parseWith(cut, threads), "cut");
    // More threads than lines, a header only, and one row without a newline.
    const std::string header = good.substr(0, good.find('\n', good.find("t,b1x")) + 1);
    for (const std::string& t : {header, header + "0,1,2,3,4,5,6,7,8,9,10,11,12,,,,,",
                                 header + "\n\n# comment\n0,1,2,3,4,5,6,7,8,9,10,11,12,,,,,\n\n"})
        for (int threads : {2, 64}) expectSameResult(parseWith(t, 1), parseWith(t, threads), t);
}

TEST(LogThreads, RandomlyDamagedLogsAgree) {
    // Differential check: bytes flipped, lines cut or doubled anywhere; every thread count
    // must agree with one thread on the status, the message and every sample.
    const std::string good = bigLog(400);
    std::mt19937 rng(5);
    const char junk[] = ",\n\r#x9.-e ";
    for (int k = 0; k < 300; ++k) {
        std::string t = good;
        const int edits = 1 + k % 4;
        for (int e = 0; e < edits; ++e) {
            const std::size_t at = std::uniform_int_distribution<std::size_t>(0, t.size() - 1)(rng);
            switch (rng() % 3) {
                case 0:
                    t[at] = junk[rng() % (sizeof junk - 1)];
                    break;
                case 1:
                    t.erase(at, 1 + rng() % 40);
                    break;
                default:
                    t.insert(at, t.substr(at, 1 + rng() % 300));
                    break;
            }
        }
        for (bool skip : {false, true}) {
            const LogReadResult one = parseWith(t, 1, skip);
            for (int threads : {2, 3})
                expectSameResult(one, parseWith(t, threads, skip),
                                 "case " + std::to_string(k) + (skip ? " skip" : ""));
        }
    }
}

TEST(LogThreads, MostlyBlankLinesAndLineNumbers) {
    // Rows placed where they stand (their lines counted first) and, when blank and comment
    // lines make a sample per line cost more than 3 times the text, appended per chunk and
    // copied: both give the one-thread samples, lines and messages.
    const std::string good = bigLog(300);
    std::string sparse;
    std::size_t at = 0;
    for (int line = 1; at < good.size(); ++line) {
        const std::size_t nl = good.find('\n', at);
        sparse += good.substr(at, nl + 1 - at);
        if (line > kHeaderLines) sparse += line % 2 ? std::string(40, '\n') : "#\n\n \n";
        at = nl + 1;
    }
    const LogReadResult one = parseWith(sparse, 1);
    ASSERT_TRUE(one.status.ok()) << one.status.message;
    ASSERT_EQ(one.log.samples.size(), 300u);
    EXPECT_EQ(one.log.samples[0].line, kHeaderLines + 1);
    EXPECT_EQ(one.log.samples[2].line, kHeaderLines + 1 + 41 + 4);
    for (const std::string& t : {good, sparse}) {
        const LogReadResult ref = parseWith(t, 1);
        for (int threads : {2, 3, 4}) expectSameResult(ref, parseWith(t, threads), "threads");
        // A bad row late in the text: the same message, with its line, in any chunk.
        const std::size_t late = t.rfind("\n", t.size() - 100 * (t.size() / 1000));
        std::string bad = t;
        bad.insert(late + 1, kBadRow + "\n");
        const LogReadResult bad_one = parseWith(bad, 1);
        ASSERT_FALSE(bad_one.status.ok());
        for (bool skip : {false, true})
            for (int threads : {2, 3})
                expectSameResult(parseWith(bad, 1, skip), parseWith(bad, threads, skip),
                                 skip ? "bad, skipped" : "bad");
    }
}
