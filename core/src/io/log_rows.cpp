// SPDX-License-Identifier: GPL-3.0-or-later
// Row parsing of a tensorcal log v1: std::from_chars per cell, no per-cell allocation.
// Errors name FILE:LINE:COL and what was expected.
#include "io/log_rows.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <system_error>
#include <thread>
#include <unordered_map>

#include "io/log_text.h"
#include "io/number_cell.h"
#include "io/row_cells.h"
#include "tensorcal/huge_pages.h"

namespace tensorcal::logrows {
namespace {

const Sample kBlankSample{};

// Rows in [chunk.begin, chunk.end): no state shared with other chunks but the column layout.
class RowParser {
  public:
    RowParser(std::string_view text, const std::string& name, const ColumnLayout& layout,
              const LogReadOptions& options, bool skip_bad_rows, RowChunk& out)
        : text_(text),
          name_(name),
          layout_(layout),
          options_(options),
          skip_bad_rows_(skip_bad_rows),
          out_(out),
          pos_(out.begin),
          end_(out.end),
          limit_(text.data() + text.size()) {
        // Rows of numbers only (time, field components, f_ref) try rowcells::plainRow first.
        const std::vector<Column>& columns = layout_.columns;
        plain_ = !columns.empty() && columns.size() <= rowcells::kMaxCells;
        for (std::size_t k = 0; plain_ && k < columns.size(); ++k) {
            const Kind kind = columns[k].kind;
            plain_ = kind == Kind::Time || kind == Kind::B || kind == Kind::FRef;
            bounds_[k] = kind == Kind::Time ? 0.0 : kMaxLogValue;
        }
    }

    void run();

  private:
    // Parses one data row into `s`; false with `error_` set on a bad row.
    bool row(std::string_view line, bool last_unterminated, Sample& s);
    // The row when every cell is a plain decimal (rowcells::plainRow); false leaves `s` as
    // it was, for row().
    bool plainRow(std::string_view line, Sample& s);
    bool number(std::string_view cell, const Column& c, std::size_t col, double* value);
    bool fail(std::size_t col, std::string message);
    // The file line of the current line (out_.line_base resolved first when deferred).
    std::int64_t lineNo();
    // The last column's cell ended at a comma; `start` is past it.
    bool tooManyCells(std::string_view line, std::size_t start, std::size_t n);
    int segmentIndex(std::string_view name);
    // Next line without its terminator; false at the end of the chunk.
    bool nextLine(std::string_view* line, bool* unterminated);
    // Block mode: hands the rows parsed so far to the block callback; false when it cancels.
    bool flush();

