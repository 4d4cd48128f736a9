// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Serial line protocol, pure code: `$TCS,<seq>,<t_s>,<b1x>,...,<b4z>*XX\r\n` (XX = XOR of the
// bytes between '$' and '*', two upper-case hex digits), optional `$TCF,<seq>,<t_s>,<f_nT>*XX`,
// `$TCA,<seq>,<t_s>,<qw>,<qx>,<qy>,<qz>*XX` (attitude), `$TCT,<seq>,<t_s>,<T1>[,<T2>,<T3>,<T4>]*XX`
// (temperatures), or plain CSV lines with the log's columns. See docs/formats.md.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tensorcal/dataset.h"

namespace tensorcal {

enum class LineMode { TCS, CSV };

struct ParserCounters {
    std::uint64_t lines = 0, samples = 0, scalar = 0;  // non-empty lines, $TCS/CSV rows, $TCF
    std::uint64_t attitude = 0, temperature = 0;       // $TCA, $TCT
    std::uint64_t checksum_errors = 0, malformed = 0, overlong = 0, garbage_bytes = 0;
    std::uint64_t seq_gaps = 0, seq_missing = 0;  // gaps seen, samples missing in them
    std::uint64_t seq_restarts = 0;  // seq went backwards or leapt beyond kMaxSequenceGap
};

// A sequence number this far ahead of the last (an hour at 1 kHz and more) is a restart or a
// corrupt number, never that many missing samples.
inline constexpr std::uint64_t kMaxSequenceGap = 10'000'000;

// A $TCF reading is attached as f_ref to every following sample (a proton magnetometer is
// slower than the fluxgates) until the next $TCF, but never to a sample more than this many
// seconds after the $TCF's own t_s, and never after reset().
inline constexpr double kFRefMaxAge_s = 10.0;
// $TCA (attitude) and $TCT (temperatures) attach the same way, with the same age limit.

// Incremental parser: feed arbitrary chunks; complete samples are appended to `out`.
class StreamParser {
  public:
    explicit StreamParser(LineMode mode = LineMode::TCS, int sensors = 4,
                          std::size_t max_line = 512);
    // Appends parsed samples to `out` (no allocation per sample beyond `out` growth).
    void feed(std::string_view bytes, std::vector<Sample>& out);
    const ParserCounters& counters() const { return counters_; }
    std::string lastError() const { return last_error_; }
    void reset();

  private:
    void parseLine(std::string_view line, std::vector<Sample>& out);
    void parseTCS(std::string_view line, std::vector<Sample>& out);
    void parseCSV(std::string_view line, std::vector<Sample>& out);
    void malformed(const char* why, std::string_view line);
    void sequence(std::uint64_t seq);
    void attachFRef(Sample& s) const;
    void parseTCA(const std::string_view* f, int n, std::string_view line);
    void parseTCT(const std::string_view* f, int n, std::string_view line);
    LineMode mode_;
    int sensors_;
    std::size_t max_line_;
    std::string line_;
    bool discarding_ = false;
    bool have_seq_ = false;
    std::uint64_t last_seq_ = 0;
    double pending_f_ref_ = kNotMeasured;
    double pending_f_ref_t_s_ = 0.0;
    std::array<double, 4> pending_q_ = {kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
    double pending_q_t_s_ = 0.0;
    double pending_temp_C_ = kNotMeasured;  // $TCT with one value: the array's temperature
    std::array<double, kMaxSensors> pending_sensor_temp_C_ = {kNotMeasured, kNotMeasured,
                                                              kNotMeasured, kNotMeasured};
    double pending_temp_t_s_ = 0.0;
    std::vector<int> csv_columns_;  // CSV mode: header column -> field index
    ParserCounters counters_;
    std::string last_error_;
};

// Encodes one sample as a $TCS line (CR LF included); empty fields for unmeasured sensors.
std::string encodeTCS(std::uint64_t seq, const Sample& sample, int sensors = 4);
std::string encodeTCF(std::uint64_t seq, double t_s, double f_nT);
// Attitude (qw, qx, qy, qz), the log's convention (array frame -> lab frame).
std::string encodeTCA(std::uint64_t seq, double t_s, const std::array<double, 4>& q);
// One temperature (the array's) or one per sensor, degC.
std::string encodeTCT(std::uint64_t seq, double t_s, std::span<const double> temps_C);
std::uint8_t nmeaChecksum(std::string_view between);

}  // namespace tensorcal
