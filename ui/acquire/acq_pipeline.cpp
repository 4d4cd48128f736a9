// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/acq_pipeline.h"

#include "session/session_store.h"

namespace tensorcal::ui {

AcqPipeline::AcqPipeline(SessionStore* store, LiveRing* ring) : store_(store), ring_(ring) {}

void AcqPipeline::setGeometry(const ArrayGeometry& geometry) {
    std::lock_guard lock(mutex_);
    geometry_ = geometry;
}

void AcqPipeline::push(std::span<const Sample> samples) {
    if (samples.empty()) return;
    // The journal first: what reaches the store is already on its way to the disk.
    if (JournalWriter* j = journal_.load()) j->append(samples);
    store_->append(samples);
    ArrayGeometry geometry;
    {
        std::lock_guard lock(mutex_);
        geometry = geometry_;
    }
    // The live C_T uses the current calibration when there is one (else raw readings).
    const auto calibration = store_->calibration();
    const ArrayCorrection correction = calibration ? calibration->correction : ArrayCorrection{};
    if (ring_) ring_->push(samples, geometry, correction);
    pushed_.fetch_add(samples.size(), std::memory_order_release);
    last_push_ns_.store(std::chrono::steady_clock::now().time_since_epoch().count());
}

std::chrono::steady_clock::time_point AcqPipeline::lastPush() const {
    return std::chrono::steady_clock::time_point(
        std::chrono::steady_clock::duration(last_push_ns_.load()));
}

}  // namespace tensorcal::ui
