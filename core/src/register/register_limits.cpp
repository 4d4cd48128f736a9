// SPDX-License-Identifier: GPL-3.0-or-later
// Limits files, the change between two calibrations in sd units, and the pass/fail checks.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "tensorcal/register.h"

namespace tensorcal {
namespace {

using json = nlohmann::json;

struct BadLimits {
    std::string what;
};

double positive(const json& v, const std::string& where) {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0)
        throw BadLimits{where + " must be a number >= 0"};
    return v.get<double>();
}

RegisterLimitSet limitSet(const json& j, const std::string& where) {
    RegisterLimitSet s;
    if (!j.is_object()) throw BadLimits{where + " must be an object"};
    for (const auto& [key, v] : j.items()) {
        const std::string at = where + "." + key;
        if (key == "scale_ppm")
            s.scale_ppm = positive(v, at);
        else if (key == "nonorthogonality_deg")
            s.nonorthogonality_deg = positive(v, at);
        else if (key == "misalignment_deg")
            s.misalignment_deg = positive(v, at);
        else if (key == "offset_nT")
            s.offset_nT = positive(v, at);
        else if (key == "z")
            s.z = positive(v, at);
        else if (key == "parameters") {
            if (!v.is_object()) throw BadLimits{at + " must be an object of name: limit"};
            for (const auto& [name, limit] : v.items())
                s.parameters.emplace_back(name, positive(limit, at + "." + name));
        } else
            throw BadLimits{"unknown key " + at +
                            " (scale_ppm, nonorthogonality_deg, "
                            "misalignment_deg, offset_nT, z, parameters)"};
    }
    return s;
}

// The physical error family of a parameter name ("scale3[0]" -> "scale"), else empty.
std::string family(const std::string& name) {
    for (const char* f : {"scale", "nonorthogonality_deg", "misalignment_deg", "offset_nT"})
        if (name.rfind(f, 0) == 0 && name.size() > std::strlen(f) &&
            std::isdigit(static_cast<unsigned char>(name[std::strlen(f)])))
            return f;
    return {};
}

// The limit of a physical parameter and its value in the limit's unit (scale: ppm).
std::optional<LimitCheck> physicalCheck(const std::string& name, double value, bool absolute,
                                        const RegisterLimitSet& s) {
    const std::string f = family(name);
    std::optional<double> limit;
    double v = std::abs(value);
    if (f == "scale") {
        limit = s.scale_ppm;
        v = std::abs(absolute ? value - 1.0 : value) * 1e6;
    } else if (f == "nonorthogonality_deg")
        limit = s.nonorthogonality_deg;
    else if (f == "misalignment_deg")
        limit = s.misalignment_deg;
    else if (f == "offset_nT")
        limit = s.offset_nT;
    if (!limit) return std::nullopt;
    return LimitCheck{f == "scale" ? "scale_ppm" + name.substr(5) : name, v, *limit, v <= *limit};
}

std::optional<double> namedLimit(const RegisterLimitSet& s, const std::string& name) {
    for (const auto& [n, limit] : s.parameters)
        if (n == name) return limit;
    return std::nullopt;
}

double sortKey(const ParameterChange& c) {
    return std::isnan(c.z) ? -1.0 : std::abs(c.z);
}

}  // namespace

bool RegisterLimitSet::empty() const {
    return !scale_ppm && !nonorthogonality_deg && !misalignment_deg && !offset_nT && !z &&
           parameters.empty();
}

RegisterLimitsResult parseRegisterLimits(std::string_view text, const std::string& name) {
    RegisterLimitsResult r;
    r.text = std::string(text);
    const json j = json::parse(text, nullptr, false);
    try {
        if (j.is_discarded()) throw BadLimits{"not JSON"};
        if (!j.is_object()) throw BadLimits{"must be a JSON object"};
        for (const auto& [key, v] : j.items()) {
            if (key == "format") {
                if (v != "tensorcal-limits") throw BadLimits{"format must be tensorcal-limits"};
            } else if (key == "version") {
                if (!v.is_number_integer() || v.get<int>() != 1)
                    throw BadLimits{"version must be 1"};
            } else if (key == "absolute")
                r.limits.absolute = limitSet(v, "absolute");
            else if (key == "change")
                r.limits.change = limitSet(v, "change");
            else
                throw BadLimits{"unknown key " + key + " (format, version, absolute, change)"};
        }
        if (r.limits.empty()) throw BadLimits{"no limit in absolute or change"};
    } catch (const BadLimits& e) {
        r.status = Status::error(
            StatusCode::BadInput,
            makeMessage(MessageCode::RegBadLimits,
                        {MessageArg::str("file", name), MessageArg::str("reason", e.what)}));
        r.limits = {};
    }
    return r;
}

std::vector<LimitCheck> checkLimits(const RegisterEntry& entry, const RegisterLimitSet& limits) {
    std::vector<LimitCheck> out;
    for (const RegisterParameter& p : entry.parameters) {
        if (p.kind == "physical") {
            if (auto c = physicalCheck(p.name, p.value, true, limits)) out.push_back(*c);
        }
        if (auto limit = namedLimit(limits, p.name))
            out.push_back({p.name, std::abs(p.value), *limit, std::abs(p.value) <= *limit});
    }
    return out;
}

RegisterDiff diffEntries(const RegisterEntry& before, const RegisterEntry& after,
                         const RegisterLimitSet* limits) {
    RegisterDiff d;
    d.before = before;
    d.after = after;
    std::map<std::string, const RegisterParameter*> old;
    for (const RegisterParameter& p : before.parameters) old[p.name] = &p;
    double max_z = 0.0;
    for (const RegisterParameter& p : after.parameters) {
        const auto it = old.find(p.name);
        if (it == old.end()) continue;
        const RegisterParameter& q = *it->second;
        const double change = p.value - q.value;
        if (p.kind == "physical") {
            if (limits)
                if (auto c = physicalCheck(p.name, change, false, *limits)) d.checks.push_back(*c);
            continue;
        }
        const double sd = std::hypot(q.sd, p.sd);
        ParameterChange c{p.name, p.kind, q.value, p.value, change, change / sd, {}};
        if (change == 0.0 && !std::isfinite(c.z)) continue;  // e.g. a reference sensor
        if (!std::isfinite(c.z)) c.z = NAN;
        if (limits) {
            if (auto limit = namedLimit(*limits, p.name))
                c.check = LimitCheck{p.name, std::abs(change), *limit, std::abs(change) <= *limit};
            if (c.check) d.checks.push_back(*c.check);
        }
        if (std::isfinite(c.z)) max_z = std::max(max_z, std::abs(c.z));
        d.changes.push_back(std::move(c));
    }
    std::stable_sort(
        d.changes.begin(), d.changes.end(),
        [](const ParameterChange& a, const ParameterChange& b) { return sortKey(a) > sortKey(b); });
    if (limits && limits->z) d.checks.push_back({"z", max_z, *limits->z, max_z <= *limits->z});
    return d;
}

bool RegisterDiff::pass() const {
    return std::all_of(checks.begin(), checks.end(), [](const LimitCheck& c) { return c.pass; });
}

}  // namespace tensorcal
