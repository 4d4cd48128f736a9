#pragma once
// A bounded ring of the values the live plots show, derived once per sample as it arrives:
// 12 components, 4 totals, C_T, I1, I2. Producers push from any thread under a short lock;
// the plot copies only the visible range, decimated to about two points per pixel.
#include <QPointF>
#include <QVector>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/model.h"

namespace tensorcal::ui {

namespace channel {
constexpr int component(int sensor, int axis) {
    return sensor * 3 + axis;
}
constexpr int total(int sensor) {
    return 12 + sensor;
}
constexpr int kCT = 16, kI1 = 17, kI2 = 18;
constexpr int kCount = 19;
}  // namespace channel

class LiveRing {
  public:
    explicit LiveRing(std::size_t capacity = std::size_t(1) << 18);

    // Any thread. Derives the plot values of each sample; invariants with `correction`
    // (identity = raw), NaN when a sensor of the geometry is not measured.
    void push(std::span<const Sample> samples, const ArrayGeometry& geometry,
              const ArrayCorrection& correction);
    // Drops everything; a new capacity (0 = keep) for a loaded log that should fit whole.
    void clear(std::size_t capacity = 0);

    std::uint64_t revision() const { return revision_.load(std::memory_order_acquire); }
    std::uint64_t totalPushed() const;
    std::size_t size() const;
    std::size_t capacity() const;
    bool timeRange(double* first_s, double* last_s) const;

    // Points of `channel` with t in [t0_s, t1_s] (plus one either side so lines reach the
    // edges). More than 2 * max_points: min and max of each of max_points buckets.
    // NaN values are skipped. Returns the number of ring entries walked.
    std::size_t visible(int channel, double t0_s, double t1_s, int max_points,
                        QVector<QPointF>& out) const;

  private:
    std::size_t lowerBound(double t_s) const;  // first logical index with t >= t_s
    std::size_t physical(std::size_t logical) const {
        return (head_ + capacity_ - count_ + logical) % capacity_;
    }

    mutable std::mutex mutex_;
    std::size_t capacity_;
    std::vector<double> t_;
    std::vector<float> v_;              // capacity * kCount, row per sample
    std::size_t head_ = 0, count_ = 0;  // head = next write position
    std::uint64_t pushed_ = 0;
    std::atomic<std::uint64_t> revision_{0};
};

}  // namespace tensorcal::ui
