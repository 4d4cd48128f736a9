// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The streaming logic of tensorcal-sim, pure code (no I/O, no clock): turns a Dataset into the
// byte stream a $TCS instrument would send, with timing and injected faults. The program
// around it owns the pseudo-terminal and the wall clock; tests drive this class directly.
#include <cstdint>
#include <string>

#include "tensorcal/dataset.h"
#include "tensorcal/status.h"

namespace tensorcal {

enum class FaultKind {
    None,
    Garbage,   // random non-protocol bytes inserted between lines
    Drop,      // a line not sent (its seq is skipped: the reader sees a gap)
    Checksum,  // a line sent with a wrong checksum
    Stall,     // the stream pauses for stall_s, then resumes
    Hangup,    // the device disconnects (the stream ends)
};

const char* toString(FaultKind kind);
bool parseFaultKind(const std::string& text, FaultKind* out);

struct EmulatorOptions {
    double speed = 1.0;  // 1 = real time, 10 = ten times faster, 0 = as fast as read
    // Sample clock: > 0 re-times samples at i / rate_Hz; 0 keeps the Dataset's t_s.
    double rate_Hz = 0.0;
    std::uint64_t count = 0;  // stop after this many samples (sent or faulted); 0 = all
    bool loop = false;        // start over at the end (seq and time keep increasing)
    int sensors = 4;
    bool send_f_ref = true;  // a $TCF line after each sample that has f_ref
    // The digitiser's step: readings (and f_ref) go out rounded to it, as short numbers
    // (47450.11 at 0.01 nT), the way a device sends them. 0 sends every double in full.
    double resolution_nT = 0.0;

    FaultKind fault = FaultKind::None;
    // Per-sample probability of the fault (Garbage, Drop, Checksum, Stall) ...
    double fault_rate = 0.0;
    // ... or one fault at this stream time in seconds (>= 0; Hangup and Stall use it too).
    double fault_at_s = -1.0;
    double stall_s = 2.0;    // length of a stall
    int garbage_bytes = 24;  // bytes per garbage burst
    std::uint64_t seed = 1;

    bool isValid(std::string* why) const;
};

// Rounds every reading and f_ref of `sample` to a multiple of `step_nT` (> 0), the nearest
// double of the short decimal (47450.11 at 0.01 nT): what a digitiser sends.
void roundReadings(Sample& sample, double step_nT);

struct EmulatorCounters {
    std::uint64_t samples_sent = 0;  // sample lines sent intact (what a reader must keep)
    std::uint64_t dropped = 0, bad_checksum = 0, garbage_bursts = 0, garbage_bytes = 0;
    std::uint64_t stalls = 0;
    bool hung_up = false;
    std::uint64_t last_seq = 0;  // seq of the last sample line emitted
};

// One write: `bytes` due at stream time `at_s` (seconds since the stream started, already
// divided by the speed; 0 everywhere when speed is 0). A stall adds its length to later times.
struct Emission {
    std::string bytes;
    double at_s = 0.0;
    bool hangup = false;  // the device disconnects now (bytes is empty)
};

class DeviceEmulator {
  public:
    DeviceEmulator(Dataset log, EmulatorOptions options);
    // Fills `out` with the next write; false when the stream has ended.
    bool next(Emission* out);
    const EmulatorCounters& counters() const { return counters_; }
    std::uint64_t totalSamples() const;  // samples the stream will emit (0 = endless)

  private:
    bool faultNow(double stream_t_s);
    double sampleTime(std::uint64_t emitted) const;

    Dataset log_;
    EmulatorOptions o_;
    EmulatorCounters counters_;
    std::uint64_t emitted_ = 0;   // sample slots consumed (sent, dropped or corrupted)
    double delay_s_ = 0.0;        // accumulated stall time
    bool one_shot_done_ = false;  // fault_at_s fired
    bool ended_ = false;
    std::uint64_t rng_state_;
};

}  // namespace tensorcal
