// SPDX-License-Identifier: GPL-3.0-or-later
// Session journal writer and crash recovery.
#include "tensorcal/journal.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

#include "tensorcal/log_io.h"

namespace tensorcal {

JournalWriter::~JournalWriter() {
    close();
}

Status JournalWriter::open(const std::string& path, const Dataset& header,
                           const JournalOptions& options) {
    close();
    if (!(options.flush_interval_s > 0.0 && options.flush_interval_s <= 1.0))
        return Status::error(StatusCode::BadInput, "journal flush_interval_s must be in (0, 1]");
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return Status::error(StatusCode::IoError, "cannot create journal " + path);
    header_ = header;
    header_.samples.clear();
    header_.extra_names.clear();
    header_.extra_values.clear();
    segment_column_ = options.segment_column || !header_.segment_names.empty();
    // The column exists from the header on; an empty name stands in until a mark names one
    // (a row without a segment writes an empty cell either way).
    if (segment_column_ && header_.segment_names.empty()) header_.segment_names = {""};
    const std::string text = logHeaderText(header_);
    if (std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fflush(f) != 0) {
        std::fclose(f);
        return Status::error(StatusCode::IoError, "cannot write journal " + path);
    }
    path_ = path;
    options_ = options;
    file_ = f;
    error_ = Status::success();
    stop_ = false;
    appended_ = 0;
    written_ = 0;
    syncs_ = 0;
    since_sync_s_ = 0.0;
    thread_ = std::thread([this] { run(); });
    return Status::success();
}

void JournalWriter::append(std::span<const Sample> samples) {
    if (!file_ || samples.empty()) return;
    std::string rows;
    rows.reserve(samples.size() * 160);
    const std::uint64_t first = appended_.fetch_add(samples.size());
    {
        std::lock_guard names(names_mutex_);
        for (std::size_t k = 0; k < samples.size(); ++k)
            rows += logRowText(header_, samples[k], static_cast<std::size_t>(first + k));
    }
    std::lock_guard lock(mutex_);
    pending_ += rows;
    rows_pending_ += samples.size();
}

void JournalWriter::setSegmentNames(std::vector<std::string> names) {
    std::lock_guard lock(names_mutex_);
    if (!segment_column_) return;  // the header has no column for them
    if (names.empty()) names = {""};
    header_.segment_names = std::move(names);
}

Status JournalWriter::flush() {
    std::lock_guard file_lock(file_mutex_);
    if (!file_) return Status::success();
    std::string chunk;
    std::uint64_t rows = 0;
    {
        std::lock_guard lock(mutex_);
        chunk.swap(pending_);
        rows = rows_pending_;
        rows_pending_ = 0;
    }
    if (!chunk.empty()) {
        if (std::fwrite(chunk.data(), 1, chunk.size(), file_) != chunk.size() ||
            std::fflush(file_) != 0) {
            std::lock_guard lock(mutex_);
            error_ = Status::error(StatusCode::IoError, "journal write failed: " + path_);
            return error_;
        }
        written_ += rows;
    }
    since_sync_s_ += options_.flush_interval_s;
    if (options_.fsync && since_sync_s_ >= 1.0) {
        since_sync_s_ = 0.0;
        sync();  // power loss: at most a second lost
    }
    return Status::success();
}

void JournalWriter::sync() {
    if (::fsync(fileno(file_)) == 0) ++syncs_;
}

void JournalWriter::run() {
    const auto period = std::chrono::duration<double>(options_.flush_interval_s);
    std::unique_lock lock(mutex_);
    while (!stop_) {
        wake_.wait_for(lock, period, [this] { return stop_; });
        lock.unlock();
        flush();
        lock.lock();
    }
}

Status JournalWriter::close() {
    if (!file_) return Status::success();
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    Status s = flush();
    std::lock_guard file_lock(file_mutex_);
    if (options_.fsync) sync();
    if (std::fclose(file_) != 0 && s.ok())
        s = Status::error(StatusCode::IoError, "journal close failed: " + path_);
    file_ = nullptr;
    return s;
}

Status JournalWriter::lastError() const {
    std::lock_guard lock(mutex_);
    return error_;
}

JournalRecovery recoverJournal(const std::string& path) {
    JournalRecovery r;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        r.status = Status::error(StatusCode::IoError, "cannot open journal " + path);
        r.message = r.status.message;
        return r;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    std::string text = buffer.str();
    // The writer only ever writes whole lines: a line without its end was cut by the crash.
    if (!text.empty() && text.back() != '\n') {
        const std::size_t cut = text.rfind('\n');
        r.dropped_line = std::count(text.begin(), text.end(), '\n') + 1;
        text.resize(cut == std::string::npos ? 0 : cut + 1);
        r.truncated_row_dropped = true;
    }
    LogReadOptions options;
    options.skip_bad_rows = true;
    LogReadResult read = parseLog(text, path, options);
    r.status = read.status;
    r.skipped_rows = read.skipped_rows;
    if (!read.status.ok()) {
        r.message = "The journal cannot be recovered: " + read.status.message;
        return r;
    }
    r.log = std::move(read.log);
    r.messages.push_back(
        makeMessage(MessageCode::JournalRecovered,
                    {MessageArg::count("n", static_cast<std::int64_t>(r.log.samples.size())),
                     MessageArg::str("file", path)}));
    if (r.truncated_row_dropped)
        r.messages.push_back(makeMessage(MessageCode::JournalRowCutOff,
                                         {MessageArg::count("line", r.dropped_line)}));
    if (r.skipped_rows > 0)
        r.messages.push_back(makeMessage(MessageCode::JournalRowsSkipped,
                                         {MessageArg::count("n", r.skipped_rows),
                                          MessageArg::str("first", read.first_skipped)}));
    for (const std::string& line : renderEnglish(r.messages))
        r.message += (r.message.empty() ? "" : " ") + line;
    return r;
}

}  // namespace tensorcal
