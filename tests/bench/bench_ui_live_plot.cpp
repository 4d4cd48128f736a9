// SPDX-License-Identifier: GPL-3.0-or-later
// Live plot under load: the simulator at 1 kHz for 4 sensors into the pipeline (store, ring)
// and the live plot, offscreen. Reports frame time, ingest cost per sample and, in the
// real-time case, frames drawn, samples lost, input-to-plot latency and CPU use.
//   build-x/bin/bench_ui_live_plot --benchmark_counters_tabular=true
// The long real-path run (not in CTest): tensorcal-sim at 1 kHz on a pseudo-terminal into the
// acquisition panel (serial source, store, ring, journal, live plot, guide) for N seconds:
//   TENSORCAL_BENCH_PTY_S=600 build-x/bin/bench_ui_live_plot --benchmark_filter=SerialPty
// (TENSORCAL_BENCH_PTY_WINDOW_S sets the plot window, default 300 s.)
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <qwt_plot.h>

#include <qwt_plot_curve.h>
#include <qwt_series_data.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <numeric>

#include "acquire/acq_pipeline.h"
#include "acquire/acquisition_panel.h"
#include "session/journal_session.h"
#include "session/ring_buffer.h"
#include "session/session_store.h"
#include "sources/demo_source.h"
#include "sources/serial_source.h"
#include "tensorcal/procedure.h"
#include "widgets/live_plot.h"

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
        // A real event loop (a processEvents() spin would burn a core and inflate CPU %).
        QEventLoop loop;
        QTimer::singleShot(20000, &loop, &QEventLoop::quit);
        loop.exec();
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

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

// Times the paint events of the plot canvases (the part of a frame refreshNow() leaves to
// the event loop), and notes when the C_T canvas last finished painting.
class PaintTimer : public QObject {
  public:
    std::vector<double> paints_ms;
    QWidget* last_canvas = nullptr;
    std::function<void()> after_last;  // called after the C_T canvas painted
    bool eventFilter(QObject* o, QEvent* e) override {
        if (e->type() != QEvent::Paint || inside_) return QObject::eventFilter(o, e);
        inside_ = true;
        QElapsedTimer t;
        t.start();
        o->event(e);  // the canvas paints now, inside the backing store's paint
        paints_ms.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
        inside_ = false;
        if (o == last_canvas && after_last) after_last();
        return true;
    }

  private:
    bool inside_ = false;
};

