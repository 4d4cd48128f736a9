// SPDX-License-Identifier: GPL-3.0-or-later
// Calibration file v1: what is written reads back exactly; bad files are refused clearly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;
namespace fs = std::filesystem;

namespace {

CalibrationResult paperResult() {
    CalibrationResult r;
    r.model = ModelKind::Paper;
    r.objective = Objective::CT;
    r.pipeline_used = Pipeline::DALM;
    r.pipeline_reason =
        makeMessage(MessageCode::CalReasonRequested, {MessageArg::str("pipeline", "da-lm")});
    r.verdict = {
        makeMessage(MessageCode::CalSensorNotDetermined,
                    {MessageArg::str("sensor", "3"), MessageArg::str("names", "P3[1][2]")}),
        makeMessage(MessageCode::CalRank,
                    {MessageArg::count("rank", 23), MessageArg::count("p", 24)})};
    r.correction = paperTable1Correction();
    r.correction_sd = ArrayCorrection::identity(4);
    for (auto& s : r.correction_sd.sensors) {
        s.P.setConstant(1.5e-7);
        s.Q_nT.setConstant(0.003);
    }
    r.correction_sd.sensors[0].P(1, 2) = std::nan("");  // not determined
    r.seed = 42;
    r.identifiable = false;
    r.warnings = {
        genericMessage("gradient not uniform"), genericMessage("\"quoted\" and unicode \xC2\xB5T"),
        makeMessage(MessageCode::CalNoTotalField, {MessageArg::fixed("F", 48123.25, "nT")}),
        makeMessage(MessageCode::CalDaAtBound,
                    {MessageArg::str("parameter", "c"), MessageArg::fixed("lower", -1.5),
                     MessageArg::fixed("upper", 2.0)}),
        makeMessage(MessageCode::PosDeadZone, {MessageArg::num("condition", std::nan(""))})};
    r.invariant_constant = 289.8;
    r.ct_before = {3295.0, 2500.5, 2400.25, 2450.0, 3100.0, 3200.0};
    r.ct_after = {0.15, 0.05, 0.04, 0.03, 0.1, 0.12};
    r.condition_number = 1.25e6;
    r.samples = 360;
    r.stages = {{"dragonfly", 300, 12040, 1.3e9, 3.49e8, 0.375, "population 40"},
                {"levenberg-marquardt", 127, 129, 3.49e8, 3.4e-19, 0.045, "CONVERGENCE: \"x\""}};
    return r;
}

fs::path tempDir() {
    fs::path d = fs::temp_directory_path() /
                 ("tensorcal-test-cal-" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(d);
    return d;
}

}  // namespace

TEST(CalibrationFile, RoundTripKeepsEveryValue) {
    const fs::path dir = tempDir();
    const std::string log_path = (dir / "run.csv").string();
    ASSERT_TRUE(writeFileAtomically(log_path, "abc").ok());
    CalibrationProvenance info;
    info.log_path = log_path;
    info.geometry = crossGeometry(0.2);
    info.created_utc = "2026-12-14T03:42:07Z";
    const std::string path = (dir / "cal.json").string();
    ASSERT_TRUE(writeCalibrationFile(path, paperResult(), info).ok());

    CalibrationFileResult r = readCalibrationFile(path);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const CalibrationFile& f = r.file;
    const ArrayCorrection truth = paperTable1Correction();
    ASSERT_EQ(f.correction.sensors.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(f.correction.sensors[i].P, truth.sensors[i].P) << i;  // bit-identical
        EXPECT_EQ(f.correction.sensors[i].Q_nT, truth.sensors[i].Q_nT) << i;
    }
    EXPECT_TRUE(std::isnan(f.correction_sd.sensors[0].P(1, 2)));
    EXPECT_EQ(f.correction_sd.sensors[0].P(0, 0), 1.5e-7);
    EXPECT_EQ(f.correction_sd.sensors[3].Q_nT(2), 0.003);
    // Hash of "abc" (FIPS 180-2), computed from the log path.
    EXPECT_EQ(f.log_sha256, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(f.log_path, log_path);
    EXPECT_EQ(f.created_utc, "2026-12-14T03:42:07Z");
    EXPECT_FALSE(f.software_version.empty());
    EXPECT_EQ(f.model, ModelKind::Paper);
    EXPECT_EQ(f.objective, Objective::CT);
    EXPECT_EQ(f.pipeline, Pipeline::DALM);
    EXPECT_EQ(f.seed, 42u);
    EXPECT_FALSE(f.identifiable);
    // Codes and arguments survive (NaN, which never equals itself, compared by its text).
    const std::vector<Message> want = paperResult().warnings;
    ASSERT_EQ(f.warnings.size(), want.size());
    for (std::size_t k = 0; k + 1 < want.size(); ++k) EXPECT_EQ(f.warnings[k], want[k]) << k;
    EXPECT_EQ(f.warnings.back().code, MessageCode::PosDeadZone);
    EXPECT_EQ(renderEnglish(f.warnings.back()), renderEnglish(want.back()));
    EXPECT_EQ(f.verdict, paperResult().verdict);
    EXPECT_EQ(f.pipeline_reason, paperResult().pipeline_reason);
    ASSERT_EQ(f.stages.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        const StageSummary &got = f.stages[k], want = paperResult().stages[k];
        EXPECT_EQ(got.stage, want.stage);
        EXPECT_EQ(got.iterations, want.iterations);
        EXPECT_EQ(got.evaluations, want.evaluations);
        EXPECT_EQ(got.initial_cost, want.initial_cost);
        EXPECT_EQ(got.final_cost, want.final_cost);
        EXPECT_EQ(got.seconds, want.seconds);
        EXPECT_EQ(got.message, want.message);
    }
    ASSERT_TRUE(f.invariant_constant.has_value());
    EXPECT_EQ(*f.invariant_constant, 289.8);
    EXPECT_EQ(f.ct_before.max, 3295.0);
    EXPECT_EQ(f.ct_after.p99, 0.12);
    EXPECT_EQ(f.condition_number, 1.25e6);
    EXPECT_EQ(f.samples, 360);
    EXPECT_EQ(f.geometry.layout, Layout::Cross);
    EXPECT_EQ(f.geometry.baseline_m, 0.2);
    fs::remove_all(dir);
}

TEST(CalibrationFile, TruthFileCarriesThePhysicalErrors) {
    // Errors chosen by hand: the file's decomposed values must give them back.
    SensorErrors e;
    e.scale = {1.01, 0.99, 1.002};
    e.nonorthogonality_deg = {0.3, -0.2, 0.1};
    e.misalignment_deg = {0.05, -0.1, 0.2};
    e.offset_nT = {120.0, -45.0, 10.0};
    ArrayCorrection truth = ArrayCorrection::identity(4);
    truth.sensors[2] = e.correction();
    CalibrationProvenance info;
    info.seed = 7;
    const std::string text = calibrationFileText(makeTruthCalibrationFile(truth, info));
    CalibrationFileResult r = parseCalibrationFile(text, "truth.json");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const PhysicalErrors& p = r.file.physical[2];
    EXPECT_NEAR((p.scale - e.scale).norm(), 0.0, 1e-12);
    EXPECT_NEAR((p.nonorthogonality_deg - e.nonorthogonality_deg).norm(), 0.0, 1e-9);
    EXPECT_NEAR((p.misalignment_deg - e.misalignment_deg).norm(), 0.0, 1e-9);
    EXPECT_NEAR((p.offset_nT - e.offset_nT).norm(), 0.0, 1e-9);
    EXPECT_EQ(r.file.seed, 7u);
    EXPECT_NE(text.find("\"offset_nT\""), std::string::npos);
    EXPECT_NE(text.find("\"nonorthogonality_deg\""), std::string::npos);
}

TEST(CalibrationFile, RefusesBadFilesClearly) {
    const std::string good = calibrationFileText(
        makeTruthCalibrationFile(ArrayCorrection::identity(4), CalibrationProvenance{}));
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        const auto at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return s.replace(at, from.size(), to);
    };
    struct Case {
        std::string text, message;
    };
    const Case cases[] = {
        {replaced("\"version\": 1", "\"version\": 2"),
         "c.json: calibration file version 2 is not supported"},
        {replaced("\"version\": 1", "\"version\": 1.3"), ""},  // minor versions are fine
        {replaced("tensorcal-calibration", "something-else"),
         "c.json: not a TensorCal calibration file"},
        {"{\"format\": \"tensorcal-calibration\",\n \"version\": }",
         "c.json:2:13: not valid JSON: syntax error while parsing value - unexpected '}'"},
        {"", "c.json:1:1: not valid JSON"},
        // Found by fuzz_calfile: an overflowing number threw out of the parser.
        {"{\"format\": \"tensorcal-calibration\", \"version\": 1e99999}", "c.json: not valid JSON"},
        {replaced("\"layout\": \"cross\"", "\"layout\": \"single\""),
         "c.json: sensors must be an array of 1 entries (layout single)"},
        {replaced("\"identifiable\": true", "\"identifiable\": \"yes\""),
         "c.json: identifiable must be true or false"},
        {replaced("\"id\": 2", "\"id\": 1"), "c.json: sensors[1].id 1 appears twice"},
        {replaced("\"stages\": []", "\"stages\": {}"), "c.json: stages must be an array"},
        {replaced("\"stages\": []", "\"stages\": [{\"stage\": \"linear\", \"iterations\": -1}]"),
         "c.json: stages[0].iterations must be a count"},
        {replaced("\"stages\": []",
                  "\"stages\": [{\"stage\": \"linear\", \"iterations\": 1, "
                  "\"evaluations\": 2, \"initial_cost\": 1}]"),
         "c.json: missing field stages[0].final_cost"},
        {replaced("\"stages\": [],", ""), ""},  // files written before the stage list
        {replaced("\"messages\": {", "\"messages\": 3, \"x\": {"),
         "c.json: messages must be an object"},
        {replaced("\"code\": \"cal_truth_verdict\"", "\"code\": 7"),
         "c.json: messages.verdict[0]: code must be a string"},
        {replaced("\"args\": []", "\"args\": [{\"name\": \"n\", \"kind\": \"integer\"}]"),
         "c.json: messages.verdict[0].args[0]: value must be an integer"},
        {replaced("\"args\": []", "\"args\": [{\"name\": \"n\", \"kind\": \"complex\"}]"),
         "c.json: messages.verdict[0].args[0]: kind must be number, integer, text, fixed or "
         "messages"},
    };
    for (const Case& c : cases) {
        CalibrationFileResult r = parseCalibrationFile(c.text, "c.json");
        if (c.message.empty()) {
            EXPECT_TRUE(r.status.ok()) << r.status.message;
            continue;
        }
        EXPECT_EQ(r.status.code, StatusCode::BadInput);
        EXPECT_EQ(r.status.message.rfind(c.message, 0), 0u) << r.status.message;
    }
    EXPECT_EQ(readCalibrationFile("/nonexistent/cal.json").status.code, StatusCode::IoError);
}

// The file keeps each message's code and arguments beside the English text; the text-only keys
// an older reader knows stay strings.
TEST(CalibrationFile, MessagesKeepCodeArgumentsAndText) {
    CalibrationProvenance info;
    info.created_utc = "2026-12-14T03:42:07Z";
    const std::string text = calibrationFileText(makeCalibrationFile(paperResult(), info));
    EXPECT_NE(text.find("\"verdict\": \"sensor 3: P3[1][2] not determined (rank 23 of 24)\""),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("\"pipeline_reason\": \"requested: da-lm\""), std::string::npos);
    EXPECT_NE(text.find("F = median |B| = 48123.250000 nT"), std::string::npos) << text;
    EXPECT_NE(text.find("\"code\": \"cal_no_total_field\""), std::string::npos);
    EXPECT_NE(
        text.find("\"text\": \"dragonfly result at the bound of c (box [-1.500000, 2.000000]"),
        std::string::npos)
        << text;
}

TEST(CalibrationFile, OlderFilesWithTextOnlyAndNewerCodesStillRead) {
    std::string text = calibrationFileText(
        makeTruthCalibrationFile(ArrayCorrection::identity(4), CalibrationProvenance{}));
    const auto at = text.find("  \"messages\"");
    ASSERT_NE(at, std::string::npos);
    const auto end = text.find("\n  \"stages\"", at);
    std::string old = text;
    old.erase(at, end + 1 - at);  // a file written before messages were data
    old.replace(old.find("\"warnings\": []"), 14, "\"warnings\": [\"gradient not uniform\"]");
    CalibrationFileResult r = parseCalibrationFile(old, "old.json");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_EQ(r.file.verdict.size(), 1u);
    EXPECT_EQ(r.file.verdict[0].code, MessageCode::Generic);
    EXPECT_EQ(joinEnglish(r.file.verdict),
              "simulation truth: the corrections that undo the simulated sensor errors");
    ASSERT_EQ(r.file.warnings.size(), 1u);
    EXPECT_EQ(renderEnglish(r.file.warnings[0]), "gradient not uniform");

    // A code this version does not know shows its stored English words.
    std::string newer = text;
    newer.replace(newer.find("\"code\": \"cal_truth_verdict\""), 27,
                  "\"code\": \"from_the_future\"");
    r = parseCalibrationFile(newer, "newer.json");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_EQ(r.file.verdict.size(), 1u);
    EXPECT_EQ(r.file.verdict[0].code, MessageCode::Generic);
    EXPECT_EQ(joinEnglish(r.file.verdict),
              "simulation truth: the corrections that undo the simulated sensor errors");
}

// "fit": {"balance": ...} survives the round trip; a file without it (written before
// --balance) reads as none, and an unknown value is refused by name.
TEST(CalibrationFile, BalanceRoundTrips) {
    CalibrationResult r = paperResult();
    r.balance = Balance::Cells;
    const std::string text = calibrationFileText(makeCalibrationFile(r, CalibrationProvenance{}));
    EXPECT_NE(text.find("\"balance\": \"cells\""), std::string::npos);
    CalibrationFileResult back = parseCalibrationFile(text, "c.json");
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    EXPECT_EQ(back.file.balance, Balance::Cells);
    std::string old = text;
    old.erase(old.find("\"balance\": \"cells\","), std::string("\"balance\": \"cells\",").size());
    back = parseCalibrationFile(old, "c.json");
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    EXPECT_EQ(back.file.balance, Balance::None);
    std::string bad = text;
    bad.replace(bad.find("\"cells\""), 7, "\"rows\"");
    back = parseCalibrationFile(bad, "c.json");
    EXPECT_EQ(back.status.code, StatusCode::BadInput);
    EXPECT_NE(back.status.message.find("unknown fit.balance 'rows'"), std::string::npos)
        << back.status.message;
}
