// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/calibration_json.h"

#include <cmath>
#include <limits>

namespace tensorcal::calfile {

json num(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}
json vec(const Eigen::Vector3d& v) {
    return json::array({num(v(0)), num(v(1)), num(v(2))});
}
json mat(const Eigen::Matrix3d& m) {
    return json::array(
        {vec(m.row(0).transpose()), vec(m.row(1).transpose()), vec(m.row(2).transpose())});
}
json stats(const ResidualStats& s) {
    return {{"max", num(s.max)}, {"rms", num(s.rms)}, {"mean", num(s.mean)},
            {"p50", num(s.p50)}, {"p95", num(s.p95)}, {"p99", num(s.p99)}};
}

const json& field(const json& j, const char* key, const std::string& path) {
    if (!j.is_object() || !j.contains(key)) throw Bad("missing field " + path + key);
    return j.at(key);
}
double getNum(const json& j, const std::string& path, bool nullable) {
    if (nullable && j.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!j.is_number()) throw Bad(path + " must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) throw Bad(path + " must be finite");
    return v;
}
Eigen::Vector3d getVec(const json& j, const std::string& path, bool nullable) {
    if (!j.is_array() || j.size() != 3) throw Bad(path + " must be an array of 3 numbers");
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v(k) = getNum(j[k], path + "[" + std::to_string(k) + "]", nullable);
    return v;
}
Eigen::Matrix3d getMat(const json& j, const std::string& path, bool nullable) {
    if (!j.is_array() || j.size() != 3) throw Bad(path + " must be a 3x3 array of arrays");
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
        m.row(r) = getVec(j[r], path + "[" + std::to_string(r) + "]", nullable).transpose();
    return m;
}
ResidualStats getStats(const json& j, const std::string& path) {
    ResidualStats s;
    if (j.is_null()) return s;
    s.max = getNum(field(j, "max", path + "."), path + ".max", true);
    s.rms = getNum(field(j, "rms", path + "."), path + ".rms", true);
    s.mean = getNum(field(j, "mean", path + "."), path + ".mean", true);
    s.p50 = getNum(field(j, "p50", path + "."), path + ".p50", true);
    s.p95 = getNum(field(j, "p95", path + "."), path + ".p95", true);
    s.p99 = getNum(field(j, "p99", path + "."), path + ".p99", true);
    return s;
}
std::string getString(const json& j, const char* key, const std::string& fallback) {
    if (!j.contains(key) || j.at(key).is_null()) return fallback;
    if (!j.at(key).is_string()) throw Bad(std::string(key) + " must be a string");
    return j.at(key).get<std::string>();
}

}  // namespace tensorcal::calfile
