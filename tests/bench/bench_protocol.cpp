// SPDX-License-Identifier: GPL-3.0-or-later
// Serial parser throughput on $TCS lines (simulated, full precision) fed in 4 KiB chunks as a
// serial port delivers them. Target: >= 50 MB/s.
#include <benchmark/benchmark.h>

#include <random>

#include "tensorcal/protocol.h"

using namespace tensorcal;

namespace {

std::string stream(int lines, bool two_pass) {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    std::string out;
    for (int i = 0; i < lines; ++i) {
        Sample s;
        s.t_s = 0.01 * i;
        for (int k = 0; k < 4; ++k)
            s.b_nT[k] =
                Eigen::Vector3d(47450.1 + 30 * n(rng), 27395.4 + 30 * n(rng), 4793.6 + 30 * n(rng));
        if (two_pass) s.b_nT[1 + i % 2].setConstant(kNotMeasured);
        if (i % 10 == 0) out += encodeTCF(static_cast<std::uint64_t>(i), s.t_s, 55000.0 + n(rng));
        out += encodeTCS(static_cast<std::uint64_t>(i), s);
    }
    return out;
}

void BM_ParseTCS(benchmark::State& state) {
    const std::string bytes = stream(100000, state.range(0) != 0);
    std::vector<Sample> out;
    out.reserve(100000);
    for (auto _ : state) {
        StreamParser parser;
        out.clear();
        for (std::size_t i = 0; i < bytes.size(); i += 4096)
            parser.feed(std::string_view(bytes).substr(i, 4096), out);
        if (out.size() != 100000) state.SkipWithError("lost samples");
        benchmark::DoNotOptimize(out.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_ParseTCS)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_EncodeTCS(benchmark::State& state) {
    Sample s;
    for (int k = 0; k < 4; ++k) s.b_nT[k] = Eigen::Vector3d(47450.123456, 27395.4321, 4793.6789);
    std::uint64_t seq = 0;
    for (auto _ : state) benchmark::DoNotOptimize(encodeTCS(seq++, s));
}
BENCHMARK(BM_EncodeTCS);

}  // namespace

BENCHMARK_MAIN();
