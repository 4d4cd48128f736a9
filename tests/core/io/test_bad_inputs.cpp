// SPDX-License-Identifier: GPL-3.0-or-later
// The hostile-input corpus (tests/data/bad): every file gives exactly its expected message
// (or is accepted with the expected number of samples), never a crash.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"

using namespace tensorcal;

namespace {

const std::string kDir = std::string(TENSORCAL_TEST_DATA) + "/bad/";

struct Expectation {
    std::string file, message;
};

std::vector<Expectation> load(const std::string& list) {
    std::vector<Expectation> out;
    std::ifstream in(kDir + list);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto tab = line.find('\t');
        if (tab == std::string::npos) continue;
        out.push_back({line.substr(0, tab), line.substr(tab + 1)});
    }
    return out;
}

std::string withPath(std::string message, const std::string& path) {
    if (message.rfind("FILE", 0) == 0) message.replace(0, 4, path);
    return message;
}

}  // namespace

TEST(BadInputs, EveryLogGivesItsExpectedMessage) {
    const std::vector<Expectation> cases = load("expected.txt");
    ASSERT_GE(cases.size(), 20u);
    for (const Expectation& c : cases) {
        const std::string path = kDir + c.file;
        const LogReadResult r = readLog(path);
        if (c.message.rfind("OK ", 0) == 0) {
            EXPECT_TRUE(r.status.ok()) << c.file << ": " << r.status.message;
            EXPECT_EQ(std::to_string(r.log.samples.size()), c.message.substr(3)) << c.file;
            continue;
        }
        EXPECT_EQ(r.status.code, StatusCode::BadInput) << c.file;
        EXPECT_EQ(r.status.message, withPath(c.message, path)) << c.file;
        // With skip_bad_rows, row errors become a count; file-level errors stay errors.
        LogReadOptions skip;
        skip.skip_bad_rows = true;
        skip.allow_empty = true;
        const LogReadResult s = readLog(path, skip);
        if (c.message.find("no data rows") != std::string::npos) {  // allowed by allow_empty
            EXPECT_TRUE(s.status.ok() && s.log.samples.empty()) << c.file;
        } else if (s.status.ok()) {
            EXPECT_GE(s.skipped_rows, 1) << c.file;
            EXPECT_EQ(s.first_skipped, withPath(c.message, path)) << c.file;
        } else {
            EXPECT_EQ(s.status.message, r.status.message) << c.file;
        }
    }
}

TEST(BadInputs, EveryCalibrationFileGivesItsExpectedMessage) {
    const std::vector<Expectation> cases = load("expected_cal.txt");
    ASSERT_GE(cases.size(), 6u);
    for (const Expectation& c : cases) {
        const std::string path = kDir + c.file;
        const CalibrationFileResult r = readCalibrationFile(path);
        EXPECT_EQ(r.status.code, StatusCode::BadInput) << c.file;
        EXPECT_EQ(r.status.message.rfind(withPath(c.message, path), 0), 0u)
            << c.file << ": " << r.status.message;
    }
}
