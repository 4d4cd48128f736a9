// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A pseudo-terminal for the serial tests: the test writes the device side (master), the
// serial source opens the slave path like a real port.
#include <pty.h>
#include <unistd.h>

#include <QString>
#include <QtGlobal>
#include <cerrno>
#include <cstring>
#include <string>

struct Pty {
    int master = -1;
    QString slave;
    Pty() {
        int slave_fd = -1;
        char name[256] = {};
        if (openpty(&master, &slave_fd, name, nullptr, nullptr) == 0) {
            slave = QString::fromLocal8Bit(name);
            ::close(slave_fd);  // the serial source opens its own descriptor
        }
    }
    Pty(const Pty&) = delete;
    Pty& operator=(const Pty&) = delete;
    ~Pty() { closeMaster(); }
    void closeMaster() {
        if (master >= 0) ::close(master);
        master = -1;
    }
    // Retries what a busy machine can make transient (a signal, a full buffer, the slave
    // between close and reopen); anything else, or 2 s of it, fails and says why.
    bool write(const std::string& bytes) const {
        std::size_t done = 0;
        int retries = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(master, bytes.data() + done, bytes.size() - done);
            if (n >= 0) {
                done += static_cast<std::size_t>(n);
                continue;
            }
            const int e = errno;
            if ((e == EINTR || e == EAGAIN || e == EIO) && ++retries < 2000) {
                ::usleep(1000);
                continue;
            }
            qWarning("pty write failed after %zu of %zu bytes: %s", done, bytes.size(),
                     std::strerror(e));
            return false;
        }
        return true;
    }
};
