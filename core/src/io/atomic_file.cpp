// SPDX-License-Identifier: GPL-3.0-or-later
// Atomic file writes: temporary file in the same folder (so rename() stays on one file
// system), fsync, rename, fsync of the folder. A crash leaves the old file or the new one.
// The temporary is unnamed (O_TMPFILE) until just before the rename, so a killed run leaves
// nothing; where the file system has no O_TMPFILE it is a locked `PATH.tmp-XXXXXX`, and
// unlocked leftovers of that pattern are removed by the next write to PATH.
#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

constexpr const char* kTempInfix = ".tmp-";
constexpr std::size_t kTempSuffix = 6;  // XXXXXX

std::string folderOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

std::string baseOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

Status ioError(const std::string& what, const std::string& path) {
    return Status::error(StatusCode::IoError, path + ": " + what + ": " + std::strerror(errno));
}

// Named temporaries of this process, for removal from a signal handler: fixed storage, no
// allocation, lock-free.
struct TempSlot {
    std::atomic<bool> used{false};
    char path[4096] = {};
};
std::array<TempSlot, 16> g_temps;

int registerTemp(const std::string& path) {
    if (path.size() >= sizeof(TempSlot::path)) return -1;
    for (std::size_t k = 0; k < g_temps.size(); ++k) {
        bool expected = false;
        if (g_temps[k].used.load() || !g_temps[k].used.compare_exchange_strong(expected, true))
            continue;
        std::memcpy(g_temps[k].path, path.c_str(), path.size() + 1);
        return static_cast<int>(k);
    }
    return -1;
}

void unregisterTemp(int slot) {
    if (slot >= 0) g_temps[static_cast<std::size_t>(slot)].used.store(false);
}

extern "C" void cleanupAndReraise(int sig) {
    removeOpenTemporaryFiles();
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

// Leftovers `BASE.tmp-XXXXXX` in the target's folder whose writer is gone: a live writer
// holds an exclusive flock on its temporary for as long as it exists, so one we can lock is
// an orphan (from kill -9, a power cut, or an older TensorCal).
void removeStaleTemporaries(const std::string& path) {
    const std::string folder = folderOf(path);
    const std::string prefix = baseOf(path) + kTempInfix;
    DIR* dir = ::opendir(folder.c_str());
    if (!dir) return;
    while (const dirent* e = ::readdir(dir)) {
        const std::string name = e->d_name;
        if (name.size() != prefix.size() + kTempSuffix || name.compare(0, prefix.size(), prefix))
            continue;
        const std::string full = folder + "/" + name;
        const int fd = ::open(full.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0) continue;
        struct stat held {
        }, now{};
        if (::fstat(fd, &held) == 0 && S_ISREG(held.st_mode) &&
            ::flock(fd, LOCK_EX | LOCK_NB) == 0 && ::lstat(full.c_str(), &now) == 0 &&
            now.st_ino == held.st_ino && now.st_dev == held.st_dev)
            ::unlink(full.c_str());
        ::close(fd);
    }
    ::closedir(dir);
}

bool startsWith(const std::string& s, const char* prefix) {
    return s.rfind(prefix, 0) == 0;
}

// An output path that is a symbolic link is written through, at the file it names, so the
// link stays a link. A link into /proc or /dev/fd (a file descriptor, as /dev/stdout is)
// names no file to replace: refused, as is a chain that ends nowhere.
Status resolveOutputLink(const std::string& path, std::string* resolved) {
    *resolved = path;
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return Status::success();
    std::string hop = path;
    for (int depth = 0; depth < 40; ++depth) {
        if (::lstat(hop.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) break;
        std::array<char, 4096> buf{};
        const ssize_t n = ::readlink(hop.c_str(), buf.data(), buf.size() - 1);
        if (n < 0) break;
        std::string target(buf.data(), static_cast<std::size_t>(n));
        if (target.empty() || target[0] != '/') target = folderOf(hop) + "/" + target;
        if (startsWith(target, "/proc/") || startsWith(target, "/dev/fd") ||
            startsWith(hop, "/proc/") || startsWith(hop, "/dev/fd"))
            return Status::error(StatusCode::BadInput,
                                 path + ": is a link to a file descriptor (" + target +
                                     "); refusing to replace it: name a regular file");
        hop = target;
    }
    char* real = ::realpath(path.c_str(), nullptr);
    if (!real)
        return Status::error(StatusCode::BadInput,
                             path + ": is a symbolic link to a file that cannot be reached (" +
                                 std::strerror(errno) + "): name a regular file");
    *resolved = real;
    std::free(real);
    return Status::success();
}

std::string randomSuffix() {
    static const char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    thread_local std::mt19937_64 rng{std::random_device{}()};
    std::string out(kTempSuffix, 'x');
    for (char& c : out) c = kChars[rng() % (sizeof kChars - 1)];
    return out;
}

}  // namespace

void removeOpenTemporaryFiles() {
    for (TempSlot& slot : g_temps)
        if (slot.used.load()) ::unlink(slot.path);
}

void installTemporaryCleanupOnSignals() {
    struct sigaction sa {};
    sa.sa_handler = cleanupAndReraise;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
}

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
    if (path_.empty()) {
        status_ = Status::error(StatusCode::BadInput, "no output file name given");
        return;
    }
    if (std::string target; (status_ = resolveOutputLink(path_, &target)).ok())
        path_ = target;
    else
        return;
    // rename() would replace a device node or FIFO with a regular file (as root: /dev/null).
    struct stat st {};
    if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        status_ = Status::error(StatusCode::BadInput,
                                path_ +
                                    ": exists and is not a regular file (a folder, device or "
                                    "FIFO); refusing to replace it: write to a regular file");
        return;
    }
    removeStaleTemporaries(path_);
    fd_ = ::open(folderOf(path_).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
    if (fd_ >= 0) {
        ::flock(fd_, LOCK_EX);  // keeps it ours once it is linked under a name at commit
        ::fchmod(fd_, 0644);
        return;
    }
    // No O_TMPFILE here: a named temporary, created exclusively and locked at once. If a
    // cleaner locked it first (it looked orphaned), take another name.
    for (int attempt = 0; attempt < 8 && fd_ < 0; ++attempt) {
        std::string name = path_ + kTempInfix + std::string(kTempSuffix, 'X');
        std::vector<char> buf(name.begin(), name.end());
        buf.push_back('\0');
        const int fd = ::mkostemp(buf.data(), O_CLOEXEC);
        if (fd < 0) break;
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            ::close(fd);
            continue;
        }
        fd_ = fd;
        temp_.assign(buf.data());
        slot_ = registerTemp(temp_);
    }
    if (fd_ < 0) {
        status_ = ioError("cannot create a temporary file in " + folderOf(path_), path_);
        return;
    }
    ::fchmod(fd_, 0644);  // mkstemp creates 0600; logs and calibrations are shared files
}

