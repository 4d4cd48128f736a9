// SPDX-License-Identifier: GPL-3.0-or-later
// Site gradient and temperature terms estimated with the sensors, against simulator truth
// (paper schedule and Table 1 errors, 0.1 nT noise): the accuracy the fit must reach, and the
// bias of the plain uniform-field calibration they remove.
#include <gtest/gtest.h>

#include <cmath>

#include "tensorcal/calibration.h"
#include "tensorcal/procedure.h"
#include "tensorcal/simulation.h"
#include "tensorcal/site_gradient.h"

using namespace tensorcal;

namespace {

// A generic symmetric traceless gradient with |G| (Frobenius) = norm_nT_m.
Eigen::Matrix3d siteGradient(double norm_nT_m) {
    Eigen::Matrix3d G;
    G << 40, -25, 18, -25, -10, 31, 18, 31, -30;
    return G * (norm_nT_m / G.norm());
}

double maxOffsetError(const CalibrationResult& r, const ArrayCorrection& truth) {
    double e = 0.0;
    for (int s = 2; s < 4; ++s)
        e = std::max(e,
                     (r.correction.sensors[s].Q_nT - truth.sensors[s].Q_nT).cwiseAbs().maxCoeff());
    return e;
}

CalibrationResult fitSite(const SimulationResult& sim, SiteFitOptions site) {
    SiteData data;
    const Status st = siteData(sim.log, "sim.csv", site, &data);
    EXPECT_TRUE(st.ok()) << st.message;
    return calibrateSite(data, CalibrationOptions{}, site);
}

SimulationOptions gradientScenario(double norm_nT_m) {
    SimulationOptions o = paperScenario();
    o.noise_nT = 0.1;
    o.seed = 3;
    o.gradient_nT_m = siteGradient(norm_nT_m);
    o.log_attitude = true;
    return o;
}

}  // namespace

TEST(SiteGradient, ExactAttitudesRecoverOffsetsAndGradient) {
    const SimulationResult sim = simulate(gradientScenario(100.0));
    // The plain uniform-field calibration is biased by the site gradient (the issue: 7.7 nT).
    const CalibrationResult plain = calibrate(calibrationData(sim.log), CalibrationOptions{});
    EXPECT_GT(maxOffsetError(plain, sim.truth), 3.0);

    SiteFitOptions site;
    site.site_gradient = true;
    const CalibrationResult r = fitSite(sim, site);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_TRUE(r.site_gradient);
    EXPECT_LT(maxOffsetError(r, sim.truth), 0.1);
    const Eigen::Matrix3d dG = r.site_gradient->G_lab_nT_m - sim.site_gradient_nT_m;
    EXPECT_LT(dG.cwiseAbs().maxCoeff(), 0.5) << r.site_gradient->G_lab_nT_m;
    EXPECT_NEAR(r.site_gradient->ct_nT_m, 100.0, 0.5);
    // The sds are honest: every G entry within 4 sd, and sds neither zero nor huge.
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            const double sd = r.site_gradient->sd_nT_m(a, b);
            EXPECT_GT(sd, 1e-4);
            EXPECT_LT(sd, 0.5);
            EXPECT_LT(std::fabs(dG(a, b)), 4.0 * sd + 1e-9) << a << b;
        }
    // C_T after: the measured tensor minus the modelled gradient is at the noise floor
    // (0.1 nT per component on a 0.2 m baseline: ~1-2 nT/m), the raw one is not.
    EXPECT_LT(r.ct_after.rms, 3.0);
    EXPECT_GT(plain.ct_after.rms, 10.0);
    // Closed form, its Gauss-Newton polish, then the default robust (Huber) refit.
    ASSERT_EQ(r.stages.size(), 3u);
    EXPECT_LE(r.stages[1].final_cost, r.stages[1].initial_cost * (1.0 + 1e-12));
    EXPECT_EQ(r.stages[2].stage, "robust-refit");
    EXPECT_TRUE(r.stages[2].converged);
    EXPECT_EQ(r.loss, RobustLoss::Huber);
    // Why it ran: the site pipeline's own message, naming where the attitudes came from.
    ASSERT_TRUE(r.pipeline_reason);
    EXPECT_EQ(r.pipeline_reason->code, MessageCode::SiteReasonGradient);
    EXPECT_NE(englishPipelineReason(r).find("site gradient G_lab (attitudes: columns)"),
              std::string::npos)
        << englishPipelineReason(r);
}

