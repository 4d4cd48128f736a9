// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs calibrate() on a worker thread. The solver's progress callback only appends to a
// locked buffer; the GUI drains it on its own timer, so the solver never waits for painting.
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

#include "tensorcal/calibration.h"
#include "tensorcal/site_gradient.h"

namespace tensorcal::ui {

struct ProgressPoint {
    std::string stage;
    int iteration = 0;
    int iterations = 0;
    double best_cost = 0.0;
    double fraction = 0.0;
};

class CalibRunner : public QObject {
    Q_OBJECT
  public:
    explicit CalibRunner(QObject* parent = nullptr);
    ~CalibRunner() override;  // cancels and waits

    // False (and nothing started) when a run is in progress.
    bool start(CalibrationData data, CalibrationOptions options);
    // With the site terms the options ask for (calibrateSite), else calibrate() on data.base;
    // either way the result carries each sample's temperature when data has them.
    bool start(SiteData data, CalibrationOptions options, SiteFitOptions site);
    void cancel();  // returns at once; finished() follows
    bool running() const { return running_; }
    void wait();  // blocks until the worker ends (shutdown only)

    // Progress reported since the last call (GUI thread).
    std::vector<ProgressPoint> takeProgress();
    // Milliseconds from the last cancel() to the worker returning; -1 when not cancelled.
    double lastCancelLatencyMs() const { return cancel_latency_ms_; }

  signals:
    void finished(std::shared_ptr<const tensorcal::CalibrationResult> result);

  private:
    void onFinished();

    QFutureWatcher<std::shared_ptr<const CalibrationResult>> watcher_;
    std::atomic<bool> cancel_{false};
    std::atomic<qint64> returned_ns_{0};
    std::mutex mutex_;
    std::vector<ProgressPoint> pending_;
    QElapsedTimer clock_;
    qint64 cancel_ns_ = -1;
    double cancel_latency_ms_ = -1.0;
    bool running_ = false;
};

}  // namespace tensorcal::ui
