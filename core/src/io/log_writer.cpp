// SPDX-License-Identifier: GPL-3.0-or-later
// tensorcal log v1 writer: shortest round-trip numbers (std::to_chars), atomic output.
#include <charconv>
#include <cmath>

#include "io/log_text.h"
#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

// Metadata values live on one line: line breaks would end the block.
std::string oneLine(const std::string& s) {
    std::string out = s;
    for (char& c : out)
        if (c == '\n' || c == '\r') c = ' ';
    return out;
}

void appendNumber(std::string& out, double value) {
    if (std::isnan(value)) return;  // not measured: empty cell
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, r.ptr);
}

void appendRow(std::string& out, const Dataset& log, const Sample& s, std::size_t row) {
    appendNumber(out, s.t_s);
    for (int i = 0; i < log.geometry.sensorCount(); ++i)
        for (int a = 0; a < 3; ++a) {
            out += ',';
            appendNumber(out, s.b_nT[i](a));
        }
    if (log.has_f_ref) {
        out += ',';
        appendNumber(out, s.f_ref_nT);
    }
    if (log.has_step) {
        out += ',';
        if (s.step >= 0) out += std::to_string(s.step);
    }
    if (log.has_pass) {
        out += ',';
        if (s.pass) out += s.pass;
    }
    if (!log.segment_names.empty()) {
        out += ',';
        if (s.segment >= 0 && s.segment < static_cast<int>(log.segment_names.size()))
            out += log.segment_names[s.segment];
    }
    if (log.has_attitude)
        for (double v : s.q) {
            out += ',';
            appendNumber(out, v);
        }
    if (log.has_temp) {
        out += ',';
        appendNumber(out, s.temp_C);
    }
    if (log.has_sensor_temp)
        for (int i = 0; i < log.geometry.sensorCount(); ++i) {
            out += ',';
            appendNumber(out, s.sensor_temp_C[static_cast<std::size_t>(i)]);
        }
    for (std::size_t k = 0; k < log.extra_names.size(); ++k) {
        out += ',';
        if (k < log.extra_values.size() && row < log.extra_values[k].size())
            out += log.extra_values[k][row];
    }
    out += '\n';
}

// The reader's rules for a row, checked before anything is written: a file TensorCal writes
// must read back (apply with an extreme P, simulate with an extreme gradient).
Status rowError(std::size_t row, const Sample& s, std::string_view what) {
    std::string m = "row ";
    m += std::to_string(row + 1);
    m += " (t = ";
    m += formatNumber(s.t_s);
    m += " s): ";
    m += what;
    return Status::error(StatusCode::BadInput, std::move(m));
}

}  // namespace

Status checkLogRow(const Dataset& log, const Sample& s, std::size_t row) {
    if (!std::isfinite(s.t_s)) return rowError(row, s, "the time is not finite");
    static const char* kAxis = "xyz";
    for (int i = 0; i < log.geometry.sensorCount(); ++i) {
        const bool measured = !std::isnan(s.b_nT[i](0));
        for (int a = 0; a < 3; ++a) {
            const double v = s.b_nT[i](a);
            std::string col = "b";
            col += static_cast<char>('1' + i);
            col += kAxis[a];
            if (std::isnan(v) == measured) {
                col += ": the sensor is only partly measured";
                return rowError(row, s, col);
            }
            if (measured && !(std::fabs(v) <= kMaxLogValue)) {
                col += " = ";
                col += formatNumber(v);
                col += " nT is beyond +-1e9 nT, which no log may hold";
                return rowError(row, s, col);
            }
        }
    }
    auto temperature = [&](double v) {
        return std::isnan(v) || (v >= kMinLogTemp_C && v <= kMaxLogTemp_C);
    };
    if (log.has_temp && !temperature(s.temp_C))
        return rowError(row, s, "temp_C is outside -273.15..1000 degC");
    if (log.has_sensor_temp)
        for (double v : s.sensor_temp_C)
            if (!temperature(v))
                return rowError(row, s, "a sensor temperature is outside -273.15..1000 degC");
    if (log.has_attitude && !std::isnan(s.q[0])) {
        const double norm =
            std::sqrt(s.q[0] * s.q[0] + s.q[1] * s.q[1] + s.q[2] * s.q[2] + s.q[3] * s.q[3]);
        if (!(std::fabs(norm - 1.0) <= kUnitQuaternionTolerance))
            return rowError(row, s, "the attitude qw,qx,qy,qz is not a unit quaternion");
    }
    if (log.has_f_ref && !std::isnan(s.f_ref_nT) && !(std::fabs(s.f_ref_nT) <= kMaxLogValue)) {
        std::string m = "f_ref = ";
        m += formatNumber(s.f_ref_nT);
        m += " nT is beyond +-1e9 nT, which no log may hold";
        return rowError(row, s, m);
    }
    return Status::success();
}