TEST(SiteGradient, TwoDegreesOfAttitudeError) {
    SimulationOptions o = gradientScenario(100.0);
    o.attitude_error_deg = 2.0;
    const SimulationResult sim = simulate(o);
    SiteFitOptions site;
    site.site_gradient = true;
    const CalibrationResult r = fitSite(sim, site);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_LT(maxOffsetError(r, sim.truth), 0.2);
    EXPECT_LT((r.site_gradient->G_lab_nT_m - sim.site_gradient_nT_m).cwiseAbs().maxCoeff(), 1.0);
}

TEST(SiteGradient, NominalPlanAttitudesWithPlacementError) {
    SimulationOptions o = gradientScenario(100.0);
    o.log_attitude = false;  // a guided session's log: step only
    o.attitudes.clear();
    for (const TurntableStep& s : turntablePlan().steps) o.attitudes.push_back(stepAttitude(s));
    o.samples_per_orientation = 5;
    o.attitude_error_deg = 1.0;
    const SimulationResult sim = simulate(o);
    ASSERT_FALSE(sim.log.has_attitude);
    SiteFitOptions site;
    site.site_gradient = true;
    site.attitude = AttitudeSource::Plan;
    const CalibrationResult r = fitSite(sim, site);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_LT(maxOffsetError(r, sim.truth), 0.3);
}

