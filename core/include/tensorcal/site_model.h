// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What a real lab adds to the sensor model: the site's own gradient and the sensors'
// temperature drift. Both are estimated jointly with the sensor corrections when the array's
// attitude (site gradient) or temperature (drift) is logged; see site_gradient.h.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/model.h"
#include "tensorcal/tensor.h"

namespace tensorcal {

// The site's gradient: constant, symmetric and traceless in the lab frame. In the array frame
// of sample i it reads G_body,i = R_i^T G_lab R_i (R_i: array -> lab, the log's attitude).
struct SiteGradient {
    Eigen::Matrix3d G_lab_nT_m = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d sd_nT_m = Eigen::Matrix3d::Zero();  // standard deviations of the entries
    double ct_nT_m = 0.0;                               // C_T (Frobenius norm) of G_lab
};

// Linear temperature terms about ref_C: P(T) = P + P_temp (T - ref_C) (offset+scale only),
// Q(T) = Q + Q_temp (T - ref_C). Zero for sensors not estimated (the references).
struct TemperatureTerms {
    bool scale = false;   // offset+scale: P_temp estimated too
    double ref_C = 0.0;   // the log's mean temperature
    double span_C = 0.0;  // max - min temperature of the samples used
    bool identifiable = true;
    std::vector<bool> estimated;  // per sensor
    std::vector<Eigen::Vector3d> Q_temp_nT_per_C, Q_temp_sd_nT_per_C;
    std::vector<Eigen::Matrix3d> P_temp_per_C, P_temp_sd_per_C;

    // Sensor `sensor`'s correction at temperature T (the base one when T is NaN).
    SensorCorrection at(const SensorCorrection& base, int sensor, double T_C) const;
};

// Corrected readings of one sample with the temperature terms (each sensor at its own
// temperature, Sample::temperature()); `terms` may be null.
Readings applyCorrection(const ArrayCorrection& correction, const TemperatureTerms* terms,
                         const Sample& sample);

// Where attitudes come from.
enum class AttitudeSource {
    Auto,     // the qw,qx,qy,qz columns when the log has them, else none
    Columns,  // the qw,qx,qy,qz columns
    Plan,     // the guided turntable plan's nominal attitude of each row's `step`
    None,
};
bool parseAttitudeSource(const std::string& text, AttitudeSource* out);
const char* toString(AttitudeSource source);

enum class TemperatureModel { None, Offset, OffsetScale };
bool parseTemperatureModel(const std::string& text, TemperatureModel* out);
const char* toString(TemperatureModel model);  // "none", "offset", "offset+scale"

// Hamilton quaternion (w, x, y, z) -> rotation matrix (array -> lab).
Eigen::Matrix3d rotationFromQuaternion(const std::array<double, 4>& q);

}  // namespace tensorcal
