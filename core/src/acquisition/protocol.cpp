// SPDX-License-Identifier: GPL-3.0-or-later
// Serial line protocol parser: byte chunks in, samples out. Lines are parsed in place when
// they lie inside one chunk; only lines split across chunks are copied (into a buffer whose
// capacity is kept), so a sample costs no allocation beyond the output vector's growth.
#include "tensorcal/protocol.h"

#include <charconv>
#include <cmath>
#include <cstring>

#include "io/log_text.h"
#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

// Splits `body` at commas into at most `max` fields; returns the field count (max + 1 when
// there are more).
int split(std::string_view body, std::string_view* fields, int max) {
    int n = 0;
    std::size_t start = 0;
    for (;;) {
        const auto comma = body.find(',', start);
        if (n == max) return max + 1;
        fields[n++] = body.substr(
            start, comma == std::string_view::npos ? body.size() - start : comma - start);
        if (comma == std::string_view::npos) return n;
        start = comma + 1;
    }
}

bool finite(std::string_view f, double* v) {
    f = logtext::trim(f);
    if (f.empty()) return false;
    auto [p, ec] = logtext::parseDouble(f.data(), f.data() + f.size(), *v);
    return ec == std::errc() && p == f.data() + f.size() && std::isfinite(*v) &&
           std::fabs(*v) <= 1e9;
}

bool unsignedInt(std::string_view f, std::uint64_t* v) {
    f = logtext::trim(f);
    auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), *v);
    return !f.empty() && ec == std::errc() && p == f.data() + f.size();
}

// Field k of sensor readings: empty = not measured; a sensor is all three or none.
bool readings(const std::string_view* f, int sensors, Sample& s) {
    for (int i = 0; i < sensors; ++i) {
        int empty = 0;
        for (int a = 0; a < 3; ++a) empty += logtext::trim(f[3 * i + a]).empty();
        if (empty == 3) continue;
        if (empty != 0) return false;
        for (int a = 0; a < 3; ++a)
            if (!finite(f[3 * i + a], &s.b_nT[i](a))) return false;
    }
    return true;
}

enum CsvField {
    kT = 0,
    kB = 1,
    kFRef = 13,
    kStep = 14,
    kPass = 15,
    kQ = 16,  // qw, qx, qy, qz: 16..19
    kTemp = 20,
    kSensorTemp = 21,  // temp1_C..temp4_C: 21..24
    kIgnore = 25
};

bool unitQuaternion(const std::array<double, 4>& q) {
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    return std::fabs(norm - 1.0) <= kUnitQuaternionTolerance;
}

bool temperature(std::string_view f, double* v) {
    return finite(f, v) && *v >= kMinLogTemp_C && *v <= kMaxLogTemp_C;
}

}  // namespace

std::uint8_t nmeaChecksum(std::string_view between) {
    std::uint8_t x = 0;
    for (char c : between) x ^= static_cast<std::uint8_t>(c);
    return x;
}

namespace {
std::string sentence(std::string body) {
    const std::uint8_t x = nmeaChecksum(body);
    std::string out;
    out.reserve(body.size() + 6);
    out += '$';
    out += body;
    out += '*';
    out += kHex[x >> 4];
    out += kHex[x & 15];
    out += "\r\n";
    return out;
}

}  // namespace

std::string encodeTCS(std::uint64_t seq, const Sample& sample, int sensors) {
    std::string body = "TCS," + std::to_string(seq) + "," + formatNumber(sample.t_s);
    for (int i = 0; i < sensors && i < kMaxSensors; ++i)
        for (int a = 0; a < 3; ++a) {
            body += ',';
            if (sample.measured(i)) body += formatNumber(sample.b_nT[i](a));
        }
    return sentence(std::move(body));
}

std::string encodeTCF(std::uint64_t seq, double t_s, double f_nT) {
    return sentence("TCF," + std::to_string(seq) + "," + formatNumber(t_s) + "," +
                    formatNumber(f_nT));
}

std::string encodeTCA(std::uint64_t seq, double t_s, const std::array<double, 4>& q) {
    std::string body = "TCA," + std::to_string(seq) + "," + formatNumber(t_s);
    for (double v : q) {
        body += ',';
        body += formatNumber(v);
    }
    return sentence(std::move(body));
}

std::string encodeTCT(std::uint64_t seq, double t_s, std::span<const double> temps_C) {
    std::string body = "TCT," + std::to_string(seq) + "," + formatNumber(t_s);
    for (double v : temps_C) {
        body += ',';
        body += formatNumber(v);
    }
    return sentence(std::move(body));
}

