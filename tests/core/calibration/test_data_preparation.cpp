// SPDX-License-Identifier: GPL-3.0-or-later
// Preparing data before calibrating: a time window and excluded ranges make a
// sample mask, the calibration sees only the kept samples, moving segments are found with a
// noise-derived threshold, outliers map back to their samples, and the calibration file
// records it all. Skipped rows name their lines, whatever the reader's thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "tensorcal/calibration.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/data_preparation.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;

namespace {

// 2000 random attitudes at 10 Hz (t = 0, 0.1, ... s), Table 1 errors, 0.1 nT noise.
SimulationResult table1Random() {
    SimulationOptions so = paperScenario();
    so.schedule = AttitudeSchedule::Random;
    so.orientations = 2000;
    so.noise_nT = 0.1;
    so.seed = 5;
    return simulate(so);
}

double offsetError(const CalibrationResult& r, const ArrayCorrection& truth) {
    double e = 0.0;
    for (int s = 2; s < 4; ++s)
        e = std::max(e,
                     (r.correction.sensors[s].Q_nT - truth.sensors[s].Q_nT).cwiseAbs().maxCoeff());
    return e;
}

// Holds of `hold` samples at 10 Hz with Gaussian noise, `moves` samples of turning between.
Dataset holdsAndMoves(int holds, int hold, int moves, double noise_nT, std::vector<char>* moving) {
    Dataset log;
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n(0.0, noise_nT);
    double t = 0.0;
    for (int h = 0; h < holds; ++h) {
        const double a = 0.7 * h, b = 0.7 * (h + 1);
        auto field = [](double angle) {
            return Eigen::Vector3d(50000.0 * std::cos(angle), 50000.0 * std::sin(angle), 8000.0);
        };
        auto add = [&](const Eigen::Vector3d& f, bool is_moving) {
            Sample s;
            s.t_s = t;
            t += 0.1;
            for (int i = 0; i < 4; ++i)
                s.b_nT[std::size_t(i)] = f + Eigen::Vector3d(n(rng), n(rng), n(rng));
            log.samples.push_back(s);
            moving->push_back(is_moving ? 1 : 0);
        };
        for (int k = 0; k < hold; ++k) add(field(a), false);
        if (h + 1 < holds)
            for (int k = 1; k <= moves; ++k) add(field(a + (b - a) * k / (moves + 1)), true);
    }
    return log;
}

}  // namespace

TEST(DataPreparation, TimeRangesParseAndRefuse) {
    TimeRange r;
    std::string why;
    ASSERT_TRUE(parseTimeRange("12.5:30", &r, &why)) << why;
    EXPECT_EQ(r, (TimeRange{12.5, 30.0}));
    ASSERT_TRUE(parseTimeRange("-1e-3:+4", &r, &why)) << why;
    EXPECT_EQ(r, (TimeRange{-1e-3, 4.0}));
    for (const char* bad : {"", "12", "a:3", "3:nan", "1:2:3", "5:4", "1:inf"}) {
        EXPECT_FALSE(parseTimeRange(bad, &r, &why)) << bad;
        EXPECT_NE(why.find('\''), std::string::npos) << why;
    }
}

