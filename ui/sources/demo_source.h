// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The demo: the core simulator (paper Table 1 errors, the paper's field) with an operator
// following the turntable plan, streamed in real time (or faster) from a worker thread.
#include <atomic>
#include <memory>
#include <thread>

#include "sources/acq_source.h"
#include "tensorcal/procedure.h"

namespace tensorcal::ui {

struct DemoOptions {
    double rate_Hz = 100.0;
    double speed = 1.0;  // simulated seconds per wall second
    double noise_nT = 0.3;
    bool two_pass = false;
    std::uint64_t seed = 1;
};

class DemoSource : public AcqSource {
    Q_OBJECT
  public:
    explicit DemoSource(const DemoOptions& options, QObject* parent = nullptr);
    ~DemoSource() override;

    bool start(AcqPipeline* sink, QString* error) override;
    void stop() override;
    bool running() const override { return running_.load(); }
    QString name() const override;
    void setSpeed(double speed) { speed_.store(speed); }
    const ProcedurePlan& plan() const { return plan_; }
    const ArrayGeometry& geometry() const { return geometry_; }

  private:
    void run(AcqPipeline* sink);

    DemoOptions options_;
    ProcedurePlan plan_;
    ArrayGeometry geometry_;
    std::atomic<double> speed_{1.0};
    std::atomic<bool> stop_{false}, running_{false};
    std::thread thread_;
};

}  // namespace tensorcal::ui
