// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration file's site terms: site gradient with sds, temperature reference, span and
// per-sensor coefficients survive writing and reading; a file without them has none.
#include <gtest/gtest.h>

#include <cmath>

#include "tensorcal/calibration_file.h"
#include "tensorcal/simulation.h"
#include "tensorcal/site_gradient.h"

using namespace tensorcal;

TEST(CalibrationFileSite, SiteTermsRoundTrip) {
    SimulationOptions o = paperScenario();
    o.noise_nT = 0.1;
    o.gradient_nT_m << 40, -25, 18, -25, -10, 31, 18, 31, -30;
    o.log_attitude = true;
    o.temp_start_C = 15.0;
    o.temp_end_C = 35.0;
    o.temp_drift_nT_per_C = {
        Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {1.3, -2.1, 2.8}, {-1.7, 2.4, -1.1}};
    const SimulationResult sim = simulate(o);
    SiteFitOptions site;
    site.site_gradient = true;
    site.temperature = TemperatureModel::OffsetScale;
    SiteData data;
    ASSERT_TRUE(siteData(sim.log, "sim.csv", site, &data).ok());
    const CalibrationResult r = calibrateSite(data, CalibrationOptions{}, site);
    ASSERT_TRUE(r.status.ok()) << r.status.message;

    const std::string text = calibrationFileText(makeCalibrationFile(r, CalibrationProvenance{}));
    const CalibrationFileResult back = parseCalibrationFile(text, "cal.json");
    ASSERT_TRUE(back.status.ok()) << back.status.message;
    const CalibrationFile& f = back.file;
    ASSERT_TRUE(f.site_gradient && f.temperature);
    // JSON doubles are written shortest-round-trip: equal, not just close.
    EXPECT_EQ(f.site_gradient->G_lab_nT_m, r.site_gradient->G_lab_nT_m);
    EXPECT_EQ(f.site_gradient->sd_nT_m, r.site_gradient->sd_nT_m);
    EXPECT_TRUE(f.temperature->scale);
    EXPECT_EQ(f.temperature->ref_C, r.temperature->ref_C);
    EXPECT_EQ(f.temperature->span_C, 20.0);
    for (int s = 0; s < 4; ++s) {
        EXPECT_EQ(f.temperature->estimated[s], s >= 2) << s;
        if (s < 2) continue;
        EXPECT_EQ(f.temperature->Q_temp_nT_per_C[s], r.temperature->Q_temp_nT_per_C[s]);
        EXPECT_EQ(f.temperature->Q_temp_sd_nT_per_C[s], r.temperature->Q_temp_sd_nT_per_C[s]);
        EXPECT_EQ(f.temperature->P_temp_per_C[s], r.temperature->P_temp_per_C[s]);
    }
    // The reference sensors carry no coefficients: written as null.
    EXPECT_NE(text.find("\"Q_temp_nT_per_C\": null"), std::string::npos);
    // A plain calibration's file has no site keys at all (older readers see what they know).
    const CalibrationResult plain = calibrate(data.base, CalibrationOptions{});
    const std::string plain_text =
        calibrationFileText(makeCalibrationFile(plain, CalibrationProvenance{}));
    EXPECT_EQ(plain_text.find("site_gradient"), std::string::npos);
    EXPECT_EQ(plain_text.find("temp_ref_C"), std::string::npos);
    EXPECT_FALSE(parseCalibrationFile(plain_text, "p.json").file.temperature);
}
