// SPDX-License-Identifier: GPL-3.0-or-later
// Every writer checks with the readers' own rules: what TensorCal writes reads back, and what
// a reader refuses is never written (calibration files, logs, Geosoft XYZ); CSV dialects.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "tensorcal/calibration_file.h"
#include "tensorcal/csv_import.h"
#include "tensorcal/log_io.h"
#include "tensorcal/xyz_export.h"

using namespace tensorcal;
namespace fs = std::filesystem;

namespace {

class HostileWriters : public ::testing::Test {
  protected:
    void SetUp() override {
        char tmpl[] = "/tmp/tensorcal-writers-XXXXXX";
        ASSERT_NE(::mkdtemp(tmpl), nullptr);
        dir_ = tmpl;
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return dir_ + "/" + name; }
    std::string dir_;
};

CalibrationFile identityFile() {
    ArrayCorrection c = ArrayCorrection::identity(4);
    return makeTruthCalibrationFile(c, CalibrationProvenance{});
}

Dataset oneRowLog(double b1x_nT) {
    Dataset log;
    log.geometry = crossGeometry(0.2);
    Sample s;
    s.t_s = 0.0;
    for (auto& b : s.b_nT) b = Eigen::Vector3d(1.0, 2.0, 3.0);
    s.b_nT[0].x() = b1x_nT;
    log.samples.push_back(s);
    return log;
}

}  // namespace

TEST_F(HostileWriters, AStageThatFailedBeforeItsFirstIterationReadsBack) {
    // Ceres counts -1 iterations when it fails at once; the reader takes counts only.
    CalibrationFile f = identityFile();
    StageSummary st;
    st.stage = "levenberg-marquardt";
    st.iterations = -1;
    f.stages.push_back(st);
    ASSERT_TRUE(writeCalibrationFile(path("c.json"), f).ok());
    const CalibrationFileResult back = readCalibrationFile(path("c.json"));
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    ASSERT_EQ(back.file.stages.size(), 1u);
    EXPECT_EQ(back.file.stages[0].iterations, 0);
}

TEST_F(HostileWriters, ACalibrationFileNoReaderTakesIsNotWritten) {
    CalibrationFile f = identityFile();
    f.geometry = crossGeometry(1e-320);  // a denormal baseline
    const Status s = writeCalibrationFile(path("c.json"), f);
    EXPECT_EQ(s.code, StatusCode::BadInput);
    EXPECT_NE(s.message.find("c.json: not written: no reader would take it back: "
                             "geometry.baseline_m must be within 0.001..1000 m"),
              std::string::npos)
        << s.message;
    EXPECT_FALSE(fs::exists(path("c.json")));
    // Absurd temperature coefficients: refused by the writer with the reader's words.
    f = identityFile();
    TemperatureTerms t;
    t.scale = true;
    t.ref_C = 25.0;
    t.estimated.assign(4, true);
    t.Q_temp_nT_per_C.assign(4, Eigen::Vector3d::Zero());
    t.Q_temp_sd_nT_per_C.assign(4, Eigen::Vector3d::Zero());
    t.P_temp_per_C.assign(4, Eigen::Matrix3d::Zero());
    t.P_temp_sd_per_C.assign(4, Eigen::Matrix3d::Zero());
    t.P_temp_per_C[1] = Eigen::Matrix3d::Identity();  // doubles the field every degree
    f.temperature = t;
    const Status temp = writeCalibrationFile(path("t.json"), f);
    EXPECT_NE(temp.message.find("sensors[1].P_temp_per_C has an entry of magnitude 1 per degC"),
              std::string::npos)
        << temp.message;
    EXPECT_FALSE(fs::exists(path("t.json")));
    // A real drift (20 ppm/degC, 0.5 nT/degC) passes both ways.
    t.P_temp_per_C[1] = 2e-5 * Eigen::Matrix3d::Identity();
    t.Q_temp_nT_per_C[2] = Eigen::Vector3d(0.5, -0.3, 0.1);
    f.temperature = t;
    ASSERT_TRUE(writeCalibrationFile(path("t.json"), f).ok());
    const CalibrationFileResult back = readCalibrationFile(path("t.json"));
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    EXPECT_EQ(back.file.temperature->Q_temp_nT_per_C[2], Eigen::Vector3d(0.5, -0.3, 0.1));
}

