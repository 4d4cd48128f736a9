// SPDX-License-Identifier: GPL-3.0-or-later
#include "session/ring_buffer.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "tensorcal/tensor.h"

namespace tensorcal::ui {

LiveRing::LiveRing(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 16)) {
    allocate();
}

void LiveRing::allocate() {
    t_.assign(capacity_, 0.0);
    v_.assign(capacity_ * channel::kCount, 0.0f);
    for (int l = 0; l < kLevels; ++l) {
        blocks_[l] = (capacity_ >> kShift[l]) + 2;
        ext_[l].assign(blocks_[l] * channel::kCount, Extreme{0.0f, 0.0f, 0, 0});
    }
}

void LiveRing::clear(std::size_t capacity) {
    {
        std::lock_guard lock(mutex_);
        if (capacity > 0 && capacity != capacity_) {
            capacity_ = std::max<std::size_t>(capacity, 16);
            allocate();
        }
        count_ = 0;
        pushed_ = 0;
    }
    revision_.fetch_add(1, std::memory_order_release);
}

void LiveRing::push(std::span<const Sample> samples, const ArrayGeometry& geometry,
                    const ArrayCorrection& correction, const TemperatureTerms* terms) {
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
        // Components, totals and invariants alike: all raw or all corrected.
        const Readings r = corrected ? applyCorrection(correction, terms, s) : s.b_nT;
        for (int i = 0; i < kMaxSensors; ++i) {
            if (!s.measured(i)) {
                complete = complete && i >= sensors;
                continue;
            }
            const Eigen::Vector3d& b = r[static_cast<std::size_t>(i)];
            for (int a = 0; a < 3; ++a) row[channel::component(i, a)] = static_cast<float>(b(a));
            row[channel::total(i)] = static_cast<float>(b.norm());
        }
        if (!complete) continue;
        const Invariants inv = invariants(gradientTensor(geometry, r));
        row[channel::kCT] = static_cast<float>(inv.CT_nT_m);
        row[channel::kI1] = static_cast<float>(inv.I1);
        row[channel::kI2] = static_cast<float>(inv.I2);
    }
    {
        std::lock_guard lock(mutex_);
        for (std::size_t k = 0; k < samples.size(); ++k) {
            const std::size_t at = static_cast<std::size_t>(pushed_ % capacity_);
            const float* row = rows.data() + k * channel::kCount;
            t_[at] = samples[k].t_s;
            for (int ch = 0; ch < channel::kCount; ++ch)
                v_[static_cast<std::size_t>(ch) * capacity_ + at] = row[ch];
            for (int l = 0; l < kLevels; ++l) {
                const std::uint64_t block = pushed_ >> kShift[l];
                const auto offset = static_cast<std::uint16_t>(pushed_ - (block << kShift[l]));
                Extreme* e = ext_[l].data() + static_cast<std::size_t>(block % blocks_[l]);
                for (int ch = 0; ch < channel::kCount; ++ch, e += blocks_[l]) {
                    if (offset == 0) *e = Extreme{kNaN, kNaN, 0, 0};  // a new block starts
                    const float v = row[ch];
                    if (std::isnan(v)) continue;
                    if (std::isnan(e->min) || v < e->min) {
                        e->min = v;
                        e->imin = offset;
                    }
                    if (std::isnan(e->max) || v > e->max) {
                        e->max = v;
                        e->imax = offset;
                    }
                }
            }
            ++pushed_;
            count_ = std::min(count_ + 1, capacity_);
        }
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
    const std::uint64_t first = pushed_ - count_;  // absolute index of logical 0
    auto point = [&](std::uint64_t j) {
        return QPointF(t_[static_cast<std::size_t>(j % capacity_)], value(ch, j));
    };
    const std::size_t buckets = static_cast<std::size_t>(std::max(max_points, 1));
    if (n <= 2 * buckets) {
        out.reserve(static_cast<qsizetype>(n));
        for (std::uint64_t j = first + lo; j < first + hi; ++j)
            if (!std::isnan(value(ch, j))) out.append(point(j));
        return n;
    }
    // Min and max per bucket, in the order they occur: the envelope survives decimation.
    // Each bucket is covered left to right by the largest aligned blocks that fit, and raw
    // values at its ragged ends; strict comparisons keep the first extreme, as a scan would.
    out.reserve(static_cast<qsizetype>(2 * buckets));
    std::size_t reads = 0;
    const float* values = v_.data() + static_cast<std::size_t>(ch) * capacity_;
    for (std::size_t b = 0; b < buckets; ++b) {
        const std::uint64_t a = first + lo + n * b / buckets;
        const std::uint64_t e = first + lo + n * (b + 1) / buckets;
        // Ring positions relative to the bucket start: one division per level per bucket,
        // not one per read (the walk is otherwise dominated by them).
        const std::size_t a_at = static_cast<std::size_t>(a % capacity_);
        std::uint64_t a_block[kLevels];
        std::size_t a_slot[kLevels];
        for (int l = 0; l < kLevels; ++l) {
            a_block[l] = a >> kShift[l];
            a_slot[l] = static_cast<std::size_t>(a_block[l] % blocks_[l]);
        }
        float vmin = std::numeric_limits<float>::quiet_NaN(), vmax = vmin;
        std::uint64_t imin = e, imax = e;
        for (std::uint64_t j = a; j < e;) {
            int l = kLevels - 1;
            while (l >= 0 && ((j & ((std::uint64_t(1) << kShift[l]) - 1)) != 0 ||
                              j + (std::uint64_t(1) << kShift[l]) > e))
                --l;
            ++reads;
            if (l < 0) {
                std::size_t at = a_at + static_cast<std::size_t>(j - a);
                if (at >= capacity_) at -= capacity_;
                const float v = values[at];
                if (!std::isnan(v)) {
                    if (imin == e || v < vmin) {
                        vmin = v;
                        imin = j;
                    }
                    if (imax == e || v > vmax) {
                        vmax = v;
                        imax = j;
                    }
                }
                ++j;
                continue;
            }
            std::size_t slot = a_slot[l] + static_cast<std::size_t>((j >> kShift[l]) - a_block[l]);
            if (slot >= blocks_[l]) slot -= blocks_[l];
            const Extreme& x = ext_[l][static_cast<std::size_t>(ch) * blocks_[l] + slot];
            if (!std::isnan(x.min)) {
                if (imin == e || x.min < vmin) {
                    vmin = x.min;
                    imin = j + x.imin;
                }
                if (imax == e || x.max > vmax) {
                    vmax = x.max;
                    imax = j + x.imax;
                }
            }
            j += std::uint64_t(1) << kShift[l];
        }
        if (imin == e) continue;
        // The first and the last bucket also keep their edge samples: the curve then ends
        // at the newest value, not at an extreme up to one column earlier.
        std::uint64_t keep[4] = {std::min(imin, imax), std::max(imin, imax), e, e};
        if (b == 0 && !std::isnan(value(ch, a))) keep[2] = a;
        if (b + 1 == buckets && !std::isnan(value(ch, e - 1))) keep[3] = e - 1;
        std::sort(std::begin(keep), std::end(keep));
        for (int k = 0; k < 4 && keep[k] != e; ++k)
            if (k == 0 || keep[k] != keep[k - 1]) out.append(point(keep[k]));
    }
    return reads;
}

}  // namespace tensorcal::ui
