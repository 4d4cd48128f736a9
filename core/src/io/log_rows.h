// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Row parsing of a tensorcal log v1: the column layout the header produced, and the rows of
// one byte range parsed with no state shared with other ranges (so ranges run in parallel).
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "tensorcal/log_io.h"

namespace tensorcal::logrows {

enum class Kind { Time, B, FRef, Step, Pass, Segment, Quat, Temp, SensorTemp, Extra };

struct Column {
    Kind kind = Kind::Extra;
    int sensor = 0, axis = 0;  // Kind::B, SensorTemp (sensor); Quat (axis 0..3 = w,x,y,z)
    int extra = -1;            // Kind::Extra: index into extra_names
    std::string name;
};

// Where the header put each column, shared read-only by every row chunk.
struct ColumnLayout {
    std::vector<Column> columns;
    int sensors = 4;
    std::size_t extras = 0;
};

// The rows of one byte range [begin, end) that starts at a line start. Chunks are parsed
// independently (possibly in parallel) and merged in order; see Parser::rows().
struct RowChunk {
    std::size_t begin = 0, end = 0;
    std::int64_t line_base = 0;  // lines before `begin`
    std::int64_t lines = 0;      // lines consumed
    // When set, line_base is not known yet: called (once) when a message needs a line, it
    // returns the lines before the range, or sets *status (the file could not be recounted).
    std::function<std::int64_t(Status* status)> line_base_of;
    bool sample_lines = true;  // Sample::line set (else 0: LogRowSink::needsLines)
    // Rows go to `slots` (slot_count default-constructed samples, one per line of the range)
    // when set, else appended to `samples`. `used`: rows in slots.
    Sample* slots = nullptr;
    std::size_t first_slot = 0, slot_count = 0, used = 0;
    std::vector<Sample> samples;
    std::vector<std::vector<std::string>> extra_values;
    std::vector<std::string> segment_names;
    // Name -> index into segment_names; the keys view segment_store, which never moves its
    // strings, so a chunk parsed window by window (text reused) keeps its names.
    std::unordered_map<std::string_view, int> segment_index;
    std::deque<std::string> segment_store;
    std::int64_t skipped = 0;
    std::string first_skipped;
    std::vector<std::int64_t> skipped_lines;  // file lines, like Sample::line
    Status status;
    // Block mode (block set, slots not): rows go to `samples` in blocks of up to block_rows,
    // each handed to `block` and then dropped (capacity kept, so no fresh memory per row);
    // extra cells are not kept. A false return cancels. `delivered`: rows handed over.
    std::size_t block_rows = 0, delivered = 0;
    std::function<bool(RowChunk&)> block;
};

// Rows per block handed to a LogRowSink: 256 samples (~53 KB) stay in cache beside the read
// window while the sink uses them; 2048 (~430 KB) did not (~5 % more CPU in `invariants`).
inline constexpr std::size_t kSinkBlockRows = 256;

// Rows from the mean length of a few lines: memory stays proportional to the samples.
std::size_t estimateRows(std::string_view text, std::size_t begin, std::size_t end);

// Reserves room for `rows` samples, keeping those there. Filling fresh memory costs a page
// fault per 4 KiB, most of the reader's time on short rows: the buffer asks for transparent
// huge pages (io/huge_pages.h).
void reserveRows(std::vector<Sample>& samples, std::size_t rows);

// Lines in [begin, end) as the parser counts them: one per '\n', one for an unterminated end.
std::int64_t countLines(std::string_view text, std::size_t begin, std::size_t end);

// f(0) .. f(n - 1), f(k) for k > 0 each on a thread of its own (or here when none can be
// had), f(0) here; an exception is rethrown after all have ended.
void forEachChunk(std::size_t n, const std::function<void(std::size_t)>& f);

// Parses the rows of [chunk.begin, chunk.end) into chunk.
void parseChunk(std::string_view text, const std::string& name, const ColumnLayout& layout,
                const LogReadOptions& options, bool skip_bad_rows, RowChunk& chunk);

// The chunks' statuses in order (the first error wins) and their skipped rows into `out`.
Status collectChunks(const std::vector<RowChunk>& chunks, LogReadResult& out);
// "NAME: no data rows after the header", with the skipped rows when there were some.
Status noDataRows(const std::string& name, std::int64_t skipped_rows);

// The metadata and header row at the start of `text` into out.log and `layout`; the rows
// start at byte *rows_begin, after *line_no lines.
Status parseHeader(std::string_view text, const std::string& name, const LogReadOptions& options,
                   LogReadResult& out, ColumnLayout& layout, std::size_t* rows_begin,
                   std::int64_t* line_no);

// readLogRows on a large regular file read window by window (pread into a buffer per range
// that is reused, so no fresh memory per row); nullopt where that does not apply (small file,
// pipe, sha256 or progress wanted, a header the whole-file reader must judge).
std::optional<LogReadResult> readRowsInWindows(const std::string& path,
                                               const LogReadOptions& options, LogRowSink& sink);

}  // namespace tensorcal::logrows
