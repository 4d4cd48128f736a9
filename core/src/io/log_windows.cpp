// SPDX-License-Identifier: GPL-3.0-or-later
// readLogRows on a large regular file without the file in memory: the header from the first
// bytes, then per range (split at line starts, parsed in parallel as in memory) the rows read
// with pread(2) into one buffer that is reused. A whole-file buffer is fresh memory the kernel
// zeroes page by page and the copy from the page cache lands in it; here both stay in cache.
// Anything unusual (a header the first bytes do not settle) goes back to the whole-file reader,
// which names the problem as it always has.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <future>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "io/log_rows.h"

namespace tensorcal::logrows {
namespace {

constexpr std::size_t kMinWindowedBytes = std::size_t(16) << 20;  // below: one buffer is cheap
// The header is within the first 2.1 MiB (line and metadata limits); read a little more.
constexpr std::size_t kHeadBytes = std::size_t(4) << 20;
constexpr std::size_t kSmallHeadBytes = std::size_t(64) << 10;
// A window holds any line the parser accepts (kMaxLineBytes + CR LF) and then some.
constexpr std::size_t kWindowBytes = kMaxLineBytes + (std::size_t(1) << 20);
constexpr std::size_t kCountBytes = std::size_t(256) << 10;
// The usual window: text and a block of samples stay in the L2 cache.
constexpr std::size_t kSmallWindowBytes = std::size_t(256) << 10;

struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

// Up to `n` bytes at `offset`; fewer only at the end of the file. -1 on a read error.
ssize_t readAt(int fd, char* buffer, std::size_t n, std::uint64_t offset) {
    std::size_t got = 0;
    while (got < n) {
        const ssize_t r = ::pread(fd, buffer + got, n - got, static_cast<off_t>(offset + got));
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) return -1;
        if (r == 0) break;
        got += static_cast<std::size_t>(r);
    }
    return static_cast<ssize_t>(got);
}

Status changed(const std::string& path, std::uint64_t size, std::uint64_t got) {
    return Status::error(StatusCode::IoError, path + ": the file changed while it was read (" +
                                                  std::to_string(size) + " bytes when opened, " +
                                                  std::to_string(got) +
                                                  " read): read it again when it is complete");
}

Status readFailed(const std::string& path) {
    return Status::error(StatusCode::IoError,
                         path + ": read failed: " + std::string(std::strerror(errno)));
}

// The first line start at or after `at` (the byte after a '\n'), or `size` when none.
std::uint64_t nextLineStart(int fd, std::uint64_t at, std::uint64_t size) {
    std::vector<char> piece(std::size_t(1) << 16);
    while (at < size) {
        const ssize_t n = readAt(fd, piece.data(), piece.size(), at);
        if (n <= 0) return size;
        if (const void* nl = std::memchr(piece.data(), '\n', static_cast<std::size_t>(n)))
            return at + static_cast<std::uint64_t>(static_cast<const char*>(nl) - piece.data()) + 1;
        at += static_cast<std::uint64_t>(n);
    }
    return size;
}

// Ranges of the file read through one reused window: their lines counted, or parsed.
class RangeReader {
  public:
    RangeReader(int fd, const std::string& path, std::uint64_t size)
        : fd_(fd), path_(path), size_(size), buffer_(new char[kWindowBytes]) {}

    // '\n' bytes in [begin, end) (every range but the last ends with one).
    Status countLines(std::uint64_t begin, std::uint64_t end, std::int64_t* lines) {
        *lines = 0;
        for (std::uint64_t at = begin; at < end;) {
            // Counted in pieces that stay in the L2 cache: the copy is most of the cost.
            const auto want =
                static_cast<std::size_t>(std::min<std::uint64_t>(kCountBytes, end - at));
            const ssize_t n = readAt(fd_, buffer_.get(), want, at);
            if (n < 0) return readFailed(path_);
            at += static_cast<std::uint64_t>(n);
            if (static_cast<std::size_t>(n) < want) return changed(path_, size_, at);
            if (n > 0) {  // countLines adds one for an unterminated end: not a line here
                const std::string_view piece(buffer_.get(), static_cast<std::size_t>(n));
                *lines += logrows::countLines(piece, 0, piece.size()) - (piece.back() != '\n');
            }
        }
        return Status::success();
    }

