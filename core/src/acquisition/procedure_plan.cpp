// SPDX-License-Identifier: GPL-3.0-or-later
// The turntable plan, its instructions, and the real-time simulation of an operator.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tensorcal/procedure.h"

namespace tensorcal {
namespace {
constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d symmetricTraceless(const Eigen::Matrix3d& g) {
    Eigen::Matrix3d s = 0.5 * (g + g.transpose());
    s -= (s.trace() / 3.0) * Eigen::Matrix3d::Identity();
    return s;
}
}  // namespace

bool PlanOptions::isValid(std::string* why) const {
    auto fail = [&](const char* m) {
        if (why) *why = m;
        return false;
    };
    if (tilts_x_deg.empty() && tilts_y_deg.empty()) return fail("no tilt given");
    if (!(heading_step_deg > 0.0 && heading_step_deg <= 360.0))
        return fail("heading_step_deg must be in (0, 360]");
    if (!(hold_s > 0.0) || !(move_s >= 0.0)) return fail("hold_s must be > 0, move_s >= 0");
    if (!(tolerance_deg > 0.0 && tolerance_deg <= 45.0))
        return fail("tolerance_deg must be in (0, 45]");
    for (double t : tilts_x_deg)
        if (!(std::abs(t) <= 180.0)) return fail("tilts must be within +-180 deg");
    for (double t : tilts_y_deg)
        if (!(std::abs(t) <= 180.0)) return fail("tilts must be within +-180 deg");
    return true;
}

ProcedurePlan turntablePlan(const PlanOptions& o) {
    ProcedurePlan plan;
    plan.hold_s = o.hold_s;
    plan.move_s = o.move_s;
    plan.two_pass = o.two_pass;
    plan.tolerance_deg = o.tolerance_deg;
    const int heads = std::max(1, static_cast<int>(std::lround(360.0 / o.heading_step_deg)));
    auto add = [&](int axis, const std::vector<double>& tilts) {
        for (double tilt : tilts)
            for (int k = 0; k < heads; ++k)
                plan.steps.push_back({axis, tilt, k * o.heading_step_deg});
    };
    add(0, o.tilts_x_deg);
    add(1, o.tilts_y_deg);
    return plan;
}

Eigen::Quaterniond stepAttitude(const TurntableStep& s) {
    const Eigen::Vector3d tilt_axis = Eigen::Vector3d::Unit(s.tilt_axis == 1 ? 1 : 0);
    return Eigen::Quaterniond(Eigen::AngleAxisd(s.tilt_deg * kDeg, tilt_axis)) *
           Eigen::Quaterniond(Eigen::AngleAxisd(s.heading_deg * kDeg, Eigen::Vector3d::UnitZ()));
}

StepDescription describeStep(const ProcedurePlan& plan, int index) {
    StepDescription d;
    const int n = static_cast<int>(plan.steps.size());
    d.hold_s = plan.hold_s;
    if (n == 0) return d;
    index = std::clamp(index, 0, plan.totalSteps() - 1);
    const int k = index % n;
    d.number = k + 1;
    d.of = n;
    if (plan.two_pass) d.pass = index < n ? 'A' : 'B';
    d.step = plan.steps[static_cast<std::size_t>(k)];
    const TurntableStep* before = k > 0 ? &plan.steps[static_cast<std::size_t>(k - 1)] : nullptr;
    d.new_tilt =
        !before || before->tilt_deg != d.step.tilt_deg || before->tilt_axis != d.step.tilt_axis;
    return d;
}

Message stepMessage(const ProcedurePlan& plan, int index) {
    const StepDescription d = describeStep(plan, index);
    if (d.of == 0) return makeMessage(MessageCode::GuideNoSteps);
    // Angles and the hold as %g: "turn the table to 22.5°, hold 3 s."
    std::vector<MessageArg> action = {MessageArg::num("heading", d.step.heading_deg, "deg", 6),
                                      MessageArg::num("hold", d.hold_s, "s", 6)};
    if (d.new_tilt) {
        action.push_back(MessageArg::num("tilt", d.step.tilt_deg, "deg", 6));
        action.push_back(MessageArg::str("axis", d.step.tilt_axis == 1 ? "y" : "x"));
    }
    const MessageCode header = d.pass == 'A'   ? MessageCode::GuidePassAStep
                               : d.pass == 'B' ? MessageCode::GuidePassBStep
                                               : MessageCode::GuideStep;
    return makeMessage(
        header, {MessageArg::count("number", d.number), MessageArg::count("of", d.of),
                 MessageArg::nested("action", {makeMessage(d.new_tilt ? MessageCode::GuideTiltTurn
                                                                      : MessageCode::GuideTurn,
                                                           std::move(action))})});
}

std::string stepInstruction(const ProcedurePlan& plan, int index) {
    return renderEnglish(stepMessage(plan, index));
}

ProcedureSimulator::ProcedureSimulator(const SimulationOptions& simulation, ProcedurePlan plan)
    : sim_(simulation), plan_(std::move(plan)), rng_(simulation.seed) {
    if (plan_.steps.empty()) plan_.steps.push_back({});
    // The simulator owns the error model: take its truth for these options.
    SimulationOptions one = simulation;
    one.schedule = AttitudeSchedule::ZOnly;
    one.orientations = 1;
    one.samples_per_orientation = 1;
    one.two_pass = false;
    truth_ = simulate(one).truth;
    for (const SensorCorrection& c : truth_.sensors) inverse_P_.push_back(c.P.inverse());
    earth_nT_ = earthField_nT(sim_.F_nT, sim_.inclination_deg, sim_.declination_deg);
    sim_.gradient_nT_m = symmetricTraceless(sim_.gradient_nT_m);
}

double ProcedureSimulator::duration_s() const {
    const double period = plan_.hold_s + plan_.move_s;
    return plan_.totalSteps() * period - plan_.move_s;
}

Eigen::Quaterniond ProcedureSimulator::attitudeAt(double t_s, int* step) const {
    const int n = static_cast<int>(plan_.steps.size());
    const int total = plan_.totalSteps();
    const double period = plan_.hold_s + plan_.move_s;
    const int k =
        std::clamp(static_cast<int>(std::floor(std::max(0.0, t_s) / period)), 0, total - 1);
    const double local = t_s - k * period;
    const Eigen::Quaterniond a = stepAttitude(plan_.steps[static_cast<std::size_t>(k % n)]);
    if (local < plan_.hold_s || k == total - 1 || plan_.move_s <= 0.0) {
        if (step) *step = k;
        return a;
    }
    if (step) *step = -1;
    const double f = std::clamp((local - plan_.hold_s) / plan_.move_s, 0.0, 1.0);
    const double smooth = f * f * (3.0 - 2.0 * f);  // the table accelerates and brakes
    const Eigen::Quaterniond b = stepAttitude(plan_.steps[static_cast<std::size_t>((k + 1) % n)]);
    return a.slerp(smooth, b);
}

Sample ProcedureSimulator::sampleAt(double t_s) {
    int step = -1;
    const Eigen::Matrix3d R = attitudeAt(t_s, &step).toRotationMatrix();  // array -> world
    const int n = static_cast<int>(plan_.steps.size());
    const double period = plan_.hold_s + plan_.move_s;
    const int k = std::clamp(static_cast<int>(std::floor(std::max(0.0, t_s) / period)), 0,
                             plan_.totalSteps() - 1);
    const int pass = plan_.two_pass && k >= n ? 1 : 0;
    Sample s;
    s.t_s = t_s;
    s.step = step >= 0 ? step % n : -1;
    s.pass = plan_.two_pass ? (pass == 0 ? 'A' : 'B') : 0;
    for (auto& v : s.b_nT) v.setConstant(kNotMeasured);
    const int sensors = std::min(sim_.geometry.sensorCount(), kMaxSensors);
    for (int i = 0; i < sensors && i < static_cast<int>(inverse_P_.size()); ++i) {
        const bool in_pass = !plan_.two_pass || ((i % 2 == 0) == (pass == 0));
        const Eigen::Vector3d x_world = R * sim_.geometry.positions_m[static_cast<std::size_t>(i)];
        Eigen::Vector3d b_world = earth_nT_ + sim_.gradient_nT_m * x_world;
        if (sim_.target) b_world += dipoleField_nT(*sim_.target, x_world);
        const Eigen::Vector3d truth = R.transpose() * b_world;
        Eigen::Vector3d m = inverse_P_[static_cast<std::size_t>(i)] *
                            (truth - truth_.sensors[static_cast<std::size_t>(i)].Q_nT);
        if (sim_.noise_nT > 0.0)
            for (int c = 0; c < 3; ++c) m(c) += sim_.noise_nT * noise_(rng_);
        if (std::isfinite(temp_C_) && i < static_cast<int>(sim_.temp_drift_nT_per_C.size()))
            m += sim_.temp_drift_nT_per_C[static_cast<std::size_t>(i)] * (temp_C_ - temp_ref_C_);
        if (in_pass) s.b_nT[static_cast<std::size_t>(i)] = m;
    }
    if (std::isfinite(temp_C_)) s.temp_C = temp_C_;
    if (sim_.log_f_ref) {
        Eigen::Vector3d c = earth_nT_;
        if (sim_.target) c += dipoleField_nT(*sim_.target, R * sim_.geometry.centre_m());
        s.f_ref_nT = c.norm();
    }
    return s;
}

void ProcedureSimulator::setTemperature(double temp_C, double ref_C) {
    temp_C_ = temp_C;
    temp_ref_C_ = ref_C;
}

}  // namespace tensorcal
