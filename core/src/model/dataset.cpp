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
    }
    Dataset out;
    out.metadata = log.metadata;
    out.geometry = log.geometry;
    out.has_step = true;
    out.has_f_ref = log.has_f_ref;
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
