// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/simulation.h"

#include <Eigen/LU>
#include <cmath>
#include <random>

namespace tensorcal {
namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kMu0Over4Pi_nT = 1e-7 * 1e9;  // mu0/4pi in T m/A, times 1e9 for nT

Eigen::Quaterniond axisRotation(int axis, double angle_rad) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::Unit(axis)));
}

// Array-to-world rotations for the schedule; the sensor frame is the array frame.
std::vector<Eigen::Quaterniond> schedule(const SimulationOptions& o, std::mt19937_64& rng) {
    std::vector<Eigen::Quaterniond> q;
    const int n = std::max(1, o.orientations);
    switch (o.schedule) {
        case AttitudeSchedule::PaperAxes: {
            const int per_axis = std::max(1, n / 3);
            for (int axis = 0; axis < 3; ++axis)
                for (int k = 0; k < per_axis; ++k)
                    q.push_back(axisRotation(axis, 2.0 * M_PI * k / per_axis));
            break;
        }
        case AttitudeSchedule::Random: {
            std::normal_distribution<double> g(0.0, 1.0);
            for (int k = 0; k < n; ++k) {
                Eigen::Quaterniond r(g(rng), g(rng), g(rng), g(rng));
                q.push_back(r.normalized());
            }
            break;
        }
        case AttitudeSchedule::Turntable: {
            // Vertical axis tilted about x (0, 30, 60, 90 deg) and about y (30, 60), the
            // horizontal axis turned in equal steps at each tilt.
            const double tilts[6][2] = {{0, 0}, {30, 0}, {60, 0}, {90, 0}, {0, 30}, {0, 60}};
            const int heads = std::max(1, n / 6);
            for (const auto& t : tilts)
                for (int k = 0; k < heads; ++k)
                    q.push_back(axisRotation(0, t[0] * kDeg) * axisRotation(1, t[1] * kDeg) *
                                axisRotation(2, 2.0 * M_PI * k / heads));
            break;
        }
        case AttitudeSchedule::ZOnly:
            for (int k = 0; k < n; ++k) q.push_back(axisRotation(2, 2.0 * M_PI * k / n));
            break;
    }
    return q;
}

Eigen::Matrix3d symmetricTraceless(const Eigen::Matrix3d& g) {
    Eigen::Matrix3d s = 0.5 * (g + g.transpose());
    s -= (s.trace() / 3.0) * Eigen::Matrix3d::Identity();
    return s;
}
}  // namespace

Eigen::Vector3d earthField_nT(double F_nT, double inclination_deg, double declination_deg) {
    const double I = inclination_deg * kDeg, D = declination_deg * kDeg;
    return {F_nT * std::cos(I) * std::sin(D), F_nT * std::cos(I) * std::cos(D),
            -F_nT * std::sin(I)};
}

Eigen::Vector3d dipoleField_nT(const DipoleTarget& t, const Eigen::Vector3d& at_m) {
    const Eigen::Vector3d r = at_m - t.position_m;
    const double d = r.norm();
    if (d == 0.0) return Eigen::Vector3d::Zero();
    const double d3 = d * d * d, d5 = d3 * d * d;
    return kMu0Over4Pi_nT * (3.0 * t.moment_Am2.dot(r) * r / d5 - t.moment_Am2 / d3);
}

std::vector<SensorErrors> randomErrors(int sensors, const RandomErrorRanges& r,
                                       std::uint64_t seed) {
    std::mt19937_64 rng(seed ^ 0x5eed5eedULL);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<SensorErrors> out(static_cast<std::size_t>(sensors));
    for (auto& e : out) {
        for (int k = 0; k < 3; ++k) e.scale(k) = 1.0 + r.scale * u(rng);
        for (int k = 0; k < 3; ++k) e.nonorthogonality_deg(k) = r.angle_deg * u(rng);
        for (int k = 0; k < 3; ++k) e.misalignment_deg(k) = r.angle_deg * u(rng);
        for (int k = 0; k < 3; ++k) e.offset_nT(k) = r.offset_nT * u(rng);
    }
    return out;
}

