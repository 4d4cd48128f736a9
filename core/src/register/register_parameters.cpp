// SPDX-License-Identifier: GPL-3.0-or-later
#include "register/register_parameters.h"

#include <cmath>

namespace tensorcal::reg {
namespace {

std::string indexed(const std::string& base, int sensor_id, int r) {
    return base + std::to_string(sensor_id) + "[" + std::to_string(r) + "]";
}
std::string indexed(const std::string& base, int sensor_id, int r, int c) {
    return indexed(base, sensor_id, r) + "[" + std::to_string(c) + "]";
}

void addMatrix(std::vector<RegisterParameter>& out, const std::string& base, int id,
               const char* kind, const Eigen::Matrix3d& v, const Eigen::Matrix3d& sd) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            out.push_back({indexed(base, id, r, c), kind, v(r, c), sd(r, c)});
}

void addVector(std::vector<RegisterParameter>& out, const std::string& base, int id,
               const char* kind, const Eigen::Vector3d& v, const Eigen::Vector3d& sd) {
    for (int r = 0; r < 3; ++r) out.push_back({indexed(base, id, r), kind, v(r), sd(r)});
}

void addTemperature(std::vector<RegisterParameter>& out, const TemperatureTerms& t) {
    for (std::size_t i = 0; i < t.estimated.size(); ++i) {
        if (!t.estimated[i]) continue;
        const int id = static_cast<int>(i) + 1;
        if (i < t.Q_temp_nT_per_C.size() && i < t.Q_temp_sd_nT_per_C.size())
            addVector(out, "Q_temp", id, "temperature", t.Q_temp_nT_per_C[i],
                      t.Q_temp_sd_nT_per_C[i]);
        if (t.scale && i < t.P_temp_per_C.size() && i < t.P_temp_sd_per_C.size())
            addMatrix(out, "P_temp", id, "temperature", t.P_temp_per_C[i], t.P_temp_sd_per_C[i]);
    }
}

}  // namespace

std::vector<RegisterParameter> parametersOf(const CalibrationFile& f) {
    std::vector<RegisterParameter> out;
    const Eigen::Vector3d nan3 = Eigen::Vector3d::Constant(NAN);
    const Eigen::Matrix3d nan33 = Eigen::Matrix3d::Constant(NAN);
    for (std::size_t i = 0; i < f.correction.sensors.size(); ++i) {
        const int id = static_cast<int>(i) + 1;
        const SensorCorrection& c = f.correction.sensors[i];
        const bool has_sd = i < f.correction_sd.sensors.size();
        addMatrix(out, "P", id, "correction", c.P, has_sd ? f.correction_sd.sensors[i].P : nan33);
        addVector(out, "Q", id, "correction", c.Q_nT,
                  has_sd ? f.correction_sd.sensors[i].Q_nT : nan3);
        // Recomputed from P and Q, as readers do (the file's copies are informative).
        const PhysicalErrors e = decompose(c);
        addVector(out, "scale", id, "physical", e.scale, nan3);
        addVector(out, "nonorthogonality_deg", id, "physical", e.nonorthogonality_deg, nan3);
        addVector(out, "misalignment_deg", id, "physical", e.misalignment_deg, nan3);
        addVector(out, "offset_nT", id, "physical", e.offset_nT, nan3);
    }
    if (f.temperature) addTemperature(out, *f.temperature);
    if (f.site_gradient)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                out.push_back({"G_lab[" + std::to_string(r) + "][" + std::to_string(c) + "]",
                               "site", f.site_gradient->G_lab_nT_m(r, c),
                               f.site_gradient->sd_nT_m(r, c)});
    std::erase_if(out, [](const RegisterParameter& p) { return !std::isfinite(p.value); });
    return out;
}

}  // namespace tensorcal::reg