    std::string_view text_;
    const std::string& name_;
    const ColumnLayout& layout_;
    const LogReadOptions& options_;
    const bool skip_bad_rows_;
    RowChunk& out_;
    std::size_t pos_, end_;
    const char* limit_;  // number cells may load bytes up to here (the end of the text)
    std::vector<std::string_view> extra_cells_;
    bool line_too_long_ = false;
    bool plain_ = false;    // every column a number column: plainRow() is tried first
    int plain_misses_ = 0;  // rows plainRow() declined, less those it took
    double bounds_[rowcells::kMaxCells] = {};
    std::string error_;
    Status base_status_;  // a deferred line base that could not be counted: this wins
};

bool RowParser::nextLine(std::string_view* line, bool* unterminated) {
    if (pos_ >= end_) return false;
    const char* begin = text_.data() + pos_;
    const std::size_t left = end_ - pos_;
    // Bounded search, so one endless line costs at most the limit (kMaxLineBytes).
    const std::size_t scan = std::min(left, kMaxLineBytes + 2);  // + CR LF
    const void* nl = std::memchr(begin, '\n', scan);
    line_too_long_ = nl == nullptr && left > kMaxLineBytes;
    std::size_t length = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - begin) : scan;
    *unterminated = nl == nullptr;
    pos_ += length + (nl ? 1 : 0);
    if (length > 0 && begin[length - 1] == '\r') --length;  // CRLF
    line_too_long_ = line_too_long_ || length > kMaxLineBytes;
    *line = std::string_view(begin, length);
    ++out_.lines;
    return true;
}

std::int64_t RowParser::lineNo() {
    if (out_.line_base_of) {
        Status counted;
        out_.line_base = out_.line_base_of(&counted);
        out_.line_base_of = nullptr;
        if (!counted.ok()) base_status_ = counted;
    }
    return out_.line_base + out_.lines;
}

bool RowParser::fail(std::size_t col, std::string message) {
    error_ = name_;
    error_ += ':';
    error_ += std::to_string(lineNo());
    if (col) {
        error_ += ':';
        error_ += std::to_string(col);
    }
    error_ += ": ";
    error_ += message;
    return false;
}

bool RowParser::tooManyCells(std::string_view line, std::size_t start, std::size_t n) {
    std::size_t extra = 1;
    for (char ch : line.substr(start)) extra += ch == ',';
    return fail(start + 1, "too many cells: expected " + std::to_string(n) + ", found " +
                               std::to_string(n + extra));
}

// Hashed: a log whose every row names a new segment stays linear.
int RowParser::segmentIndex(std::string_view name) {
    auto& names = out_.segment_names;
    if (const auto it = out_.segment_index.find(name); it != out_.segment_index.end())
        return it->second;
    const std::string_view kept = out_.segment_store.emplace_back(name);
    const int index = static_cast<int>(names.size());
    out_.segment_index.emplace(kept, index);
    names.emplace_back(name);
    return index;
}

bool RowParser::number(std::string_view cell, const Column& c, std::size_t col, double* value) {
    const char* b = cell.data();
    const char* e = b + cell.size();
    if (b != e && *b == '+') ++b;                  // from_chars rejects a leading '+'
    auto [p, ec] = std::from_chars(b, e, *value);  // row() tried numbers::numberCell already
    if (ec == std::errc::result_out_of_range)
        return fail(col, "number out of range in column " + c.name + ", found '" +
                             logtext::quote(cell) + "'");
    if (ec != std::errc() || p != e)
        return fail(col, "expected a number in column " + c.name + ", found '" +
                             logtext::quote(cell) + "'");
    if (!std::isfinite(*value))
        return fail(col, "NaN or infinity in column " + c.name +
                             " (leave the cell empty for 'not measured')");
    if ((c.kind == Kind::B || c.kind == Kind::FRef) && std::fabs(*value) > kMaxLogValue)
        return fail(
            col, "value " + logtext::quote(cell) + " in column " + c.name + " is beyond +-1e9 nT");
    if ((c.kind == Kind::Temp || c.kind == Kind::SensorTemp) &&
        !(*value >= kMinLogTemp_C && *value <= kMaxLogTemp_C))
        return fail(col, "temperature " + logtext::quote(cell) + " in column " + c.name +
                             " is outside -273.15..1000 degC");
    return true;
}

bool RowParser::row(std::string_view line, bool last_unterminated, Sample& s) {
    int filled[kMaxSensors] = {0, 0, 0, 0};
    std::size_t empty_col[kMaxSensors] = {0, 0, 0, 0};
    int q_filled = 0;
    std::size_t q_col = 0, q_empty_col = 0;
    std::size_t start = 0;
    const std::vector<Column>& columns = layout_.columns;
    const std::size_t n = columns.size();
    for (std::size_t k = 0; k < n; ++k) {
        const Column& c = columns[k];
        if (start > line.size()) {
            const std::string what = std::to_string(n) + " cells, found " + std::to_string(k);
            return fail(line.size() + 1, last_unterminated ? "truncated last row: expected " + what
                                                           : "too few cells: expected " + what);
        }
        const char* base = line.data() + start;
        const char* end = line.data() + line.size();
        // Number cells: parsed where they stand, the parser finding the comma. A cell it
        // cannot decide (empty, spaces, odd forms, bad text, out of range) goes the slow way.
        if (c.kind == Kind::B || c.kind == Kind::Time || c.kind == Kind::FRef) {
            double fast = 0.0;
            const char* q = numbers::numberCell(base, end, limit_,
                                                c.kind == Kind::Time ? 0.0 : kMaxLogValue, fast);
            if (q) {
                if (c.kind == Kind::B) {
                    s.b_nT[c.sensor](c.axis) = fast;
                    ++filled[c.sensor];
                } else if (c.kind == Kind::Time) {
                    s.t_s = fast;
                } else {
                    s.f_ref_nT = fast;
                }
                start = static_cast<std::size_t>(q - line.data()) + 1;
                if (k + 1 == n && q != end) return tooManyCells(line, start, n);
                continue;
            }
        }
        const char* q = base;  // cells are short: a plain loop beats a memchr call per cell
        while (q != end && *q != ',') ++q;
        const bool comma = q != end;
        const std::size_t len = static_cast<std::size_t>(q - base);
        const std::size_t col = start + 1;
        const std::string_view cell = logtext::trim(std::string_view(base, len));
        start += len + 1;  // past the comma (or one past the end)
        if (k + 1 == n && comma) return tooManyCells(line, start, n);
        double v = 0.0;
        switch (c.kind) {
            case Kind::B:
                if (cell.empty()) {
                    if (!empty_col[c.sensor]) empty_col[c.sensor] = col;
                    break;
                }
                if (!number(cell, c, col, &v)) return false;
                s.b_nT[c.sensor](c.axis) = v;
                ++filled[c.sensor];
                break;
            case Kind::Time:
                if (cell.empty())
                    return fail(col, "expected a time in column t, found an empty cell");
                if (!number(cell, c, col, &s.t_s)) return false;
                break;
            case Kind::FRef:
                if (!cell.empty() && !number(cell, c, col, &s.f_ref_nT)) return false;
                break;
            case Kind::Step:
                if (cell.empty()) break;
                {
                    auto [p, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), s.step);
                    if (ec != std::errc() || p != cell.data() + cell.size() || s.step < 0)
                        return fail(col, "expected a step number >= 0 in column step, found '" +
                                             logtext::quote(cell) + "'");
                }
                break;
            case Kind::Pass:
                if (cell.empty()) break;
                if (cell != "A" && cell != "B")
                    return fail(col, "expected A or B in column pass, found '" +
                                         logtext::quote(cell) + "'");
                s.pass = cell[0];
                break;
            case Kind::Segment:
                if (!cell.empty()) s.segment = segmentIndex(cell);
                break;
            case Kind::Quat:
                if (!q_col) q_col = col;
                if (cell.empty()) {
                    if (!q_empty_col) q_empty_col = col;
                    break;
                }
                if (!number(cell, c, col, &s.q[static_cast<std::size_t>(c.axis)])) return false;
                ++q_filled;
                break;
            case Kind::Temp:
                if (!cell.empty() && !number(cell, c, col, &s.temp_C)) return false;
                break;
            case Kind::SensorTemp:
                if (!cell.empty() &&
                    !number(cell, c, col, &s.sensor_temp_C[static_cast<std::size_t>(c.sensor)]))
                    return false;
                break;
            case Kind::Extra:
                extra_cells_[static_cast<std::size_t>(c.extra)] = cell;
                break;
        }
    }
    for (int i = 0; i < layout_.sensors; ++i)
        if (filled[i] != 0 && filled[i] != 3)
            return fail(empty_col[i],
                        "sensor " + std::to_string(i + 1) + " is only partly measured (fill b" +
                            std::to_string(i + 1) + "x,y,z or leave all three empty)");
    if (q_filled != 0 && q_filled != 4)
        return fail(q_empty_col,
                    "the attitude is only partly given (fill qw,qx,qy,qz or leave "
                    "all four empty)");
    if (q_filled == 4) {
        const double norm =
            std::sqrt(s.q[0] * s.q[0] + s.q[1] * s.q[1] + s.q[2] * s.q[2] + s.q[3] * s.q[3]);
        if (!(std::fabs(norm - 1.0) <= kUnitQuaternionTolerance)) {
            char buffer[32];
            const auto r = std::to_chars(buffer, buffer + sizeof buffer, norm);
            return fail(q_col, "the attitude qw,qx,qy,qz is not a unit quaternion (norm " +
                                   std::string(buffer, r.ptr) + ", expected 1 to within 1e-3)");
        }
    }
    return true;
}

