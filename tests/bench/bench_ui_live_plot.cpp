// Live plot under load: the simulator at 1 kHz for 4 sensors into the pipeline (store, ring)
// and the live plot, offscreen. Reports frame time, ingest cost per sample and, in the
// real-time case, frames drawn, samples lost, input-to-plot latency and CPU use.
//   build-x/bin/bench_ui_live_plot --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <qwt_plot.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <chrono>

#include "acq_pipeline.h"
#include "demo_source.h"
#include "live_plot.h"
#include "ring_buffer.h"
#include "session_store.h"
#include "tensorcal/procedure.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

constexpr double kRate_Hz = 1000.0;

const std::vector<Sample>& tenMinutes() {
    static const std::vector<Sample> samples = [] {
        SimulationOptions o = paperScenario();
        o.noise_nT = 0.3;
        ProcedureSimulator sim(o, turntablePlan());
        std::vector<Sample> out;
        const std::size_t n = static_cast<std::size_t>(600.0 * kRate_Hz);
        out.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
            out.push_back(
                sim.sampleAt(std::fmod(static_cast<double>(i) / kRate_Hz, sim.duration_s())));
        // Keep time increasing across the plan's repeats.
        for (std::size_t i = 0; i < n; ++i) out[i].t_s = static_cast<double>(i) / kRate_Hz;
        return out;
    }();
    return samples;
}

double cpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

// Counts the paint events of a widget, to prove the frame bench really paints.
class PaintCounter : public QObject {
  public:
    int paints = 0;
    bool eventFilter(QObject* o, QEvent* e) override {
        if (e->type() == QEvent::Paint) ++paints;
        return QObject::eventFilter(o, e);
    }
};

// One iteration = one 33 ms frame of 1 kHz data: push 33 samples, refresh the curves (copy
// the visible range, decimated), then paint (the event loop's update requests).
// Arg: plot window in seconds (0 = everything, up to 10 minutes in the ring).
void BM_FrameAt1kHz(benchmark::State& state) {
    const double window_s = static_cast<double>(state.range(0));
    const auto& samples = tenMinutes();
    SessionStore store;
    LiveRing ring(samples.size());
    AcqPipeline pipeline(&store, &ring);
    LivePlot plot(&ring);
    plot.resize(1280, 760);
    plot.show();
    QApplication::processEvents();
    plot.setWindowSeconds(window_s);
    PaintCounter counter;
    plot.plot(2)->canvas()->installEventFilter(&counter);
    // Prefill 5 minutes so the window and the ring are realistic.
    std::size_t next = 300 * 1000;
    pipeline.push(std::span(samples).first(next));
    QApplication::processEvents();
    counter.paints = 0;
    double frame_ms = 0.0, refresh_ms = 0.0, push_us = 0.0, max_frame_ms = 0.0, max_push_us = 0.0;
    std::int64_t frames = 0;
    for (auto _ : state) {
        if (next + 33 > samples.size()) next = 300 * 1000;
        QElapsedTimer t;
        t.start();
        pipeline.push(std::span(samples).subspan(next, 33));
        const double pushed_us = static_cast<double>(t.nsecsElapsed()) / 1e3;
        next += 33;
        t.restart();
        plot.refreshNow(true);
        const double refreshed_ms = static_cast<double>(t.nsecsElapsed()) / 1e6;
        QApplication::processEvents();  // paints the three plots
        const double ms = static_cast<double>(t.nsecsElapsed()) / 1e6;
        frame_ms += ms;
        refresh_ms += refreshed_ms;
        push_us += pushed_us;
        max_push_us = std::max(max_push_us, pushed_us);
        max_frame_ms = std::max(max_frame_ms, ms);
        ++frames;
    }
    const double f = static_cast<double>(frames);
    state.counters["frame_ms"] = frame_ms / f;  // refresh + paint
    state.counters["refresh_ms"] = refresh_ms / f;
    state.counters["max_frame_ms"] = max_frame_ms;
    state.counters["ingest_us_per_sample"] = push_us / (33.0 * f);
    state.counters["max_push33_us"] = max_push_us;
    state.counters["points_CT"] = plot.curvePoints(2, 0);
    state.counters["paints_per_frame"] = static_cast<double>(counter.paints) / f;
}
BENCHMARK(BM_FrameAt1kHz)->Arg(10)->Arg(30)->Arg(300)->Arg(0)->Unit(benchmark::kMillisecond);

// Real time: the demo source at 1 kHz on its thread, the GUI event loop with the plot's
// 30 Hz timer, for 20 s of wall time.
void BM_RealTime1kHz(benchmark::State& state) {
    for (auto _ : state) {
        SessionStore store;
        LiveRing ring;
        AcqPipeline pipeline(&store, &ring);
        LivePlot plot(&ring);
        plot.resize(1280, 760);
        plot.show();
        DemoOptions o;
        o.rate_Hz = kRate_Hz;
        DemoSource demo(o);
        // Frame intervals seen from the event loop (a 1 ms probe timer).
        double interval_sum_ms = 0.0, interval_max_ms = 0.0;
        std::int64_t intervals = 0;
        quint64 frames_before = plot.frames();
        QElapsedTimer since_frame;
        since_frame.start();
        QTimer probe;
        QObject::connect(&probe, &QTimer::timeout, [&] {
            if (plot.frames() == frames_before) return;
            frames_before = plot.frames();
            const double ms = static_cast<double>(since_frame.nsecsElapsed()) / 1e6;
            since_frame.restart();
            if (store.size() == 0) return;
            interval_sum_ms += ms;
            interval_max_ms = std::max(interval_max_ms, ms);
            ++intervals;
        });
        probe.start(1);
        const double cpu0 = cpuSeconds();
        QElapsedTimer wall;
        wall.start();
        QString error;
        demo.start(&pipeline, &error);
        while (wall.elapsed() < 20000) QApplication::processEvents(QEventLoop::AllEvents, 5);
        demo.stop();
        const double seconds = static_cast<double>(wall.elapsed()) / 1000.0;
        const double expected = std::floor(seconds * kRate_Hz);
        state.counters["samples"] = static_cast<double>(store.size());
        state.counters["lost"] =
            std::max(0.0, expected - static_cast<double>(store.size()) - kRate_Hz * 0.05);
        state.counters["fps"] = static_cast<double>(plot.frames()) / seconds;
        state.counters["max_frame_ms"] = plot.maxFrameMs();
        // A sample waits for the source's 10 ms batch, then for the next frame, then is drawn:
        // mean = 5 ms + interval / 2 + frame time; worst = 10 ms + max interval + max frame.
        const double interval = intervals ? interval_sum_ms / static_cast<double>(intervals) : 0.0;
        state.counters["frame_interval_ms"] = interval;
        state.counters["latency_mean_ms"] = 5.0 + interval / 2.0 + plot.lastFrameMs();
        state.counters["latency_max_ms"] = 10.0 + interval_max_ms + plot.maxFrameMs();
        state.counters["cpu_percent"] = 100.0 * (cpuSeconds() - cpu0) / seconds;
    }
}
BENCHMARK(BM_RealTime1kHz)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM",
            qgetenv("QT_QPA_PLATFORM").isEmpty() ? "offscreen" : qgetenv("QT_QPA_PLATFORM"));
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
