// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim_scenario.h"

#include <charconv>
#include <cmath>
#include <random>
#include <vector>

#include "tensorcal/log_io.h"
#include "tensorcal/procedure.h"
#include "tensorcal/simulation.h"

namespace tensorcal::sim {
namespace {
bool parseNumbers(const std::string& text, std::vector<double>* out) {
    out->clear();
    const char* p = text.data();
    const char* end = p + text.size();
    while (p < end) {
        double v = 0.0;
        auto r = std::from_chars(p, end, v);
        if (r.ec != std::errc() || !std::isfinite(v)) return false;
        out->push_back(v);
        p = r.ptr;
        if (p < end) {
            if (*p != ',') return false;
            ++p;
        }
    }
    return !out->empty();
}

Status bad(const std::string& msg) {
    return Status::error(StatusCode::BadInput, msg);
}

// A symmetric traceless shape with unit Frobenius norm, so `--gradient g` gives C_T = g nT/m.
Eigen::Matrix3d presetGradient(double g_nT_m) {
    Eigen::Matrix3d s;
    s << 1.0, 0.5, 0.3, 0.5, -0.4, 0.2, 0.3, 0.2, -0.6;
    return g_nT_m * s / s.norm();
}
// The guided procedure's plan (procedure.h) followed by a simulated operator in real time:
// hold each position, then move smoothly to the next, sampled at the stream's rate.
// Half a second more at the last position, so its hold is complete when the stream ends.
constexpr double kTail_s = 0.5;

Status guidedTurntable(const ScenarioConfig& c, const SimulationOptions& o, ScenarioData* out) {
    PlanOptions po;
    po.hold_s = c.dwell_s > 0.0 ? c.dwell_s : 2.0;
    po.move_s = c.move_s;
    po.two_pass = c.two_pass;
    std::string why;
    if (!po.isValid(&why)) return bad("turntable plan: " + why);
    ProcedureSimulator operatorSim(o, turntablePlan(po));
    // Counted in double first: a --move of 1e300 s is no size_t (the cast gave 0 samples).
    const double samples = std::floor((operatorSim.duration_s() + kTail_s) * c.rate_Hz);
    if (!(samples <= 50'000'000.0))
        return bad("the turntable stream would be too long: lower --rate, --dwell or --move");
    const auto n = static_cast<std::size_t>(samples);
    Dataset& log = out->log;
    log.geometry = operatorSim.geometry();
    log.setMeta("tensorcal-log", "v1");
    log.setMeta("layout", toString(log.geometry.layout));
    log.setMeta("instrument", "tensorcal-sim");
    log.setMeta("scenario", "turntable");
    log.has_step = true;
    log.has_pass = c.two_pass;
    log.has_f_ref = o.log_f_ref;
    log.samples.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / c.rate_Hz;
        Sample s = operatorSim.sampleAt(t);
        s.t_s = t;
        if (c.attitude) {
            const Eigen::Quaterniond q = operatorSim.attitudeAt(t);
            s.q = {q.w(), q.x(), q.y(), q.z()};
        }
        log.samples.push_back(s);
    }
    out->truth = operatorSim.truth();
    return Status::success();
}
}  // namespace

