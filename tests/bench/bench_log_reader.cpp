// SPDX-License-Identifier: GPL-3.0-or-later
// Log reader throughput: 1 000 000 rows x 13 columns (t + 12 field components), in memory
// and from a file, in one thread and in two (threads; 0 = the reader's default), for two kinds
// of file side by side: full-precision numbers as the simulator writes them (digits 0) and
// short numbers as devices send them (digits 4: "47450.1234").
// Targets (docs/performance.md): <= 1.5 s per million rows; >= 600 MB/s per core on the
// short-number file. bytes_per_second is per wall second; cpu_MB_per_s is per second of
// process CPU time (all threads), the per-core figure, and the one that still means something
// on a loaded machine, where wall time is mostly waiting for a core.
#include <benchmark/benchmark.h>

#include <charconv>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <random>
#include <span>
#include <vector>

#include "io/row_cells.h"
#include "tensorcal/log_io.h"

using namespace tensorcal;

namespace {

double processCpu_s() {
    timespec ts{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Bytes per second of process CPU time over the timed loop.
void setCpuRate(benchmark::State& state, double bytes, double cpu_s) {
    state.counters["cpu_MB_per_s"] = cpu_s > 0 ? bytes / cpu_s / 1e6 : 0.0;
}

// A number with `digits` decimals ("%.*f"), or full precision (shortest round trip) for 0.
std::string cellText(double v, int digits) {
    if (digits <= 0) return formatNumber(v);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

// Field values as the simulator writes them (digits 0: up to 17 significant digits) or as a
// device sends them (digits > 0 decimals). Both kinds stay in memory for the whole run.
const std::string& bigLog(int rows, int digits = 0) {
    static std::map<std::pair<int, int>, std::string> made;
    std::string& text = made[{rows, digits}];
    if (!text.empty()) return text;
    std::mt19937_64 rng(1);
    std::normal_distribution<double> n(0.0, 1.0);
    text =
        "# tensorcal-log v1\n# layout=cross\n# baseline_m=0.2\n"
        "t,b1x,b1y,b1z,b2x,b2y,b2z,b3x,b3y,b3z,b4x,b4y,b4z\n";
    text.reserve(static_cast<std::size_t>(rows) * 240);
    const double base[3] = {47450.1, 27395.4, 4793.6};
    for (int r = 0; r < rows; ++r) {
        text += cellText(r * 0.1, digits > 0 ? 1 : 0);
        for (int s = 0; s < 4; ++s)
            for (int c = 0; c < 3; ++c) {
                text += ',';
                text += cellText(base[c] + 3000.0 * n(rng), digits);
            }
        text += '\n';
    }
    return text;
}

void BM_ParseLog(benchmark::State& state) {
    const std::string& text =
        bigLog(static_cast<int>(state.range(0)), static_cast<int>(state.range(2)));
    LogReadOptions options;
    options.threads = static_cast<int>(state.range(1));
    double cpu_s = 0.0;
    for (auto _ : state) {
        const double c0 = processCpu_s();
        {
            LogReadResult r = parseLog(text, "bench.csv", options);
            if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
            benchmark::DoNotOptimize(r.log.samples.data());
        }  // the result's release counted, as in the timing
        cpu_s += processCpu_s() - c0;
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    setCpuRate(state, static_cast<double>(state.iterations() * text.size()), cpu_s);
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParseLog)
    ->ArgsProduct({{1000000}, {1, 2}, {0, 4}})
    ->ArgNames({"rows", "threads", "digits"})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The reader alone, rows handed over in blocks and dropped (parseLogRows, as `invariants`
// reads): the parse without the ~200 bytes of fresh memory per kept Sample. The sink sums the
// times so no row can be skipped unseen.
class SumSink final : public LogRowSink {
  public:
    bool begin(const Dataset&, std::span<const std::size_t> estimated_rows) override {
        sums.assign(estimated_rows.size(), 0.0);
        return true;
    }
    bool rows(const LogRowBlock& block) override {
        double& sum = sums[static_cast<std::size_t>(block.range)];
        for (const Sample& s : block.samples) sum += s.t_s + s.b_nT[3].z();
        return true;
    }
    bool needsLines() const override { return false; }  // as invariants: lines unread
    std::vector<double> sums;
};

void BM_ParseLogRows(benchmark::State& state) {
    const std::string& text =
        bigLog(static_cast<int>(state.range(0)), static_cast<int>(state.range(2)));
    LogReadOptions options;
    options.threads = static_cast<int>(state.range(1));
    double cpu_s = 0.0;
    for (auto _ : state) {
        const double c0 = processCpu_s();
        SumSink sink;
        LogReadResult r = parseLogRows(text, "bench.csv", options, sink);
        if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
        benchmark::DoNotOptimize(sink.sums.data());
        cpu_s += processCpu_s() - c0;
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    setCpuRate(state, static_cast<double>(state.iterations() * text.size()), cpu_s);
}
BENCHMARK(BM_ParseLogRows)
    ->ArgsProduct({{1000000}, {1, 2}, {0, 4}})
    ->ArgNames({"rows", "threads", "digits"})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The peer, in the same run: the least any reader does, std::from_chars over every cell of
// the same text and nothing else (no checks, no samples). The reader's time over this one's
// is its overhead.
void BM_FromCharsCells(benchmark::State& state) {
    const std::string& text =
        bigLog(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    const char* const first_row = text.data() + text.find("b4z\n") + 4;
    double cpu_s = 0.0;
    for (auto _ : state) {
        const double c0 = processCpu_s();
        double sum = 0.0;
        const char* p = first_row;
        const char* const e = text.data() + text.size();
        while (p < e) {
            double v = 0.0;
            p = std::from_chars(p, e, v).ptr + 1;  // past the ',' or '\n'
            sum += v;
        }
        benchmark::DoNotOptimize(sum);
        cpu_s += processCpu_s() - c0;
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    setCpuRate(state, static_cast<double>(state.iterations() * text.size()), cpu_s);
}
BENCHMARK(BM_FromCharsCells)
    ->ArgsProduct({{1000000}, {0, 4}})
    ->ArgNames({"rows", "digits"})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The row converter alone on the same rows in one run: the portable steps (impl 0), the
// SSSE3 ones (impl 1) and the reader's choice between them per row (impl 2, plainRowFast).
void BM_PlainRows(benchmark::State& state) {
    const std::string& text =
        bigLog(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    const auto impl = state.range(2);
    if (impl == 1 && !rowcells::ssse3Available()) {
        state.SkipWithError("this processor has no SSSE3");
        return;
    }
    std::vector<std::pair<std::size_t, std::size_t>> rows;  // offset, length
    for (std::size_t at = text.find("b4z\n") + 4; at < text.size();) {
        const std::size_t end = text.find('\n', at);
        rows.emplace_back(at, end - at);
        at = end + 1;
    }
    double bounds[13] = {0.0};
    for (int k = 1; k < 13; ++k) bounds[k] = kMaxLogValue;
    const char* const limit = text.data() + text.size();
    double cpu_s = 0.0;
    for (auto _ : state) {
        const double c0 = processCpu_s();
        double sum = 0.0, values[rowcells::kMaxCells];
        for (const auto& [at, len] : rows) {
            const char* const row = text.data() + at;
            const bool ok = impl == 0 ? rowcells::plainRow(row, len, limit, bounds, 13, values)
                            : impl == 1
                                ? rowcells::plainRowSsse3(row, len, limit, bounds, 13, values)
                                : rowcells::plainRowFast(row, len, limit, bounds, 13, values);
            sum += ok ? values[12] : 0.0;
        }
        benchmark::DoNotOptimize(sum);
        cpu_s += processCpu_s() - c0;
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    setCpuRate(state, static_cast<double>(state.iterations() * text.size()), cpu_s);
}
BENCHMARK(BM_PlainRows)
    ->ArgsProduct({{1000000}, {0, 4}, {0, 1, 2}})
    ->ArgNames({"rows", "digits", "impl"})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_ReadLogFile(benchmark::State& state) {
    const std::string& text =
        bigLog(static_cast<int>(state.range(0)), static_cast<int>(state.range(2)));
    const std::string path =
        (std::filesystem::temp_directory_path() / "tensorcal-bench-log.csv").string();
    if (!writeFileAtomically(path, text).ok()) state.SkipWithError("cannot write");
    LogReadOptions options;
    options.threads = static_cast<int>(state.range(1));
    double cpu_s = 0.0;
    for (auto _ : state) {
        const double c0 = processCpu_s();
        {
            LogReadResult r = readLog(path, options);
            if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
            benchmark::DoNotOptimize(r.log.samples.data());
        }  // the result's release counted, as in the timing
        cpu_s += processCpu_s() - c0;
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    setCpuRate(state, static_cast<double>(state.iterations() * text.size()), cpu_s);
    std::remove(path.c_str());
}
BENCHMARK(BM_ReadLogFile)
    ->ArgsProduct({{1000000}, {1, 2, 0}, {0, 4}})
    ->ArgNames({"rows", "threads", "digits"})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_WriteLog(benchmark::State& state) {
    const LogReadResult r = parseLog(bigLog(static_cast<int>(state.range(0))), "bench.csv");
    const std::string path =
        (std::filesystem::temp_directory_path() / "tensorcal-bench-out.csv").string();
    for (auto _ : state) benchmark::DoNotOptimize(writeLog(path, r.log).ok());
    state.SetItemsProcessed(state.iterations() * state.range(0));
    std::remove(path.c_str());
}
BENCHMARK(BM_WriteLog)->Arg(1000000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
