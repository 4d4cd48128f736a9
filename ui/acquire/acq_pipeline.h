// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Where acquired samples go, from any thread: the session store (everything), the live ring
// (bounded, for the plots) and the session journal (on disk, flushed by its own thread).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>

#include "session/ring_buffer.h"
#include "tensorcal/calibration.h"
#include "tensorcal/journal.h"

namespace tensorcal::ui {

class SessionStore;

class AcqPipeline {
  public:
    AcqPipeline(SessionStore* store, LiveRing* ring);

    // Any thread, in arrival order (one producer at a time).
    void push(std::span<const Sample> samples);
    // GUI thread, no source running. The journal (may be null) receives every sample pushed.
    // It learns the store's segment names, so the marks reach the disk too.
    void setJournal(JournalWriter* journal);
    JournalWriter* journal() const { return journal_.load(); }
    void setGeometry(const ArrayGeometry& geometry);
    // GUI thread. The live plots' values: raw readings, or corrected with the session's
    // calibration. Re-derives what the ring holds from the store, so no plot mixes the two.
    void setCorrected(bool corrected);
    bool corrected() const { return corrected_.load(); }
    void rederive();  // after a new calibration, with corrected values shown

    // Any thread. Samples pushed from now on carry this segment (an index from
    // SessionStore::segmentIndex: "background", "target"); -1 = none, as they came.
    void setSegmentMark(int segment) { mark_.store(segment); }
    // GUI thread. Marks the samples from now on with segment `name` ("background", "target";
    // empty: none), telling the journal the name first.
    void markSegment(const std::string& name);
    int segmentMark() const { return mark_.load(); }

    std::uint64_t pushed() const { return pushed_.load(std::memory_order_acquire); }
    // Steady-clock time of the last push (for input-to-plot latency).
    std::chrono::steady_clock::time_point lastPush() const;
    SessionStore* store() const { return store_; }
    LiveRing* ring() const { return ring_; }

  private:
    SessionStore* store_;
    LiveRing* ring_;
    std::atomic<JournalWriter*> journal_{nullptr};
    // The session's calibration when corrected values are shown, else null.
    std::shared_ptr<const CalibrationResult> liveCalibration() const;
    void pushToRing(std::span<const Sample> samples, const ArrayGeometry& geometry);
    std::mutex push_mutex_;  // one push or re-derivation at a time: the ring stays in order
    std::atomic<bool> corrected_{false};
    std::atomic<int> mark_{-1};
    mutable std::mutex mutex_;
    ArrayGeometry geometry_ = crossGeometry();
    std::atomic<std::uint64_t> pushed_{0};
    std::atomic<std::int64_t> last_push_ns_{0};
};

}  // namespace tensorcal::ui