ScenarioData buildScenario(const ScenarioConfig& c) {
    ScenarioData out;
    if (!c.replay_path.empty()) {
        LogReadResult r = readLog(c.replay_path);
        if (!r.status.ok()) {
            out.status = r.status;
            return out;
        }
        if (r.log.samples.empty()) {
            out.status = bad(c.replay_path + ": the log has no samples to replay");
            return out;
        }
        out.log = std::move(r.log);
        return out;
    }
    if (!(c.rate_Hz > 0.0 && c.rate_Hz <= 1000.0)) {
        out.status = bad("--rate must be in (0, 1000] Hz");
        return out;
    }
    if (!(c.noise_nT >= 0.0 && c.noise_nT < 1e5) || !(c.dwell_s >= 0.0 && c.dwell_s < 3600.0) ||
        c.orientations < 0 || c.orientations > 100000) {
        out.status = bad("--noise, --dwell and --orientations must be >= 0 and reasonable");
        return out;
    }
    SimulationOptions o = paperScenario();
    std::string errors = c.errors;
    if (c.scenario == "paper") {
        if (errors.empty()) errors = "paper";
    } else if (c.scenario == "random") {
        o.schedule = AttitudeSchedule::Random;
        if (errors.empty()) errors = "random";
    } else if (c.scenario == "turntable") {
        if (errors.empty()) errors = "paper";
    } else {
        out.status =
            bad("--scenario must be paper, random or turntable (got '" + c.scenario + "')");
        return out;
    }
    o.truth.clear();
    o.errors.clear();
    if (errors == "paper") {
        o.truth = paperTable1Correction().sensors;
    } else if (errors == "random") {
        o.errors = randomErrors(4, RandomErrorRanges{}, c.seed);
    } else if (errors != "none") {
        out.status = bad("--errors must be paper, random or none (got '" + errors + "')");
        return out;
    }
    if (c.orientations > 0) o.orientations = c.orientations;
    o.seed = c.seed;
    o.noise_nT = c.noise_nT;
    o.sample_rate_Hz = c.rate_Hz;
    o.samples_per_orientation = std::max(1, static_cast<int>(std::lround(c.dwell_s * c.rate_Hz)));
    o.log_f_ref = c.f_ref;

    std::vector<double> v;
    if (!c.gradient.empty()) {
        if (!parseNumbers(c.gradient, &v) || (v.size() != 1 && v.size() != 5)) {
            out.status =
                bad("--gradient takes one magnitude in nT/m or five numbers "
                    "gxx,gxy,gxz,gyy,gyz (got '" +
                    c.gradient + "')");
            return out;
        }
        if (v.size() == 1) {
            o.gradient_nT_m = presetGradient(v[0]);
        } else {
            o.gradient_nT_m << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], -v[0] - v[3];
        }
    }
    if (!c.target.empty()) {
        if (c.target == "paper") {
            o.target = paperTable2Target();
        } else if (parseNumbers(c.target, &v) && v.size() == 6) {
            o.target = DipoleTarget{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
        } else {
            out.status = bad("--target takes 'paper' or x,y,z,mx,my,mz in m and A m^2 (got '" +
                             c.target + "')");
            return out;
        }
    }
    o.log_attitude = c.attitude;
    if (!c.temp_ramp.empty()) {
        if (!parseNumbers(c.temp_ramp, &v) || v.size() != 2 || c.scenario == "turntable") {
            out.status =
                bad("--temp-ramp takes START,END in degC (paper and random scenarios), got '" +
                    c.temp_ramp + "'");
            return out;
        }
        o.temp_start_C = v[0];
        o.temp_end_C = v[1];
        if (!c.temp_drift.empty()) {
            if (!parseNumbers(c.temp_drift, &v) || v.size() > 2 || v[0] < 0.0 || v.back() < v[0]) {
                out.status =
                    bad("--temp-drift takes K or LO,HI in nT/degC, got '" + c.temp_drift + "'");
                return out;
            }
            // Each offset component of sensors 3 and 4 (the paper model's calibrated ones):
            // a magnitude in [lo, hi] with a random sign, from the seed.
            std::mt19937_64 rng(c.seed ^ 0x7e3b0dULL);
            std::uniform_real_distribution<double> u(v[0], v.back());
            o.temp_drift_nT_per_C.assign(4, Eigen::Vector3d::Zero());
            for (int i = 2; i < 4; ++i)
                for (int k = 0; k < 3; ++k) {
                    const double sign = rng() & 1 ? 1.0 : -1.0;  // drawn first: a fixed order
                    o.temp_drift_nT_per_C[i](k) = sign * u(rng);
                }
        }
    }
    if (c.scenario == "turntable") {
        out.status = guidedTurntable(c, o, &out);
        return out;
    }
    SimulationResult r = simulate(o);
    out.log = std::move(r.log);
    out.log.setMeta("scenario", c.scenario);
    out.truth = std::move(r.truth);
    return out;
}

}  // namespace tensorcal::sim
