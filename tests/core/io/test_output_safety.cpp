// SPDX-License-Identifier: GPL-3.0-or-later
// Output safety and reader limits: outputs never destroy inputs, devices or FIFOs;
// temporaries never outlive a writer; what TensorCal writes its own readers take back; the
// reader reads regular files and pipes once, within documented limits.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;
namespace fs = std::filesystem;

namespace {

class OutputSafety : public ::testing::Test {
  protected:
    void SetUp() override {
        char tmpl[] = "/tmp/tensorcal-safety-XXXXXX";
        ASSERT_NE(::mkdtemp(tmpl), nullptr);
        dir_ = tmpl;
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return dir_ + "/" + name; }
    static void write(const std::string& p, const std::string& text) {
        std::ofstream(p, std::ios::binary) << text;
    }
    static std::string read(const std::string& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }
    int temporaries() const {
        int n = 0;
        for (const auto& e : fs::directory_iterator(dir_))
            n += e.path().filename().string().find(".tmp-") != std::string::npos;
        return n;
    }
    std::string dir_;
};

const char* kLog =
    "# tensorcal-log v1\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z\n"
    "0,1,2,3,4,5,6,7,8,9,10,11,12\n0.1,1,2,3,4,5,6,7,8,9,10,11,12\n";

}  // namespace

TEST_F(OutputSafety, AnOutputThatIsAnInputIsRefusedWhateverItsName) {
    write(path("in.csv"), kLog);
    ASSERT_EQ(::link(path("in.csv").c_str(), path("hard.csv").c_str()), 0);
    ASSERT_EQ(::symlink(path("in.csv").c_str(), path("soft.csv").c_str()), 0);
    for (const std::string& out :
         {path("in.csv"), path("hard.csv"), path("soft.csv"), dir_ + "/./in.csv",
          dir_ + "/../" + fs::path(dir_).filename().string() + "/in.csv"}) {
        const Status s = checkOutputPaths({out}, {path("in.csv")});
        EXPECT_EQ(s.code, StatusCode::BadInput) << out;
        EXPECT_NE(s.message.find("is the same file as the input"), std::string::npos) << s.message;
    }
    EXPECT_TRUE(checkOutputPaths({path("new.csv")}, {path("in.csv")}).ok());
    write(path("other.csv"), kLog);  // same bytes, another file: fine
    EXPECT_TRUE(checkOutputPaths({path("other.csv")}, {path("in.csv")}).ok());
    // Two outputs naming one file, neither existing yet.
    const Status two = checkOutputPaths({path("s.csv"), dir_ + "/./s.csv"}, {});
    EXPECT_EQ(two.code, StatusCode::BadInput);
    EXPECT_NE(two.message.find("is the same file as the output"), std::string::npos);
    EXPECT_EQ(read(path("in.csv")), kLog);
}

