// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/dataset.h"

#include <map>

namespace tensorcal {

const std::string* Dataset::meta(const std::string& key) const {
    for (const auto& kv : metadata)
        if (kv.first == key) return &kv.second;
    return nullptr;
}

void Dataset::setMeta(const std::string& key, const std::string& value) {
    for (auto& kv : metadata)
        if (kv.first == key) {
            kv.second = value;
            return;
        }
    metadata.emplace_back(key, value);
}

void Dataset::append(std::span<const Sample> rows) {
    samples.insert(samples.end(), rows.begin(), rows.end());
    padExtraColumns();
}

void Dataset::padExtraColumns() {
    if (extra_values.size() < extra_names.size()) extra_values.resize(extra_names.size());
    for (auto& column : extra_values)
        if (column.size() < samples.size()) column.resize(samples.size());
}

int Dataset::segmentIndex(const std::string& name) {
    for (std::size_t i = 0; i < segment_names.size(); ++i)
        if (segment_names[i] == name) return static_cast<int>(i);
    segment_names.push_back(name);
    return static_cast<int>(segment_names.size() - 1);
}

bool Dataset::allMeasured(const Sample& s) const {
    for (int i = 0; i < geometry.sensorCount(); ++i)
        if (!s.measured(i)) return false;
    return true;
}

Dataset pairTwoPass(const Dataset& log, int* unpaired_steps) {
    struct Acc {
        Readings sum{};
        int count[kMaxSensors] = {0, 0, 0, 0};
        double t_s = 0.0, f_sum = 0.0;
        int f_count = 0;
        std::array<double, 4> q = {kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
        double temp_sum = 0.0, sensor_temp_sum[kMaxSensors] = {0, 0, 0, 0};
        int temp_count = 0, sensor_temp_count[kMaxSensors] = {0, 0, 0, 0};
        bool seen = false;
    };
    std::map<int, Acc> steps;
    for (const Sample& s : log.samples) {
        if (s.step < 0) continue;
        Acc& a = steps[s.step];
        if (!a.seen) {
            for (auto& v : a.sum) v.setZero();
            a.t_s = s.t_s;
            a.seen = true;
        }
        for (int i = 0; i < log.geometry.sensorCount(); ++i)
            if (s.measured(i)) {
                a.sum[i] += s.b_nT[i];
                ++a.count[i];
            }
        if (!std::isnan(s.f_ref_nT)) {
            a.f_sum += s.f_ref_nT;
            ++a.f_count;
        }
        if (std::isnan(a.q[0]) && s.hasAttitude()) a.q = s.q;  // one attitude per step
        if (!std::isnan(s.temp_C)) {
            a.temp_sum += s.temp_C;
            ++a.temp_count;
        }
        for (int i = 0; i < kMaxSensors; ++i)
            if (!std::isnan(s.sensor_temp_C[static_cast<std::size_t>(i)])) {
                a.sensor_temp_sum[i] += s.sensor_temp_C[static_cast<std::size_t>(i)];
                ++a.sensor_temp_count[i];
            }
    }
    Dataset out;
    out.metadata = log.metadata;
    out.geometry = log.geometry;
    out.has_step = true;
    out.has_f_ref = log.has_f_ref;
    out.has_attitude = log.has_attitude;
    out.has_temp = log.has_temp;
    out.has_sensor_temp = log.has_sensor_temp;
    int unpaired = 0;
    for (const auto& [step, a] : steps) {
        Sample s;
        s.t_s = a.t_s;
        s.step = step;
        bool complete = true;
        for (int i = 0; i < log.geometry.sensorCount(); ++i) {
            if (a.count[i] == 0) {
                complete = false;
                break;
            }
            s.b_nT[i] = a.sum[i] / a.count[i];
        }
        if (!complete) {
            ++unpaired;
            continue;
        }
        for (int i = log.geometry.sensorCount(); i < kMaxSensors; ++i)
            s.b_nT[i].setConstant(kNotMeasured);
        if (a.f_count > 0) s.f_ref_nT = a.f_sum / a.f_count;
        s.q = a.q;
        if (a.temp_count > 0) s.temp_C = a.temp_sum / a.temp_count;
        for (int i = 0; i < kMaxSensors; ++i)
            if (a.sensor_temp_count[i] > 0)
                s.sensor_temp_C[static_cast<std::size_t>(i)] =
                    a.sensor_temp_sum[i] / a.sensor_temp_count[i];
        out.samples.push_back(s);
    }
    if (unpaired_steps) *unpaired_steps = unpaired;
    return out;
}

std::vector<Readings> completeReadings(const Dataset& log) {
    std::vector<Readings> out;
    out.reserve(log.samples.size());
    bool partial = false;
    for (const Sample& s : log.samples)
        if (log.allMeasured(s))
            out.push_back(s.b_nT);
        else
            partial = true;
    if (partial && log.has_step && out.empty()) {
        const Dataset paired = pairTwoPass(log);
        for (const Sample& s : paired.samples) out.push_back(s.b_nT);
    }
    return out;
}

}  // namespace tensorcal
