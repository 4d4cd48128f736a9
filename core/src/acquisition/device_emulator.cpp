// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/device_emulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tensorcal/protocol.h"

namespace tensorcal {
namespace {

// `v` rounded to a multiple of `step`. A step of 10^-k divides by 10^k (one rounding), so the
// value prints as the short decimal (47450.11), where multiplying by 0.01 would not.
double quantized(double v, double step) {
    if (std::isnan(v)) return v;
    const double inv = std::round(1.0 / step);
    const bool decimal = inv >= 1.0 && std::abs(inv * step - 1.0) < 1e-12;
    const double units = std::round(decimal ? v * inv : v / step);
    return decimal ? units / inv : units * step;
}

// splitmix64: small, deterministic across platforms (std distributions are not).
std::uint64_t nextRandom(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}
double uniform01(std::uint64_t& state) {
    return static_cast<double>(nextRandom(state) >> 11) * (1.0 / 9007199254740992.0);
}

// Replaces the two checksum digits after '*' by a value that is certainly different.
void corruptChecksum(std::string& line) {
    const auto star = line.rfind('*');
    if (star == std::string::npos || star + 2 >= line.size()) return;
    const unsigned good = static_cast<unsigned>(std::stoul(line.substr(star + 1, 2), nullptr, 16));
    char hex[3];
    std::snprintf(hex, sizeof hex, "%02X", (good ^ 0x5Au) & 0xFFu);
    line[star + 1] = hex[0];
    line[star + 2] = hex[1];
}
}  // namespace

const char* toString(FaultKind kind) {
    switch (kind) {
        case FaultKind::None:
            return "none";
        case FaultKind::Garbage:
            return "garbage";
        case FaultKind::Drop:
            return "drop";
        case FaultKind::Checksum:
            return "checksum";
        case FaultKind::Stall:
            return "stall";
        case FaultKind::Hangup:
            return "hangup";
    }
    return "none";
}

bool parseFaultKind(const std::string& text, FaultKind* out) {
    for (FaultKind k : {FaultKind::None, FaultKind::Garbage, FaultKind::Drop, FaultKind::Checksum,
                        FaultKind::Stall, FaultKind::Hangup}) {
        if (text == toString(k)) {
            *out = k;
            return true;
        }
    }
    return false;
}

void roundReadings(Sample& sample, double step_nT) {
    for (int i = 0; i < kMaxSensors; ++i)
        for (int a = 0; a < 3; ++a) sample.b_nT[i](a) = quantized(sample.b_nT[i](a), step_nT);
    sample.f_ref_nT = quantized(sample.f_ref_nT, step_nT);
}

bool EmulatorOptions::isValid(std::string* why) const {
    auto fail = [why](const char* msg) {
        if (why) *why = msg;
        return false;
    };
    if (!(speed >= 0.0) || !std::isfinite(speed)) return fail("speed must be >= 0");
    if (!(rate_Hz >= 0.0) || rate_Hz > 1000.0) return fail("rate must be in (0, 1000] Hz");
    if (sensors < 1 || sensors > 4) return fail("sensors must be 1..4");
    if (!(fault_rate >= 0.0 && fault_rate <= 1.0)) return fail("fault rate must be in [0, 1]");
    if (!(stall_s >= 0.0) || !std::isfinite(stall_s)) return fail("stall time must be >= 0 s");
    if (garbage_bytes < 1 || garbage_bytes > 4096) return fail("garbage bytes must be 1..4096");
    // A step below 1e-9 nT (the finest a log's readings show) overflows v / step to inf.
    if (!(resolution_nT == 0.0 || (resolution_nT >= 1e-9 && resolution_nT <= 1000.0)))
        return fail("resolution must be 0 (full precision) or in [1e-9, 1000] nT");
    if (fault != FaultKind::None && fault_rate == 0.0 && fault_at_s < 0.0)
        return fail("a fault needs a rate (--fault-rate) or a time (--fault-at)");
    if (fault == FaultKind::Hangup && fault_rate > 0.0 && fault_at_s < 0.0)
        return fail("a hang-up happens once: give its time (--fault-at), not a rate");
    return true;
}

DeviceEmulator::DeviceEmulator(Dataset log, EmulatorOptions options)
    : log_(std::move(log)), o_(options), rng_state_(options.seed * 0x2545F4914F6CDD1DULL + 7) {
    if (log_.samples.empty()) ended_ = true;
}

std::uint64_t DeviceEmulator::totalSamples() const {
    const std::uint64_t n = log_.samples.size();
    if (o_.loop) return o_.count;
    return o_.count > 0 && o_.count < n ? o_.count : n;
}

double DeviceEmulator::sampleTime(std::uint64_t emitted) const {
    if (o_.rate_Hz > 0.0) return static_cast<double>(emitted) / o_.rate_Hz;
    const std::size_t n = log_.samples.size();
    const double t0 = log_.samples.front().t_s, t1 = log_.samples.back().t_s;
    // One loop lasts the log's span plus its mean sample interval.
    const double dt = n > 1 ? (t1 - t0) / static_cast<double>(n - 1) : 0.1;
    const std::uint64_t loops = emitted / n;
    return log_.samples[emitted % n].t_s - t0 + static_cast<double>(loops) * (t1 - t0 + dt);
}

bool DeviceEmulator::faultNow(double stream_t_s) {
    if (o_.fault == FaultKind::None) return false;
    if (o_.fault_at_s >= 0.0) {
        if (one_shot_done_ || stream_t_s < o_.fault_at_s) return false;
        one_shot_done_ = true;
        return true;
    }
    return uniform01(rng_state_) < o_.fault_rate;
}

bool DeviceEmulator::next(Emission* out) {
    if (ended_) return false;
    const std::uint64_t total = totalSamples();
    if (total > 0 && emitted_ >= total) {
        ended_ = true;
        return false;
    }
    const double t = sampleTime(emitted_);
    const bool fault = faultNow(t);
    if (fault && o_.fault == FaultKind::Hangup) {
        ended_ = true;
        counters_.hung_up = true;
        out->bytes.clear();
        out->hangup = true;
        out->at_s = (o_.speed > 0.0 ? t / o_.speed : 0.0) + delay_s_;
        return true;
    }
    if (fault && o_.fault == FaultKind::Stall) {
        delay_s_ += o_.stall_s;
        ++counters_.stalls;
    }
    out->hangup = false;
    out->at_s = (o_.speed > 0.0 ? t / o_.speed : 0.0) + delay_s_;
    out->bytes.clear();

    if (fault && o_.fault == FaultKind::Garbage) {
        // A junk line of its own (no '$', CR or LF inside), so the next sample stays intact.
        for (int i = 0; i < o_.garbage_bytes; ++i) {
            char c;
            do {
                c = static_cast<char>(nextRandom(rng_state_) & 0xFF);
            } while (c == '$' || c == '\r' || c == '\n');
            out->bytes.push_back(c);
        }
        out->bytes += "\r\n";
        ++counters_.garbage_bursts;
        counters_.garbage_bytes += static_cast<std::uint64_t>(o_.garbage_bytes) + 2;
    }

    Sample s = log_.samples[emitted_ % log_.samples.size()];
    s.t_s = t;
    const std::uint64_t seq = emitted_;
    ++emitted_;
    counters_.last_seq = seq;
    if (fault && o_.fault == FaultKind::Drop) {
        ++counters_.dropped;
        return true;  // nothing but the time passes; the reader sees a seq gap later
    }
    if (o_.resolution_nT > 0.0) roundReadings(s, o_.resolution_nT);
    if (o_.send_f_ref && !std::isnan(s.f_ref_nT)) out->bytes += encodeTCF(seq, t, s.f_ref_nT);
    // Attitude and temperatures go out as $TCA / $TCT just before the sample they belong to.
    if (s.hasAttitude()) out->bytes += encodeTCA(seq, t, s.q);
    const int n_temp = std::min(o_.sensors, kMaxSensors);
    bool per_sensor = n_temp > 0;
    for (int i = 0; i < n_temp; ++i)
        per_sensor = per_sensor && !std::isnan(s.sensor_temp_C[static_cast<std::size_t>(i)]);
    if (per_sensor)
        out->bytes += encodeTCT(
            seq, t,
            std::span<const double>(s.sensor_temp_C.data(), static_cast<std::size_t>(n_temp)));
    else if (!std::isnan(s.temp_C))
        out->bytes += encodeTCT(seq, t, std::span<const double>(&s.temp_C, 1));
    std::string line = encodeTCS(seq, s, o_.sensors);
    if (fault && o_.fault == FaultKind::Checksum) {
        corruptChecksum(line);
        ++counters_.bad_checksum;
    } else {
        ++counters_.samples_sent;
    }
    out->bytes += line;
    return true;
}

}  // namespace tensorcal