    // The rows of [begin, end) into `chunk`: each window's complete lines parsed, its cut last
    // line carried to the next window's start.
    void parse(std::uint64_t begin, std::uint64_t end, const std::string& name,
               const ColumnLayout& layout, const LogReadOptions& options, RowChunk& chunk) {
        std::size_t carry = 0;
        std::size_t window = kSmallWindowBytes;  // grown for a line longer than it
        for (std::uint64_t at = begin; at < end;) {
            const auto want =
                static_cast<std::size_t>(std::min<std::uint64_t>(window - carry, end - at));
            const ssize_t n = readAt(fd_, buffer_.get() + carry, want, at);
            if (n < 0) {
                chunk.status = readFailed(path_);
                return;
            }
            at += static_cast<std::uint64_t>(n);
            if (static_cast<std::size_t>(n) < want) {
                chunk.status = changed(path_, size_, at);
                return;
            }
            const std::size_t filled = carry + static_cast<std::size_t>(n);
            const std::string_view text(buffer_.get(), filled);
            // The range's last bytes are parsed whole (an unterminated last line is the
            // parser's to judge), as is a full window without a line end (a line over the
            // limit: the full window is longer than any line the parser accepts).
            std::size_t cut = filled;
            if (at < end) {
                const std::size_t nl = text.rfind('\n');
                if (nl != std::string_view::npos) {
                    cut = nl + 1;
                } else if (window < kWindowBytes) {
                    window = kWindowBytes;
                    carry = filled;
                    continue;
                }
            }
            chunk.begin = 0;
            chunk.end = cut;
            parseChunk(text, name, layout, options, options.skip_bad_rows, chunk);
            if (!chunk.status.ok()) return;
            carry = filled - cut;
            std::memmove(buffer_.get(), buffer_.get() + cut, carry);
        }
    }

  private:
    int fd_;
    const std::string& path_;
    std::uint64_t size_;
    std::unique_ptr<char[]> buffer_;  // not zero-filled
};

int rangeCount(const LogReadOptions& options, std::uint64_t bytes) {
    if (options.threads > 0) return std::min(options.threads, 64);
    constexpr std::uint64_t kMinBytesPerThread = std::uint64_t(4) << 20;
    const unsigned hw = std::thread::hardware_concurrency();
    const std::uint64_t n = std::min<std::uint64_t>({hw ? hw : 1, 4, bytes / kMinBytesPerThread});
    return static_cast<int>(std::max<std::uint64_t>(n, 1));
}

// The ranges' outcome into `result`: the first error, skipped rows, a file that shrank, none.
LogReadResult finish(int fd, const std::string& path, std::uint64_t size,
                     const LogReadOptions& options, const std::vector<RowChunk>& chunks,
                     LogReadResult& result) {
    if (Status s = collectChunks(chunks, result); !s.ok()) {
        result.status = s;
        return std::move(result);
    }
    std::size_t rows = 0;
    for (const RowChunk& c : chunks) rows += c.delivered;
    struct stat after {};
    if (::fstat(fd, &after) == 0 && static_cast<std::uint64_t>(after.st_size) < size)
        result.status = changed(path, size, static_cast<std::uint64_t>(after.st_size));
    else if (rows == 0 && !options.allow_empty)
        result.status = noDataRows(path, result.skipped_rows);
    return std::move(result);
}

}  // namespace