TEST_F(OutputSafety, FifosAndFoldersAreNeverReplaced) {
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0644), 0);
    fs::create_directory(path("folder"));
    for (const std::string& target : {path("fifo"), path("folder")}) {
        EXPECT_EQ(checkOutputPaths({target}, {}).code, StatusCode::BadInput) << target;
        const Status s = writeFileAtomically(target, "data");
        EXPECT_EQ(s.code, StatusCode::BadInput) << target;
        EXPECT_NE(s.message.find("not a regular file"), std::string::npos) << s.message;
    }
    struct stat st {};
    ASSERT_EQ(::stat(path("fifo").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputSafety, StaleTemporariesGoLiveOnesStay) {
    const std::string out = path("cal.json");
    write(out + ".tmp-AbC123", "left by kill -9");  // unlocked: its writer is gone
    write(out + ".tmp-Live42", "being written");
    const int held = ::open((out + ".tmp-Live42").c_str(), O_RDONLY);
    ASSERT_GE(held, 0);
    ASSERT_EQ(::flock(held, LOCK_EX), 0);  // what a live writer holds
    write(out + ".tmp-toolong1", "another pattern");
    write(path("other.json.tmp-AbC123"), "another target's");
    ASSERT_TRUE(writeFileAtomically(out, "{}").ok());
    EXPECT_FALSE(fs::exists(out + ".tmp-AbC123"));
    EXPECT_TRUE(fs::exists(out + ".tmp-Live42"));
    EXPECT_TRUE(fs::exists(out + ".tmp-toolong1"));
    EXPECT_TRUE(fs::exists(path("other.json.tmp-AbC123")));
    EXPECT_EQ(read(out), "{}");
    ::close(held);
}

TEST_F(OutputSafety, AWriterLeavesNoNamedTemporaryWhileWritingOrAfterAFailure) {
    const int probe = ::open(dir_.c_str(), O_TMPFILE | O_WRONLY, 0644);
    if (probe < 0) GTEST_SKIP() << "no O_TMPFILE on this file system: named temporaries";
    ::close(probe);
    {
        AtomicFileWriter w(path("x.csv"));
        w.write("partial");
        EXPECT_EQ(temporaries(), 0);  // a kill -9 now leaves nothing behind
    }                                 // destroyed without commit
    EXPECT_FALSE(fs::exists(path("x.csv")));
    EXPECT_EQ(temporaries(), 0);
    AtomicFileWriter w(path("x.csv"));
    w.write("whole");
    ASSERT_TRUE(w.commit().ok());
    EXPECT_EQ(read(path("x.csv")), "whole");
    EXPECT_EQ(temporaries(), 0);
}

TEST_F(OutputSafety, WriteLogRefusesWhatTheReaderWouldRefuse) {
    LogReadResult r = parseLog(kLog, "mem");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    Dataset log = r.log;
    log.samples[1].b_nT[2](1) = 2e9;  // beyond kMaxLogValue
    Status s = writeLog(path("o.csv"), log);
    EXPECT_EQ(s.code, StatusCode::BadInput);
    EXPECT_NE(s.message.find("row 2 (t = 0.1 s): b3y = 2e+09 nT is beyond"), std::string::npos)
        << s.message;
    log = r.log;
    log.samples[0].b_nT[0](2) = std::nan("");  // partly measured
    s = writeLog(path("o.csv"), log);
    EXPECT_NE(s.message.find("b1z: the sensor is only partly measured"), std::string::npos)
        << s.message;
    log = r.log;
    log.samples[0].t_s = INFINITY;
    EXPECT_EQ(writeLog(path("o.csv"), log).code, StatusCode::BadInput);
    EXPECT_FALSE(fs::exists(path("o.csv")));
    EXPECT_EQ(temporaries(), 0);
    // The limit itself is writable and reads back.
    log = r.log;
    log.samples[0].b_nT[3](0) = -kMaxLogValue;
    ASSERT_TRUE(writeLog(path("o.csv"), log).ok());
    const LogReadResult back = readLog(path("o.csv"));
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    EXPECT_EQ(back.log.samples[0].b_nT[3](0), -kMaxLogValue);
}

TEST_F(OutputSafety, TheReaderHashesExactlyTheBytesItReadFromAFileOrAFifo) {
    write(path("in.csv"), kLog);
    LogReadOptions o;
    o.sha256 = true;
    const LogReadResult f = readLog(path("in.csv"), o);
    ASSERT_TRUE(f.status.ok()) << f.status.message;
    // sha256File reads the file on its own: an independent computation of the same bytes.
    EXPECT_EQ(f.sha256, sha256File(path("in.csv")));
    EXPECT_EQ(f.sha256, sha256(kLog));
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0644), 0);
    std::thread producer([&] { std::ofstream(path("fifo"), std::ios::binary) << kLog; });
    const LogReadResult p = readLog(path("fifo"), o);
    producer.join();
    ASSERT_TRUE(p.status.ok()) << p.status.message;
    EXPECT_EQ(p.log.samples.size(), 2u);
    EXPECT_EQ(p.sha256, sha256(kLog));
    EXPECT_EQ(sha256File(path("fifo")), "");  // never blocks on a FIFO
}

