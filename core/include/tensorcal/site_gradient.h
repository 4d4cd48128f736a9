// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Joint calibration of the sensors with the site's gradient and the sensors' temperature
// drift (paper model). On the tensor-components residual the measured tensor columns are
//   (B1m - P3(T) B3m - Q3(T)) / Lx = G_body,i e_x,   (B2m - P4(T) B4m - Q4(T)) / Ly = G_body,i e_y
// with G_body,i = R_i^T G_lab R_i: linear in (P, Q, G_lab, the temperature terms), so the
// closed form is one linear least-squares problem, refined by a Gauss-Newton (LM) step.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "tensorcal/calibration.h"
#include "tensorcal/dataset.h"
#include "tensorcal/site_model.h"

namespace tensorcal {

struct SiteFitOptions {
    bool site_gradient = false;  // estimate G_lab (needs attitudes)
    TemperatureModel temperature = TemperatureModel::None;
    AttitudeSource attitude = AttitudeSource::Auto;
    // Below this temperature span the drift cannot be told from a slow offset change.
    double min_temp_span_C = 2.0;
};

// The calibration data with what the site fit needs per complete sample.
struct SiteData {
    CalibrationData base;
    std::vector<Eigen::Matrix3d> R_array_to_lab;          // one per sample, or empty (no attitudes)
    std::vector<std::array<double, kMaxSensors>> temp_C;  // per sample and sensor, or empty
    AttitudeSource attitude_used = AttitudeSource::None;
};

// The array's temperature of one sample: the mean of the first `sensors` temperatures that
// are logged (NaN when none is).
double meanTemperature(const std::array<double, kMaxSensors>& temp_C, int sensors);

// From a log: complete samples (two-pass logs paired by step), their attitudes from the
// source options.attitude names and their temperatures. BadInput, naming `name` and what is
// missing, when the options need attitudes or temperatures the log does not have (e.g. a row
// without an attitude, or --attitude plan on a log without step).
Status siteData(const Dataset& log, const std::string& name, const SiteFitOptions& options,
                SiteData* out);

// The paper model with the site terms the options ask for, on the tensor components (an
// invariant objective is refused: BadInput), with the calibration's robust loss and held-out
// validation. The result's correction holds P and Q at temp_ref_C; result.site_gradient and
// result.temperature the new terms; ct_after is C_T of the measured tensor minus the modelled
// site gradient; sample_temp_C each sample's temperature when the data have them.
CalibrationResult calibrateSite(const SiteData& data, const CalibrationOptions& calibration,
                                const SiteFitOptions& options);

}  // namespace tensorcal
