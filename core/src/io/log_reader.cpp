// SPDX-License-Identifier: GPL-3.0-or-later
// tensorcal log v1 reader: the file read once into memory (read(2), not a mapping: a file that
// shrinks under a mapping kills the reader with SIGBUS), the header and metadata here, the rows
// in io/log_rows. Errors name FILE:LINE:COL and what was expected. Header and metadata parse in
// linear time (hashed duplicate checks) within the limits of log_io.h.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <exception>
#include <future>
#include <memory>
#include <optional>
#include <system_error>
#include <thread>
#include <unordered_map>
#include <vector>

#include "io/log_rows.h"
#include "io/log_text.h"
#include "tensorcal/data_preparation.h"
#include "tensorcal/huge_pages.h"
#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

using logrows::Column;
using logrows::ColumnLayout;
using logrows::Kind;
using logrows::RowChunk;

class Parser {
  public:
    Parser(std::string_view text, const std::string& name, const LogReadOptions& options,
           LogReadResult& out, LogRowSink* sink = nullptr)
        : text_(text), name_(name), options_(options), out_(out), sink_(sink) {}

    Status run();
    // The checks before the metadata, the metadata and the header row; no rows.
    Status head();
    const ColumnLayout& layout() const { return layout_; }
    std::size_t pos() const { return pos_; }
    std::int64_t lineNo() const { return line_no_; }

  private:
    Status metadata();
    Status preparationLine(std::string_view key, std::string_view value) const;
    Status header(std::string_view line);
    Status rows();
    // The chunks' rows handed to sink_ in blocks; the chunks know their first lines.
    void sinkRows(std::vector<RowChunk>& chunks);
    void mergeChunks(std::vector<RowChunk>& chunks);
    int chunkCount() const;
    std::string where(std::size_t col) const {
        std::string out = name_;
        out += ':';
        out += std::to_string(line_no_);
        if (col) {
            out += ':';
            out += std::to_string(col);
        }
        return out;
    }
    Status bad(std::size_t col, const std::string& message) const {
        return Status::error(StatusCode::BadInput, where(col) + ": " + message);
    }
    // Next line without its terminator; false at the end of the text. A line longer than
    // kMaxLineBytes sets line_too_long_ (the line is then cut at the limit).
    bool nextLine(std::string_view* line, bool* unterminated);
    Status tooLong() const {
        return bad(0, "line longer than " + std::to_string(kMaxLineBytes) +
                          " bytes (a log line is at most 1 MiB)");
    }

    std::string_view text_;
    const std::string& name_;
    const LogReadOptions& options_;
    LogReadResult& out_;
    LogRowSink* sink_;
    std::size_t pos_ = 0;
    std::int64_t line_no_ = 0;
    bool line_too_long_ = false;
    ColumnLayout layout_;
};

bool Parser::nextLine(std::string_view* line, bool* unterminated) {
    if (pos_ >= text_.size()) return false;
    const char* begin = text_.data() + pos_;
    const std::size_t left = text_.size() - pos_;
    // Bounded search: a file of one endless line costs at most the limit.
    const std::size_t scan = std::min(left, kMaxLineBytes + 2);  // + CR LF
    const void* nl = std::memchr(begin, '\n', scan);
    line_too_long_ = nl == nullptr && left > kMaxLineBytes;
    std::size_t length = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - begin) : scan;
    *unterminated = nl == nullptr;
    pos_ += length + (nl ? 1 : 0);
    if (length > 0 && begin[length - 1] == '\r') --length;  // CRLF
    line_too_long_ = line_too_long_ || length > kMaxLineBytes;
    *line = std::string_view(begin, length);
    ++line_no_;
    return true;
}

Status Parser::run() {
    Status s = head();
    if (!s.ok()) return s;
    return rows();
}

