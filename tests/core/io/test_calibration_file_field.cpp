// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration file's "field": the F a scalar fit used and its source read back exactly;
// a bad one is refused naming the key; a file without one (paper model, older files) has none.
#include <gtest/gtest.h>

#include <filesystem>

#include "tensorcal/calibration_file.h"

using namespace tensorcal;
namespace fs = std::filesystem;

namespace {

CalibrationResult scalarResult(FieldSource source, double F_nT) {
    CalibrationResult r;
    r.model = ModelKind::Scalar;
    r.objective = Objective::Scalar;
    r.pipeline_used = Pipeline::LM;
    r.correction = ArrayCorrection::identity(1);
    r.correction.sensors[0].P(0, 1) = 0.01;
    r.correction.sensors[0].Q_nT = {120.0, -40.0, 7.5};
    r.correction_sd = ArrayCorrection::identity(1);
    r.field = FieldUsed{source, F_nT};
    r.field_before = {900.0, 400.0, 10.0, 350.0, 800.0, 880.0};
    r.field_after = {2.0, 0.6, 0.0, 0.5, 1.2, 1.8};
    r.samples = 500;
    return r;
}

CalibrationProvenance singleProvenance() {
    CalibrationProvenance info;
    info.geometry = singleGeometry();
    info.software_version = "test";
    info.created_utc = "2026-12-16T22:00:00Z";
    return info;
}

std::string fileName(const char* what) {
    const fs::path d = fs::temp_directory_path() / "tensorcal-test-cal-field";
    fs::create_directories(d);
    return (d / what).string();
}

}  // namespace

TEST(CalibrationFileField, FieldAndSourceRoundTrip) {
    for (FieldSource s : {FieldSource::Given, FieldSource::Reference, FieldSource::Ellipsoid}) {
        const std::string path = fileName("round.json");
        ASSERT_TRUE(
            writeCalibrationFile(path, scalarResult(s, 44779.3125), singleProvenance()).ok());
        const CalibrationFileResult back = readCalibrationFile(path);
        ASSERT_TRUE(back.status.ok()) << back.status.message;
        ASSERT_TRUE(back.file.field.has_value());
        EXPECT_EQ(back.file.field->source, s);
        EXPECT_DOUBLE_EQ(back.file.field->F_nT, 44779.3125);
        EXPECT_DOUBLE_EQ(back.file.field_after.rms, 0.6);
    }
}

TEST(CalibrationFileField, WrittenAsSourceAndFInNanotesla) {
    const std::string text = calibrationFileText(
        makeCalibrationFile(scalarResult(FieldSource::Ellipsoid, 44779.3), singleProvenance()));
    EXPECT_NE(text.find("\"source\": \"ellipsoid\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"F_nT\": 44779.3"), std::string::npos) << text;
}

TEST(CalibrationFileField, NoFieldWithoutAScalarFit) {
    CalibrationResult r = scalarResult(FieldSource::Given, 50000.0);
    r.field.reset();
    const std::string text = calibrationFileText(makeCalibrationFile(r, singleProvenance()));
    EXPECT_EQ(text.find("\"field\""), std::string::npos);
    const CalibrationFileResult back = parseCalibrationFile(text, "none.json");
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    EXPECT_FALSE(back.file.field.has_value());
}

TEST(CalibrationFileField, BadFieldIsRefusedNamingTheKey) {
    const std::string good = calibrationFileText(
        makeCalibrationFile(scalarResult(FieldSource::Given, 50000.0), singleProvenance()));
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string t = good;
        const auto at = t.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return t.replace(at, from.size(), to);
    };
    const CalibrationFileResult source =
        parseCalibrationFile(replaced("\"source\": \"given\"", "\"source\": \"median\""), "a.json");
    EXPECT_EQ(source.status.code, StatusCode::BadInput);
    EXPECT_NE(source.status.message.find("a.json: field.source 'median'"), std::string::npos)
        << source.status.message;
    const CalibrationFileResult negative =
        parseCalibrationFile(replaced("\"F_nT\": 50000.0", "\"F_nT\": -1.0"), "b.json");
    EXPECT_EQ(negative.status.code, StatusCode::BadInput);
    EXPECT_NE(negative.status.message.find("field.F_nT must be positive"), std::string::npos)
        << negative.status.message;
}

TEST(CalibrationFileField, IgrfPlaceAndDateRoundTrip) {
    CalibrationResult r = scalarResult(FieldSource::Igrf, 49876.25);
    IgrfQuery q;
    q.lat_deg = 52.5163;
    q.lon_deg = -13.3238;
    q.alt_m = 40.5;
    q.year = 2026;
    q.month = 2;
    q.day = 28;
    r.field->igrf = q;
    const std::string path = fileName("igrf.json");
    ASSERT_TRUE(writeCalibrationFile(path, r, singleProvenance()).ok());
    const CalibrationFileResult back = readCalibrationFile(path);
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    ASSERT_TRUE(back.file.field.has_value());
    EXPECT_EQ(back.file.field->source, FieldSource::Igrf);
    EXPECT_DOUBLE_EQ(back.file.field->F_nT, 49876.25);
    ASSERT_TRUE(back.file.field->igrf.has_value());
    EXPECT_EQ(*back.file.field->igrf, q);
    const std::string text = calibrationFileText(makeCalibrationFile(r, singleProvenance()));
    EXPECT_NE(text.find("\"source\": \"igrf\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"date\": \"2026-02-28\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"model\": \"IGRF-14\""), std::string::npos) << text;
}

TEST(CalibrationFileField, BadIgrfPlaceIsRefusedNamingTheKey) {
    CalibrationResult r = scalarResult(FieldSource::Igrf, 49876.25);
    IgrfQuery q;
    q.lat_deg = 52.5;
    q.year = 2026;
    r.field->igrf = q;
    const std::string good = calibrationFileText(makeCalibrationFile(r, singleProvenance()));
    const auto refused = [&](const std::string& from, const std::string& to) {
        std::string t = good;
        const auto at = t.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) t.replace(at, from.size(), to);
        return parseCalibrationFile(t, "c.json").status;
    };
    Status s = refused("\"date\": \"2026-01-01\"", "\"date\": \"2026-02-30\"");
    EXPECT_EQ(s.code, StatusCode::BadInput);
    EXPECT_NE(s.message.find("c.json: field.igrf.date: date '2026-02-30' does not exist"),
              std::string::npos)
        << s.message;
    s = refused("\"lat_deg\": 52.5", "\"lat_deg\": 152.5");
    EXPECT_NE(s.message.find("field.igrf.lat_deg must be in -90..90"), std::string::npos)
        << s.message;
    s = refused("\"date\": \"2026-01-01\"", "\"date\": 2026");
    EXPECT_NE(s.message.find("field.igrf.date: must be a YYYY-MM-DD string"), std::string::npos)
        << s.message;
    // A source igrf without its place is refused: the file would not say where F came from.
    const auto at = good.find("\"igrf\": {");
    ASSERT_NE(at, std::string::npos);
    std::string t = good;
    t.replace(at, 6, "\"place\"");
    s = parseCalibrationFile(t, "d.json").status;
    EXPECT_NE(s.message.find("missing field field.igrf"), std::string::npos) << s.message;
}