std::optional<LogReadResult> readRowsInWindows(const std::string& path,
                                               const LogReadOptions& options, LogRowSink& sink) {
    if (options.sha256 || options.progress) return std::nullopt;
    Fd file;
    file.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat st {};
    if (file.fd < 0 || ::fstat(file.fd, &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size < kMinWindowedBytes || size > kMaxLogBytes) return std::nullopt;

    LogReadResult result;
    ColumnLayout layout;
    std::size_t rows_begin = 0;
    std::int64_t line_no = 0;
    double rows_per_byte = 0.0;  // from the rows in the first bytes
    // The first 64 KiB hold nearly every header (and rows enough for the estimate); fresh
    // pages cost: 4 MiB of them took ~35 ms here, all of it before any range could start.
    for (const std::size_t head_bytes : {kSmallHeadBytes, kHeadBytes}) {
        const std::unique_ptr<char[]> head(new char[head_bytes]);  // not zero-filled
        const ssize_t n = readAt(file.fd, head.get(), head_bytes, 0);
        if (n != static_cast<ssize_t>(head_bytes)) return std::nullopt;
        const std::string_view text(head.get(), head_bytes);
        result = LogReadResult{};
        layout = ColumnLayout{};
        const bool last = head_bytes == kHeadBytes;
        if (!parseHeader(text, path, options, result, layout, &rows_begin, &line_no).ok()) {
            if (last) return std::nullopt;
            continue;  // perhaps cut by the end of the small head
        }
        // The header row must have ended inside these bytes, not been cut by their end, and
        // rows enough must follow for the estimate.
        if (rows_begin == 0 || rows_begin >= text.size() || text[rows_begin - 1] != '\n' ||
            (!last && text.size() - rows_begin < kSmallHeadBytes / 4)) {
            if (last) return std::nullopt;
            continue;
        }
        rows_per_byte = static_cast<double>(estimateRows(text, rows_begin, text.size())) /
                        static_cast<double>(text.size() - rows_begin);
        break;
    }

    // Ranges split at line starts, as parseLog splits a text.
    std::vector<std::uint64_t> starts = {rows_begin};
    const int want = rangeCount(options, size - rows_begin);
    for (int k = 1; k < want; ++k) {
        const std::uint64_t at = rows_begin + (size - rows_begin) /
                                                  static_cast<std::uint64_t>(want) *
                                                  static_cast<std::uint64_t>(k);
        if (at <= starts.back()) continue;
        const std::uint64_t next = nextLineStart(file.fd, at, size);
        if (next >= size) break;
        if (next <= starts.back()) continue;
        starts.push_back(next);
    }
    const std::size_t n = starts.size();
    starts.push_back(size);
    std::vector<RowChunk> chunks(n);
    std::vector<std::size_t> estimates(n);
    for (std::size_t k = 0; k < n; ++k)
        estimates[k] = static_cast<std::size_t>(
            static_cast<double>(starts[k + 1] - starts[k]) * rows_per_byte + 16);
    if (!sink.begin(result.log, estimates)) {
        result.status = Status::error(StatusCode::Cancelled, path + ": reading cancelled");
        return result;
    }
    for (std::size_t k = 0; k < n; ++k) {
        chunks[k].block_rows = kSinkBlockRows;
        chunks[k].block = [&sink, k](RowChunk& c) {
            return sink.rows(LogRowBlock{static_cast<int>(k), c.samples, c.segment_names});
        };
    }
    // Range k's first line: range k - 1's first plus its lines, counted on range k's thread
    // while the others count theirs (-1: a count failed). Range 0's is known before any thread
    // starts, so ranges run here one after another (no thread to be had) wait for nothing.
    // A sink that reads no lines lets every range start at once: range k's first line is
    // counted only if a message needs it, on its own reader (its window holds the text).
    if (!sink.needsLines()) {
        for (std::size_t k = 0; k < n; ++k) {
            chunks[k].sample_lines = false;
            if (k == 0) continue;
            chunks[k].line_base_of = [&file, &path, size, &starts, line_no, k](Status* status) {
                RangeReader counter(file.fd, path, size);
                std::int64_t base = line_no;
                for (std::size_t j = 0; j < k && status->ok(); ++j) {
                    std::int64_t lines = 0;
                    *status = counter.countLines(starts[j], starts[j + 1], &lines);
                    base += lines;
                }
                return base;
            };
        }
        chunks[0].line_base = line_no;
        forEachChunk(n, [&](std::size_t k) {
            RangeReader reader(file.fd, path, size);
            reader.parse(starts[k], starts[k + 1], path, layout, options, chunks[k]);
        });
        return finish(file.fd, path, size, options, chunks, result);
    }
    std::vector<std::promise<std::int64_t>> based(n);
    std::vector<std::shared_future<std::int64_t>> bases(n);
    for (std::size_t k = 0; k < n; ++k) bases[k] = based[k].get_future().share();
    based[0].set_value(line_no);
    forEachChunk(n, [&](std::size_t k) {
        RowChunk& c = chunks[k];
        std::int64_t base = k == 0 ? line_no : -1;
        std::optional<RangeReader> reader;
        try {
            reader.emplace(file.fd, path, size);
            if (k > 0) {
                std::int64_t lines = 0;
                const Status s = reader->countLines(starts[k - 1], starts[k], &lines);
                const std::int64_t before = bases[k - 1].get();
                base = s.ok() && before >= 0 ? before + lines : -1;
                if (!s.ok()) c.status = s;
            }
        } catch (...) {
            if (k > 0) based[k].set_value(-1);  // the ranges after this one must not wait
            throw;
        }
        if (k > 0) based[k].set_value(base);
        if (base < 0) {
            if (c.status.ok()) c.status = changed(path, size, starts[k]);  // reported earlier
            return;
        }
        c.line_base = base;
        reader->parse(starts[k], starts[k + 1], path, layout, options, c);
    });
    return finish(file.fd, path, size, options, chunks, result);
}

}  // namespace tensorcal::logrows