// tensorcal-sim writes $TCS at 1 kHz (4 sensors) to a pty; the acquisition panel reads it as
// the GUI would. Counts samples written (simulator), parsed, stored, ring, journalled (read
// back from disk); event-loop lateness of a 10 ms timer; refresh and paint time; fps;
// input-to-plot latency; CPU of this process (GUI, serial reader, journal, guide).
void BM_SerialPty1kHz(benchmark::State& state) {
    const double seconds = static_cast<double>(state.range(0));
    const char* w = std::getenv("TENSORCAL_BENCH_PTY_WINDOW_S");
    const double window_s = w ? std::atof(w) : 300.0;
    const QString sim = QCoreApplication::applicationDirPath() + "/tensorcal-sim";
    if (!QFile::exists(sim)) {
        state.SkipWithError("tensorcal-sim is not built next to the benchmark");
        return;
    }
    for (auto _ : state) {
        QTemporaryDir dir;
        const QString stats = dir.filePath("sim-stats.json");
        const auto count = static_cast<qint64>(seconds * kRate_Hz);
        QProcess proc;
        proc.start(sim, {"--scenario", "turntable", "--rate", "1000", "--loop", "--count",
                         QString::number(count), "--reader-timeout", "30", "--stats", stats});
        if (!proc.waitForStarted(10000) || !proc.waitForReadyRead(30000)) {
            state.SkipWithError("tensorcal-sim did not start");
            return;
        }
        const QString pty = QString::fromLocal8Bit(proc.readLine()).trimmed();

        SessionStore store;
        AcquisitionPanel panel(&store);
        panel.setJournalDirectory(dir.filePath("journal"));
        panel.resize(1400, 900);
        panel.show();
        LivePlot* plot = panel.livePlot();
        PaintTimer painter;
        for (int i = 0; i < 3; ++i) plot->plot(i)->canvas()->installEventFilter(&painter);
        painter.last_canvas = plot->plot(2)->canvas();

        // Input-to-plot latency. The simulator emits sample t at (its start + t); that start
        // is estimated as min over the run of (arrival - t), so the latency below is the
        // delay beyond the fastest arrival seen (it leaves out the minimal pty transit).
        using Clock = std::chrono::steady_clock;
        double offset_s = 1e300;
        std::vector<std::pair<double, double>> drawn;  // (paint done, newest t drawn)
        const auto since = [t0 = Clock::now()](Clock::time_point t) {
            return std::chrono::duration<double>(t - t0).count();
        };
        QwtPlotCurve* ct = nullptr;
        for (QwtPlotItem* item : plot->plot(2)->itemList(QwtPlotItem::Rtti_PlotCurve))
            if (!ct) ct = static_cast<QwtPlotCurve*>(item);
        painter.after_last = [&] {
            if (ct && ct->dataSize() > 0)
                drawn.emplace_back(since(Clock::now()), ct->sample(ct->dataSize() - 1).x());
        };

        SerialSettings settings;
        settings.port = pty;
        if (!panel.startSerial(settings)) {
            state.SkipWithError("the panel could not open the pty");
            return;
        }
        plot->setWindowSeconds(window_s);

        // Event-loop lateness: a 10 ms timer measuring how late each tick comes.
        std::vector<double> late_ms, refresh_ms;
        QElapsedTimer tick;
        tick.start();
        quint64 frames_seen = plot->frames();
        ParserCounters parsed;  // the source goes away when the simulator hangs up
        QTimer probe;
        probe.setTimerType(Qt::PreciseTimer);
        QObject::connect(&probe, &QTimer::timeout, [&] {
            late_ms.push_back(std::max(0.0, static_cast<double>(tick.nsecsElapsed()) / 1e6 - 10.0));
            tick.restart();
            if (auto* serial = dynamic_cast<SerialSource*>(panel.source()))
                parsed = serial->counters();
            if (plot->frames() != frames_seen) {
                frames_seen = plot->frames();
                refresh_ms.push_back(plot->lastFrameMs());
            }
            double first = 0.0, last = 0.0;
            if (panel.ring()->timeRange(&first, &last)) {
                const double pushed = since(panel.pipeline()->lastPush());
                offset_s = std::min(offset_s, pushed - last);
            }
        });
        const quint64 frames0 = plot->frames();
        const double cpu0 = cpuSeconds();
        QElapsedTimer wall;
        wall.start();
        probe.start(10);
        QEventLoop loop;
        QObject::connect(&proc, &QProcess::finished, &loop, &QEventLoop::quit);
        QTimer::singleShot(static_cast<int>(seconds * 1000.0 + 60000.0), &loop, &QEventLoop::quit);
        loop.exec();  // until the simulator has written and drained everything
        probe.stop();
        const double wall_s = static_cast<double>(wall.elapsed()) / 1000.0;
        const double cpu_s = cpuSeconds() - cpu0;
        // Whatever is still in flight reaches the store within a moment.
        QElapsedTimer settle;
        settle.start();
        while (settle.elapsed() < 3000 && store.size() < static_cast<std::size_t>(count))
            QApplication::processEvents(QEventLoop::AllEvents, 50);
        const quint64 frames = plot->frames() - frames0;

        const QString journal_path = panel.journal()->currentPath();
        if (JournalWriter* j = panel.journal()->writer()) j->flush();
        const JournalRecovery on_disk = JournalSession::recover(journal_path);
        QFile f(stats);
        f.open(QIODevice::ReadOnly);
        const QJsonObject sim_stats = QJsonDocument::fromJson(f.readAll()).object();
        const double written = sim_stats.value("samples_written").toDouble(-1.0);

        std::vector<double> latency_ms;
        for (const auto& [painted, t] : drawn)
            if (t > 0.0) latency_ms.push_back(1000.0 * (painted - (offset_s + t)));
        std::vector<double> frame_paint_ms;  // the three canvases of a frame
        for (std::size_t i = 0; i + 2 < painter.paints_ms.size(); i += 3)
            frame_paint_ms.push_back(painter.paints_ms[i] + painter.paints_ms[i + 1] +
                                     painter.paints_ms[i + 2]);

        state.counters["written"] = written;
        state.counters["parsed"] = static_cast<double>(parsed.samples);
        state.counters["stored"] = static_cast<double>(store.size());
        state.counters["ring"] = static_cast<double>(panel.ring()->totalPushed());
        state.counters["journalled"] = static_cast<double>(on_disk.log.samples.size());
        state.counters["lost"] = written - static_cast<double>(store.size());
        state.counters["bad_lines"] =
            static_cast<double>(parsed.checksum_errors + parsed.malformed + parsed.seq_missing);
        state.counters["sim_late"] = sim_stats.value("late_samples").toDouble(-1.0);
        state.counters["wall_s"] = wall_s;
        state.counters["fps"] = static_cast<double>(frames) / wall_s;
        state.counters["loop_late_p99_ms"] = percentile(late_ms, 0.99);
        state.counters["loop_late_max_ms"] = percentile(late_ms, 1.0);
        state.counters["refresh_mean_ms"] =
            refresh_ms.empty() ? 0.0
                               : std::accumulate(refresh_ms.begin(), refresh_ms.end(), 0.0) /
                                     static_cast<double>(refresh_ms.size());
        state.counters["refresh_max_ms"] = plot->maxFrameMs();
        state.counters["paint_p50_ms"] = percentile(frame_paint_ms, 0.5);
        state.counters["paint_p99_ms"] = percentile(frame_paint_ms, 0.99);
        state.counters["latency_p50_ms"] = percentile(latency_ms, 0.5);
        state.counters["latency_p99_ms"] = percentile(latency_ms, 0.99);
        state.counters["latency_max_ms"] = percentile(latency_ms, 1.0);
        state.counters["cpu_percent"] = 100.0 * cpu_s / wall_s;  // of one core
        panel.shutdown();
    }
}

}  // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM",
            qgetenv("QT_QPA_PLATFORM").isEmpty() ? "offscreen" : qgetenv("QT_QPA_PLATFORM"));
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    // Real time for minutes: only on request, never in a plain run.
    if (const char* pty_s = std::getenv("TENSORCAL_BENCH_PTY_S"))
        benchmark::RegisterBenchmark("BM_SerialPty1kHz", BM_SerialPty1kHz)
            ->Arg(std::atoi(pty_s))
            ->Iterations(1)
            ->Unit(benchmark::kSecond);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
