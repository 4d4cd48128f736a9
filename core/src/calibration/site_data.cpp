// SPDX-License-Identifier: GPL-3.0-or-later
// The site model's plumbing: attitude sources, temperature terms applied to readings, and the
// per-sample data (readings, attitudes, temperatures) the site fit needs from a log.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "tensorcal/message.h"
#include "tensorcal/procedure.h"
#include "tensorcal/site_gradient.h"

namespace tensorcal {

bool parseAttitudeSource(const std::string& text, AttitudeSource* out) {
    if (text == "auto")
        *out = AttitudeSource::Auto;
    else if (text == "columns")
        *out = AttitudeSource::Columns;
    else if (text == "plan")
        *out = AttitudeSource::Plan;
    else if (text == "none")
        *out = AttitudeSource::None;
    else
        return false;
    return true;
}

const char* toString(AttitudeSource s) {
    switch (s) {
        case AttitudeSource::Auto:
            return "auto";
        case AttitudeSource::Columns:
            return "columns";
        case AttitudeSource::Plan:
            return "plan";
        case AttitudeSource::None:
            return "none";
    }
    return "none";
}

bool parseTemperatureModel(const std::string& text, TemperatureModel* out) {
    if (text == "none")
        *out = TemperatureModel::None;
    else if (text == "offset")
        *out = TemperatureModel::Offset;
    else if (text == "offset+scale")
        *out = TemperatureModel::OffsetScale;
    else
        return false;
    return true;
}

const char* toString(TemperatureModel m) {
    switch (m) {
        case TemperatureModel::None:
            return "none";
        case TemperatureModel::Offset:
            return "offset";
        case TemperatureModel::OffsetScale:
            return "offset+scale";
    }
    return "none";
}

Eigen::Matrix3d rotationFromQuaternion(const std::array<double, 4>& q) {
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

SensorCorrection TemperatureTerms::at(const SensorCorrection& base, int sensor, double T_C) const {
    const auto i = static_cast<std::size_t>(sensor);
    if (std::isnan(T_C) || i >= estimated.size() || !estimated[i]) return base;
    SensorCorrection c = base;
    const double dT = T_C - ref_C;
    c.Q_nT += Q_temp_nT_per_C[i] * dT;
    if (scale) c.P += P_temp_per_C[i] * dT;
    return c;
}

Readings applyCorrection(const ArrayCorrection& correction, const TemperatureTerms* terms,
                         const Sample& sample) {
    if (!terms) return applyCorrection(correction, sample.b_nT);
    Readings out = sample.b_nT;
    for (std::size_t i = 0; i < correction.sensors.size() && i < out.size(); ++i)
        out[i] = terms
                     ->at(correction.sensors[i], static_cast<int>(i),
                          sample.temperature(static_cast<int>(i)))
                     .apply(sample.b_nT[i]);
    return out;
}

double meanTemperature(const std::array<double, kMaxSensors>& temp_C, int sensors) {
    double sum = 0.0;
    int count = 0;
    for (int i = 0; i < sensors && i < kMaxSensors; ++i)
        if (!std::isnan(temp_C[static_cast<std::size_t>(i)]))
            sum += temp_C[static_cast<std::size_t>(i)], ++count;
    return count ? sum / count : std::nan("");
}

Status siteData(const Dataset& log, const std::string& name, const SiteFitOptions& o,
                SiteData* out) {
    *out = SiteData{};
    auto bad = [&name](const std::string& what) {
        return Status::error(StatusCode::BadInput, name + ": " + what);
    };
    // Two-pass logs are paired by step, as calibrationData() does.
    Dataset paired_copy;
    const Dataset* paired = &log;
    if (log.has_step && std::none_of(log.samples.begin(), log.samples.end(),
                                     [&log](const Sample& s) { return log.allMeasured(s); })) {
        paired_copy = pairTwoPass(log);
        paired = &paired_copy;
    }
    AttitudeSource source = o.attitude;
    if (source == AttitudeSource::Auto)
        source = log.has_attitude ? AttitudeSource::Columns : AttitudeSource::None;
    if (o.site_gradient && source == AttitudeSource::None)
        return bad(renderEnglish(makeMessage(MessageCode::SiteNeedsAttitude)));
    if (source == AttitudeSource::Columns && !log.has_attitude)
        return bad("--attitude columns: the log has no qw,qx,qy,qz columns");
    const ProcedurePlan plan = turntablePlan();
    if (source == AttitudeSource::Plan && !log.has_step)
        return bad("--attitude plan: the log has no step column to look the plan's attitude up");
    const bool want_temp = o.temperature != TemperatureModel::None;
    if (want_temp && !log.has_temp && !log.has_sensor_temp)
        return bad("--temperature needs temperatures: the log has no temp_C or temp1_C..temp" +
                   std::to_string(log.geometry.sensorCount()) + "_C column");
    const bool use_attitude = o.site_gradient && source != AttitudeSource::None;
    out->attitude_used = use_attitude ? source : AttitudeSource::None;

    CalibrationData& d = out->base;
    d.geometry = log.geometry;
    bool all_f = paired->has_f_ref;
    bool all_lines = paired == &log;  // a paired sample has no one line (outlier messages)
    for (std::size_t row = 0; row < paired->samples.size(); ++row) {
        const Sample& s = paired->samples[row];
        if (!paired->allMeasured(s)) continue;
        const std::string where =
            "sample " + std::to_string(row + 1) + " (t = " + std::to_string(s.t_s) + " s)";
        if (use_attitude) {
            if (source == AttitudeSource::Columns) {
                if (!s.hasAttitude())
                    return bad(where + " has no attitude (empty qw,qx,qy,qz cells)");
                out->R_array_to_lab.push_back(rotationFromQuaternion(s.q));
            } else {
                const int steps = static_cast<int>(plan.steps.size());
                if (s.step < 0 || s.step >= steps)
                    return bad(where + " has step " + std::to_string(s.step) +
                               ", not one of the guided plan's steps 0.." +
                               std::to_string(steps - 1));
                out->R_array_to_lab.push_back(
                    stepAttitude(plan.steps[static_cast<std::size_t>(s.step)]).toRotationMatrix());
            }
        }
        if (want_temp) {
            std::array<double, kMaxSensors> t{};
            for (int i = 0; i < kMaxSensors; ++i) {
                t[static_cast<std::size_t>(i)] = s.temperature(i);
                if (i < log.geometry.sensorCount() && std::isnan(t[static_cast<std::size_t>(i)]))
                    return bad(where + " has no temperature for sensor " + std::to_string(i + 1));
            }
            out->temp_C.push_back(t);
        }
        d.measured_nT.push_back(s.b_nT);
        d.line.push_back(s.line);
        all_lines = all_lines && s.line > 0;
        d.f_ref_nT.push_back(s.f_ref_nT);
        all_f = all_f && std::isfinite(s.f_ref_nT) && s.f_ref_nT > 0.0;
    }
    if (!all_f) d.f_ref_nT.clear();
    if (!all_lines) d.line.clear();
    if (d.measured_nT.empty()) return bad("no sample with every sensor measured");
    return Status::success();
}

}  // namespace tensorcal