TEST(DataPreparation, WindowAndExclusionsMaskTheSamplesAndKeepExtraCellsWithTheirRows) {
    Dataset log;
    log.extra_names = {"note"};
    log.extra_values = {{}};
    for (int i = 0; i < 100; ++i) {  // t = 0 .. 99 s
        Sample s;
        s.t_s = i;
        log.samples.push_back(s);
        log.extra_values[0].push_back("row" + std::to_string(i));
    }
    DataPreparation prep;
    prep.window = TimeRange{10.0, 89.0};                                   // 80 samples
    prep.exclusions.push_back({{20.0, 29.0}, ExclusionReason::Operator});  // 10 of them
    prep.exclusions.push_back({{25.0, 34.0}, ExclusionReason::Moving});    // 5 more (30..34)
    prep.exclusions.push_back({{95.0, 99.0}, ExclusionReason::Outlier});   // outside the window
    const PreparedLog p = prepareLog(log, prep);
    EXPECT_EQ(p.summary.samples_total, 100);
    EXPECT_EQ(p.summary.window_removed, 20);
    ASSERT_EQ(p.summary.exclusions.size(), 3u);
    EXPECT_EQ(p.summary.exclusions[0].samples, 10);
    EXPECT_EQ(p.summary.exclusions[1].samples, 5);
    EXPECT_EQ(p.summary.exclusions[2].samples, 0);
    EXPECT_EQ(p.summary.samples_kept, 65);
    ASSERT_EQ(p.log.samples.size(), 65u);
    ASSERT_EQ(p.log.extra_values[0].size(), 65u);
    for (std::size_t i = 0; i < p.log.samples.size(); ++i)
        EXPECT_EQ(p.log.extra_values[0][i], "row" + std::to_string(int(p.log.samples[i].t_s)));
    EXPECT_EQ(p.log.samples.front().t_s, 10.0);
    EXPECT_EQ(p.log.samples[10].t_s, 35.0);  // 10..19 kept, then 35
    EXPECT_EQ(sampleMask(log, prep), p.keep);
}

// Many overlapping ranges over unsorted times: the same mask and counts as the definition
// (each sample counted by the first range of the list that holds it), checked by brute force.
TEST(DataPreparation, ManyOverlappingRangesCountAsTheDefinitionSays) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1000.0), len(0.0, 30.0);
    Dataset log;
    for (int i = 0; i < 5000; ++i) {
        Sample s;
        s.t_s = i % 7 == 0 ? std::round(u(rng)) : u(rng);  // ties with range ends too
        log.samples.push_back(s);
    }
    log.samples[17].t_s = std::nan("");
    DataPreparation prep;
    for (int k = 0; k < 400; ++k) {
        const double t0 = std::round(u(rng));
        prep.exclusions.push_back({{t0, t0 + std::round(len(rng))}, ExclusionReason::Operator});
    }
    const PreparedLog p = prepareLog(log, prep);
    std::vector<std::int64_t> counts(prep.exclusions.size(), 0);
    std::vector<char> keep(log.samples.size(), 1);
    for (std::size_t i = 0; i < log.samples.size(); ++i)
        for (std::size_t k = 0; k < prep.exclusions.size(); ++k)
            if (prep.exclusions[k].range.contains(log.samples[i].t_s)) {
                keep[i] = 0;
                ++counts[k];
                break;
            }
    EXPECT_EQ(p.keep, keep);
    for (std::size_t k = 0; k < counts.size(); ++k)
        EXPECT_EQ(p.summary.exclusions[k].samples, counts[k]) << "range " << k;
    EXPECT_EQ(p.keep[17], 1);  // a NaN time is in no range
}

TEST(DataPreparation, MetadataRoundTripsAndRefusesMalformedText) {
    DataPreparation prep;
    prep.window = TimeRange{0.1, 1e5};
    prep.exclusions = {{{1.25, 2.5}, ExclusionReason::Operator},
                       {{3.0, 3.0}, ExclusionReason::Outlier},
                       {{-1.0, 0.3}, ExclusionReason::Moving}};
    Dataset log;
    setPreparationMetadata(log, prep);
    EXPECT_EQ(*log.meta(kExclusionsMetaKey), "1.25:2.5:operator;3:3:outlier;-1:0.3:moving");
    DataPreparation back;
    std::string why;
    ASSERT_TRUE(preparationFromMetadata(log, &back, &why)) << why;
    EXPECT_EQ(back, prep);
    // Cleared: empty values, which read as nothing.
    setPreparationMetadata(log, DataPreparation{});
    ASSERT_TRUE(preparationFromMetadata(log, &back, &why)) << why;
    EXPECT_TRUE(back.empty());
    log.setMeta(kExclusionsMetaKey, "1:2:operator;3:4:because");
    EXPECT_FALSE(preparationFromMetadata(log, &back, &why));
    EXPECT_NE(why.find("3:4:because"), std::string::npos) << why;
}

