// SPDX-License-Identifier: GPL-3.0-or-later
// Closed-form localisation, invariant ranges, uncertainty geometry and input assembly.
// The least-squares dipole fit is in positioning_fit.cpp, locate() in positioning_locate.cpp.
#include "tensorcal/positioning.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "positioning/positioning_internal.h"

namespace tensorcal {

const char* toString(LocateMethod m) {
    switch (m) {
        case LocateMethod::Euler:
            return "euler";
        case LocateMethod::Fit:
            return "fit";
        case LocateMethod::Star:
            return "star";
    }
    return "fit";
}

bool parseLocateMethod(const std::string& text, LocateMethod* out) {
    if (text == "euler")
        *out = LocateMethod::Euler;
    else if (text == "fit")
        *out = LocateMethod::Fit;
    else if (text == "star")
        *out = LocateMethod::Star;
    else
        return false;
    return true;
}

Eigen::Vector3d dipoleMoment_Am2(const Eigen::Vector3d& B_nT, const Eigen::Vector3d& r_m) {
    const double r = r_m.norm();
    if (!(r > 0.0)) return Eigen::Vector3d::Constant(kNotMeasured);
    const Eigen::Vector3d u = r_m / r;
    return (r * r * r / detail::kMu0Over4Pi_nT) * (1.5 * B_nT.dot(u) * u - B_nT);
}

double normalizedSourceStrength(const Eigen::Matrix3d& G_nT_m) {
    const Eigen::Matrix3d S = 0.5 * (G_nT_m + G_nT_m.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(S, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d l = eig.eigenvalues();  // ascending: l3, l2, l1
    return std::sqrt(std::max(0.0, -l(1) * l(1) - l(2) * l(0)));
}

EulerEstimate eulerLocate(const Eigen::Matrix3d& G_nT_m, const Eigen::Vector3d& B_nT,
                          const Eigen::Vector3d& x_obs_m, double baseline_m) {
    EulerEstimate e;
    const Eigen::Matrix3d S = 0.5 * (G_nT_m + G_nT_m.transpose());
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d sv = svd.singularValues();
    if (!std::isfinite(sv(0)) || !(sv(2) > 0.0)) return e;
    e.condition_number = sv(0) / sv(2);
    if (e.condition_number > 1e12) return e;
    const Eigen::Vector3d d = 3.0 * svd.solve(B_nT);  // = x_src - x_obs
    if (!d.allFinite()) return e;
    e.ok = true;
    e.position_m = x_obs_m + d;
    e.distance_m = d.norm();
    e.moment_Am2 = dipoleMoment_Am2(B_nT, -d);
    const double ratio = baseline_m / e.distance_m;
    e.fd_error_m = detail::kEulerFdFactor * ratio * ratio * e.distance_m;
    return e;
}

Ellipsoid ellipsoidFromCovariance(const Eigen::Vector3d& centre_m, const Eigen::Matrix3d& cov) {
    Ellipsoid el;
    el.centre_m = centre_m;
    if (!cov.allFinite()) return el;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (cov + cov.transpose()));
    for (int k = 0; k < 3; ++k) {  // descending
        el.semi_axes_m(k) = std::sqrt(std::max(0.0, eig.eigenvalues()(2 - k)));
        el.axes.col(k) = eig.eigenvectors().col(2 - k);
    }
    return el;
}

Ellipse2D projectedEllipse(const Eigen::Matrix3d& cov, int i, int j) {
    Ellipse2D e;
    if (!cov.allFinite()) return e;
    // Closed-form eigen-decomposition of the symmetric 2x2 block [[a, b], [b, c]].
    const double a = cov(i, i), c = cov(j, j), b = 0.5 * (cov(i, j) + cov(j, i));
    const double mid = 0.5 * (a + c), half = std::hypot(0.5 * (a - c), b);
    e.major_m = std::sqrt(std::max(0.0, mid + half));
    e.minor_m = std::sqrt(std::max(0.0, mid - half));
    e.angle_rad = 0.5 * std::atan2(2.0 * b, a - c);
    return e;
}

Status makeLocateInput(const Dataset& target, const Dataset* background, LocateInput* out) {
    *out = LocateInput{};
    out->geometry = target.geometry;
    if (target.geometry.sensorCount() != kMaxSensors || !target.geometry.hasTensor())
        return Status::error(StatusCode::BadInput, makeMessage(MessageCode::PosNeedsCross));
    auto find = [&](const char* name) {
        const auto& n = target.segment_names;
        const auto it = std::find(n.begin(), n.end(), std::string(name));
        return it == n.end() ? -1 : static_cast<int>(it - n.begin());
    };
    const int seg_target = find("target"), seg_background = find("background");
    if (target.has_pass && (seg_target >= 0 || seg_background >= 0))
        return Status::error(StatusCode::BadInput, makeMessage(MessageCode::PosTwoPassLog));
    // Two-pass rows are paired per step first (the segment is then not kept).
    const Dataset paired = target.has_pass ? pairTwoPass(target) : Dataset{};
    const Dataset& rows = target.has_pass ? paired : target;
    for (const Sample& s : rows.samples) {
        if (!rows.allMeasured(s)) continue;
        if (seg_target < 0)
            out->target_nT.push_back(s.b_nT);
        else if (s.segment == seg_target)
            out->target_nT.push_back(s.b_nT);
        else if (s.segment == seg_background && !background)
            out->background_nT.push_back(s.b_nT);
    }
    if (seg_target < 0 && seg_background >= 0)
        return Status::error(StatusCode::BadInput, makeMessage(MessageCode::PosNoTargetSegment));
    if (background) {
        if (background->geometry.sensorCount() != kMaxSensors)
            return Status::error(StatusCode::BadInput,
                                 makeMessage(MessageCode::PosBackgroundLayout));
        for (const Readings& r : completeReadings(*background)) out->background_nT.push_back(r);
        if (out->background_nT.empty())
            return Status::error(StatusCode::BadInput,
                                 makeMessage(MessageCode::PosBackgroundIncomplete));
    }
    if (out->target_nT.empty())
        return Status::error(StatusCode::BadInput, makeMessage(MessageCode::PosNoCompleteTarget));
    return Status::success();
}

double PositioningSummary::errorUncorrected_m() const {
    if (!truth) return kNotMeasured;
    return (uncorrected.position_m - truth->position_m).norm();
}

double PositioningSummary::errorCorrected_m() const {
    if (!truth) return kNotMeasured;
    return (corrected.position_m - truth->position_m).norm();
}

PositioningSummary summarizePositioning(const LocateInput& input, const LocateOptions& options,
                                        const std::optional<DipoleTarget>& truth) {
    PositioningSummary s;
    s.truth = truth;
    s.has_correction = !options.correction.sensors.empty();
    LocateOptions raw = options;
    raw.correction = ArrayCorrection::identity(input.geometry.sensorCount());
    s.uncorrected = locate(input, raw);
    s.corrected = s.has_correction ? locate(input, options) : s.uncorrected;
    return s;
}

namespace {
std::string triple(const Eigen::Vector3d& v, const char* format) {
    if (!v.allFinite()) return "-";
    char buf[128];
    std::snprintf(buf, sizeof buf, format, v.x(), v.y(), v.z());
    return buf;
}

std::string number(double v, const char* format) {
    if (!std::isfinite(v)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

std::string describe(const LocateResult& r) {
    std::string m = toString(r.method);
    if (r.background_fitted) m += ", uniform background fitted";
    if (r.background_subtracted) m += ", background log subtracted";
    return m;
}

void addResult(std::vector<SummaryRow>& rows, const char* stage, const char* label,
               const LocateResult& r, double error_m, bool has_truth) {
    auto add = [&](const char* quantity, const char* what, std::string value) {
        rows.push_back({std::string(stage) + "." + quantity, std::string(label) + ": " + what,
                        std::move(value)});
    };
    if (!r.status.ok()) {
        add("status", "status", r.status.message);
        return;
    }
    add("position", "position (m)", triple(r.position_m, "(%.4f, %.4f, %.4f)"));
    add("position_sd", "position sd (m)", triple(r.position_sd_m, "(%.2g, %.2g, %.2g)"));
    add("distance", "distance (m)", number(r.distance_m, "%.4f"));
    if (has_truth) add("distance_error", "distance error (m)", number(error_m, "%.4f"));
    add("moment", "moment (A m^2)", triple(r.moment_Am2, "(%.3f, %.3f, %.3f)"));
    add("moment_norm", "|moment| (A m^2)", number(r.moment_Am2.norm(), "%.3f"));
    add("residual_rms", "fit residual rms (nT)", number(r.residual_rms_nT, "%.3g"));
    add("warnings", "warnings", std::to_string(r.warnings.size()));
}
}  // namespace

std::vector<SummaryRow> summaryRows(const PositioningSummary& s) {
    std::vector<SummaryRow> rows;
    rows.push_back({"method", "Method", describe(s.corrected)});
    if (s.truth) {
        rows.push_back({"true_position", "True position (m)",
                        triple(s.truth->position_m, "(%.4f, %.4f, %.4f)")});
        rows.push_back({"true_moment", "True moment (A m^2)",
                        triple(s.truth->moment_Am2, "(%.3f, %.3f, %.3f)")});
    }
    const bool truth = s.truth.has_value();
    if (s.has_correction) {
        addResult(rows, "before", "Before correction", s.uncorrected, s.errorUncorrected_m(),
                  truth);
        addResult(rows, "after", "After correction", s.corrected, s.errorCorrected_m(), truth);
    } else {
        addResult(rows, "uncorrected", "Uncorrected", s.uncorrected, s.errorUncorrected_m(), truth);
    }
    return rows;
}

SimulationOptions paperTable2Simulation(int samples, double noise_nT, std::uint64_t seed) {
    SimulationOptions o = paperScenario();
    o.schedule = AttitudeSchedule::ZOnly;  // one orientation: the identity (array = world)
    o.orientations = 1;
    o.samples_per_orientation = std::max(1, samples);
    o.noise_nT = noise_nT;
    o.seed = seed;
    o.target = paperTable2Target();
    return o;
}

SimulationResult simulatePaperTable2(int samples, double noise_nT, std::uint64_t seed) {
    SimulationOptions o = paperTable2Simulation(samples, noise_nT, seed);
    SimulationOptions bg = o;
    bg.target.reset();
    bg.seed = seed * 7919 + 17;  // independent noise
    SimulationResult with = simulate(o);
    const SimulationResult without = simulate(bg);
    SimulationResult out = without;
    Dataset& log = out.log;
    const int b = log.segmentIndex("background"), t = log.segmentIndex("target");
    for (Sample& s : log.samples) s.segment = b;
    const double t0 = log.samples.empty() ? 0.0 : log.samples.back().t_s + 1.0 / o.sample_rate_Hz;
    for (std::size_t k = 0; k < with.log.samples.size(); ++k) {
        Sample s = with.log.samples[k];
        s.segment = t;
        s.t_s += t0;
        log.samples.push_back(s);
        out.attitude.push_back(with.attitude[k]);
        out.true_nT.push_back(with.true_nT[k]);
    }
    log.setMeta("scenario", "paper Table 2 target, Table 1 errors");
    return out;
}

}  // namespace tensorcal