std::string formatNumber(double value) {
    std::string out;
    appendNumber(out, value);
    return out;
}

std::string logHeaderText(const Dataset& log) {
    std::string out = "# tensorcal-log v1\n";
    // Geometry keys are written from the value (in their metadata position, else first), so
    // the file reads back with the same geometry.
    const std::string layout = toString(log.geometry.layout);
    const bool cross = log.geometry.layout == Layout::Cross;
    const std::string baseline = formatNumber(log.geometry.baseline_m);
    // Keys matched as the reader matches them (logtext::geometryKey: any case), one line each,
    // so what the reader accepted writes back with the same metadata.
    bool has_layout = false, has_baseline = false;
    for (const auto& kv : log.metadata) {
        const std::string_view g = logtext::geometryKey(kv.first);
        has_layout = has_layout || g == "layout";
        has_baseline = has_baseline || g == "baseline_m";
    }
    if (!has_layout) out += "# layout=" + layout + "\n";
    if (cross && !has_baseline) out += "# baseline_m=" + baseline + "\n";
    bool wrote_layout = false, wrote_baseline = false;
    for (const auto& [key, value] : log.metadata) {
        if (key == "tensorcal-log" || key.empty()) continue;
        const std::string_view g = logtext::geometryKey(key);
        if (g == "layout") {
            if (!wrote_layout) out += "# layout=" + layout + "\n";
            wrote_layout = true;
        } else if (g == "baseline_m") {
            // A single sensor has no baseline: the value read is kept as it was.
            if (!wrote_baseline)
                out += "# baseline_m=" + (cross ? baseline : oneLine(value)) + "\n";
            wrote_baseline = true;
        } else {
            out += "# " + oneLine(key) + "=" + oneLine(value) + "\n";
        }
    }
    out += "t";
    for (int i = 0; i < log.geometry.sensorCount(); ++i)
        for (char a : {'x', 'y', 'z'}) out += ",b" + std::to_string(i + 1) + a;
    if (log.has_f_ref) out += ",f_ref";
    if (log.has_step) out += ",step";
    if (log.has_pass) out += ",pass";
    if (!log.segment_names.empty()) out += ",segment";
    if (log.has_attitude) out += ",qw,qx,qy,qz";
    if (log.has_temp) out += ",temp_C";
    if (log.has_sensor_temp)
        for (int i = 0; i < log.geometry.sensorCount(); ++i)
            out += ",temp" + std::to_string(i + 1) + "_C";
    for (const std::string& name : log.extra_names) out += "," + name;
    out += '\n';
    return out;
}

std::string logRowText(const Dataset& log, const Sample& sample, std::size_t row) {
    std::string out;
    appendRow(out, log, sample, row);
    return out;
}

Status writeLog(const std::string& path, const Dataset& log) {
    // The header through the reader's own rules (baseline, metadata and column limits): what
    // TensorCal writes reads back. The rows: checkLogRow, the reader's row rules.
    std::string chunk = logHeaderText(log);
    LogReadOptions header_only;
    header_only.allow_empty = true;
    header_only.threads = 1;
    if (const LogReadResult back = parseLog(chunk, path, header_only); !back.status.ok()) {
        std::string why = back.status.message;
        if (why.rfind(path + ": ", 0) == 0)
            why.erase(0, path.size() + 2);
        else if (why.rfind(path + ":", 0) == 0)
            why = "line " + why.substr(path.size() + 1);
        return Status::error(StatusCode::BadInput,
                             path + ": not written: no reader would take it back: " + why);
    }
    for (std::size_t row = 0; row < log.samples.size(); ++row)
        if (Status s = checkLogRow(log, log.samples[row], row); !s.ok()) {
            std::string m = path;
            m += ": not written: ";
            m += s.message;
            s.message = std::move(m);
            return s;
        }
    AtomicFileWriter writer(path);
    chunk.reserve(1 << 20);
    for (std::size_t row = 0; row < log.samples.size(); ++row) {
        appendRow(chunk, log, log.samples[row], row);
        if (chunk.size() > (1 << 20) - 512) {
            writer.write(chunk);
            chunk.clear();
        }
    }
    writer.write(chunk);
    return writer.commit();
}

}  // namespace tensorcal
