// SPDX-License-Identifier: GPL-3.0-or-later
// Atomic file writes: temporary file in the same folder (so rename() stays on one file
// system), fsync, rename, fsync of the folder. A crash leaves the old file or the new one.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

std::string folderOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

Status ioError(const std::string& what, const std::string& path) {
    return Status::error(StatusCode::IoError, path + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
    if (path_.empty()) {
        status_ = Status::error(StatusCode::BadInput, "no output file name given");
        return;
    }
    temp_ = path_ + ".tmp-XXXXXX";
    std::vector<char> name(temp_.begin(), temp_.end());
    name.push_back('\0');
    fd_ = ::mkstemp(name.data());
    if (fd_ < 0) {
        status_ = ioError("cannot create a temporary file in " + folderOf(path_), path_);
        temp_.clear();
        return;
    }
    temp_.assign(name.data());
    ::fchmod(fd_, 0644);  // mkstemp creates 0600; logs and calibrations are shared files
}

AtomicFileWriter::~AtomicFileWriter() {
    if (fd_ >= 0) ::close(fd_);
    if (!temp_.empty()) ::unlink(temp_.c_str());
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
    const int rc = ::close(fd_);
    fd_ = -1;
    if (rc != 0) return status_ = ioError("close failed", path_);
    if (::rename(temp_.c_str(), path_.c_str()) != 0)
        return status_ = ioError("rename failed", path_);
    temp_.clear();
    // The rename itself is durable only once the folder is synced.
    const int dir = ::open(folderOf(path_).c_str(), O_RDONLY | O_DIRECTORY);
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