Status Parser::head() {
    if (text_.size() >= 2 &&
        ((text_[0] == '\xFF' && text_[1] == '\xFE') || (text_[0] == '\xFE' && text_[1] == '\xFF')))
        return Status::error(StatusCode::BadInput,
                             name_ + ":1:1: the file is UTF-16; save it as UTF-8");
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 BOM: accepted, skipped
    if (text_.size() == pos_)
        return Status::error(StatusCode::BadInput,
                             name_ + ": the file is empty (expected '# tensorcal-log v1')");
    return metadata();
}

// A saved session's window= and exclusions= lines, checked where they are (FILE:LINE).
Status Parser::preparationLine(std::string_view key, std::string_view value) const {
    if (key != kWindowMetaKey && key != kExclusionsMetaKey) return Status::success();
    Dataset one;
    one.metadata.emplace_back(std::string(key), std::string(value));
    DataPreparation unused;
    std::string why;
    if (!preparationFromMetadata(one, &unused, &why)) return bad(0, why);
    return Status::success();
}

Status Parser::metadata() {
    std::string_view line;
    bool unterminated = false;
    nextLine(&line, &unterminated);
    if (line_too_long_) return tooLong();
    const std::string_view first = logtext::trim(line);
    if (first.substr(0, 1) != "#" ||
        logtext::trim(first.substr(1)).substr(0, 13) != "tensorcal-log") {
        // A header row of another program's CSV: say how to bring it in.
        const bool csv = first.find_first_of(",;\t") != std::string_view::npos;
        return bad(1, "not a tensorcal log: the first line must be '# tensorcal-log v1', found '" +
                          logtext::quote(line) + "'" +
                          (csv ? "; another program's CSV is converted with 'tensorcal-cli "
                                 "import' (columns, unit and time named there)"
                               : ""));
    }
    const std::string_view version = logtext::trim(logtext::trim(first.substr(1)).substr(13));
    if (version != "v1")
        return bad(
            1, "unknown log version '" + logtext::quote(version) + "' (this TensorCal reads v1)");
    auto& metadata = out_.log.metadata;
    metadata.clear();
    metadata.emplace_back("tensorcal-log", "v1");
    // Key -> index in metadata: a repeated key overwrites in place (as setMeta does), in
    // constant time per line.
    std::unordered_map<std::string_view, std::size_t> index;
    index.emplace("tensorcal-log", 0);
    const std::size_t metadata_begin = pos_;
    while (nextLine(&line, &unterminated)) {
        if (line_too_long_) return tooLong();
        const std::string_view t = logtext::trim(line);
        if (t.empty()) continue;
        if (t[0] != '#') {
            Status s = header(line);
            if (!s.ok()) return s;
            break;
        }
        if (pos_ - metadata_begin > kMaxMetadataBytes)
            return bad(0, "more than " + std::to_string(kMaxMetadataBytes / 1024) +
                              " KiB of metadata before the header row (the limit)");
        const std::string_view body = logtext::trim(t.substr(1));
        const auto eq = body.find('=');
        if (eq == std::string_view::npos) continue;  // a comment
        const std::string_view key = logtext::canonicalKey(logtext::trim(body.substr(0, eq)));
        const std::string_view value = logtext::trim(body.substr(eq + 1));
        if (key.empty()) continue;
        if (Status s = preparationLine(key, value); !s.ok()) return s;
        const auto [it, added] = index.emplace(key, metadata.size());
        if (added) {
            metadata.emplace_back(std::string(key), std::string(value));
        } else if (key == kExclusionsMetaKey && !value.empty()) {
            // Every exclusions line applies: their ranges are joined, none dropped.
            std::string& all = metadata[it->second].second;
            all.append(all.empty() ? "" : ";").append(value);
        } else if (key == kWindowMetaKey && metadata[it->second].second != value) {
            return bad(0, "a second metadata window='" + logtext::quote(value) +
                              "' after window='" + logtext::quote(metadata[it->second].second) +
                              "': a log has one time window");
        } else {
            metadata[it->second].second = std::string(value);
        }
    }
    if (layout_.columns.empty())
        return Status::error(StatusCode::BadInput,
                             name_ + ":" + std::to_string(line_no_) +
                                 ": expected a header row (t,b1x,b1y,...) after the metadata, "
                                 "found the end of the file");
    return Status::success();
}

