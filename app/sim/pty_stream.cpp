// SPDX-License-Identifier: GPL-3.0-or-later
#include "pty_stream.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

namespace tensorcal::sim {
namespace {
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

void napMs(int ms) {
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

// Linux reports POLLHUP on the master while no process holds the slave open.
bool readerConnected(int master) {
    pollfd p{master, POLLIN, 0};
    if (::poll(&p, 1, 0) < 0) return true;
    return (p.revents & POLLHUP) == 0;
}

// Whatever the reader writes (commands, echo) is read and discarded so it never blocks us.
void discardInput(int master) {
    char buf[512];
    while (::read(master, buf, sizeof buf) > 0) {
    }
}

class Streamer {
  public:
    Streamer(int master, std::string slave, const PtyOptions& o,
             const volatile std::sig_atomic_t* stop)
        : master_(master), slave_(std::move(slave)), o_(o), stop_(stop) {}

    // Blocks until a reader holds the slave; the time waited does not count as stream time.
    bool waitForReader(PtyReport& report) {
        if (readerConnected(master_)) return true;
        const auto t0 = Clock::now();
        while (!*stop_) {
            if (readerConnected(master_)) {
                const double waited = secondsSince(t0);
                pause_s_ += waited;
                report.reader_wait_s += waited;
                return true;
            }
            if (o_.reader_timeout_s > 0.0 && secondsSince(t0) > o_.reader_timeout_s) {
                report.message = "no reader opened " + slave_ + " within the timeout";
                report.exit_code = 4;
                return false;
            }
            napMs(10);
        }
        return false;
    }

    // Sleeps until stream time `due_s`, watching for signals and for the reader leaving.
    bool sleepUntil(double due_s, PtyReport& report) {
        for (;;) {
            if (*stop_) return false;
            discardInput(master_);
            if (!readerConnected(master_) && !waitForReader(report)) return false;
            const double left = due_s + pause_s_ - secondsSince(start_);
            if (left <= 0.0) return true;
            std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left, 0.05)));
        }
    }

    // Writes all of `bytes`; a full pty (slow reader) makes us wait, a gone reader pauses us.
    bool writeAll(const std::string& bytes, PtyReport& report) {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
            if (n > 0) {
                done += static_cast<std::size_t>(n);
                continue;
            }
            if (n < 0 && errno == EINTR) {
                if (*stop_) return false;
                continue;
            }
            if (n < 0 && errno != EAGAIN && errno != EIO) {
                report.message = std::string("write to the pty failed: ") + std::strerror(errno);
                report.exit_code = 5;
                return false;
            }
            if (*stop_) return false;
            discardInput(master_);
            if (!readerConnected(master_) && !waitForReader(report)) return false;
            pollfd p{master_, POLLOUT, 0};
            ::poll(&p, 1, 50);
        }
        return true;
    }

    // Waits until the reader has taken every byte: closing the master discards unread input.
    void drain(double timeout_s) {
        const int fd = ::open(slave_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        const auto t0 = Clock::now();
        if (fd < 0) {  // e.g. the reader locked the port (TIOCEXCL): a fixed grace instead
            napMs(500);
            return;
        }
        int empty_polls = 0;
        while (secondsSince(t0) < timeout_s && empty_polls < 3) {
            int pending = 0;
            if (::ioctl(fd, FIONREAD, &pending) < 0) break;
            empty_polls = pending == 0 ? empty_polls + 1 : 0;
            discardInput(master_);
            napMs(10);
        }
        ::close(fd);
    }

    // Stream time starts now: waiting for the first reader is not owed to the stream, so a
    // late open gets its first line at once rather than after as long as it waited.
    void start() {
        start_ = Clock::now();
        pause_s_ = 0.0;
    }
    double streamTime() const { return secondsSince(start_) - pause_s_; }

  private:
    int master_;
    std::string slave_;
    const PtyOptions& o_;
    const volatile std::sig_atomic_t* stop_;
    Clock::time_point start_ = Clock::now();
    double pause_s_ = 0.0;
};
}  // namespace

PtyReport runPty(DeviceEmulator& emulator, const PtyOptions& o,
                 const volatile std::sig_atomic_t* stop) {
    PtyReport report;
    int master = -1, slave = -1;
    char name[256] = {0};
    if (::openpty(&master, &slave, name, nullptr, nullptr) < 0) {
        report.message = std::string("openpty failed: ") + std::strerror(errno);
        report.exit_code = 5;
        return report;
    }
    // Raw 8-bit line: no echo, no CR/LF translation. The settings outlive our slave fd.
    termios tio{};
    ::tcgetattr(slave, &tio);
    ::cfmakeraw(&tio);
    ::cfsetspeed(&tio, B115200);
    ::tcsetattr(slave, TCSANOW, &tio);
    ::close(slave);  // from now on POLLHUP on the master means "no reader"
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    if (!o.link_path.empty()) {
        ::unlink(o.link_path.c_str());
        if (::symlink(name, o.link_path.c_str()) != 0)
            std::fprintf(stderr, "tensorcal-sim: cannot create link %s: %s\n", o.link_path.c_str(),
                         std::strerror(errno));
    }
    std::printf("%s\n", name);
    std::fflush(stdout);

    Streamer s(master, name, o, stop);
    bool ok = !o.wait_for_reader || s.waitForReader(report);
    // A reader configures the port right after opening it (termios, perhaps a flush):
    // give it a moment so the first lines are not lost to that.
    if (ok && o.wait_for_reader) napMs(100);
    s.start();
    std::string batch;
    std::uint64_t batch_samples = 0, sent_before = emulator.counters().samples_sent;
    bool hung_up = false;
    Emission e;
    auto flush = [&] {
        if (batch.empty()) return true;
        const bool done = s.writeAll(batch, report);
        if (done) report.samples_written += batch_samples;
        batch.clear();
        batch_samples = 0;
        return done;
    };
    while (ok && !*stop) {
        if (!emulator.next(&e)) break;
        if (e.at_s > s.streamTime()) {
            ok = flush() && s.sleepUntil(e.at_s, report);
            if (!ok) break;
        } else if (s.streamTime() - e.at_s > 0.1) {
            ++report.late_samples;
        }
        if (e.hangup) {
            hung_up = true;
            break;
        }
        batch += e.bytes;
        batch_samples += emulator.counters().samples_sent - sent_before;
        sent_before = emulator.counters().samples_sent;
        if (batch.size() >= 16384) ok = flush();
    }
    if (ok) ok = flush();
    // A signal still gets a short drain, so "written" stays "delivered" for a live reader.
    if (ok || hung_up)
        s.drain(o.drain_timeout_s);
    else if (*stop)
        s.drain(std::min(1.0, o.drain_timeout_s));
    if (o.linger && !hung_up)
        while (!*stop) napMs(50);
    ::close(master);
    // Only our own link goes: something put there meanwhile (another simulator's link, a file)
    // is left alone.
    if (!o.link_path.empty()) {
        char target[256] = {0};
        const ssize_t len = ::readlink(o.link_path.c_str(), target, sizeof target - 1);
        if (len > 0 && std::string(target, std::size_t(len)) == name) ::unlink(o.link_path.c_str());
    }
    if (report.message.empty())
        report.message = hung_up ? "hang-up (fault injected)"
                         : *stop ? "stopped by signal"
                                 : "end of stream";
    return report;
}

}  // namespace tensorcal::sim
