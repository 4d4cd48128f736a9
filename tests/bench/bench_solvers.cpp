// SPDX-License-Identifier: GPL-3.0-or-later
// Calibration pipelines on the paper scenario and on 100 000 samples; DA evaluations per second.
// Run: build/bin/bench_solvers (Release). Targets (2 cores): default <= 50 ms on the
// paper scenario, DA-LM <= 1 s, 100 000 samples <= 2 s.
#include <benchmark/benchmark.h>

#include "core/random_draw.h"
#include "tensorcal/calibration.h"
#include "tensorcal/dragonfly.h"
#include "tensorcal/simulation.h"

namespace tensorcal {
namespace {

CalibrationData makeData(int orientations, double noise_nT) {
    SimulationOptions so = paperScenario();
    so.orientations = orientations;
    so.noise_nT = noise_nT;
    return testing::calibrationData(simulate(so));
}

const CalibrationData& paperData() {
    static const CalibrationData d = makeData(360, 0.0);
    return d;
}
const CalibrationData& bigData() {
    static const CalibrationData d = makeData(100000, 0.1);
    return d;
}

void runPipeline(benchmark::State& state, const CalibrationData& d, Pipeline p,
                 std::optional<Objective> obj, CtResidual residual = CtResidual::Entries,
                 bool plain = false, Balance balance = Balance::None,
                 ModelKind model = ModelKind::Paper) {
    CalibrationOptions o;
    o.balance = balance;
    o.model = model;
    if (plain) {  // plain least squares, no validation: the peer
        o.loss = RobustLoss::None;
        o.validation_folds = 0;
    }
    o.pipeline = p;
    o.objective = obj;
    o.ct_residual = residual;
    CalibrationResult r;
    for (auto _ : state) {
        r = calibrate(d, o);
        benchmark::DoNotOptimize(r.final_cost);
    }
    state.counters["samples"] = double(d.measured_nT.size());
    state.counters["max_ct_nT_m"] = r.ct_after.max;
    state.counters["lm_iterations"] = r.stages.empty() ? 0.0 : double(r.stages.back().iterations);
    // Stage times of the last run: the robust stage's cost against the plain stage it refits.
    for (const StageSummary& st : r.stages) {
        if (st.stage == "levenberg-marquardt") state.counters["lm_ms"] = 1e3 * st.seconds;
        if (st.stage == "robust-refit") state.counters["robust_ms"] = 1e3 * st.seconds;
    }
}

void BM_PaperDefault(benchmark::State& s) {
    runPipeline(s, paperData(), Pipeline::Default, {});
}
void BM_PaperLinear(benchmark::State& s) {
    runPipeline(s, paperData(), Pipeline::Linear, {});
}
void BM_PaperLmComponents(benchmark::State& s) {
    runPipeline(s, paperData(), Pipeline::LM, Objective::Components);
}
void BM_PaperLmCt(benchmark::State& s) {
    runPipeline(s, paperData(), Pipeline::LM, Objective::CT);
}
void BM_PaperLmCtPerSample(benchmark::State& s) {
    runPipeline(s, paperData(), Pipeline::LM, Objective::CT, CtResidual::PerSample);
}
void BM_PaperDaLmCt(benchmark::State& s) {
    runPipeline(s, paperData(), Pipeline::DALM, Objective::CT);
}
void BM_PaperDaLmCtPerSample(benchmark::State& s) {
    runPipeline(s, paperData(), Pipeline::DALM, Objective::CT, CtResidual::PerSample);
}
void BM_100kDefault(benchmark::State& s) {
    runPipeline(s, bigData(), Pipeline::Default, {});
}
// Budget: robust loss plus 5-fold validation <= 3x the plain default, same run.
void BM_100kDefaultPlain(benchmark::State& s) {
    runPipeline(s, bigData(), Pipeline::Default, {}, CtResidual::Entries, true);
}
// --balance cells against the default, same run: attitude cells, the
// weighted median of the MAD, the sandwich covariance; no LM polish (the weighted closed form
// is the minimum).
void BM_100kDefaultBalanced(benchmark::State& s) {
    runPipeline(s, bigData(), Pipeline::Default, {}, CtResidual::Entries, false, Balance::Cells);
}
// The scalar model: balanced, every LM stage runs one residual block per sample (the weight
// in a ScaledLoss) instead of blocks of 256.
void BM_100kScalar(benchmark::State& s) {
    runPipeline(s, bigData(), Pipeline::Default, {}, CtResidual::Entries, false, Balance::None,
                ModelKind::Scalar);
}
void BM_100kScalarBalanced(benchmark::State& s) {
    runPipeline(s, bigData(), Pipeline::Default, {}, CtResidual::Entries, false, Balance::Cells,
                ModelKind::Scalar);
}
void BM_100kLinear(benchmark::State& s) {
    runPipeline(s, bigData(), Pipeline::Linear, {});
}
void BM_100kLmCt(benchmark::State& s) {
    runPipeline(s, bigData(), Pipeline::LM, Objective::CT);
}
// The robust stage of ct against the plain one, same run: the Huber refit (IRLS on the
// weighted structured Gram) should cost at most 3x the least-squares LM it starts from.
void BM_100kLmCtPlain(benchmark::State& s) {
    runPipeline(s, bigData(), Pipeline::LM, Objective::CT, CtResidual::Entries, true);
}
void BM_100kLmCtPerSample(benchmark::State& s) {
    runPipeline(s, bigData(), Pipeline::LM, Objective::CT, CtResidual::PerSample);
}

// Fitness evaluations of the paper's ct cost by the Dragonfly stage, per second.
void BM_DragonflyEvaluations(benchmark::State& state) {
    const CalibrationData& d = paperData();
    CalibrationOptions o;
    o.pipeline = Pipeline::DALM;
    o.objective = Objective::CT;
    o.lm.max_iterations = 1;
    o.threads = static_cast<int>(state.range(0));
    long evals = 0;
    for (auto _ : state) {
        const CalibrationResult r = calibrate(d, o);
        evals += r.stages.empty() ? 0 : r.stages[0].evaluations;
    }
    state.counters["evaluations_per_s"] =
        benchmark::Counter(double(evals), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_PaperDefault)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperLinear)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperLmComponents)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperLmCt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperLmCtPerSample)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperDaLmCt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperDaLmCtPerSample)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_100kDefault)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_100kDefaultPlain)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_100kDefaultBalanced)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_100kScalar)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_100kScalarBalanced)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_100kLinear)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_100kLmCt)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_100kLmCtPlain)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_100kLmCtPerSample)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DragonflyEvaluations)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tensorcal

BENCHMARK_MAIN();