bool RowParser::plainRow(std::string_view line, Sample& s) {
    double values[rowcells::kMaxCells];
    const std::vector<Column>& columns = layout_.columns;
    if (!rowcells::plainRowFast(line.data(), line.size(), limit_, bounds_, columns.size(),
                                values)) {
        // A log whose rows are not of this kind stops trying after a few hundred.
        if (++plain_misses_ > 256) plain_ = false;
        return false;
    }
    if (plain_misses_ > 0) --plain_misses_;
    for (std::size_t k = 0; k < columns.size(); ++k) {
        const Column& c = columns[k];
        if (c.kind == Kind::B)
            s.b_nT[c.sensor](c.axis) = values[k];
        else if (c.kind == Kind::Time)
            s.t_s = values[k];
        else
            s.f_ref_nT = values[k];
    }
    return true;
}

bool RowParser::flush() {
    std::vector<Sample>& samples = out_.samples;
    if (samples.empty()) return true;
    out_.delivered += samples.size();
    const bool more = out_.block(out_);
    samples.clear();  // capacity kept: the next block reuses memory already in cache
    if (!more) {
        out_.status = Status::error(StatusCode::Cancelled, name_ + ": reading cancelled");
        return false;
    }
    return true;
}

void RowParser::run() {
    const bool blocks = out_.block && !out_.slots;
    // Block mode keeps no extra cells: a cell would cost a string per row.
    extra_cells_.assign(layout_.extras, {});
    out_.extra_values.assign(blocks ? 0 : layout_.extras, {});
    if (blocks) out_.samples.reserve(std::max<std::size_t>(out_.block_rows, 1));
    std::string_view line;
    bool unterminated = false;
    std::uint64_t counter = 0;
    std::vector<Sample>& samples = out_.samples;
    while (nextLine(&line, &unterminated)) {
        if (line_too_long_) {
            fail(0, "line longer than " + std::to_string(kMaxLineBytes) +
                        " bytes (a log line is at most 1 MiB)");
            out_.status =
                base_status_.ok() ? Status::error(StatusCode::BadInput, error_) : base_status_;
            return;
        }
        if (line.empty() || line[0] == '#') continue;
        if (logtext::trim(line).empty()) continue;
        if (options_.progress && (++counter & 0xFFFF) == 0 &&
            !options_.progress(pos_, text_.size())) {
            out_.status = Status::error(StatusCode::Cancelled, name_ + ": reading cancelled");
            return;
        }
        Sample* s = nullptr;
        if (out_.slots) {
            s = out_.slots + out_.used;  // default-constructed, or reset after a bad row
        } else {
            if (samples.size() == samples.capacity())  // the estimate was short
                reserveRows(samples, samples.size() + samples.size() / 2 + 1024);
            // Every sensor not measured until its cells say so. Copied from a blank sample:
            // emplace_back() would zero the ~200 bytes before the constructor writes them.
            s = &samples.emplace_back(kBlankSample);
        }
        s->line = out_.sample_lines ? out_.line_base + out_.lines : 0;
        if (!(plain_ && plainRow(line, *s)) && !row(line, unterminated, *s)) {
            if (out_.slots)
                *s = Sample();
            else
                samples.pop_back();
            if (!base_status_.ok()) {
                out_.status = base_status_;
                return;
            }
            if (!skip_bad_rows_) {
                out_.status = Status::error(StatusCode::BadInput, error_);
                return;
            }
            if (out_.skipped++ == 0) out_.first_skipped = error_;
            if (out_.skipped_lines.size() < kListedSkippedRows)
                out_.skipped_lines.push_back(lineNo());
            continue;
        }
        out_.used += out_.slots != nullptr;
        if (blocks) {
            if (samples.size() >= out_.block_rows && !flush()) return;
            continue;
        }
        for (std::size_t k = 0; k < extra_cells_.size(); ++k)
            out_.extra_values[k].emplace_back(extra_cells_[k]);
    }
    if (blocks) flush();
}

}  // namespace

