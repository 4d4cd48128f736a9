// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A bounded ring of the values the live plots show, derived once per sample as it arrives:
// 12 components, 4 totals, C_T, I1, I2. Producers push from any thread under a short lock;
// the plot copies only the visible range, decimated to min and max per pixel column.
// Min/max of aligned blocks of 16, 256 and 4096 samples are kept up to date on push (O(1)
// per sample), so decimating a window costs O(columns), not O(samples in the window).
#include <QPointF>
#include <QVector>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/model.h"
#include "tensorcal/site_model.h"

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
    // (identity = raw), NaN when a sensor of the geometry is not measured. With `terms`, each
    // sensor is corrected at its own temperature (as tensorcal-cli apply does).
    void push(std::span<const Sample> samples, const ArrayGeometry& geometry,
              const ArrayCorrection& correction, const TemperatureTerms* terms = nullptr);
    // Drops everything; a new capacity (0 = keep) for a loaded log that should fit whole.
    void clear(std::size_t capacity = 0);

    std::uint64_t revision() const { return revision_.load(std::memory_order_acquire); }
    std::uint64_t totalPushed() const;
    std::size_t size() const;
    std::size_t capacity() const;
    bool timeRange(double* first_s, double* last_s) const;

    // Points of `channel` with t in [t0_s, t1_s] (plus one either side so lines reach the
    // edges): entries [lo, hi) of the ring, n = hi - lo. More than 2 * max_points: bucket b
    // is entries [lo + n * b / max_points, lo + n * (b + 1) / max_points), and gives its
    // first minimum and first maximum in time order (one point if they coincide), the
    // first bucket also its first entry and the last bucket its last entry. NaN
    // values are skipped. Returns the number of values and block extremes read (the work).
    std::size_t visible(int channel, double t0_s, double t1_s, int max_points,
                        QVector<QPointF>& out) const;

  private:
    // Extremes of one block of one channel; min NaN = no value. Offsets from the block start.
    struct Extreme {
        float min, max;
        std::uint16_t imin, imax;
    };
    static constexpr int kLevels = 3;
    static constexpr int kShift[kLevels] = {4, 8, 12};  // blocks of 16, 256, 4096 samples

    void allocate();
    std::size_t lowerBound(double t_s) const;  // first logical index with t >= t_s
    // Samples are numbered from the last clear (absolute index); the ring holds the last
    // count_ of them, sample j at j % capacity_.
    std::size_t physical(std::size_t logical) const {
        return static_cast<std::size_t>((pushed_ - count_ + logical) % capacity_);
    }
    float value(int ch, std::uint64_t absolute) const {
        return v_[static_cast<std::size_t>(ch) * capacity_ +
                  static_cast<std::size_t>(absolute % capacity_)];
    }

    mutable std::mutex mutex_;
    std::size_t capacity_;
    std::vector<double> t_;
    std::vector<float> v_;  // channel-major: v_[channel * capacity + physical]
    // Block extremes per level: [channel * blocks_[L] + block % blocks_[L]]. One block more
    // than fits in the ring, so a block still inside the ring is never overwritten.
    std::vector<Extreme> ext_[kLevels];
    std::size_t blocks_[kLevels] = {};
    std::size_t count_ = 0;
    std::uint64_t pushed_ = 0;  // since the last clear; the next write goes to pushed_ % capacity_
    std::atomic<std::uint64_t> revision_{0};
};

}  // namespace tensorcal::ui
