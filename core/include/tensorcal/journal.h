// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Session journal: every acquired sample is appended to an on-disk file in the log format as
// it arrives; a writer thread flushes it at least every flush_interval_s (and fsyncs), so a
// crash, a kill or an unplug loses at most that much. recoverJournal() reads a journal back
// after a crash: a truncated final row (no line end) is dropped and the recovery says so.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/message.h"
#include "tensorcal/status.h"

namespace tensorcal {

struct JournalOptions {
    double flush_interval_s = 0.25;  // the writer thread's period (must be in (0, 1])
    bool fsync = true;               // fsync after each flush (at most once per second)
    // A `segment` column from the first row, for marks made while the journal is open
    // (setSegmentNames() names them); without it, a header with no segment has none.
    bool segment_column = false;
};

class JournalWriter {
  public:
    JournalWriter() = default;
    ~JournalWriter();
    JournalWriter(const JournalWriter&) = delete;
    JournalWriter& operator=(const JournalWriter&) = delete;

    // Creates `path` (truncating) and writes the log header of `header` (its metadata,
    // geometry and column flags; its samples are ignored). Starts the writer thread.
    Status open(const std::string& path, const Dataset& header, const JournalOptions& options = {});
    // Any thread: formats the rows now, the writer thread writes them.
    void append(std::span<const Sample> samples);
    // Any thread: the names of the samples' segment indices from now on (index k names
    // Sample::segment == k), so a mark made after open() reaches the file.
    void setSegmentNames(std::vector<std::string> names);
    Status flush();  // writes what is pending now (any thread)
    Status close();  // flushes, stops the thread, closes the file

    bool isOpen() const { return file_ != nullptr; }
    std::string path() const { return path_; }
    std::uint64_t appended() const { return appended_.load(); }
    std::uint64_t written() const { return written_.load(); }  // rows handed to the OS
    std::uint64_t syncs() const { return syncs_.load(); }      // fsyncs that succeeded
    Status lastError() const;

  private:
    void run();
    void sync();  // fsync the file, counted in syncs_

    std::string path_;
    JournalOptions options_;
    Dataset header_;  // rows are formatted from it; its segment names under names_mutex_
    std::mutex names_mutex_;
    bool segment_column_ = false;
    std::FILE* file_ = nullptr;
    mutable std::mutex mutex_;  // pending_, rows_pending_, error_
    std::mutex file_mutex_;     // the FILE, one flusher at a time
    std::condition_variable wake_;
    std::string pending_;
    std::uint64_t rows_pending_ = 0;
    Status error_;
    bool stop_ = false;
    std::thread thread_;
    std::atomic<std::uint64_t> appended_{0}, written_{0}, syncs_{0};
    double since_sync_s_ = 0.0;
};

struct JournalRecovery {
    Status status;
    Dataset log;
    bool truncated_row_dropped = false;
    std::int64_t dropped_line = 0;  // 1-based line of the dropped row
    std::int64_t skipped_rows = 0;  // unparsable complete rows (reported, skipped)
    std::vector<Message> messages;  // what the operator is told, as data (JournalRecovered ...)
    std::string message;            // the same in English, one sentence after the other
};

JournalRecovery recoverJournal(const std::string& path);

}  // namespace tensorcal