// The mean length of up to 16 lines spread over the range, plus a margin: rows vary in length
// (signs, digits), and a short estimate costs a reallocation and a copy.
std::size_t estimateRows(std::string_view text, std::size_t begin, std::size_t end) {
    if (begin >= end) return 0;
    constexpr std::size_t kProbes = 16;
    const std::size_t bytes = end - begin;
    std::size_t probed = 0, lines = 0;
    for (std::size_t k = 0; k < kProbes; ++k) {
        std::size_t at = begin + bytes / kProbes * k;
        if (k > 0) {  // to the next line start
            const void* nl = std::memchr(text.data() + at, '\n', std::min(end - at, kMaxLineBytes));
            if (!nl) break;
            at = static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) + 1;
        }
        if (at >= end) break;
        const void* nl = std::memchr(text.data() + at, '\n', std::min(end - at, kMaxLineBytes));
        probed +=
            nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - (text.data() + at)) + 1
               : end - at;
        ++lines;
    }
    const std::size_t mean = std::max<std::size_t>(probed / std::max<std::size_t>(lines, 1), 8);
    return bytes / mean + bytes / mean / 8 + 16;
}

// Grown into a fresh buffer advised before it is touched (a plain reserve() copies into pages
// it has not advised yet).
void reserveRows(std::vector<Sample>& samples, std::size_t rows) {
    if (rows <= samples.capacity()) return;
    std::vector<Sample> grown;
    grown.reserve(rows);
    hugepages::advise(grown.data(), grown.capacity() * sizeof(Sample));
    grown.insert(grown.end(), samples.begin(), samples.end());
    samples.swap(grown);
}

