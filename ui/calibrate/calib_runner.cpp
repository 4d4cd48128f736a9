// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/calib_runner.h"

#include <QtConcurrent/QtConcurrentRun>

namespace tensorcal::ui {

CalibRunner::CalibRunner(QObject* parent) : QObject(parent) {
    clock_.start();
    connect(&watcher_, &QFutureWatcherBase::finished, this, &CalibRunner::onFinished);
}

CalibRunner::~CalibRunner() {
    cancel();
    wait();
}

bool CalibRunner::start(CalibrationData data, CalibrationOptions options) {
    SiteData site_data;
    site_data.base = std::move(data);
    return start(std::move(site_data), std::move(options), SiteFitOptions{});
}

bool CalibRunner::start(SiteData data, CalibrationOptions options, SiteFitOptions site) {
    if (running_) return false;
    running_ = true;
    cancel_.store(false);
    cancel_ns_ = -1;
    cancel_latency_ms_ = -1.0;
    {
        std::lock_guard lock(mutex_);
        pending_.clear();
    }
    options.cancel = &cancel_;
    options.progress = [this](const Progress& p) {
        std::lock_guard lock(mutex_);
        // Bounded: a GUI that stopped draining must not grow memory without limit.
        if (pending_.size() < 100000)
            pending_.push_back({p.stage, p.iteration, p.iterations, p.best_cost, p.fraction});
        return !cancel_.load(std::memory_order_relaxed);
    };
    watcher_.setFuture(
        QtConcurrent::run([this, data = std::move(data), options = std::move(options), site]() {
            const bool site_fit = site.site_gradient || site.temperature != TemperatureModel::None;
            CalibrationResult r =
                site_fit ? calibrateSite(data, options, site) : calibrate(data.base, options);
            // The residual-against-temperature plot of a fit without a temperature term.
            if (r.sample_temp_C.empty() && data.temp_C.size() == r.after.size())
                for (const auto& t : data.temp_C)
                    r.sample_temp_C.push_back(meanTemperature(t, data.base.geometry.sensorCount()));
            auto result = std::make_shared<const CalibrationResult>(std::move(r));
            returned_ns_.store(clock_.nsecsElapsed());
            return result;
        }));
    return true;
}

void CalibRunner::cancel() {
    if (!running_ || cancel_.load()) return;
    cancel_ns_ = clock_.nsecsElapsed();
    cancel_.store(true);
}

void CalibRunner::wait() {
    watcher_.waitForFinished();
}

std::vector<ProgressPoint> CalibRunner::takeProgress() {
    std::lock_guard lock(mutex_);
    std::vector<ProgressPoint> out;
    out.swap(pending_);
    return out;
}

void CalibRunner::onFinished() {
    running_ = false;
    if (cancel_ns_ >= 0) cancel_latency_ms_ = double(returned_ns_.load() - cancel_ns_) / 1e6;
    auto result = watcher_.result();
    emit finished(std::move(result));
}

}  // namespace tensorcal::ui
