// SPDX-License-Identifier: GPL-3.0-or-later
// Geosoft XYZ writer. Numbers in std::to_chars' shortest form (read back bit-identical).
#include "tensorcal/xyz_export.h"

#include <cmath>

#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/tensor.h"
#include "tensorcal/version.h"

namespace tensorcal {
namespace {

constexpr const char* kDummy = "*";

void appendValue(std::string& out, double v) {
    out += ' ';
    if (std::isfinite(v))
        out += formatNumber(v);
    else
        out += kDummy;
}

// Comment lines cannot break: a stray newline would start a data line.
std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

std::string headerText(const Dataset& log, const std::vector<std::string>& provenance) {
    std::string out = "/ TensorCal corrected data, Geosoft XYZ; written " + utcNowIso8601() +
                      " by TensorCal " + versionString() + "\n";
    for (const std::string& line : provenance) out += "/ " + oneLine(line) + "\n";
    for (const auto& [key, value] : log.metadata)
        out += "/ " + oneLine(key) + "=" + oneLine(value) + "\n";
    out += "/ layout=" + std::string(toString(log.geometry.layout)) +
           ", baseline_m=" + formatNumber(log.geometry.baseline_m) + "; dummy value " + kDummy +
           "\n/";
    for (const std::string& c : geosoftXyzColumns(log.geometry)) out += " " + c;
    out += '\n';
    return out;
}

// One data line; true when it holds a tensor.
bool appendRow(std::string& out, const Dataset& log, const Sample& s) {
    const int n = log.geometry.sensorCount();
    out += formatNumber(s.t_s);
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) appendValue(out, s.b_nT[std::size_t(i)](k));
    if (log.geometry.hasTensor()) {
        const bool all = log.allMeasured(s);
        const Eigen::Matrix3d T =
            all ? gradientTensor(log.geometry, s.b_nT) : Eigen::Matrix3d::Constant(kNotMeasured);
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) appendValue(out, T(r, k));
        appendValue(out, all ? invariants(T).CT_nT_m : kNotMeasured);
        out += '\n';
        return all;
    }
    out += '\n';
    return false;
}

}  // namespace

std::vector<std::string> geosoftXyzColumns(const ArrayGeometry& geometry) {
    static const char* kAxis = "xyz";
    std::vector<std::string> c = {"t_s"};
    for (int i = 0; i < geometry.sensorCount(); ++i)
        for (int k = 0; k < 3; ++k) {
            std::string name = "b";  // built by appends: GCC 12 warns on "b" + to_string()
            name += std::to_string(i + 1);
            name += kAxis[k];
            name += "_nT";
            c.push_back(name);
        }
    if (geometry.hasTensor()) {
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k)
                c.push_back(std::string("T") + kAxis[r] + kAxis[k] + "_nT_m");
        c.push_back("CT_nT_m");
    }
    return c;
}

std::string geosoftXyzText(const Dataset& log, const std::vector<std::string>& provenance,
                           XyzWriteResult* counts) {
    std::string out = headerText(log, provenance);
    std::size_t tensors = 0;
    for (const Sample& s : log.samples) tensors += appendRow(out, log, s);
    if (counts) {
        counts->rows = log.samples.size();
        counts->tensor_rows = tensors;
    }
    return out;
}

XyzWriteResult writeGeosoftXyz(const std::string& path, const Dataset& log,
                               const std::vector<std::string>& provenance) {
    XyzWriteResult result;
    if (log.samples.empty()) {
        result.status = Status::error(StatusCode::BadInput, "the log has no samples");
        return result;
    }
    // The log's own rules, checked before anything is written: a value the tensorcal log
    // refuses (1.9e9 nT, an overflow to -inf) is refused here too, never written as the dummy.
    for (std::size_t row = 0; row < log.samples.size(); ++row)
        if (Status s = checkLogRow(log, log.samples[row], row); !s.ok()) {
            result.status =
                Status::error(StatusCode::BadInput, path + ": not written: " + s.message);
            return result;
        }
    AtomicFileWriter writer(path);
    std::string buffer = headerText(log, provenance);
    constexpr std::size_t kFlush = std::size_t(1) << 20;
    for (const Sample& s : log.samples) {
        result.tensor_rows += appendRow(buffer, log, s);
        if (buffer.size() >= kFlush) {
            writer.write(buffer);
            buffer.clear();
        }
    }
    writer.write(buffer);
    result.rows = log.samples.size();
    result.status = writer.commit();
    return result;
}

}  // namespace tensorcal