std::int64_t countLines(std::string_view text, std::size_t begin, std::size_t end) {
    if (begin >= end) return 0;
    const char* p = text.data() + begin;
    const char* e = text.data() + end;
    std::int64_t lines = 0;
    // Eight bytes at a time: a byte's high bit is set in `nl` exactly when it is '\n' (no
    // borrow between bytes, unlike the usual has-zero test).
    constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7FULL;
    for (; e - p >= 8; p += 8) {
        std::uint64_t v;
        std::memcpy(&v, p, 8);
        const std::uint64_t x = v ^ 0x0A0A0A0A0A0A0A0AULL;
        const std::uint64_t nl = ~(((x & kLow7) + kLow7) | x) & ~kLow7;
        lines +=
            static_cast<std::int64_t>(((nl >> 7) * 0x0101010101010101ULL) >> 56);  // bytes summed
    }
    for (; p != e; ++p) lines += *p == '\n';
    return lines + (text[end - 1] != '\n');
}

void forEachChunk(std::size_t n, const std::function<void(std::size_t)>& f) {
    std::vector<std::thread> workers;
    std::vector<std::exception_ptr> errors(n);
    auto guarded = [&](std::size_t k) {
        try {
            f(k);
        } catch (...) {
            errors[k] = std::current_exception();
        }
    };
    for (std::size_t k = 1; k < n; ++k) {
        try {
            workers.emplace_back(guarded, k);
        } catch (const std::system_error&) {
            guarded(k);  // no thread to be had: run it here
        }
    }
    if (n > 0) guarded(0);
    for (std::thread& w : workers) w.join();
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
}

Status collectChunks(const std::vector<RowChunk>& chunks, LogReadResult& out) {
    for (const RowChunk& c : chunks) {
        if (!c.status.ok()) return c.status;
        if (c.skipped > 0 && out.skipped_rows == 0) out.first_skipped = c.first_skipped;
        out.skipped_rows += c.skipped;
        for (std::int64_t l : c.skipped_lines)  // file lines: every chunk knows its first
            if (out.skipped_lines.size() < kListedSkippedRows) out.skipped_lines.push_back(l);
    }
    return Status::success();
}

Status noDataRows(const std::string& name, std::int64_t skipped_rows) {
    return Status::error(
        StatusCode::BadInput,
        name + ": no data rows after the header" +
            (skipped_rows ? " (" + std::to_string(skipped_rows) + " bad rows skipped)"
                          : std::string()));
}

void parseChunk(std::string_view text, const std::string& name, const ColumnLayout& layout,
                const LogReadOptions& options, bool skip_bad_rows, RowChunk& chunk) {
    RowParser(text, name, layout, options, skip_bad_rows, chunk).run();
}

}  // namespace tensorcal::logrows