TEST_F(OutputSafety, DevicesAndOversizedFilesAreRefusedBeforeReading) {
    const LogReadResult z = readLog("/dev/zero");
    EXPECT_EQ(z.status.code, StatusCode::BadInput);
    EXPECT_EQ(z.status.message,
              "/dev/zero: not a regular file or a pipe (a folder or a device such as /dev/zero "
              "is not a log)");
    // A sparse file past the limit: refused from its size, nothing allocated.
    const std::string big = path("big.csv");
    write(big, "");
    fs::resize_file(big, kMaxLogBytes + 1);
    const LogReadResult b = readLog(big);
    EXPECT_EQ(b.status.code, StatusCode::BadInput);
    EXPECT_EQ(b.status.message, big + ": 2147483649 bytes or more; a log is at most 2 GiB");
    write(path("big.json"), "");
    fs::resize_file(path("big.json"), kMaxCalibrationFileBytes + 1);
    const CalibrationFileResult c = readCalibrationFile(path("big.json"));
    EXPECT_EQ(c.status.message,
              path("big.json") + ": 16777217 bytes; a calibration file is at most 16 MiB");
}

TEST(ReaderLimits, RepeatedMetadataKeysKeepTheirFirstPlaceAndLastValue) {
    const LogReadResult r = parseLog(
        "# tensorcal-log v1\n# a=1\n# b=2\n# a=3\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,"
        "b4z\n0,1,2,3,4,5,6,7,8,9,10,11,12\n",
        "mem");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_EQ(r.log.metadata.size(), 3u);
    EXPECT_EQ(r.log.metadata[1], (std::pair<std::string, std::string>("a", "3")));
    EXPECT_EQ(r.log.metadata[2], (std::pair<std::string, std::string>("b", "2")));
}

TEST(ReaderLimits, ALineOverTheLimitIsNamedByItsLineNumber) {
    std::string text(kLog);
    text += std::string(kMaxLineBytes + 1, '7') + "\n";
    const LogReadResult r = parseLog(text, "mem");
    EXPECT_EQ(r.status.message,
              "mem:5: line longer than 1048576 bytes (a log line is at most 1 MiB)");
    // At the limit exactly, the row is read (and found to be one bad cell).
    std::string at(kLog);
    at += std::string(kMaxLineBytes, '7') + "\n";
    EXPECT_EQ(parseLog(at, "mem").status.message.find("line longer"), std::string::npos);
}

TEST(ReaderLimits, ManySegmentNamesMergeInFirstAppearanceOrderOnAnyThreadCount) {
    std::string text =
        "# tensorcal-log v1\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z,segment\n";
    for (int k = 0; k < 200000; ++k)
        text +=
            std::to_string(k) + ",1,2,3,4,5,6,7,8,9,10,11,12,s" + std::to_string(k % 50000) + "\n";
    LogReadOptions one, four;
    one.threads = 1;
    four.threads = 4;
    const LogReadResult a = parseLog(text, "mem", one), b = parseLog(text, "mem", four);
    ASSERT_TRUE(a.status.ok() && b.status.ok());
    ASSERT_EQ(a.log.segment_names.size(), 50000u);
    EXPECT_EQ(a.log.segment_names, b.log.segment_names);
    EXPECT_EQ(a.log.segment_names[49999], "s49999");
    for (std::size_t k = 0; k < a.log.samples.size(); k += 997)
        EXPECT_EQ(b.log.segment_names[b.log.samples[k].segment], "s" + std::to_string(k % 50000));
}