AtomicFileWriter::~AtomicFileWriter() {
    if (!temp_.empty()) ::unlink(temp_.c_str());
    unregisterTemp(slot_);
    if (fd_ >= 0) ::close(fd_);
}

void AtomicFileWriter::write(std::string_view bytes) {
    while (status_.ok() && !bytes.empty()) {
        const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            status_ = ioError("write failed", path_);
            return;
        }
        bytes.remove_prefix(static_cast<std::size_t>(n));
    }
}

Status AtomicFileWriter::commit() {
    if (!status_.ok()) return status_;
    if (fd_ < 0) return status_ = Status::error(StatusCode::IoError, path_ + ": already committed");
    if (::fsync(fd_) != 0) return status_ = ioError("fsync failed", path_);
    if (temp_.empty()) {
        // Unnamed: give it a unique name beside the target, then rename that over it (linkat
        // cannot replace an existing file). The name exists only between these two calls.
        const std::string proc = "/proc/self/fd/" + std::to_string(fd_);
        for (int attempt = 0; attempt < 16 && temp_.empty(); ++attempt) {
            const std::string name = path_ + kTempInfix + randomSuffix();
            const int slot = registerTemp(name);
            if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0 ||
                ::linkat(fd_, "", AT_FDCWD, name.c_str(), AT_EMPTY_PATH) == 0) {
                temp_ = name;
                slot_ = slot;
                break;
            }
            unregisterTemp(slot);
            if (errno != EEXIST) break;
        }
        if (temp_.empty()) return status_ = ioError("cannot name the temporary file", path_);
    }
    if (::rename(temp_.c_str(), path_.c_str()) != 0)
        return status_ = ioError("rename failed", path_);  // the destructor removes temp_
    temp_.clear();
    unregisterTemp(slot_);
    slot_ = -1;
    const int rc = ::close(fd_);  // the lock is held until the rename is done
    fd_ = -1;
    if (rc != 0) return status_ = ioError("close failed", path_);
    // The rename itself is durable only once the folder is synced.
    const int dir = ::open(folderOf(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return status_;
}

Status writeFileAtomically(const std::string& path, std::string_view contents) {
    AtomicFileWriter writer(path);
    writer.write(contents);
    return writer.commit();
}

}  // namespace tensorcal
