// SPDX-License-Identifier: GPL-3.0-or-later
// A calibrated fit above its noise floor (held-out above 1.5 times the floor) gets the fix its
// log allows; at the floor, with the floor unknown, or not calibrated, none.
#include <gtest/gtest.h>

#include <cmath>

#include "tensorcal/advice.h"

using namespace tensorcal;

namespace {
CalibrationResult heldOut(double held_out, double floor) {
    CalibrationResult r;
    r.outcome = CalibrationOutcome::Calibrated;
    ValidationSummary v;
    v.folds = 5;
    v.quantity = "C_T";
    v.quantity_unit = "nT/m";
    v.held_out_quantity_rms = held_out;
    v.noise_floor = floor;
    r.validation = v;
    return r;
}
std::string advice(const CalibrationResult& r, bool attitudes, bool temperatures) {
    const auto m = floorAdvice(r, attitudes, temperatures);
    return m ? renderEnglish(*m) : std::string("(none)");
}
}  // namespace

TEST(FloorAdvice, AboveOneAndAHalfTimesTheFloorOnly) {
    EXPECT_TRUE(aboveNoiseFloor(heldOut(1.6, 1.0)));
    EXPECT_FALSE(aboveNoiseFloor(heldOut(1.4, 1.0)));
    EXPECT_FALSE(aboveNoiseFloor(heldOut(9.0, std::nan(""))));  // floor unknown
    CalibrationResult worse = heldOut(9.0, 1.0);
    worse.outcome = CalibrationOutcome::NotConverged;
    EXPECT_FALSE(aboveNoiseFloor(worse));
    EXPECT_EQ(advice(worse, true, true), "(none)");
    EXPECT_FALSE(aboveNoiseFloor(CalibrationResult{}));
}

TEST(FloorAdvice, NamesTheFixTheLogAllows) {
    const CalibrationResult r = heldOut(4.0, 1.0);
    EXPECT_EQ(advice(r, true, false),
              "above the noise floor: the log has attitudes: estimate the site gradient");
    EXPECT_EQ(advice(r, false, true),
              "above the noise floor: the log has temperatures: add the temperature term");
    const std::string both = advice(r, true, true);
    EXPECT_NE(both.find("estimate the site gradient"), std::string::npos) << both;
    EXPECT_NE(both.find("add the temperature term"), std::string::npos) << both;
    EXPECT_NE(advice(r, false, false).find("neither attitudes nor temperatures"),
              std::string::npos);
    // No command-line flags in the words.
    EXPECT_EQ(both.find("--"), std::string::npos);
}

TEST(FloorAdvice, TermsAlreadyInTheFitAreNotAdvisedAgain) {
    CalibrationResult r = heldOut(4.0, 1.0);
    r.site_gradient = SiteGradient{};
    r.temperature = TemperatureTerms{};
    const std::string a = advice(r, true, true);
    EXPECT_EQ(a.find("estimate the site gradient"), std::string::npos) << a;
    EXPECT_NE(a.find("are in the fit"), std::string::npos) << a;
}