TEST(CalibrationLimits, RealisticCorrectionsPassAndAbsurdOnesAreRefused) {
    // What the simulator draws (2 % scale, 1 degree, 500 nT) and the paper's Table 1 must pass.
    EXPECT_TRUE(validateCorrection(paperTable1Correction()).ok());
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
        SimulationOptions o = paperScenario();
        o.truth.clear();
        o.errors = randomErrors(4, RandomErrorRanges{}, seed);
        o.orientations = 3;
        const SimulationResult sim = simulate(o);
        EXPECT_TRUE(validateCorrection(sim.truth).ok()) << seed;
    }
    auto one = [](const Eigen::Matrix3d& P, const Eigen::Vector3d& Q) {
        ArrayCorrection c;
        c.sensors.resize(1);
        c.sensors[0].P = P;
        c.sensors[0].Q_nT = Q;
        return validateCorrection(c);
    };
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    EXPECT_TRUE(one(Eigen::Matrix3d::Identity() * std::cbrt(1.99), zero).ok());
    EXPECT_FALSE(one(Eigen::Matrix3d::Identity() * std::cbrt(2.01), zero).ok());
    EXPECT_FALSE(one(Eigen::Matrix3d::Identity() * std::cbrt(0.49), zero).ok());
    // det 1, condition 9.9 then 10.1 (diag(s, 1/sqrt(s), 1/sqrt(s)) has condition s^1.5).
    const double s_in = std::pow(9.9, 2.0 / 3.0), s_out = std::pow(10.1, 2.0 / 3.0);
    EXPECT_TRUE(one(Eigen::Vector3d(s_in, 1 / std::sqrt(s_in), 1 / std::sqrt(s_in))
                        .asDiagonal()
                        .toDenseMatrix(),
                    zero)
                    .ok());
    const Status cond = one(Eigen::Vector3d(s_out, 1 / std::sqrt(s_out), 1 / std::sqrt(s_out))
                                .asDiagonal()
                                .toDenseMatrix(),
                            zero);
    EXPECT_NE(cond.message.find("sensors[0].P has condition number 10.1"), std::string::npos)
        << cond.message;
    EXPECT_TRUE(one(Eigen::Matrix3d::Identity(), Eigen::Vector3d(6e5, 8e5, 0) * 0.999999).ok());
    EXPECT_FALSE(one(Eigen::Matrix3d::Identity(), Eigen::Vector3d(6e5, 8e5, 1)).ok());
}

TEST(CalibrationLimits, ANotIdentifiableFitNeedsOnlyBoundedEntries) {
    // A rank-deficient fit (turns about z only) leaves P's undetermined directions anywhere,
    // det P negative, singular or an entry of 137 included; the file is written marked not
    // identifiable, and read back: the writer and the reader apply the same rules.
    ArrayCorrection c;
    c.sensors.resize(4);
    c.sensors[2].P << 1, 0.3, 0, 0, -0.07, 0, 0, 2, 1;
    c.sensors[1].P << 1, 0, 0, 0, 1, 0, 0, 0, 0;  // singular
    c.sensors[3].P(1, 1) = 137;
    EXPECT_FALSE(validateCorrection(c, true).ok());
    EXPECT_TRUE(validateCorrection(c, false).ok());
    CalibrationFile f = makeTruthCalibrationFile(c, CalibrationProvenance{});
    f.identifiable = false;
    const CalibrationFileResult back = parseCalibrationFile(calibrationFileText(f), "mem");
    EXPECT_TRUE(back.status.ok()) << back.status.message;
    EXPECT_EQ(back.file.correction.sensors[3].P(1, 1), 137.0);
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("undetermined-" + std::to_string(getpid()) + ".json"))
                                 .string();
    EXPECT_TRUE(writeCalibrationFile(path, f).ok());
    EXPECT_TRUE(readCalibrationFile(path).status.ok());
    std::filesystem::remove(path);
    // The same file marked identifiable is refused by both, with the same words.
    f.identifiable = true;
    const Status written = writeCalibrationFile(path, f);
    EXPECT_FALSE(std::filesystem::exists(path));
    const CalibrationFileResult read = parseCalibrationFile(calibrationFileText(f), "mem");
    EXPECT_NE(written.message.find("sensors[1].P is singular"), std::string::npos)
        << written.message;
    EXPECT_NE(read.status.message.find("sensors[1].P is singular"), std::string::npos)
        << read.status.message;
    // Entries beyond 1e100 are refused either way: 1e9 nT readings must stay finite.
    c.sensors[2].P(1, 1) = -1.01e100;
    EXPECT_NE(validateCorrection(c, false).message.find("sensors[2].P has an entry of magnitude"),
              std::string::npos);
    for (int corner = 0; corner < 8; ++corner) {  // at the bound, the extreme reading is finite
        SensorCorrection edge;
        edge.P.setConstant(kMaxUndeterminedEntry);
        edge.Q_nT.setConstant(kMaxUndeterminedEntry / 2);
        const Eigen::Vector3d b((corner & 1 ? 1 : -1) * kMaxLogValue,
                                (corner & 2 ? 1 : -1) * kMaxLogValue,
                                (corner & 4 ? 1 : -1) * kMaxLogValue);
        EXPECT_TRUE(edge.apply(b).allFinite());
    }
}

