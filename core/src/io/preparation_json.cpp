// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/preparation_json.h"

#include <cmath>
#include <stdexcept>

namespace tensorcal::detail {
namespace {

using json = nlohmann::ordered_json;

struct Bad : std::runtime_error {
    using std::runtime_error::runtime_error;
};

json rangeJson(const TimeRange& r) {
    return {{"t0_s", r.t0_s}, {"t1_s", r.t1_s}};
}

double seconds(const json& j, const std::string& path) {
    if (!j.is_number() || !std::isfinite(j.get<double>())) throw Bad(path + " must be a number");
    return j.get<double>();
}

std::int64_t count(const json& j, const std::string& path) {
    if (!j.is_number_integer() || j.get<long long>() < 0) throw Bad(path + " must be a count");
    return j.get<long long>();
}

TimeRange range(const json& j, const std::string& path) {
    if (!j.is_object() || !j.contains("t0_s") || !j.contains("t1_s"))
        throw Bad(path + " must be an object with t0_s and t1_s");
    TimeRange r{seconds(j["t0_s"], path + ".t0_s"), seconds(j["t1_s"], path + ".t1_s")};
    if (r.t0_s > r.t1_s) throw Bad(path + ": t0_s is after t1_s");
    return r;
}

}  // namespace

json preparationJson(const PreparationSummary& s) {
    json excluded = json::array();
    for (const ExcludedRange& e : s.exclusions) {
        json o = rangeJson(e.range);
        o["reason"] = toString(e.reason);
        o["samples"] = e.samples;
        excluded.push_back(o);
    }
    return {{"samples_total", s.samples_total},
            {"samples_kept", s.samples_kept},
            {"window", s.window ? rangeJson(*s.window) : json(nullptr)},
            {"window_removed", s.window_removed},
            {"excluded", excluded},
            {"moving_threshold_nT",
             s.moving_threshold_nT ? json(*s.moving_threshold_nT) : json(nullptr)},
            {"skipped_rows", s.skipped_rows},
            {"skipped_lines", s.skipped_lines}};
}

bool preparationFromJson(const json& j, PreparationSummary* out, std::string* why) {
    try {
        if (!j.is_object()) throw Bad("preparation must be an object or null");
        PreparationSummary s;
        auto opt_count = [&](const char* key) -> std::int64_t {
            return j.contains(key) ? count(j[key], std::string("preparation.") + key) : 0;
        };
        s.samples_total = opt_count("samples_total");
        s.samples_kept = opt_count("samples_kept");
        s.window_removed = opt_count("window_removed");
        s.skipped_rows = opt_count("skipped_rows");
        if (j.contains("window") && !j["window"].is_null())
            s.window = range(j["window"], "preparation.window");
        if (j.contains("moving_threshold_nT") && !j["moving_threshold_nT"].is_null())
            s.moving_threshold_nT =
                seconds(j["moving_threshold_nT"], "preparation.moving_threshold_nT");
        if (j.contains("excluded")) {
            const json& x = j["excluded"];
            if (!x.is_array()) throw Bad("preparation.excluded must be an array");
            for (std::size_t i = 0; i < x.size(); ++i) {
                const std::string path =
                    std::string("preparation.excluded[") + std::to_string(i) + "]";
                ExcludedRange e;
                e.range = range(x[i], path);
                const std::string reason = x[i].contains("reason") && x[i]["reason"].is_string()
                                               ? x[i]["reason"].get<std::string>()
                                               : std::string();
                if (!parseExclusionReason(reason, &e.reason))
                    throw Bad(path + ".reason must be operator, moving or outlier");
                if (x[i].contains("samples")) e.samples = count(x[i]["samples"], path + ".samples");
                s.exclusions.push_back(e);
            }
        }
        if (j.contains("skipped_lines")) {
            const json& l = j["skipped_lines"];
            if (!l.is_array()) throw Bad("preparation.skipped_lines must be an array");
            for (std::size_t i = 0; i < l.size() && i < kListedSkippedRows; ++i)
                s.skipped_lines.push_back(count(
                    l[i], std::string("preparation.skipped_lines[") + std::to_string(i) + "]"));
        }
        *out = s;
        return true;
    } catch (const Bad& e) {
        if (why) *why = e.what();
        return false;
    }
}

}  // namespace tensorcal::detail