ArrayCorrection paperTable1Correction() {
    ArrayCorrection c = ArrayCorrection::identity(4);
    c.sensors[2].P << 1.005299, -0.001392, 0.001493, 0.001563, 1.005903, 0.000238, -0.001224,
        0.000889, 1.004697;
    c.sensors[2].Q_nT << 74.904786, -21.269311, -11.136718;
    c.sensors[3].P << 0.998299, -0.001096, 0.001940, 0.000447, 1.001201, -0.000635, -0.001309,
        0.000391, 0.998899;
    c.sensors[3].Q_nT << -28.992672, 113.791501, 79.066059;
    return c;
}

SimulationOptions paperScenario() {
    SimulationOptions o;
    o.geometry = crossGeometry(0.2);
    o.F_nT = 55000.0;
    o.inclination_deg = -5.0;
    o.declination_deg = 60.0;
    o.schedule = AttitudeSchedule::PaperAxes;
    o.orientations = 360;
    o.truth = paperTable1Correction().sensors;
    return o;
}

DipoleTarget paperTable2Target() {
    DipoleTarget t;
    t.position_m = {1.25, 1.285, -0.75};
    t.moment_Am2 = {0.0, 0.0, 2.0};
    return t;
}

ArrayCorrection relativeTruth(const ArrayCorrection& truth) {
    ArrayCorrection rel = ArrayCorrection::identity(4);
    const int refs[4] = {0, 1, 0, 1};
    for (int i = 2; i < 4; ++i) {
        const SensorCorrection& ref = truth.sensors[refs[i]];
        const Eigen::Matrix3d Pinv = ref.P.inverse();
        rel.sensors[i].P = Pinv * truth.sensors[i].P;
        rel.sensors[i].Q_nT = Pinv * (truth.sensors[i].Q_nT - ref.Q_nT);
    }
    return rel;
}