TEST(DataPreparation, MovingSegmentsAreTheTurnsBetweenHolds) {
    std::vector<char> truth;
    // 12 holds of 5 s at 10 Hz, 4 samples of turning between: 0.5 nT noise.
    const Dataset log = holdsAndMoves(12, 50, 4, 0.5, &truth);
    const MovingDetection m = detectMoving(log);
    // The turns' steps (9 % of the differences) bias the MAD up by ~12 %.
    EXPECT_NEAR(m.noise_nT, 0.5, 0.15);
    EXPECT_NEAR(m.still_nT, 10.0 * std::sqrt(3.0) * m.noise_nT, 1e-9);
    EXPECT_EQ(m.static_segments, 12);
    ASSERT_EQ(m.moving.size(), 11u);
    DataPreparation prep;
    prep.exclusions = m.moving;
    const std::vector<char> keep = sampleMask(log, prep);
    for (std::size_t i = 0; i < keep.size(); ++i)
        EXPECT_EQ(keep[i], truth[i] ? 0 : 1) << "sample " << i << " at " << log.samples[i].t_s;

    // Continuous turning (no hold): every difference is motion, the threshold is held to 1 %
    // of |B|, no still run is found, and nothing is called moving, so nothing is lost.
    std::vector<char> spin_truth;
    const Dataset spin = holdsAndMoves(30, 1, 9, 0.5, &spin_truth);
    const MovingDetection s = detectMoving(spin);
    EXPECT_NEAR(s.still_nT, 0.01 * std::hypot(50000.0, 8000.0), 1.0);
    EXPECT_EQ(s.static_segments, 0);
    EXPECT_TRUE(s.moving.empty());
}

TEST(DataPreparation, AnExcludedSpikeBurstNoLongerMovesTheOffsets) {
    const SimulationResult sim = table1Random();
    const ArrayCorrection truth = relativeTruth(sim.truth);
    CalibrationOptions ls;  // least squares: the burst moves it, the mask must remove it
    ls.loss = RobustLoss::None;
    ls.validation_folds = 0;
    const double clean = offsetError(calibrate(calibrationData(sim.log), ls), truth);

    Dataset spiked = sim.log;
    int burst = 0;
    for (Sample& s : spiked.samples)
        if (s.t_s > 49.95 && s.t_s < 60.05) {  // samples 500..600
            s.b_nT[2].x() += 3000.0;
            ++burst;
        }
    ASSERT_EQ(burst, 101);
    const CalibrationResult moved = calibrate(calibrationData(spiked), ls);
    EXPECT_GT(offsetError(moved, truth), 100.0 * clean) << "clean " << clean << " nT";

    DataPreparation prep;
    prep.exclusions.push_back({{49.95, 60.05}, ExclusionReason::Operator});
    const PreparedLog p = prepareLog(spiked, prep);
    const CalibrationResult r = calibrate(calibrationData(p.log), ls);
    EXPECT_EQ(r.samples, 2000 - 101);
    EXPECT_EQ(r.outcome, CalibrationOutcome::Calibrated);
    EXPECT_LT(offsetError(r, truth), 3.0 * clean) << "clean " << clean << " nT";
}

TEST(DataPreparation, OutliersMapBackToTheirSamplesAndCanBeExcluded) {
    const SimulationResult sim = table1Random();
    Dataset spiked = sim.log;
    std::vector<double> spike_t;
    for (std::size_t i = 17; i < spiked.samples.size(); i += 100) {  // 20 spikes
        spiked.samples[i].b_nT[i % 4](int(i % 3)) += 3000.0;
        spike_t.push_back(spiked.samples[i].t_s);
    }
    CalibrationOptions o;
    o.validation_folds = 0;
    const CalibrationResult r = calibrate(calibrationData(spiked), o);
    const std::vector<Exclusion> x = outlierExclusions(calibrationSampleTimes(spiked), r.outliers);
    ASSERT_EQ(x.size(), r.outliers.size());
    int hits = 0;
    for (const Exclusion& e : x) {
        EXPECT_EQ(e.reason, ExclusionReason::Outlier);
        EXPECT_EQ(e.range.t0_s, e.range.t1_s);
        for (double t : spike_t) hits += e.range.contains(t) ? 1 : 0;
    }
    EXPECT_GE(hits, 16);  // the "to within 20 %"
    DataPreparation prep;
    prep.exclusions = x;
    const PreparedLog p = prepareLog(spiked, prep);
    EXPECT_EQ(p.summary.samples_kept, 2000 - std::int64_t(x.size()));
    EXPECT_EQ(calibrate(calibrationData(p.log), o).samples, 2000 - int(x.size()));
}

