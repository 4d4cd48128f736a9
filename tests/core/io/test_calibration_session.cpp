// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration file's "session": the log's session metadata (who, where, with what, when)
// goes into the file and comes back; older files have none; bad values are named.
#include <gtest/gtest.h>

#include "tensorcal/calibration_file.h"
#include "tensorcal/dataset.h"

using namespace tensorcal;

namespace {
Dataset loggedSession() {
    Dataset log;
    log.setMeta("operator", "A. Li");
    log.setMeta("site", "Hut 3, field station");
    log.setMeta("instrument", "TC-7");
    log.setMeta("array_serials", "S1 1042, S2 1043, S3 1044, S4 1045");
    log.setMeta("notes", "table levelled; heater off");
    log.setMeta("acquisition_start_utc", "2026-12-24T09:00:00Z");
    log.setMeta("acquisition_end_utc", "2026-12-24T09:12:30Z");
    log.setMeta("software_version", "9.8.7");
    log.setMeta("port", "/dev/ttyUSB0");  // not a session key
    return log;
}
}  // namespace

TEST(CalibrationSession, TheLogsSessionMetadataIsReadByKey) {
    const SessionInfo s = sessionInfoOf(loggedSession());
    EXPECT_EQ(s.operator_name, "A. Li");
    EXPECT_EQ(s.site, "Hut 3, field station");
    EXPECT_EQ(s.instrument, "TC-7");
    EXPECT_EQ(s.array_serials, "S1 1042, S2 1043, S3 1044, S4 1045");
    EXPECT_EQ(s.notes, "table levelled; heater off");
    EXPECT_EQ(s.acquisition_start_utc, "2026-12-24T09:00:00Z");
    EXPECT_EQ(s.acquisition_end_utc, "2026-12-24T09:12:30Z");
    EXPECT_EQ(s.software_version, "9.8.7");
    EXPECT_TRUE(sessionInfoOf(Dataset{}).empty());
}

TEST(CalibrationSession, WrittenAndReadBack) {
    CalibrationProvenance info;
    info.session = sessionInfoOf(loggedSession());
    const std::string text =
        calibrationFileText(makeTruthCalibrationFile(ArrayCorrection::identity(4), info));
    EXPECT_NE(text.find("\"session\""), std::string::npos);
    EXPECT_NE(text.find("\"operator\": \"A. Li\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"acquisition_start_utc\": \"2026-12-24T09:00:00Z\""), std::string::npos);
    EXPECT_EQ(text.find("ttyUSB0"), std::string::npos);
    const CalibrationFileResult r = parseCalibrationFile(text, "c.json");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.file.session, info.session);
}

TEST(CalibrationSession, AFileWithoutOneHasAnEmptySession) {
    const std::string text = calibrationFileText(
        makeTruthCalibrationFile(ArrayCorrection::identity(4), CalibrationProvenance{}));
    EXPECT_EQ(text.find("\"session\""), std::string::npos);
    const CalibrationFileResult r = parseCalibrationFile(text, "c.json");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_TRUE(r.file.session.empty());
}

TEST(CalibrationSession, BadValuesAreNamed) {
    CalibrationProvenance info;
    info.session.notes = "x";
    std::string text =
        calibrationFileText(makeTruthCalibrationFile(ArrayCorrection::identity(4), info));
    const std::string good = "\"notes\": \"x\"";
    const auto at = text.find(good);
    ASSERT_NE(at, std::string::npos) << text;
    text.replace(at, good.size(), "\"notes\": 12");
    const CalibrationFileResult r = parseCalibrationFile(text, "c.json");
    EXPECT_FALSE(r.status.ok());
    EXPECT_NE(r.status.message.find("session.notes must be text"), std::string::npos)
        << r.status.message;
}