SimulationResult simulate(const SimulationOptions& o) {
    SimulationResult res;
    std::mt19937_64 rng(o.seed);
    const int ns = o.geometry.sensorCount();
    res.truth = ArrayCorrection::identity(ns);
    for (int i = 0; i < ns; ++i) {
        if (i < static_cast<int>(o.truth.size()))
            res.truth.sensors[i] = o.truth[i];
        else if (i < static_cast<int>(o.errors.size()))
            res.truth.sensors[i] = o.errors[i].correction();
    }
    std::vector<Eigen::Matrix3d> Minv(ns);  // B_m = P^-1 (B - Q)
    for (int i = 0; i < ns; ++i) Minv[i] = res.truth.sensors[i].P.inverse();

    const Eigen::Vector3d B0 = earthField_nT(o.F_nT, o.inclination_deg, o.declination_deg);
    const Eigen::Matrix3d G = symmetricTraceless(o.gradient_nT_m);
    const std::vector<Eigen::Quaterniond> att =
        o.attitudes.empty() ? schedule(o, rng) : o.attitudes;
    res.site_gradient_nT_m = G;
    // Attitude errors come from their own stream, so the noise is the same with and without.
    std::mt19937_64 att_rng(o.seed ^ 0xa77171deULL);
    const bool ramp = std::isfinite(o.temp_start_C) && std::isfinite(o.temp_end_C);
    const double temp_mean_C = ramp ? 0.5 * (o.temp_start_C + o.temp_end_C) : 0.0;
    if (ramp) {
        TemperatureTerms t;
        t.ref_C = temp_mean_C;
        t.span_C = std::fabs(o.temp_end_C - o.temp_start_C);
        t.estimated.assign(static_cast<std::size_t>(ns), false);
        t.Q_temp_nT_per_C.assign(static_cast<std::size_t>(ns), Eigen::Vector3d::Zero());
        t.Q_temp_sd_nT_per_C.assign(static_cast<std::size_t>(ns), Eigen::Vector3d::Zero());
        t.P_temp_per_C.assign(static_cast<std::size_t>(ns), Eigen::Matrix3d::Zero());
        t.P_temp_sd_per_C.assign(static_cast<std::size_t>(ns), Eigen::Matrix3d::Zero());
        for (int i = 0; i < ns && i < static_cast<int>(o.temp_drift_nT_per_C.size()); ++i) {
            const auto u = static_cast<std::size_t>(i);
            t.estimated[u] = true;
            t.Q_temp_nT_per_C[u] = -res.truth.sensors[u].P * o.temp_drift_nT_per_C[u];
        }
        res.temperature = t;
    }
    std::normal_distribution<double> noise(0.0, 1.0);

    Dataset& log = res.log;
    log.geometry = o.geometry;
    log.metadata = {{"tensorcal-log", "v1"}, {"layout", toString(o.geometry.layout)}};
    // A single sensor has no baseline: its log names none (0 would read back as invalid).
    if (o.geometry.layout == Layout::Cross)
        log.metadata.emplace_back("baseline_m", std::to_string(o.geometry.baseline_m));
    log.metadata.insert(log.metadata.end(), {{"instrument", "tensorcal simulator"},
                                             {"site", "simulation"},
                                             {"seed", std::to_string(o.seed)}});
    log.has_step = true;
    log.has_f_ref = o.log_f_ref;
    log.has_pass = o.two_pass;
    log.has_attitude = o.log_attitude;
    log.has_temp = ramp;
    const std::size_t total =
        att.size() *
        static_cast<std::size_t>((o.two_pass ? 2 : 1) * std::max(1, o.samples_per_orientation));
    const int passes = o.two_pass ? 2 : 1;
    const int dwell = std::max(1, o.samples_per_orientation);
    std::size_t index = 0;
    for (int pass = 0; pass < passes; ++pass) {
        for (std::size_t k = 0; k < att.size(); ++k) {
            Eigen::Quaterniond actual = att[k];
            if (o.attitude_error_deg > 0.0) {
                const double sigma = o.attitude_error_deg * kDeg / std::sqrt(3.0);
                const Eigen::Vector3d w(sigma * noise(att_rng), sigma * noise(att_rng),
                                        sigma * noise(att_rng));
                if (w.norm() > 0.0)
                    actual =
                        att[k] * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()));
            }
            const Eigen::Matrix3d R = actual.toRotationMatrix();  // array -> world
            for (int d = 0; d < dwell; ++d, ++index) {
                Sample s;
                s.t_s = static_cast<double>(index) / o.sample_rate_Hz;
                s.step = static_cast<int>(k);
                s.pass = o.two_pass ? (pass == 0 ? 'A' : 'B') : 0;
                if (o.log_attitude) s.q = {att[k].w(), att[k].x(), att[k].y(), att[k].z()};
                const double T_C =
                    !ramp ? 0.0
                          : o.temp_start_C +
                                (o.temp_end_C - o.temp_start_C) *
                                    (total > 1 ? double(index) / double(total - 1) : 0.0);
                if (ramp) s.temp_C = T_C;
                Readings truth_nT{};
                for (auto& v : s.b_nT) v.setConstant(kNotMeasured);
                for (int i = 0; i < ns; ++i) {
                    const Eigen::Vector3d x_world = R * o.geometry.positions_m[i];
                    Eigen::Vector3d b_world = B0 + G * x_world;
                    if (o.target) b_world += dipoleField_nT(*o.target, x_world);
                    truth_nT[i] = R.transpose() * b_world;
                    Eigen::Vector3d m = Minv[i] * (truth_nT[i] - res.truth.sensors[i].Q_nT);
                    if (ramp && i < static_cast<int>(o.temp_drift_nT_per_C.size()))
                        m += o.temp_drift_nT_per_C[static_cast<std::size_t>(i)] *
                             (T_C - temp_mean_C);
                    if (o.noise_nT > 0.0)
                        for (int c = 0; c < 3; ++c) m(c) += o.noise_nT * noise(rng);
                    const bool in_pass = !o.two_pass || ((i % 2 == 0) == (pass == 0));
                    if (in_pass) s.b_nT[i] = m;
                }
                if (o.log_f_ref) {
                    Eigen::Vector3d c = B0;
                    if (o.target) c += dipoleField_nT(*o.target, R * o.geometry.centre_m());
                    s.f_ref_nT = c.norm();
                }
                log.samples.push_back(s);
                res.attitude.push_back(actual.conjugate());
                res.true_nT.push_back(truth_nT);
            }
        }
    }
    return res;
}

}  // namespace tensorcal