StreamParser::StreamParser(LineMode mode, int sensors, std::size_t max_line)
    : mode_(mode),
      sensors_(sensors < 1 ? 1 : (sensors > kMaxSensors ? kMaxSensors : sensors)),
      max_line_(max_line < 16 ? 16 : max_line) {
    line_.reserve(max_line_);
}

void StreamParser::reset() {
    line_.clear();
    discarding_ = false;
    have_seq_ = false;
    last_seq_ = 0;
    pending_f_ref_ = kNotMeasured;
    pending_f_ref_t_s_ = 0.0;
    pending_q_ = {kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
    pending_q_t_s_ = 0.0;
    pending_temp_C_ = kNotMeasured;
    pending_sensor_temp_C_ = {kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
    pending_temp_t_s_ = 0.0;
    csv_columns_.clear();
    counters_ = {};
    last_error_.clear();
}

void StreamParser::feed(std::string_view bytes, std::vector<Sample>& out) {
    while (!bytes.empty()) {
        std::size_t end = 0;
        while (end < bytes.size() && bytes[end] != '\n' && bytes[end] != '\r') ++end;
        const bool terminated = end < bytes.size();
        const std::string_view piece = bytes.substr(0, end);
        bytes.remove_prefix(terminated ? end + 1 : end);
        if (discarding_) {  // the rest of an over-long line
            if (terminated) discarding_ = false;
            continue;
        }
        if (line_.size() + piece.size() > max_line_) {
            ++counters_.overlong;
            last_error_ = "line longer than " + std::to_string(max_line_) + " bytes dropped";
            line_.clear();
            discarding_ = !terminated;
            continue;
        }
        if (!terminated) {
            line_.append(piece);  // wait for the rest
            break;
        }
        if (line_.empty()) {
            if (!piece.empty()) parseLine(piece, out);
        } else {
            line_.append(piece);
            parseLine(line_, out);
            line_.clear();
        }
    }
}

void StreamParser::malformed(const char* why, std::string_view line) {
    ++counters_.malformed;
    last_error_ = std::string(why) + ": '" + logtext::quote(line) + "'";
}

void StreamParser::sequence(std::uint64_t seq) {
    if (have_seq_) {
        // Compared without last_seq_ + 1 (which wraps at 2^64 - 1); a jump beyond any real
        // gap is a restart (a device reset, a corrupt number), not 1.8e19 missing samples.
        const std::uint64_t ahead = seq > last_seq_ ? seq - last_seq_ : 0;
        if (ahead > 1 && ahead - 1 <= kMaxSequenceGap) {
            ++counters_.seq_gaps;
            counters_.seq_missing += ahead - 1;
        } else if (ahead != 1) {
            ++counters_.seq_restarts;
        }
    }
    have_seq_ = true;
    last_seq_ = seq;
}

namespace {
bool fresh(double sample_t_s, double sent_t_s) {
    return sample_t_s >= sent_t_s - 1e-9 && sample_t_s - sent_t_s <= kFRefMaxAge_s;
}
}  // namespace

// Attaches the pending $TCF, $TCA and $TCT values to a sample that does not carry its own.
void StreamParser::attachFRef(Sample& s) const {
    if (std::isnan(s.f_ref_nT) && !std::isnan(pending_f_ref_) && fresh(s.t_s, pending_f_ref_t_s_))
        s.f_ref_nT = pending_f_ref_;
    if (!s.hasAttitude() && !std::isnan(pending_q_[0]) && fresh(s.t_s, pending_q_t_s_))
        s.q = pending_q_;
    if (fresh(s.t_s, pending_temp_t_s_)) {
        if (std::isnan(s.temp_C)) s.temp_C = pending_temp_C_;
        for (std::size_t i = 0; i < s.sensor_temp_C.size(); ++i)
            if (std::isnan(s.sensor_temp_C[i])) s.sensor_temp_C[i] = pending_sensor_temp_C_[i];
    }
}

void StreamParser::parseTCA(const std::string_view* f, int n, std::string_view line) {
    std::uint64_t seq = 0;
    double t = 0.0;
    std::array<double, 4> q{};
    // A refused attitude also ends the previous one: the samples after it have none, rather
    // than the attitude the array had before it moved.
    const bool ok = n == 7 && unsignedInt(f[1], &seq) && finite(f[2], &t) && finite(f[3], &q[0]) &&
                    finite(f[4], &q[1]) && finite(f[5], &q[2]) && finite(f[6], &q[3]);
    if (!ok || !unitQuaternion(q)) {
        pending_q_ = {kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
        return malformed(ok ? "$TCA attitude is not a unit quaternion (to within 1e-3)"
                            : "expected $TCA,<seq>,<t_s>,<qw>,<qx>,<qy>,<qz>",
                         line);
    }
    pending_q_ = q;
    pending_q_t_s_ = t;
    ++counters_.attitude;
}

void StreamParser::parseTCT(const std::string_view* f, int n, std::string_view line) {
    std::uint64_t seq = 0;
    double t = 0.0;
    const int values = n - 3;
    // A refused reading ends the previous one too (as $TCA).
    pending_temp_C_ = kNotMeasured;
    pending_sensor_temp_C_ = {kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
    if ((values != 1 && values != sensors_) || !unsignedInt(f[1], &seq) || !finite(f[2], &t))
        return malformed("expected $TCT,<seq>,<t_s>,<T1>[,<T2>,<T3>,<T4>]", line);
    double temps[kMaxSensors] = {};
    for (int k = 0; k < values; ++k)
        if (!temperature(f[3 + k], &temps[k]))
            return malformed("$TCT temperature is not a number in -273.15..1000 degC", line);
    if (values == 1 && sensors_ > 1)
        pending_temp_C_ = temps[0];
    else
        for (int k = 0; k < values; ++k)
            pending_sensor_temp_C_[static_cast<std::size_t>(k)] = temps[k];
    pending_temp_t_s_ = t;
    ++counters_.temperature;
}

void StreamParser::parseLine(std::string_view line, std::vector<Sample>& out) {
    ++counters_.lines;
    if (mode_ == LineMode::TCS)
        parseTCS(line, out);
    else
        parseCSV(line, out);
}

void StreamParser::parseTCS(std::string_view line, std::vector<Sample>& out) {
    const auto dollar = line.find('$');
    if (dollar == std::string_view::npos) {
        counters_.garbage_bytes += line.size();
        last_error_ = "garbage line without '$'";
        return;
    }
    counters_.garbage_bytes += dollar;  // noise before the sentence
    std::string_view s = logtext::trim(line.substr(dollar + 1));
    const auto star = s.rfind('*');
    if (star == std::string_view::npos || star + 3 != s.size())
        return malformed("no '*XX' checksum at the end", line);
    const int hi = hexValue(s[star + 1]), lo = hexValue(s[star + 2]);
    if (hi < 0 || lo < 0) return malformed("checksum is not two hex digits", line);
    const std::string_view body = s.substr(0, star);
    if (nmeaChecksum(body) != hi * 16 + lo) {
        ++counters_.checksum_errors;
        last_error_ = "bad checksum: '" + logtext::quote(line) + "'";
        return;
    }
    std::string_view f[3 + 3 * kMaxSensors + 1];
    const int n = split(body, f, 3 + 3 * kMaxSensors);
    std::uint64_t seq = 0;
    if (f[0] == "TCF") {
        double t = 0.0, v = 0.0;
        if (n != 4 || !unsignedInt(f[1], &seq) || !finite(f[2], &t) || !finite(f[3], &v)) {
            pending_f_ref_ = kNotMeasured;
            return malformed("expected $TCF,<seq>,<t_s>,<f_nT>", line);
        }
        if (!(v > 0.0)) {  // a total field is a magnitude
            pending_f_ref_ = kNotMeasured;
            return malformed("$TCF total field is not > 0 nT", line);
        }
        pending_f_ref_ = v;
        pending_f_ref_t_s_ = t;
        ++counters_.scalar;
        return;
    }
    if (f[0] == "TCA") return parseTCA(f, n, line);
    if (f[0] == "TCT") return parseTCT(f, n, line);
    if (f[0] != "TCS") return malformed("unknown sentence (expected TCS, TCF, TCA or TCT)", line);
    if (n != 3 + 3 * sensors_)
        return malformed(sensors_ == 4 ? "expected $TCS,<seq>,<t_s> and 12 field values"
                                       : "wrong number of fields for the sensor count",
                         line);
    Sample sample;
    for (auto& b : sample.b_nT) b.setConstant(kNotMeasured);
    if (!unsignedInt(f[1], &seq)) return malformed("seq is not an unsigned integer", line);
    if (!finite(f[2], &sample.t_s)) return malformed("t_s is not a number", line);
    if (!readings(f + 3, sensors_, sample))
        return malformed("a field value is not a number (or a sensor is partly empty)", line);
    sequence(seq);
    attachFRef(sample);
    out.push_back(sample);
    ++counters_.samples;
}

void StreamParser::parseCSV(std::string_view line, std::vector<Sample>& out) {
    const std::string_view t = logtext::trim(line);
    if (t.empty() || t[0] == '#') return;
    std::string_view f[32];
    const int n = split(t, f, 31);
    const bool header =
        !f[0].empty() && (f[0][0] == 't' || f[0][0] == 'T') && logtext::trim(f[0]) == "t";
    if (header) {
        if (n > 31) return malformed("header with more than 31 columns", line);
        csv_columns_.assign(static_cast<std::size_t>(n), kIgnore);
        int seen = 0;
        for (int k = 0; k < n; ++k) {
            const std::string_view name = logtext::trim(f[k]);
            int code = kIgnore;
            if (name == "t")
                code = kT;
            else if (name == "f_ref")
                code = kFRef;
            else if (name == "step")
                code = kStep;
            else if (name == "pass")
                code = kPass;
            else if (name == "qw" || name == "qx" || name == "qy" || name == "qz")
                code = kQ + (name[1] == 'w' ? 0 : name[1] - 'x' + 1);
            else if (name == "temp_C")
                code = kTemp;
            else if (name.size() == 7 && name.substr(0, 4) == "temp" && name[4] >= '1' &&
                     name[4] < '1' + sensors_ && name.substr(5) == "_C")
                code = kSensorTemp + (name[4] - '1');
            else if (name.size() == 3 && name[0] == 'b' && name[1] >= '1' &&
                     name[1] < '1' + sensors_ && name[2] >= 'x' && name[2] <= 'z')
                code = kB + 3 * (name[1] - '1') + (name[2] - 'x');
            if (code < kFRef) seen |= 1 << code;
            for (int j = 0; j < k; ++j)  // the log reader refuses a name twice
                if (logtext::trim(f[j]) == name) {
                    csv_columns_.clear();
                    return malformed("CSV header names a column twice", line);
                }
            csv_columns_[static_cast<std::size_t>(k)] = code;
        }
        // Per-sensor temperatures are all or none (as in the log reader).
        int temps = 0;
        for (int code : csv_columns_) temps += code >= kSensorTemp && code < kIgnore;
        if (temps != 0 && temps != sensors_) {
            csv_columns_.clear();
            return malformed(
                "CSV header has some per-sensor temperatures, not temp1_C.. of "
                "every sensor",
                line);
        }
        const int need = (1 << (1 + 3 * sensors_)) - 1;  // t and every b of the sensors
        if ((seen & need) != need) {
            csv_columns_.clear();
            return malformed("CSV header lacks t or a b<i>x,y,z column", line);
        }
        return;
    }
    if (csv_columns_.empty()) return malformed("CSV data before a header line", line);
    if (n != static_cast<int>(csv_columns_.size()))
        return malformed("CSV row with a different number of cells than the header", line);
    Sample s;
    for (auto& b : s.b_nT) b.setConstant(kNotMeasured);
    std::string_view b[3 * kMaxSensors];
    int q_filled = 0;
    for (int k = 0; k < n; ++k) {
        const int code = csv_columns_[static_cast<std::size_t>(k)];
        const std::string_view cell = logtext::trim(f[k]);
        if (code == kT) {
            if (!finite(cell, &s.t_s)) return malformed("t is not a number", line);
        } else if (code >= kB && code < kFRef) {
            b[code - kB] = cell;
        } else if (code == kFRef && !cell.empty()) {
            if (!finite(cell, &s.f_ref_nT) || !(s.f_ref_nT > 0.0))
                return malformed("f_ref is not a total field (a number > 0 nT)", line);
        } else if (code == kStep && !cell.empty()) {
            std::uint64_t step = 0;
            if (!unsignedInt(cell, &step) || step > 1u << 30)
                return malformed("step is not a number", line);
            s.step = static_cast<int>(step);
        } else if (code == kPass && !cell.empty()) {
            if (cell != "A" && cell != "B") return malformed("pass is not A or B", line);
            s.pass = cell[0];
        } else if (code >= kQ && code < kTemp && !cell.empty()) {
            if (!finite(cell, &s.q[static_cast<std::size_t>(code - kQ)]))
                return malformed("q is not a number", line);
            ++q_filled;
        } else if (code == kTemp && !cell.empty()) {
            if (!temperature(cell, &s.temp_C))
                return malformed("temp_C is not a temperature", line);
        } else if (code >= kSensorTemp && code < kIgnore && !cell.empty()) {
            if (!temperature(cell, &s.sensor_temp_C[static_cast<std::size_t>(code - kSensorTemp)]))
                return malformed("a sensor temperature is not a temperature", line);
        }
    }
    if (!readings(b, sensors_, s)) return malformed("a field value is not a number", line);
    if (q_filled != 0 && (q_filled != 4 || !unitQuaternion(s.q)))
        return malformed("the attitude qw,qx,qy,qz is partial or not a unit quaternion", line);
    attachFRef(s);
    out.push_back(s);
    ++counters_.samples;
}

}  // namespace tensorcal
