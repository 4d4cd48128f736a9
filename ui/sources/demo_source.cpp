// SPDX-License-Identifier: GPL-3.0-or-later
#include "sources/demo_source.h"

#include <chrono>
#include <cmath>
#include <vector>

#include "acquire/acq_pipeline.h"
#include "tensorcal/device_emulator.h"

namespace tensorcal::ui {
namespace {
// The demo's digitiser, as tensorcal-sim's default: readings saved from it are short numbers.
constexpr double kDemoResolution_nT = 0.01;
}  // namespace

DemoSource::DemoSource(const DemoOptions& options, QObject* parent)
    : AcqSource(parent), options_(options), speed_(options.speed) {
    PlanOptions p;
    p.two_pass = options.two_pass;
    plan_ = turntablePlan(p);
    geometry_ = paperScenario().geometry;
}

DemoSource::~DemoSource() {
    stop();
}

QString DemoSource::name() const {
    return tr("Demo: simulated array, paper Table 1 errors, %1 Hz").arg(options_.rate_Hz);
}

bool DemoSource::start(AcqPipeline* sink, QString* error) {
    if (running_.load()) return true;
    if (!(options_.rate_Hz > 0.0 && options_.rate_Hz <= 10000.0)) {
        if (error) *error = tr("Demo rate must be in (0, 10000] Hz.");
        return false;
    }
    stop_ = false;
    running_ = true;
    thread_ = std::thread([this, sink] { run(sink); });
    return true;
}

void DemoSource::stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    running_ = false;
}

void DemoSource::run(AcqPipeline* sink) {
    SimulationOptions sim = paperScenario();
    sim.noise_nT = options_.noise_nT;
    sim.seed = options_.seed;
    ProcedureSimulator simulator(sim, plan_);
    const double duration = simulator.duration_s();
    const double dt = 1.0 / options_.rate_Hz;
    using clock = std::chrono::steady_clock;
    auto last = clock::now(), last_status = last;
    double sim_time = 0.0;
    std::uint64_t index = 0, at_status = 0;
    std::vector<Sample> batch;
    bool done = false;
    while (!stop_.load() && !done) {
        const auto now = clock::now();
        sim_time += std::chrono::duration<double>(now - last).count() * speed_.load();
        last = now;
        batch.clear();
        // Everything due by now, as an instrument would have sent it.
        while (static_cast<double>(index) * dt <= sim_time) {
            const double t = static_cast<double>(index) * dt;
            if (t > duration) {
                done = true;
                break;
            }
            batch.push_back(simulator.sampleAt(t));
            roundReadings(batch.back(), kDemoResolution_nT);
            ++index;
        }
        sink->push(batch);
        const double since = std::chrono::duration<double>(now - last_status).count();
        if (since >= 1.0) {
            SourceStatus st;
            st.samples = index;
            st.rate_Hz = static_cast<double>(index - at_status) / since;
            at_status = index;
            last_status = now;
            emit statusChanged(st);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    running_ = false;
    if (done)
        emit finished(tr("Demo finished: %1 samples, all %2 turntable steps.")
                          .arg(index)
                          .arg(plan_.totalSteps()),
                      false);
}

}  // namespace tensorcal::ui
