// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Plays a DeviceEmulator's stream into a pseudo-terminal, paced by the wall clock.
#include <csignal>
#include <cstdint>
#include <string>

#include "tensorcal/device_emulator.h"

namespace tensorcal::sim {

struct PtyOptions {
    bool wait_for_reader = true;    // hold the stream until the slave is opened
    double reader_timeout_s = 0.0;  // give up waiting after this long; 0 = wait forever
    double drain_timeout_s = 5.0;   // at the end, wait this long for the reader to read all
    bool linger = false;            // at the end, keep the port open until a signal
    std::string link_path;          // optional symlink to the slave (e.g. /tmp/ttyTCS0)
};

struct PtyReport {
    int exit_code = 0;
    std::string message;                // why the stream stopped
    std::uint64_t samples_written = 0;  // intact sample lines written (and drained at the end)
    std::uint64_t late_samples = 0;     // written > 100 ms after their due time (reader slow)
    double reader_wait_s = 0.0;         // time spent with no reader connected
};

// Opens the pty, prints the slave path as the first stdout line (flushed), streams until the
// emulator ends, a hang-up fault, or `*stop` (set by SIGINT/SIGTERM).
PtyReport runPty(DeviceEmulator& emulator, const PtyOptions& options,
                 const volatile std::sig_atomic_t* stop);

}  // namespace tensorcal::sim