TEST_F(OutputSafety, ANonUtf8LogPathIsKeptByteForByte) {
    CalibrationProvenance info;
    info.log_path = "run-\xff\xfe-\xc3.csv";  // invalid UTF-8 (a lone lead byte at the end too)
    info.log_sha256 = "00";
    ArrayCorrection truth;
    truth.sensors.resize(4);
    CalibrationFile f = makeTruthCalibrationFile(truth, info);
    f.warnings.push_back(
        genericMessage("column \xff has text"));  // any other text: written, never thrown
    std::string text;
    ASSERT_NO_THROW(text = calibrationFileText(f));
    EXPECT_NE(text.find("\"path_bytes\": \"72756e2dfffe2dc32e637376\""), std::string::npos);
    const CalibrationFileResult back = parseCalibrationFile(text, "mem");
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    EXPECT_EQ(back.file.log_path, info.log_path);
    ASSERT_TRUE(writeCalibrationFile(path("c.json"), f).ok());
    const CalibrationFileResult disk = readCalibrationFile(path("c.json"));
    ASSERT_TRUE(disk.status.ok()) << disk.status.message;
    EXPECT_EQ(disk.file.log_path, info.log_path);
    EXPECT_EQ(disk.sha256, sha256File(path("c.json")));
}

TEST_F(OutputSafety, ACalibrationTheReaderWouldRefuseIsNotWritten) {
    ArrayCorrection bad;
    bad.sensors.resize(4);
    bad.sensors[2].P *= 1e5;
    const Status s = writeCalibrationFile(path("c.json"),
                                          makeTruthCalibrationFile(bad, CalibrationProvenance{}));
    EXPECT_EQ(s.code, StatusCode::BadInput);
    EXPECT_NE(s.message.find("not written: sensors[2].P has an entry of magnitude 100000"),
              std::string::npos)
        << s.message;
    EXPECT_FALSE(fs::exists(path("c.json")));
}

TEST(CalibrationLimits, WarningsUpToTheLimitAreRead) {
    ArrayCorrection truth;
    truth.sensors.resize(4);
    CalibrationFile f = makeTruthCalibrationFile(truth, CalibrationProvenance{});
    f.warnings.assign(kMaxCalibrationWarnings, genericMessage("w"));
    EXPECT_TRUE(parseCalibrationFile(calibrationFileText(f), "mem").status.ok());
    f.warnings.push_back(genericMessage("one more"));
    EXPECT_EQ(parseCalibrationFile(calibrationFileText(f), "mem").status.message,
              "mem: 1001 warnings; at most 1000 are read");
}