TEST(DataPreparation, TheCalibrationFileRecordsWhatWasExcluded) {
    const SimulationResult sim = table1Random();
    DataPreparation prep;
    const double t400 = sim.log.samples[400].t_s;  // 40 s
    prep.window = TimeRange{4.95, 190.05};
    prep.exclusions = {{{19.95, 30.05}, ExclusionReason::Operator},
                       {{t400, t400}, ExclusionReason::Outlier}};
    PreparedLog p = prepareLog(sim.log, prep);
    p.summary.skipped_rows = 7;
    p.summary.skipped_lines = {12, 14, 15, 30, 31};
    p.summary.moving_threshold_nT = 3.5;
    CalibrationOptions o;
    o.validation_folds = 0;
    const CalibrationResult r = calibrate(calibrationData(p.log), o);
    CalibrationProvenance info;
    info.preparation = p.summary;
    const auto path = std::filesystem::temp_directory_path() / "tensorcal-prep-test.json";
    ASSERT_TRUE(writeCalibrationFile(path.string(), r, info).ok());
    const CalibrationFileResult back = readCalibrationFile(path.string());
    std::filesystem::remove(path);
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    ASSERT_TRUE(back.file.preparation);
    EXPECT_EQ(*back.file.preparation, p.summary);
    // 5..190 s at 10 Hz: 1851 samples; 20..30 s: 101; 40 s: 1.
    EXPECT_EQ(p.summary.samples_kept, 1851 - 101 - 1);
    EXPECT_EQ(back.file.samples, p.summary.samples_kept);
    const std::vector<Message> words = preparationMessages(p.summary);
    ASSERT_FALSE(words.empty());
    EXPECT_EQ(renderEnglish(words.front()), "calibrated on 1749 of 2000 samples");
    EXPECT_EQ(renderEnglish(words.back()),
              "7 unreadable rows were skipped (lines 12, 14, 15, 30, 31, ...)");
}

TEST(DataPreparation, SkippedRowsNameTheirLinesWithAnyThreadCount) {
    // Header on line 2; 4000 rows; bad rows at known lines spread over every chunk.
    std::string text = "# tensorcal-log v1\nt,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z\n";
    const std::vector<std::int64_t> bad = {7, 1500, 1501, 2999, 3900, 3950};
    for (std::int64_t line = 3; line < 4003; ++line) {
        const bool is_bad = std::find(bad.begin(), bad.end(), line) != bad.end();
        text += std::to_string(line) + (is_bad ? ",x" : ",1") + ",2,3,4,5,6,7,8,9,10,11,12\n";
    }
    for (int threads : {1, 4}) {
        LogReadOptions o;
        o.skip_bad_rows = true;
        o.threads = threads;
        const LogReadResult r = parseLog(text, "crafted.csv", o);
        ASSERT_TRUE(r.status.ok()) << r.status.message;
        EXPECT_EQ(r.skipped_rows, 6);
        EXPECT_EQ(r.log.samples.size(), 4000u - 6u);
        EXPECT_EQ(r.skipped_lines, (std::vector<std::int64_t>{7, 1500, 1501, 2999, 3900}))
            << threads << " threads";
        EXPECT_EQ(r.first_skipped.rfind("crafted.csv:7:", 0), 0u) << r.first_skipped;
    }
}
