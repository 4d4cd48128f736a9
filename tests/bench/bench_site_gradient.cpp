// SPDX-License-Identifier: GPL-3.0-or-later
// The site-gradient fit (sensors + G_lab, closed form, robust refit, covariance, 5-fold
// validation, C_T after) on 100 000 samples, without the robust loss and the folds, and with
// the temperature term, beside the plain default pipeline on the same samples as its peer.
// Run: build/bin/bench_site_gradient (Release). Target: <= 0.2 s on 100 000 samples.
#include <benchmark/benchmark.h>

#include "tensorcal/calibration.h"
#include "tensorcal/simulation.h"
#include "tensorcal/site_gradient.h"

namespace tensorcal {
namespace {

const SiteData& bigData(bool with_temperature) {
    static auto make = [](bool temp) {
        SimulationOptions o = paperScenario();
        o.orientations = 100000;
        o.schedule = AttitudeSchedule::Random;
        o.noise_nT = 0.1;
        o.gradient_nT_m << 40, -25, 18, -25, -10, 31, 18, 31, -30;
        o.log_attitude = true;
        if (temp) {
            o.temp_start_C = 15.0;
            o.temp_end_C = 35.0;
            o.temp_drift_nT_per_C = {Eigen::Vector3d::Zero(),
                                     Eigen::Vector3d::Zero(),
                                     {1.3, -2.1, 2.8},
                                     {-1.7, 2.4, -1.1}};
        }
        SiteFitOptions so;
        so.site_gradient = true;
        so.temperature = temp ? TemperatureModel::Offset : TemperatureModel::None;
        SiteData d;
        siteData(simulate(o).log, "bench", so, &d);
        return d;
    };
    static const SiteData plain = make(false), warm = make(true);
    return with_temperature ? warm : plain;
}

void BM_SiteGradient100k(benchmark::State& state) {
    const SiteData& d = bigData(false);
    SiteFitOptions so;
    so.site_gradient = true;
    CalibrationResult r;
    for (auto _ : state) {
        r = calibrateSite(d, CalibrationOptions{}, so);
        benchmark::DoNotOptimize(r.final_cost);
    }
    state.counters["samples"] = double(d.base.measured_nT.size());
    state.counters["rms_ct_nT_m"] = r.ct_after.rms;
    for (const StageSummary& s : r.stages)
        if (s.stage == "robust-refit") state.counters["robust_iterations"] = s.iterations;
}

// The same fit without the robust loss and the validation folds (closed form and polish).
void BM_SiteGradientPlain100k(benchmark::State& state) {
    const SiteData& d = bigData(false);
    SiteFitOptions so;
    so.site_gradient = true;
    CalibrationOptions co;
    co.loss = RobustLoss::None;
    co.validation_folds = 0;
    CalibrationResult r;
    for (auto _ : state) {
        r = calibrateSite(d, co, so);
        benchmark::DoNotOptimize(r.final_cost);
    }
    state.counters["rms_ct_nT_m"] = r.ct_after.rms;
}

void BM_SiteGradientTemperature100k(benchmark::State& state) {
    const SiteData& d = bigData(true);
    SiteFitOptions so;
    so.site_gradient = true;
    so.temperature = TemperatureModel::Offset;
    CalibrationResult r;
    for (auto _ : state) {
        r = calibrateSite(d, CalibrationOptions{}, so);
        benchmark::DoNotOptimize(r.final_cost);
    }
    state.counters["rms_ct_nT_m"] = r.ct_after.rms;
}

// The peer: today's default pipeline (no site terms) on the same 100 000 samples.
void BM_Default100k(benchmark::State& state) {
    const SiteData& d = bigData(false);
    CalibrationResult r;
    for (auto _ : state) {
        r = calibrate(d.base, CalibrationOptions{});
        benchmark::DoNotOptimize(r.final_cost);
    }
}

BENCHMARK(BM_SiteGradient100k)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_SiteGradientPlain100k)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_SiteGradientTemperature100k)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_Default100k)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace tensorcal

BENCHMARK_MAIN();