TEST(HostileLimits, TemperatureTermsHavePhysicalLimits) {
    TemperatureTerms t;
    t.ref_C = 20.0;
    t.estimated = {false, true};
    t.Q_temp_nT_per_C = {Eigen::Vector3d::Constant(1e9), Eigen::Vector3d(600, 800, 0)};
    t.P_temp_per_C.assign(2, Eigen::Matrix3d::Zero());
    EXPECT_TRUE(validateTemperatureTerms(t).ok());  // |(600, 800, 0)| = 1000; sensor 0 unused
    t.Q_temp_nT_per_C[1].z() = 1.0;
    EXPECT_NE(validateTemperatureTerms(t).message.find("sensors[1].Q_temp_nT_per_C has norm"),
              std::string::npos);
    t.identifiable = false;  // never applied: finite is enough
    EXPECT_TRUE(validateTemperatureTerms(t).ok());
    t.ref_C = 1200.0;
    EXPECT_NE(validateTemperatureTerms(t).message.find("temp_ref_C 1200 is outside"),
              std::string::npos);
}

TEST_F(HostileWriters, ALogNoReaderTakesIsNotWritten) {
    Dataset log = oneRowLog(1.0);
    log.geometry = crossGeometry(1e-320);
    const Status s = writeLog(path("l.csv"), log);
    EXPECT_NE(s.message.find("l.csv: not written: no reader would take it back: metadata "
                             "baseline_m='1e-320' is outside 0.001..1000 m"),
              std::string::npos)
        << s.message;
    EXPECT_FALSE(fs::exists(path("l.csv")));
    EXPECT_FALSE(baselineInRange(std::nan("")));
    EXPECT_TRUE(baselineInRange(kMinBaseline_m));
    EXPECT_TRUE(baselineInRange(kMaxBaseline_m));
    EXPECT_FALSE(baselineInRange(std::nextafter(kMaxBaseline_m, 2e3)));
}

TEST_F(HostileWriters, XyzRefusesWhatTheLogRefuses) {
    for (double v : {1.9e9, -1e301, -double(INFINITY)}) {
        const Dataset log = oneRowLog(v);
        const Status csv = writeLog(path("o.csv"), log);
        const XyzWriteResult xyz = writeGeosoftXyz(path("o.xyz"), log, {});
        EXPECT_FALSE(csv.ok()) << v;
        EXPECT_FALSE(xyz.status.ok()) << v;
        // One rule, one message: the XYZ's is the log's, after its own path.
        const std::string rule = csv.message.substr(csv.message.find("row 1"));
        EXPECT_NE(xyz.status.message.find("o.xyz: not written: " + rule), std::string::npos)
            << xyz.status.message;
        EXPECT_FALSE(fs::exists(path("o.xyz")));
    }
    EXPECT_TRUE(writeGeosoftXyz(path("o.xyz"), oneRowLog(1e9), {}).status.ok());
}

TEST(HostileImport, TimeUnitsComeFromTheColumnNameOrAreRefused) {
    const std::string ms = "stamp_ms,mx_uT,my_uT,mz_uT\n0,40,20,5\n10,40,20,5\n";
    CsvImportOptions o;
    o.time_column = "stamp_ms";
    CsvImportResult r = importCsvText(ms, "ms.csv", o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_DOUBLE_EQ(r.log.samples[1].t_s, 0.01);
    o.time_scale_s = 1.0;
    r = importCsvText(ms, "ms.csv", o);
    EXPECT_NE(r.status.message.find("contradicts the time column 'stamp_ms', which says ms"),
              std::string::npos)
        << r.status.message;
    CsvImportOptions rate;
    rate.rate_Hz = INFINITY;
    r = importCsvText("mx_uT,my_uT,mz_uT\n40,20,5\n", "r.csv", rate);
    EXPECT_NE(r.status.message.find("the sample rate must be finite and > 0 Hz"),
              std::string::npos);
}

TEST(HostileImport, ByteOrderMarkAndLoneCarriageReturns) {
    const CsvImportResult r =
        importCsvText("\xEF\xBB\xBFt,mx_uT,my_uT,mz_uT\r0,40,20,5\r0.1,40,20.2166,5\r", "cr.csv");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_EQ(r.log.samples.size(), 2u);
    EXPECT_EQ(r.log.samples[1].b_nT[0], Eigen::Vector3d(40000, 20216.6, 5000));
    EXPECT_EQ(r.log.samples[1].line, 3);
}
