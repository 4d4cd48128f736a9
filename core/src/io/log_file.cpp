// SPDX-License-Identifier: GPL-3.0-or-later
// A log file's bytes into memory for the parser (io/log_reader): read(2), not a mapping (a
// file that shrinks under a mapping kills the reader with SIGBUS); pipes read once, and no
// further than they can still become a log.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <functional>
#include <future>
#include <optional>
#include <string>
#include <system_error>

#include "io/log_rows.h"
#include "io/log_text.h"
#include "tensorcal/huge_pages.h"
#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

// The bytes of a log in memory; `data` is not zero-filled first (a 2 GB log would pay for it).
struct LogBytes {
    hugepages::Bytes owned;
    std::string stream;  // pipes: grown as read
    std::string_view text;
};

Status readError(const std::string& path, const char* what) {
    return Status::error(StatusCode::IoError, path + ": " + what + ": " + std::strerror(errno));
}

std::string tooBig(const std::string& path, std::uint64_t bytes) {
    return path + ": " + std::to_string(bytes) + " bytes or more; a log is at most " +
           std::to_string(kMaxLogBytes >> 30) + " GiB";
}

Status readRegular(int fd, const std::string& path, std::size_t size, LogBytes* out) {
    out->owned = hugepages::allocate(size);
    if (!out->owned)
        return Status::error(StatusCode::IoError,
                             path + ": not enough memory for " + std::to_string(size) + " bytes");
    std::size_t got = 0;
    while (got < size) {
        const ssize_t n =
            ::read(fd, out->owned.get() + got, std::min<std::size_t>(size - got, 1 << 24));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return readError(path, "read failed");
        if (n == 0) break;
        got += static_cast<std::size_t>(n);
    }
    struct stat after {};
    if (got < size || (::fstat(fd, &after) == 0 && static_cast<std::size_t>(after.st_size) < size))
        return Status::error(StatusCode::IoError, path + ": the file changed while it was read (" +
                                                      std::to_string(size) +
                                                      " bytes when opened, " + std::to_string(got) +
                                                      " read): read it again when it is complete");
    out->text = std::string_view(out->owned.get(), size);
    return Status::success();
}

// Whether a stream that starts with `text` can still become a log: once its first line is
// complete (or over the line limit) it must look like '# tensorcal-log', and no line may
// exceed kMaxLineBytes. A stream that cannot is read no further (/dev/zero, random bytes):
// the parser names the problem from what was read.
class StreamCheck {
  public:
    bool hopeless(std::string_view text) {
        for (;;) {
            const std::size_t left = text.size() - line_start_;
            const void* nl = std::memchr(text.data() + line_start_, '\n', left);
            if (!nl)
                return left > kMaxLineBytes + 1 || (first_ && left > 64 && !looksLikeLog(text));
            if (first_ && !looksLikeLog(text)) return true;
            const std::string_view line = logtext::trim(std::string_view(
                text.data() + line_start_,
                static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) -
                    line_start_));
            if (!first_ && !line.empty() && line[0] != '#') in_metadata_ = false;
            first_ = false;
            line_start_ = static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) + 1;
            // Endless '#' lines: past the first line and the metadata limit, read no more.
            if (in_metadata_ && line_start_ > kMaxLineBytes + kMaxMetadataBytes + 2) return true;
        }
    }

  private:
    static bool looksLikeLog(std::string_view text) {
        if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
        const std::string_view t = logtext::trim(text.substr(0, 64));
        if (t.empty()) return true;
        if (t[0] != '#') return false;
        const std::string_view rest = logtext::trim(t.substr(1));
        const std::string_view sig = "tensorcal-log";
        return rest.substr(0, sig.size()) == sig.substr(0, rest.size());
    }
    std::size_t line_start_ = 0;
    bool first_ = true, in_metadata_ = true;
};

Status readStream(int fd, const std::string& path, LogBytes* out) {
    std::string& text = out->stream;
    StreamCheck check;
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return readError(path, "read failed");
        if (n == 0) break;
        if (text.size() + static_cast<std::size_t>(n) > kMaxLogBytes)
            return Status::error(StatusCode::BadInput, tooBig(path, kMaxLogBytes));
        text.append(buffer, static_cast<std::size_t>(n));
        if (check.hopeless(text)) break;
    }
    out->text = text;
    return Status::success();
}

// The file's bytes, then `parse` on them (parseLog or parseLogRows).
LogReadResult readAndParse(const std::string& path, const LogReadOptions& options,
                           const std::function<LogReadResult(std::string_view text)>& parse) {
    LogReadResult result;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        result.status =
            Status::error(StatusCode::IoError, path + ": cannot open: " + std::strerror(errno));
        return result;
    }
    struct stat st {};
    LogBytes bytes;
    Status s;
    if (::fstat(fd, &st) != 0) {
        s = readError(path, "cannot stat");
    } else if (S_ISREG(st.st_mode)) {
        const auto size = static_cast<std::uint64_t>(st.st_size);
        if (size > kMaxLogBytes)
            s = Status::error(StatusCode::BadInput, tooBig(path, size));
        else
            s = readRegular(fd, path, static_cast<std::size_t>(size), &bytes);
    } else if (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)) {
        s = readStream(fd, path, &bytes);  // read once: a pipe has no second reading
    } else {
        s = Status::error(StatusCode::BadInput,
                          path +
                              ": not a regular file or a pipe (a folder or a device such as "
                              "/dev/zero is not a log)");
    }
    ::close(fd);
    if (!s.ok()) {
        result.status = s;
        return result;
    }
    // The provenance hash of exactly these bytes, on another core while they are parsed.
    std::future<std::string> hash;
    if (options.sha256) {
        try {
            hash = std::async(std::launch::async, [t = bytes.text] { return sha256(t); });
        } catch (const std::system_error&) {
        }
    }
    result = parse(bytes.text);
    if (options.sha256) result.sha256 = hash.valid() ? hash.get() : sha256(bytes.text);
    return result;
}

}  // namespace

LogReadResult readLog(const std::string& path, const LogReadOptions& options) {
    return readAndParse(path, options,
                        [&](std::string_view text) { return parseLog(text, path, options); });
}

LogReadResult readLogRows(const std::string& path, const LogReadOptions& options,
                          LogRowSink& sink) {
    if (std::optional<LogReadResult> r = logrows::readRowsInWindows(path, options, sink))
        return std::move(*r);
    return readAndParse(path, options, [&](std::string_view text) {
        return parseLogRows(text, path, options, sink);
    });
}

}  // namespace tensorcal