TEST(SiteGradient, WithoutAttitudesSaysWhatIsMissing) {
    SimulationOptions o = gradientScenario(100.0);
    o.log_attitude = false;
    const SimulationResult sim = simulate(o);
    SiteFitOptions site;
    site.site_gradient = true;
    SiteData data;
    const Status st = siteData(sim.log, "run.csv", site, &data);
    EXPECT_EQ(st.code, StatusCode::BadInput);
    EXPECT_NE(st.message.find("run.csv: the site gradient needs the array's attitude"),
              std::string::npos)
        << st.message;
    EXPECT_NE(st.message.find("qw,qx,qy,qz"), std::string::npos);
    // A row without its attitude is named.
    Dataset log = simulate(gradientScenario(100.0)).log;
    log.samples[7].q = {kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
    const Status row = siteData(log, "run.csv", site, &data);
    EXPECT_EQ(row.code, StatusCode::BadInput);
    EXPECT_NE(row.message.find("sample 8 "), std::string::npos) << row.message;
}

TEST(SiteGradient, ZOnlyRotationCannotSeparateTheGradient) {
    // Turns about z alone leave offsets and part of G_lab in the same directions: the fit
    // must say not identifiable instead of printing numbers.
    SimulationOptions o = gradientScenario(100.0);
    o.schedule = AttitudeSchedule::ZOnly;
    const SimulationResult sim = simulate(o);
    SiteFitOptions site;
    site.site_gradient = true;
    const CalibrationResult r = fitSite(sim, site);
    EXPECT_FALSE(r.identifiable);
    EXPECT_EQ(r.status.code, StatusCode::NotIdentifiable);
}

namespace {

SimulationOptions warmUp(double from_C, double to_C) {
    SimulationOptions o = paperScenario();
    o.noise_nT = 0.1;
    o.seed = 5;
    o.temp_start_C = from_C;
    o.temp_end_C = to_C;
    // 1-3 nT/degC per offset component of the calibrated sensors, both signs.
    o.temp_drift_nT_per_C = {
        Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {1.3, -2.1, 2.8}, {-1.7, 2.4, -1.1}};
    return o;
}

}  // namespace

TEST(SiteTemperature, WarmUpRampRecoversOffsetsAndCoefficients) {
    const SimulationResult sim = simulate(warmUp(15.0, 35.0));
    ASSERT_TRUE(sim.log.has_temp && sim.temperature);
    // Today's calibration leaves the drift in C_T (the issue: 184 nT/m RMS).
    const CalibrationResult plain = calibrate(calibrationData(sim.log), CalibrationOptions{});
    EXPECT_GT(plain.ct_after.rms, 50.0);

    SiteFitOptions site;
    site.temperature = TemperatureModel::Offset;
    const CalibrationResult r = fitSite(sim, site);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_TRUE(r.temperature);
    EXPECT_NEAR(r.temperature->ref_C, 25.0, 1e-9);  // the log's mean temperature
    EXPECT_NEAR(r.temperature->span_C, 20.0, 1e-9);
    EXPECT_LT(maxOffsetError(r, sim.truth), 0.2);
    for (int s = 2; s < 4; ++s) {
        const Eigen::Vector3d d =
            r.temperature->Q_temp_nT_per_C[s] - sim.temperature->Q_temp_nT_per_C[s];
        EXPECT_LT(d.cwiseAbs().maxCoeff(), 0.05) << s;
        for (int k = 0; k < 3; ++k) {
            const double sd = r.temperature->Q_temp_sd_nT_per_C[s](k);
            EXPECT_GT(sd, 0.0);
            EXPECT_LT(std::fabs(d(k)), 4.0 * sd) << s << k;
        }
    }
    // RMS C_T within 1.2x of the same run without drift, calibrated the plain way.
    SimulationOptions still = warmUp(15.0, 35.0);
    still.temp_drift_nT_per_C.clear();
    const CalibrationResult ref =
        calibrate(calibrationData(simulate(still).log), CalibrationOptions{});
    EXPECT_LT(r.ct_after.rms, 1.2 * ref.ct_after.rms)
        << r.ct_after.rms << " vs " << ref.ct_after.rms;

    // Applied through the temperature terms, sample by sample, the correction removes the drift.
    double worst = 0.0;
    for (std::size_t i = 0; i < sim.log.samples.size(); ++i) {
        const Readings c = applyCorrection(r.correction, &*r.temperature, sim.log.samples[i]);
        for (int s = 2; s < 4; ++s) worst = std::max(worst, (c[s] - sim.true_nT[i][s]).norm());
    }
    EXPECT_LT(worst, 1.5);  // noise (0.1 nT per component) and the fit's own error
}

TEST(SiteTemperature, OffsetAndScaleWithGradient) {
    SimulationOptions o = warmUp(15.0, 35.0);
    o.gradient_nT_m = siteGradient(100.0);
    o.log_attitude = true;
    const SimulationResult sim = simulate(o);
    SiteFitOptions site;
    site.site_gradient = true;
    site.temperature = TemperatureModel::OffsetScale;
    const CalibrationResult r = fitSite(sim, site);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_LT(maxOffsetError(r, sim.truth), 0.2);
    EXPECT_LT((r.site_gradient->G_lab_nT_m - sim.site_gradient_nT_m).cwiseAbs().maxCoeff(), 0.5);
    // No scale drift was simulated: the scale coefficients are zero within their sds.
    for (int s = 2; s < 4; ++s)
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                EXPECT_LT(std::fabs(r.temperature->P_temp_per_C[s](k, j)),
                          4.0 * r.temperature->P_temp_sd_per_C[s](k, j) + 1e-12);
}

TEST(SiteTemperature, HalfADegreeSpanIsNotIdentifiable) {
    const SimulationResult sim = simulate(warmUp(25.0, 25.5));
    SiteFitOptions site;
    site.temperature = TemperatureModel::Offset;
    const CalibrationResult r = fitSite(sim, site);
    EXPECT_EQ(r.status.code, StatusCode::NotIdentifiable);
    EXPECT_FALSE(r.identifiable);
    ASSERT_TRUE(r.temperature);
    EXPECT_FALSE(r.temperature->identifiable);
    EXPECT_NEAR(r.temperature->span_C, 0.5, 1e-9);
    EXPECT_TRUE(std::isnan(r.temperature->Q_temp_nT_per_C[2](0)));
    EXPECT_NE(englishVerdict(r).find("temperature coefficients not identifiable"),
              std::string::npos)
        << englishVerdict(r);
}

namespace {

// The warm-up in the site gradient, with attitudes, and `spikes` samples whose sensor 3 reading
// jumps by 300 nT on x (a bumped cable, a passing car): outliers the fit must not follow.
SimulationResult warmUpWithSpikes(int spikes) {
    SimulationOptions o = warmUp(15.0, 35.0);
    o.gradient_nT_m = siteGradient(100.0);
    o.log_attitude = true;
    SimulationResult sim = simulate(o);
    for (int k = 0; k < spikes; ++k)
        sim.log.samples[static_cast<std::size_t>(17 + 29 * k)].b_nT[2](0) += 300.0;
    return sim;
}

CalibrationResult fitBoth(const SimulationResult& sim, const CalibrationOptions& o) {
    SiteFitOptions site;
    site.site_gradient = true;
    site.temperature = TemperatureModel::Offset;
    SiteData data;
    EXPECT_TRUE(siteData(sim.log, "sim.csv", site, &data).ok());
    return calibrateSite(data, o, site);
}

}  // namespace

TEST(SiteRobust, HuberLossIgnoresSpikesThatBiasLeastSquares) {
    const SimulationResult sim = warmUpWithSpikes(10);
    CalibrationOptions ls;
    ls.loss = RobustLoss::None;
    ls.validation_folds = 0;
    const CalibrationResult plain = fitBoth(sim, ls);
    // Least squares follows the spikes: 10 x 300 nT over 360 samples moves Q3 by ~8 nT.
    EXPECT_GT(maxOffsetError(plain, sim.truth), 2.0);
    EXPECT_TRUE(plain.outliers.empty());

    for (RobustLoss loss : {RobustLoss::Huber, RobustLoss::Cauchy}) {
        CalibrationOptions o;
        o.loss = loss;
        o.validation_folds = 0;
        const CalibrationResult r = fitBoth(sim, o);
        ASSERT_TRUE(r.status.ok()) << r.status.message;
        EXPECT_EQ(r.loss, loss);
        // The spikes are found, and only they (0.9999 quantile: ~0 false alarms in 360).
        ASSERT_EQ(r.outliers.size(), 10u) << toString(loss);
        for (int k = 0; k < 10; ++k) EXPECT_EQ(r.outliers[std::size_t(k)], 17 + 29 * k);
        // Huber still weighs the spikes linearly: a little bias remains; Cauchy removes them.
        EXPECT_LT(maxOffsetError(r, sim.truth), loss == RobustLoss::Huber ? 0.6 : 0.2)
            << toString(loss);
        EXPECT_LT((r.site_gradient->G_lab_nT_m - sim.site_gradient_nT_m).cwiseAbs().maxCoeff(),
                  1.0);
        for (int s = 2; s < 4; ++s)
            EXPECT_LT((r.temperature->Q_temp_nT_per_C[s] - sim.temperature->Q_temp_nT_per_C[s])
                          .cwiseAbs()
                          .maxCoeff(),
                      0.1);
        // The MAD scale is the noise's, not the spikes': 0.1 nT on 0.2 m is 0.71 nT/m per
        // component of a pair's difference.
        EXPECT_NEAR(r.robust_scale, 0.1 * std::sqrt(2.0) / 0.2, 0.15);
        bool warned = false;
        for (const Message& w : r.warnings) warned = warned || w.code == MessageCode::CalOutliers;
        EXPECT_TRUE(warned);
    }
}

TEST(SiteValidation, HeldOutResidualAtTheNoiseFloor) {
    const SimulationResult sim = warmUpWithSpikes(0);
    const CalibrationResult r = fitBoth(sim, CalibrationOptions{});  // Huber, 5 folds
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_TRUE(r.validation);
    const ValidationSummary& v = *r.validation;
    EXPECT_EQ(v.folds, 5);
    EXPECT_NE(v.method.find("with the site terms"), std::string::npos) << v.method;
    EXPECT_EQ(v.quantity, "C_T");
    // 29 unknowns from 360 samples: held out a little above in-sample, never below it.
    EXPECT_GE(v.held_out_rms, v.in_sample_rms);
    EXPECT_LT(v.held_out_rms, 1.3 * v.in_sample_rms);
    // The floor from the reading noise: C_T of 0.1 nT noise on a 0.2 m cross is
    // sqrt(5 * 4 * 0.1^2 / 0.2^2) = 2.24 nT/m; the held-out C_T is at it.
    EXPECT_NEAR(v.noise_floor, 2.24, 0.25);
    EXPECT_LT(v.held_out_quantity_rms, 1.5 * v.noise_floor);
    EXPECT_EQ(noiseFloorMessage(v).code, MessageCode::CalNoiseFloor);

    // Without the temperature term the same log leaves the drift: held out far above the floor.
    SiteFitOptions site;
    site.site_gradient = true;
    SiteData data;
    ASSERT_TRUE(siteData(sim.log, "sim.csv", site, &data).ok());
    const CalibrationResult no_temp = calibrateSite(data, CalibrationOptions{}, site);
    ASSERT_TRUE(no_temp.validation);
    EXPECT_GT(no_temp.validation->held_out_quantity_rms, 10.0 * v.noise_floor);
    // (Its own floor is no judge here: on a schedule that turns every sample, the reading
    // noise estimate falls back to the in-sample residual, which the drift inflates.)
}

TEST(SiteOptions, InvariantObjectiveIsRefusedAndReasonIsAMessage) {
    const SimulationResult sim = warmUpWithSpikes(0);
    CalibrationOptions ct;
    ct.objective = Objective::CT;
    const CalibrationResult r = fitBoth(sim, ct);
    EXPECT_EQ(r.status.code, StatusCode::BadInput);
    ASSERT_TRUE(r.status.detail);
    EXPECT_EQ(r.status.detail->code, MessageCode::SiteNeedsComponents);
    EXPECT_NE(r.status.message.find("objective ct would not see them"), std::string::npos)
        << r.status.message;

    const CalibrationResult both = fitBoth(sim, CalibrationOptions{});
    ASSERT_TRUE(both.pipeline_reason);
    EXPECT_EQ(both.pipeline_reason->code, MessageCode::SiteReasonBoth);
    EXPECT_NE(englishPipelineReason(both).find("temperature terms (offset)"), std::string::npos);
    // Each sample's temperature, for the residual-against-temperature plot: the ramp.
    ASSERT_EQ(both.sample_temp_C.size(), sim.log.samples.size());
    EXPECT_NEAR(both.sample_temp_C.front(), 15.0, 1e-9);
    EXPECT_NEAR(both.sample_temp_C.back(), 35.0, 1e-9);
}

// Above 40 000 samples the robust fit takes its MAD scale from ~20 000 evenly spaced samples
// and rebuilds its normal matrix only when the steps stop shrinking (site_robust.cpp): the
// result is still the truth's, the scale the noise's (0.1 nT on 0.2 m: 0.71 nT/m), and the
// held-out C_T at the noise floor.
TEST(SiteRobust, LongLogSubsampledScaleStillFindsTheTruth) {
    SimulationOptions o = gradientScenario(100.0);
    o.orientations = 50000;
    o.schedule = AttitudeSchedule::Random;
    const SimulationResult sim = simulate(o);
    SiteFitOptions site;
    site.site_gradient = true;
    const CalibrationResult r = fitSite(sim, site);  // Huber, 5 folds
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.samples, 50000);
    EXPECT_LT(maxOffsetError(r, sim.truth), 0.02);
    EXPECT_LT((r.site_gradient->G_lab_nT_m - sim.site_gradient_nT_m).cwiseAbs().maxCoeff(), 0.1);
    EXPECT_NEAR(r.robust_scale, 0.1 * std::sqrt(2.0) / 0.2, 0.03);
    bool robust_converged = false;
    for (const StageSummary& s : r.stages)
        if (s.stage == "robust-refit") robust_converged = s.converged;
    EXPECT_TRUE(robust_converged);
    ASSERT_TRUE(r.validation);
    EXPECT_LT(r.validation->held_out_rms, 1.05 * r.validation->in_sample_rms);
}
