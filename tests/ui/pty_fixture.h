#pragma once
// A pseudo-terminal for the serial tests: the test writes the device side (master), the
// serial source opens the slave path like a real port.
#include <pty.h>
#include <unistd.h>

#include <QString>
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
    bool write(const std::string& bytes) const {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(master, bytes.data() + done, bytes.size() - done);
            if (n < 0) return false;
            done += static_cast<std::size_t>(n);
        }
        return true;
    }
};
