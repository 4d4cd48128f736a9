#include "ring_buffer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tensorcal/tensor.h"

namespace tensorcal::ui {

LiveRing::LiveRing(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 16)) {
    t_.assign(capacity_, 0.0);
    v_.assign(capacity_ * channel::kCount, 0.0f);
}

void LiveRing::clear(std::size_t capacity) {
    {
        std::lock_guard lock(mutex_);
        if (capacity > 0 && capacity != capacity_) {
            capacity_ = std::max<std::size_t>(capacity, 16);
            t_.assign(capacity_, 0.0);
            v_.assign(capacity_ * channel::kCount, 0.0f);
        }
        head_ = count_ = 0;
        pushed_ = 0;
    }
    revision_.fetch_add(1, std::memory_order_release);
}

void LiveRing::push(std::span<const Sample> samples, const ArrayGeometry& geometry,
                    const ArrayCorrection& correction) {
    if (samples.empty()) return;
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    const int sensors = std::min(geometry.sensorCount(), kMaxSensors);
    const bool corrected = static_cast<int>(correction.sensors.size()) >= sensors;
    // Derive outside the lock: the plot never waits for the arithmetic.
    std::vector<float> rows(samples.size() * channel::kCount, kNaN);
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const Sample& s = samples[k];
        float* row = rows.data() + k * channel::kCount;
        bool complete = geometry.hasTensor();
        for (int i = 0; i < kMaxSensors; ++i) {
            if (!s.measured(i)) {
                complete = complete && i >= sensors;
                continue;
            }
            const Eigen::Vector3d& b = s.b_nT[static_cast<std::size_t>(i)];
            for (int a = 0; a < 3; ++a) row[channel::component(i, a)] = static_cast<float>(b(a));
            row[channel::total(i)] = static_cast<float>(b.norm());
        }
        if (!complete) continue;
        const Readings r = corrected ? applyCorrection(correction, s.b_nT) : s.b_nT;
        const Invariants inv = invariants(gradientTensor(geometry, r));
        row[channel::kCT] = static_cast<float>(inv.CT_nT_m);
        row[channel::kI1] = static_cast<float>(inv.I1);
        row[channel::kI2] = static_cast<float>(inv.I2);
    }
    {
        std::lock_guard lock(mutex_);
        for (std::size_t k = 0; k < samples.size(); ++k) {
            t_[head_] = samples[k].t_s;
            std::copy_n(rows.data() + k * channel::kCount, channel::kCount,
                        v_.data() + head_ * channel::kCount);
            head_ = (head_ + 1) % capacity_;
            count_ = std::min(count_ + 1, capacity_);
        }
        pushed_ += samples.size();
    }
    revision_.fetch_add(1, std::memory_order_release);
}

std::uint64_t LiveRing::totalPushed() const {
    std::lock_guard lock(mutex_);
    return pushed_;
}

std::size_t LiveRing::size() const {
    std::lock_guard lock(mutex_);
    return count_;
}

std::size_t LiveRing::capacity() const {
    std::lock_guard lock(mutex_);
    return capacity_;
}

bool LiveRing::timeRange(double* first_s, double* last_s) const {
    std::lock_guard lock(mutex_);
    if (count_ == 0) return false;
    *first_s = t_[physical(0)];
    *last_s = t_[physical(count_ - 1)];
    return true;
}

std::size_t LiveRing::lowerBound(double t_s) const {
    std::size_t lo = 0, hi = count_;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (t_[physical(mid)] < t_s)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

std::size_t LiveRing::visible(int ch, double t0_s, double t1_s, int max_points,
                              QVector<QPointF>& out) const {
    out.clear();
    if (ch < 0 || ch >= channel::kCount) return 0;
    std::lock_guard lock(mutex_);
    if (count_ == 0) return 0;
    // One point beyond each edge, so the curve reaches the axis ends.
    std::size_t lo = lowerBound(t0_s);
    std::size_t hi = lowerBound(t1_s);
    if (lo > 0) --lo;
    hi = std::min(hi + 1, count_);
    if (hi <= lo) return 0;
    const std::size_t n = hi - lo;
    auto value = [&](std::size_t logical) {
        return v_[physical(logical) * channel::kCount + static_cast<std::size_t>(ch)];
    };
    const std::size_t buckets = static_cast<std::size_t>(std::max(max_points, 1));
    if (n <= 2 * buckets) {
        out.reserve(static_cast<qsizetype>(n));
        for (std::size_t i = lo; i < hi; ++i) {
            const float v = value(i);
            if (!std::isnan(v)) out.append(QPointF(t_[physical(i)], v));
        }
        return n;
    }
    // Min and max per bucket, in the order they occur: the envelope survives decimation.
    out.reserve(static_cast<qsizetype>(2 * buckets));
    for (std::size_t b = 0; b < buckets; ++b) {
        const std::size_t a = lo + n * b / buckets, e = lo + n * (b + 1) / buckets;
        std::size_t imin = e, imax = e;
        for (std::size_t i = a; i < e; ++i) {
            const float v = value(i);
            if (std::isnan(v)) continue;
            if (imin == e || v < value(imin)) imin = i;
            if (imax == e || v > value(imax)) imax = i;
        }
        if (imin == e) continue;
        const std::size_t first = std::min(imin, imax), second = std::max(imin, imax);
        out.append(QPointF(t_[physical(first)], value(first)));
        if (second != first) out.append(QPointF(t_[physical(second)], value(second)));
    }
    return n;
}

}  // namespace tensorcal::ui
