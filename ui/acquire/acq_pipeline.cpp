// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/acq_pipeline.h"

#include <vector>

#include "session/session_store.h"

namespace tensorcal::ui {

AcqPipeline::AcqPipeline(SessionStore* store, LiveRing* ring) : store_(store), ring_(ring) {}

void AcqPipeline::setJournal(JournalWriter* journal) {
    if (journal) journal->setSegmentNames(store_->segmentNames());
    journal_.store(journal);
}

void AcqPipeline::markSegment(const std::string& name) {
    const int index = name.empty() ? -1 : store_->segmentIndex(name);
    if (JournalWriter* j = journal_.load(); j && index >= 0)
        j->setSegmentNames(store_->segmentNames());
    mark_.store(index);
}

void AcqPipeline::setGeometry(const ArrayGeometry& geometry) {
    std::lock_guard lock(mutex_);
    geometry_ = geometry;
}

std::shared_ptr<const CalibrationResult> AcqPipeline::liveCalibration() const {
    return corrected_.load() ? store_->calibration() : nullptr;
}

void AcqPipeline::pushToRing(std::span<const Sample> samples, const ArrayGeometry& geometry) {
    // The temperature terms too: a warm-up must not reappear in the corrected plot.
    const auto cal = liveCalibration();
    const TemperatureTerms* terms =
        cal && cal->temperature && cal->temperature->identifiable ? &*cal->temperature : nullptr;
    ring_->push(samples, geometry, cal ? cal->correction : ArrayCorrection{}, terms);
}

void AcqPipeline::setCorrected(bool corrected) {
    if (corrected_.exchange(corrected) != corrected) rederive();
}

void AcqPipeline::rederive() {
    if (!ring_) return;
    std::lock_guard push_lock(push_mutex_);
    ArrayGeometry geometry;
    {
        std::lock_guard lock(mutex_);
        geometry = geometry_;
    }
    const std::size_t n = store_->size(), keep = std::min(n, ring_->capacity());
    std::vector<Sample> tail;
    store_->copySamples(n - keep, keep, tail);
    ring_->clear();
    pushToRing(tail, geometry);
}

void AcqPipeline::push(std::span<const Sample> input) {
    if (input.empty()) return;
    std::lock_guard push_lock(push_mutex_);
    // A segment mark is stamped on a copy; unmarked samples pass through uncopied.
    std::vector<Sample> marked;
    if (const int mark = mark_.load(); mark >= 0) {
        marked.assign(input.begin(), input.end());
        for (Sample& s : marked) s.segment = mark;
    }
    const std::span<const Sample> samples =
        marked.empty() ? input : std::span<const Sample>(marked);
    // The journal first: what reaches the store is already on its way to the disk.
    if (JournalWriter* j = journal_.load()) j->append(samples);
    store_->append(samples);
    ArrayGeometry geometry;
    {
        std::lock_guard lock(mutex_);
        geometry = geometry_;
    }
    // Raw unless the operator chose corrected values (and a calibration exists).
    if (ring_) pushToRing(samples, geometry);
    pushed_.fetch_add(samples.size(), std::memory_order_release);
    last_push_ns_.store(std::chrono::steady_clock::now().time_since_epoch().count());
}

std::chrono::steady_clock::time_point AcqPipeline::lastPush() const {
    return std::chrono::steady_clock::time_point(
        std::chrono::steady_clock::duration(last_push_ns_.load()));
}

}  // namespace tensorcal::ui
