// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// tensorcal log v1: UTF-8 CSV with `# key=value` metadata, a header row, one row per sample.
// See docs/formats.md "Log". Errors name file:line:column and what was expected.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/status.h"

namespace tensorcal {

// Accepted: an optional UTF-8 byte-order mark (skipped), LF or CRLF line endings, blank
// lines and `#` comment lines between rows, spaces around cells. Rejected with
// FILE:LINE:COL: text or NaN/inf in a number cell, |value| > kMaxLogValue, too few or too
// many cells, a sensor with only some of its three cells filled, duplicate or empty column
// names, missing required columns (t and b<i>x,y,z for every sensor of the layout), an
// unknown version, UTF-16, and (unless allow_empty) a log with no data rows.
inline constexpr double kMaxLogValue = 1e9;  // nT; beyond any fluxgate's range
// Temperature cells (temp_C, temp<i>_C) outside this range are rejected.
inline constexpr double kMinLogTemp_C = -273.15, kMaxLogTemp_C = 1000.0;
// Attitude cells qw,qx,qy,qz: all four or none; a unit quaternion to kUnitQuaternionTolerance.

// Limits that keep hostile input from hanging the reader or exhausting memory; each is
// refused with a FILE[:LINE] message (docs/formats.md "Limits").
inline constexpr std::size_t kMaxLogBytes = std::size_t(2) << 30;   // whole file or stream
inline constexpr std::size_t kMaxLineBytes = std::size_t(1) << 20;  // any one line
inline constexpr std::size_t kMaxMetadataBytes = 64 * 1024;  // the `#` lines before the header
inline constexpr std::size_t kMaxColumns = 4096;             // header columns
inline constexpr double kMinBaseline_m = 1e-3, kMaxBaseline_m = 1e3;  // metadata baseline_m
inline constexpr const char* kBaselineRangeText = "0.001..1000 m";
// The one rule for a cross's baseline, shared by every reader and writer (log metadata,
// calibration-file geometry, import): finite and within kMinBaseline_m..kMaxBaseline_m (a
// denormal or astronomic baseline passes as a number but wrecks every gradient).
bool baselineInRange(double baseline_m);

inline constexpr std::size_t kListedSkippedRows = 5;  // skipped rows whose lines are kept

struct LogReadOptions {
    bool skip_bad_rows = false;  // report and skip unparsable rows instead of failing
    bool allow_empty = false;    // a header without rows is ok (journals just started)
    // Rows are parsed in this many threads, the text split at line starts; the result is the
    // same bit for bit. 0: up to 4 (one per core) for texts of several MB, 1: the caller's
    // thread only. With a progress callback it is always 1.
    int threads = 0;
    // Called every ~64k rows with bytes read and total bytes; return false to cancel.
    std::function<bool(std::uint64_t done, std::uint64_t total)> progress;
    // readLog: also the SHA-256 of exactly the bytes read (LogReadResult::sha256), so a
    // provenance hash never needs a second open (a FIFO can be read only once).
    bool sha256 = false;
};

struct LogReadResult {
    Status status;
    Dataset log;
    std::int64_t skipped_rows = 0;
    std::string first_skipped;                // message of the first skipped row
    std::vector<std::int64_t> skipped_lines;  // lines of the first kListedSkippedRows skipped
    std::string sha256;  // with LogReadOptions::sha256: lowercase hex of the bytes read
};

LogReadResult readLog(const std::string& path, const LogReadOptions& options = {});
LogReadResult parseLog(std::string_view text, const std::string& name,
                       const LogReadOptions& options = {});

// Rows handed over block by block instead of kept (readLogRows): memory stays O(block) however
// long the log, for a pass that needs each row once (tensorcal-cli invariants).
struct LogRowBlock {
    int range = 0;  // the text is split into ranges at line starts, parsed in parallel
    std::span<const Sample> samples;  // consecutive rows of that range, file order
    // Sample::segment indexes these: the segment names this range has seen so far (each
    // range names its own, so indices differ between ranges).
    std::span<const std::string> segment_names;
};

class LogRowSink {
  public:
    virtual ~LogRowSink() = default;
    // Once, after the header and before any row: the header (metadata, geometry, column
    // flags; no samples) and, per range, an estimate of its rows. false cancels the read.
    virtual bool begin(const Dataset& header, std::span<const std::size_t> estimated_rows) = 0;
    // A block of rows (never empty). Ranges run at the same time on threads of their own; one
    // range's blocks come in order on one thread. false cancels the read.
    virtual bool rows(const LogRowBlock& block) = 0;
    // Asked after begin(). false: the sink never reads Sample::line, so the rows carry line 0
    // and ranges after the first start at once instead of counting the lines before them
    // first (a second read of those bytes); messages still name the file's line, counted
    // only when one is needed.
    virtual bool needsLines() const { return true; }
};

// readLog/parseLog with the rows handed to `sink` instead of kept: the same checks, messages,
// skipped rows and Status, the same Sample values and lines (unless the sink declines them:
// LogRowSink::needsLines). LogReadResult::log holds the
// header only (no samples, extra cells or segment names). After an error the rows already
// handed over are to be discarded: a later range may have delivered rows past it.
LogReadResult readLogRows(const std::string& path, const LogReadOptions& options, LogRowSink& sink);
LogReadResult parseLogRows(std::string_view text, const std::string& name,
                           const LogReadOptions& options, LogRowSink& sink);

// Shortest representation that reads back bit-identical.
std::string formatNumber(double value);

// The header block and header row, then rows (an incremental writer for journals).
std::string logHeaderText(const Dataset& log);
std::string logRowText(const Dataset& log, const Sample& sample, std::size_t row);

// The reader's rules for one row of `log` (the 0-based `row`), for every writer of readings
// (the log, Geosoft XYZ): finite time, each sensor all or nothing and |b| <= kMaxLogValue,
// |f_ref| <= kMaxLogValue, temperatures in range, unit attitudes. BadInput "row N (t = T s):
// WHY".
Status checkLogRow(const Dataset& log, const Sample& sample, std::size_t row);

// Writes the whole log atomically (temporary file + rename). Refuses (BadInput, nothing
// written) a value the reader would refuse: NaN or infinite time, |b| or |f_ref| > kMaxLogValue,
// and a header (baseline, metadata, columns) parseLog() refuses.
Status writeLog(const std::string& path, const Dataset& log);

// Incremental atomic writer: data goes to a temporary file in the target's folder; commit()
// fsyncs and renames it over `path`. Destroyed without commit(), it removes the temporary.
// The temporary is unnamed where the file system allows (O_TMPFILE: nothing is left behind
// even by kill -9), else `PATH.tmp-XXXXXX` created exclusively and locked while in use;
// unlocked leftovers of that pattern (from a killed run) are removed on the next write. An
// existing target that is not a regular file (device, FIFO, folder) is refused.
class AtomicFileWriter {
  public:
    explicit AtomicFileWriter(std::string path);
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
    Status status() const { return status_; }  // first error so far
    void write(std::string_view bytes);
    Status commit();

  private:
    std::string path_, temp_;  // temp_ empty while the temporary is unnamed
    int fd_ = -1;
    int slot_ = -1;  // in the signal-cleanup registry while temp_ is named
    Status status_;
};

// Writes `contents` to `path` atomically: temporary file in the same folder, fsync, rename.
Status writeFileAtomically(const std::string& path, std::string_view contents);

// Refuses, before anything is computed, outputs that would destroy an input or each other:
// an output that is the same file as an input (same device and inode, whatever the names),
// two outputs naming one file, or an existing output that is not a regular file. BadInput
// with a message naming both paths.
Status checkOutputPaths(const std::vector<std::string>& outputs,
                        const std::vector<std::string>& inputs);

// Removes the named temporaries of writers still open (async-signal-safe): for SIGINT and
// SIGTERM handlers. installTemporaryCleanupOnSignals() installs such handlers, which then
// re-raise the signal with its default action.
void removeOpenTemporaryFiles();
void installTemporaryCleanupOnSignals();

// Lowercase hex SHA-256 of a file's bytes (for calibration-file provenance).
std::string sha256File(const std::string& path);
std::string sha256(std::string_view bytes);

}  // namespace tensorcal