Status Parser::header(std::string_view line) {
    Dataset& log = out_.log;
    // Geometry first: it decides which b columns are required.
    Layout layout = Layout::Cross;
    if (const std::string* l = log.meta("layout"); l && !parseLayout(*l, &layout))
        return Status::error(
            StatusCode::BadInput,
            name_ + ": metadata layout='" + logtext::quote(*l) + "' is not 'cross' or 'single'");
    double baseline_m = 0.2;
    if (const std::string* b = log.meta("baseline_m")) {
        const char* e = b->data() + b->size();
        auto [p, ec] = std::from_chars(b->data(), e, baseline_m);
        if (ec != std::errc() || p != e || !std::isfinite(baseline_m) || baseline_m <= 0.0)
            return Status::error(StatusCode::BadInput, name_ + ": metadata baseline_m='" +
                                                           logtext::quote(*b) +
                                                           "' is not a positive number of metres");
        if (!baselineInRange(baseline_m))
            return Status::error(StatusCode::BadInput, name_ + ": metadata baseline_m='" +
                                                           logtext::quote(*b) + "' is outside " +
                                                           kBaselineRangeText);
    }
    log.geometry = layout == Layout::Cross ? crossGeometry(baseline_m) : singleGeometry();
    layout_.sensors = log.geometry.sensorCount();

    const std::size_t columns =
        1 + static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
    if (columns > kMaxColumns)
        return bad(0, std::to_string(columns) + " columns in the header; at most " +
                          std::to_string(kMaxColumns) + " are read");
    layout_.columns.reserve(columns);
    std::unordered_map<std::string_view, std::size_t> seen;  // name -> column index (0-based)
    seen.reserve(columns);
    bool seen_b[kMaxSensors][3] = {};
    bool seen_q[4] = {};
    bool seen_temp[kMaxSensors] = {};
    bool seen_t = false;
    std::size_t col = 1;
    std::size_t start = 0;
    for (;;) {
        const auto comma = line.find(',', start);
        const std::string_view raw = line.substr(
            start, comma == std::string_view::npos ? line.size() - start : comma - start);
        const std::string_view name_view = logtext::trim(raw);
        const std::string name(name_view);
        const std::size_t cell_col = start + 1;
        if (name.empty())
            return bad(cell_col,
                       "empty column name in the header (column " + std::to_string(col) + ")");
        if (const auto [it, added] = seen.emplace(name_view, col - 1); !added)
            return bad(cell_col, "duplicate column '" + logtext::quote(name) + "' (columns " +
                                     std::to_string(it->second + 1) + " and " +
                                     std::to_string(col) + ")");
        Column c;
        c.name = name;
        if (name == "t") {
            c.kind = Kind::Time;
            seen_t = true;
        } else if (name == "f_ref") {
            c.kind = Kind::FRef;
            log.has_f_ref = true;
        } else if (name == "step") {
            c.kind = Kind::Step;
            log.has_step = true;
        } else if (name == "pass") {
            c.kind = Kind::Pass;
            log.has_pass = true;
        } else if (name == "segment") {
            c.kind = Kind::Segment;
        } else if (name == "qw" || name == "qx" || name == "qy" || name == "qz") {
            c.kind = Kind::Quat;
            c.axis = name[1] == 'w' ? 0 : name[1] - 'x' + 1;
            seen_q[c.axis] = true;
            log.has_attitude = true;
        } else if (name == "temp_C") {
            c.kind = Kind::Temp;
            log.has_temp = true;
        } else if (name.size() == 7 && name.compare(0, 4, "temp") == 0 && name[4] >= '1' &&
                   name[4] < '1' + layout_.sensors && name.compare(5, 2, "_C") == 0) {
            c.kind = Kind::SensorTemp;
            c.sensor = name[4] - '1';
            seen_temp[c.sensor] = true;
            log.has_sensor_temp = true;
        } else if (name.size() == 3 && name[0] == 'b' && name[1] >= '1' &&
                   name[1] < '1' + layout_.sensors && name[2] >= 'x' && name[2] <= 'z') {
            c.kind = Kind::B;
            c.sensor = name[1] - '1';
            c.axis = name[2] - 'x';
            seen_b[c.sensor][c.axis] = true;
        } else {
            c.kind = Kind::Extra;
            c.extra = static_cast<int>(log.extra_names.size());
            log.extra_names.push_back(name);
        }
        layout_.columns.push_back(std::move(c));
        ++col;
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    if (!seen_t) return bad(0, "the header has no 't' column (time in s)");
    for (int i = 0; i < layout_.sensors; ++i)
        for (int a = 0; a < 3; ++a)
            if (!seen_b[i][a])
                return bad(
                    0, std::string("the header has no column b") + char('1' + i) + char('x' + a) +
                           " (layout " + toString(layout) + " needs b1" +
                           (layout_.sensors > 1 ? "..b" + std::to_string(layout_.sensors) : "") +
                           " x,y,z)");
    // Attitude and per-sensor temperatures are all-or-none in the header, so a row either
    // can carry the whole of them or none.
    if (log.has_attitude)
        for (int a = 0; a < 4; ++a)
            if (!seen_q[a])
                return bad(0, std::string("the header has attitude columns but no q") + "wxyz"[a] +
                                  " (an attitude needs qw,qx,qy,qz)");
    if (log.has_sensor_temp)
        for (int i = 0; i < layout_.sensors; ++i)
            if (!seen_temp[i])
                return bad(0, "the header has per-sensor temperatures but no temp" +
                                  std::to_string(i + 1) + "_C (give temp1_C..temp" +
                                  std::to_string(layout_.sensors) + "_C, or temp_C)");
    layout_.extras = log.extra_names.size();
    return Status::success();
}

int Parser::chunkCount() const {
    if (options_.progress) return 1;  // progress and cancel stay on the caller's thread
    if (options_.threads > 0) return std::min(options_.threads, 64);
    constexpr std::size_t kMinBytesPerThread = std::size_t(4) << 20;  // below: threads cost more
    const std::size_t bytes = text_.size() - pos_;
    const unsigned hw = std::thread::hardware_concurrency();
    const std::size_t n = std::min<std::size_t>({hw ? hw : 1, 4, bytes / kMinBytesPerThread});
    return static_cast<int>(std::max<std::size_t>(n, 1));
}

// Rows in up to chunkCount() chunks split at line starts, parsed in parallel, so the result is
// the one-thread result bit for bit. Several chunks count their lines first: each then knows
// its first line (messages name the right one) and its place in the samples, which it fills
// where they stand (no copy after the parse; a gap is left only by comment, blank or skipped
// lines, and closed in order).
Status Parser::rows() {
    Dataset& log = out_.log;
    const std::size_t begin = pos_, size = text_.size();
    std::vector<RowChunk> chunks(1);
    chunks[0].begin = begin;
    const int want = chunkCount();
    for (int k = 1; k < want; ++k) {
        const std::size_t at =
            begin + (size - begin) / static_cast<std::size_t>(want) * static_cast<std::size_t>(k);
        if (at <= chunks.back().begin) continue;
        const void* nl = std::memchr(text_.data() + at, '\n', size - at);
        if (!nl) break;
        const std::size_t next =
            static_cast<std::size_t>(static_cast<const char*>(nl) - text_.data()) + 1;
        if (next >= size) break;
        if (next <= chunks.back().begin) continue;
        chunks.back().end = next;
        chunks.emplace_back().begin = next;
    }
    chunks.back().end = size;
    const bool skip = options_.skip_bad_rows;
    auto parse = [&](std::size_t k) {
        logrows::parseChunk(text_, name_, layout_, options_, skip, chunks[k]);
    };
    chunks[0].line_base = line_no_;
    if (sink_) {
        sinkRows(chunks);
    } else if (chunks.size() == 1) {
        logrows::reserveRows(chunks[0].samples, logrows::estimateRows(text_, begin, size));
        parse(0);
    } else {
        std::vector<std::int64_t> lines(chunks.size());
        logrows::forEachChunk(chunks.size(), [&](std::size_t k) {
            lines[k] = logrows::countLines(text_, chunks[k].begin, chunks[k].end);
        });
        std::size_t total = 0;
        for (std::size_t k = 0; k < chunks.size(); ++k) {
            if (k > 0) chunks[k].line_base = chunks[k - 1].line_base + lines[k - 1];
            chunks[k].first_slot = total;
            chunks[k].slot_count = static_cast<std::size_t>(lines[k]);
            total += chunks[k].slot_count;
        }
        // In place when a sample per line takes at most kInPlaceRatio times the text: the
        // samples are constructed before the parse, so a text of mostly blank or comment lines
        // must not cost a sample per line. Such a text (and a narrow log of short rows)
        // appends to per-chunk samples, merged by copy.
        constexpr std::size_t kInPlaceRatio = 3;
        if (total <= kInPlaceRatio * (size - begin) / sizeof(Sample) + 1) {
            logrows::reserveRows(log.samples, total);
            log.samples.resize(total);  // every sensor not measured until its cells say so
            for (RowChunk& c : chunks) c.slots = log.samples.data() + c.first_slot;
        } else {
            for (RowChunk& c : chunks)
                logrows::reserveRows(c.samples, logrows::estimateRows(text_, c.begin, c.end));
        }
        logrows::forEachChunk(chunks.size(), parse);
    }
    if (Status s = logrows::collectChunks(chunks, out_); !s.ok()) return s;
    std::size_t rows = 0;
    if (sink_) {
        rows = 0;
        for (const RowChunk& c : chunks) rows += c.delivered;
    } else if (chunks.size() > 1) {
        mergeChunks(chunks);
        rows = log.samples.size();
    } else {
        log.samples = std::move(chunks[0].samples);
        log.extra_values = std::move(chunks[0].extra_values);
        log.segment_names = std::move(chunks[0].segment_names);
        rows = log.samples.size();
    }
    if (rows == 0 && !options_.allow_empty) return logrows::noDataRows(name_, out_.skipped_rows);
    return Status::success();
}

// Each chunk needs only the lines before it (the last one's are never counted), and blocks of
// logrows::kSinkBlockRows rows: samples that stay in cache, reused for every block.
void Parser::sinkRows(std::vector<RowChunk>& chunks) {
    std::vector<std::size_t> estimates(chunks.size());
    for (std::size_t k = 0; k < chunks.size(); ++k)
        estimates[k] = logrows::estimateRows(text_, chunks[k].begin, chunks[k].end);
    if (!sink_->begin(out_.log, estimates)) {
        chunks[0].status = Status::error(StatusCode::Cancelled, name_ + ": reading cancelled");
        return;
    }
    if (sink_->needsLines()) {
        std::vector<std::int64_t> lines(chunks.size());
        logrows::forEachChunk(chunks.size() - 1, [&](std::size_t k) {
            lines[k] = logrows::countLines(text_, chunks[k].begin, chunks[k].end);
        });
        for (std::size_t k = 1; k < chunks.size(); ++k)
            chunks[k].line_base = chunks[k - 1].line_base + lines[k - 1];
    } else {  // lines counted only for a message (LogRowSink::needsLines)
        const std::int64_t first = chunks[0].line_base;
        const std::size_t begin = chunks[0].begin;
        for (std::size_t k = 0; k < chunks.size(); ++k) {
            chunks[k].sample_lines = false;
            if (k == 0) continue;
            const std::size_t at = chunks[k].begin;
            chunks[k].line_base_of = [this, first, begin, at](Status*) {
                // Every range but the last ends with a '\n': no unterminated line to add.
                return first + logrows::countLines(text_, begin, at) - (text_[at - 1] != '\n');
            };
        }
    }
    for (std::size_t k = 0; k < chunks.size(); ++k) {
        chunks[k].block_rows = logrows::kSinkBlockRows;
        chunks[k].block = [this, k](RowChunk& c) {
            return sink_->rows(LogRowBlock{static_cast<int>(k), c.samples, c.segment_names});
        };
    }
    logrows::forEachChunk(chunks.size(), [&](std::size_t k) {
        logrows::parseChunk(text_, name_, layout_, options_, options_.skip_bad_rows, chunks[k]);
    });
}

// The chunks' rows closed up in order, their segment indices made global and their extra
// cells appended: the one-thread result.
void Parser::mergeChunks(std::vector<RowChunk>& chunks) {
    Dataset& log = out_.log;
    log.extra_values.assign(layout_.extras, {});
    // Segment name -> global index, so merging stays linear in the number of names.
    std::unordered_map<std::string, int> segment_index;
    const bool in_place = chunks[0].slots != nullptr;
    if (!in_place) {
        std::size_t total = 0;
        for (const RowChunk& c : chunks) total += c.samples.size();
        logrows::reserveRows(log.samples, total);
    }
    std::size_t used = 0;
    for (std::size_t k = 0; k < chunks.size(); ++k) {
        RowChunk& c = chunks[k];
        if (!in_place) {
            log.samples.insert(log.samples.end(), c.samples.begin(), c.samples.end());
            std::vector<Sample>().swap(c.samples);  // release as we go
            c.used = log.samples.size() - used;
        }
        Sample* const samples = log.samples.data();
        if (in_place && used != c.first_slot)
            std::copy(samples + c.first_slot, samples + c.first_slot + c.used, samples + used);
        if (!c.segment_names.empty()) {
            // Names new to this chunk come after the earlier chunks' names, in the order they
            // first appear: the one-thread order.
            std::vector<int> global(c.segment_names.size());
            for (std::size_t i = 0; i < c.segment_names.size(); ++i) {
                const auto [it, added] = segment_index.emplace(
                    c.segment_names[i], static_cast<int>(log.segment_names.size()));
                if (added) log.segment_names.push_back(c.segment_names[i]);
                global[i] = it->second;
            }
            for (std::size_t i = used; i < used + c.used; ++i)
                if (samples[i].segment >= 0)
                    samples[i].segment = global[static_cast<std::size_t>(samples[i].segment)];
        }
        for (std::size_t e = 0; e < c.extra_values.size(); ++e) {
            auto& dst = log.extra_values[e];
            dst.insert(dst.end(), std::make_move_iterator(c.extra_values[e].begin()),
                       std::make_move_iterator(c.extra_values[e].end()));
        }
        used += c.used;
    }
    log.samples.resize(used);
}

}  // namespace

bool baselineInRange(double baseline_m) {
    return std::isfinite(baseline_m) && baseline_m >= kMinBaseline_m &&
           baseline_m <= kMaxBaseline_m;
}

LogReadResult parseLog(std::string_view text, const std::string& name,
                       const LogReadOptions& options) {
    LogReadResult result;
    Parser parser(text, name, options, result);
    result.status = parser.run();
    if (!result.status.ok()) result.log.samples.clear();
    return result;
}

Status logrows::parseHeader(std::string_view text, const std::string& name,
                            const LogReadOptions& options, LogReadResult& out, ColumnLayout& layout,
                            std::size_t* rows_begin, std::int64_t* line_no) {
    Parser parser(text, name, options, out);
    Status s = parser.head();
    layout = parser.layout();
    *rows_begin = parser.pos();
    *line_no = parser.lineNo();
    return s;
}

LogReadResult parseLogRows(std::string_view text, const std::string& name,
                           const LogReadOptions& options, LogRowSink& sink) {
    LogReadResult result;
    Parser parser(text, name, options, result, &sink);
    result.status = parser.run();
    return result;
}

}  // namespace tensorcal
