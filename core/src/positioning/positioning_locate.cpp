// SPDX-License-Identifier: GPL-3.0-or-later
// locate(): averages and corrects the readings, then runs the closed form, the fit or the
// invariant range, and turns the noise into a position covariance.
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "calibration/noise_floor.h"
#include "positioning/array_motion.h"
#include "positioning/positioning_internal.h"
#include "tensorcal/positioning.h"

namespace tensorcal {
namespace {

struct Averaged {
    Readings mean_nT{};
    double pooled_sd_nT = 0.0;  // per component and sample; 0 with one sample
    // The rounding of the readings' decimal step (q / sqrt(12)): no scatter is below it, so
    // identical rows (a device's repeated reading) do not claim a noise of 1e-12 nT.
    double floor_sd_nT = 0.0;
    int n = 0;
};

Averaged average(const std::vector<Readings>& rows, const ArrayCorrection& correction) {
    Averaged a;
    a.n = static_cast<int>(rows.size());
    for (auto& v : a.mean_nT) v.setZero();
    if (rows.empty()) return a;
    const double field_nT = rows.front()[0].allFinite() ? rows.front()[0].norm() : 0.0;
    a.floor_sd_nT =
        detail::readingFloorSigma_nT(detail::readingQuantum_nT(rows, kMaxSensors), field_nT);
    std::vector<Readings> corrected;
    corrected.reserve(rows.size());
    for (const Readings& r : rows) corrected.push_back(applyCorrection(correction, r));
    for (const Readings& r : corrected)
        for (int i = 0; i < kMaxSensors; ++i) a.mean_nT[i] += r[i];
    for (auto& v : a.mean_nT) v /= a.n;
    if (a.n < 2) return a;
    double ss = 0.0;
    for (const Readings& r : corrected)
        for (int i = 0; i < kMaxSensors; ++i) ss += (r[i] - a.mean_nT[i]).squaredNorm();
    a.pooled_sd_nT = std::max(std::sqrt(ss / (3.0 * kMaxSensors * (a.n - 1))), a.floor_sd_nT);
    return a;
}

// Covariance of the free parameters for residuals of sd sigma: sigma^2 (J^T J)^+.
Eigen::MatrixXd covariance(const Eigen::MatrixXd& J, double sigma, double* condition) {
    Eigen::VectorXd scale = J.colwise().norm().transpose();
    for (Eigen::Index k = 0; k < scale.size(); ++k)
        if (!(scale(k) > 0.0)) scale(k) = 1.0;
    const Eigen::MatrixXd Js = J * scale.cwiseInverse().asDiagonal();  // unit-free conditioning
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinV);
    const Eigen::VectorXd sv = svd.singularValues();
    *condition = sv(sv.size() - 1) > 0.0 ? sv(0) / sv(sv.size() - 1) : INFINITY;
    Eigen::VectorXd inv2(sv.size());
    for (Eigen::Index k = 0; k < sv.size(); ++k)
        inv2(k) = sv(k) > 1e-12 * sv(0) ? 1.0 / (sv(k) * sv(k)) : INFINITY;
    const Eigen::MatrixXd V = svd.matrixV();
    Eigen::MatrixXd Cs = Eigen::MatrixXd::Zero(sv.size(), sv.size());
    for (Eigen::Index k = 0; k < sv.size(); ++k)
        if (std::isfinite(inv2(k)))
            Cs += inv2(k) * V.col(k) * V.col(k).transpose();
        else
            Cs.setConstant(INFINITY);
    const Eigen::MatrixXd D = scale.cwiseInverse().asDiagonal();
    return sigma * sigma * (D * Cs * D);
}

void setPositionCovariance(LocateResult* r, const Eigen::Matrix3d& cov) {
    r->position_cov_m2 = cov;
    for (int k = 0; k < 3; ++k) r->position_sd_m(k) = std::sqrt(std::max(0.0, cov(k, k)));
    r->ellipsoid = ellipsoidFromCovariance(r->position_m, cov);
}

// Euler estimate from averaged (and background-subtracted) readings.
EulerEstimate eulerFrom(const ArrayGeometry& g, const Readings& anomaly_nT) {
    return eulerLocate(gradientTensor(g, anomaly_nT), centreField(g, anomaly_nT), g.centre_m(),
                       g.baseline_m);
}

// Closed-form covariance by propagating the reading noise (central differences).
Eigen::Matrix3d eulerCovariance(const ArrayGeometry& g, const Readings& anomaly_nT,
                                double sigma_nT) {
    Eigen::Matrix<double, 3, 3 * kMaxSensors> J;
    const double h = 1e-3;
    for (int i = 0; i < kMaxSensors; ++i)
        for (int c = 0; c < 3; ++c) {
            Readings up = anomaly_nT, dn = anomaly_nT;
            up[i](c) += h;
            dn[i](c) -= h;
            J.col(3 * i + c) =
                (eulerFrom(g, up).position_m - eulerFrom(g, dn).position_m) / (2 * h);
        }
    return sigma_nT * sigma_nT * J * J.transpose();
}

}  // namespace

bool LocateOptions::isValid(std::string* why) const {
    auto fail = [&](const char* m) {
        if (why) *why = m;
        return false;
    };
    if (!(noise_nT >= 0.0) || !std::isfinite(noise_nT)) return fail("noise_nT must be >= 0");
    if (max_iterations < 1 || max_iterations > 100000) return fail("max_iterations: 1..100000");
    if (restarts < 0 || restarts > 200) return fail("restarts: 0..200");
    for (const SensorCorrection& s : correction.sensors)
        if (!s.P.allFinite() || !s.Q_nT.allFinite()) return fail("correction is not finite");
    return true;
}

LocateResult locate(const LocateInput& in, const LocateOptions& o) {
    LocateResult r;
    r.method = o.method;
    std::string why;
    if (!o.isValid(&why)) {
        r.status = Status::error(StatusCode::BadInput, "locate options: " + why);
        return r;
    }
    const ArrayGeometry& g = in.geometry;
    if (g.sensorCount() != kMaxSensors || !g.hasTensor() || !(g.baseline_m > 0.0)) {
        r.status = Status::error(StatusCode::BadInput, makeMessage(MessageCode::PosNeedsCross));
        return r;
    }
    if (in.target_nT.empty()) {
        r.status =
            Status::error(StatusCode::BadInput, makeMessage(MessageCode::PosNoTargetSamples));
        return r;
    }
    for (const auto& [rows, what] :
         {std::pair{&in.target_nT, "target"}, std::pair{&in.background_nT, "background"}})
        if (const auto m = detail::arrayMotion(*rows)) {
            r.status = Status::error(StatusCode::NotIdentifiable,
                                     makeMessage(MessageCode::PosArrayMoves,
                                                 {MessageArg::str("data", what),
                                                  MessageArg::fixed("angle", m->angle_deg, "", 2),
                                                  MessageArg::count("first", m->first + 1),
                                                  MessageArg::count("last", m->last + 1),
                                                  MessageArg::num("limit", m->limit_deg)}));
            return r;
        }
    const ArrayCorrection correction =
        o.correction.sensors.empty() ? ArrayCorrection::identity(kMaxSensors) : o.correction;
    if (correction.sensors.size() < static_cast<std::size_t>(kMaxSensors)) {
        r.status =
            Status::error(StatusCode::BadInput, makeMessage(MessageCode::PosCorrectionTooSmall));
        return r;
    }
    const Averaged tgt = average(in.target_nT, correction);
    const Averaged bg = average(in.background_nT, correction);
    for (const auto& v : tgt.mean_nT)
        if (!v.allFinite()) {
            r.status =
                Status::error(StatusCode::BadInput, makeMessage(MessageCode::PosTargetNotFinite));
            return r;
        }
    r.target_samples = tgt.n;
    r.background_samples = bg.n;
    r.background_subtracted = bg.n > 0;
    Readings data = tgt.mean_nT;
    if (r.background_subtracted)
        for (int i = 0; i < kMaxSensors; ++i) data[i] -= bg.mean_nT[i];

    // Noise of one averaged, background-subtracted component.
    const double sd_t = o.noise_nT > 0.0 ? o.noise_nT : tgt.pooled_sd_nT;
    const double sd_b = o.noise_nT > 0.0 ? o.noise_nT : bg.pooled_sd_nT;
    double sigma = sd_t / std::sqrt(double(tgt.n));
    if (bg.n > 0) sigma = std::hypot(sigma, sd_b / std::sqrt(double(bg.n)));
    const bool noise_known = o.noise_nT > 0.0 || tgt.n > 1;
    r.noise_nT = sd_t;

    bool identity = true;
    for (int i = 0; i < kMaxSensors; ++i)
        identity = identity && correction.sensors[i].P.isIdentity(0.0) &&
                   correction.sensors[i].Q_nT.isZero(0.0);

    // Signal checks shared by every method: the gradient over one baseline against the noise.
    const Eigen::Matrix3d G = gradientTensor(g, data);
    const double ct = invariants(G).CT_nT_m;
    if (sigma > 0.0 && ct * g.baseline_m < 20.0 * std::sqrt(2.0) * sigma)
        r.warnings.push_back(makeMessage(MessageCode::PosWeakSignal,
                                         {MessageArg::num("signal", ct * g.baseline_m, "nT"),
                                          MessageArg::num("noise", sigma, "nT")}));
    if (!r.background_subtracted && identity)
        r.warnings.push_back(makeMessage(MessageCode::PosUncorrected));

    if (r.background_subtracted) {
        EulerEstimate e = eulerFrom(g, data);
        const double nss = normalizedSourceStrength(G);
        const double b = centreField(g, data).norm();
        if (nss > 0.0) r.range_bracket_m = std::make_pair(1.5 * b / nss, 3.0 * b / nss);
        if (e.ok) {
            if (e.condition_number > 30.0)
                r.warnings.push_back(makeMessage(
                    MessageCode::PosDeadZone, {MessageArg::num("condition", e.condition_number)}));
            if (g.baseline_m / e.distance_m > 0.3)
                r.warnings.push_back(
                    makeMessage(MessageCode::PosNearTarget,
                                {MessageArg::num("baselines", e.distance_m / g.baseline_m, "", 2),
                                 MessageArg::num("error", e.fd_error_m, "m", 2)}));
            r.euler = e;
        }
    }

    if (o.method == LocateMethod::Star) {
        if (!r.range_bracket_m) {
            r.status = Status::error(StatusCode::NotIdentifiable,
                                     makeMessage(MessageCode::PosRangeNeedsAnomaly));
            return r;
        }
        r.distance_m = std::sqrt(r.range_bracket_m->first * r.range_bracket_m->second);
        r.warnings.push_back(makeMessage(MessageCode::PosStarOnePosition));
        return r;
    }

    if (o.method == LocateMethod::Euler) {
        if (!r.background_subtracted) {
            r.status = Status::error(StatusCode::NotIdentifiable,
                                     makeMessage(MessageCode::PosEulerNeedsAnomaly));
            return r;
        }
        if (!r.euler) {
            r.status = Status::error(StatusCode::NotIdentifiable,
                                     makeMessage(MessageCode::PosTensorSingular));
            return r;
        }
        r.position_m = r.euler->position_m;
        r.moment_Am2 = r.euler->moment_Am2;
        r.distance_m = r.euler->distance_m;
        setPositionCovariance(&r, eulerCovariance(g, data, sigma));
        r.warnings.push_back(makeMessage(MessageCode::PosTruncation,
                                         {MessageArg::num("error", r.euler->fd_error_m, "m", 2)}));
        return r;
    }

    detail::FitProblem p;
    p.sensors_m = g.positions_m;
    p.data_nT = data;
    p.fit_background = o.fit_background.value_or(!r.background_subtracted);
    p.max_iterations = o.max_iterations;
    std::vector<Eigen::Vector3d> extra;
    if (r.euler) extra.push_back(r.euler->position_m);
    detail::FitSolution mirror;
    detail::FitSolution s =
        detail::fitDipole(p, extra, o.restarts, g.baseline_m, o.cancel, &r.seeds_tried, &mirror);
    if (o.cancel && o.cancel->load()) {
        r.status = Status::error(StatusCode::Cancelled, makeMessage(MessageCode::PosCancelled));
        return r;
    }
    if (!s.ok) {
        r.status =
            Status::error(StatusCode::NotConverged, makeMessage(MessageCode::PosFitNoSolution));
        return r;
    }
    r.background_fitted = p.fit_background;
    r.position_m = s.position_m;
    r.moment_Am2 = s.moment_Am2;
    if (p.fit_background) r.background_nT = s.background_nT;
    r.distance_m = (s.position_m - g.centre_m()).norm();
    const int dof = 3 * kMaxSensors - static_cast<int>(s.jacobian.cols());
    r.residual_rms_nT = std::sqrt(2.0 * s.cost / (3.0 * kMaxSensors));
    if (!noise_known && dof > 0) {
        sigma = std::max(std::sqrt(2.0 * s.cost / dof), tgt.floor_sd_nT);
        r.noise_nT = sigma;
        r.warnings.push_back(makeMessage(MessageCode::PosOneSample));
    }
    const Eigen::MatrixXd C = covariance(s.jacobian, sigma, &r.condition_number);
    setPositionCovariance(&r, C.topLeftCorner<3, 3>());
    if (!r.position_cov_m2.allFinite())
        r.warnings.push_back(makeMessage(MessageCode::PosSingularFit));
    else if (r.position_sd_m.norm() > 0.25 * r.distance_m)
        r.warnings.push_back(makeMessage(MessageCode::PosPoorlyDetermined,
                                         {MessageArg::num("sd", r.position_sd_m.norm(), "m"),
                                          MessageArg::num("distance", r.distance_m, "m")}));
    const bool mirrored = mirror.ok && mirror.position_m.z() * s.position_m.z() < 0.0;
    if (mirrored && sigma > 0.0 && 2.0 * (mirror.cost - s.cost) < 9.0 * sigma * sigma)
        r.warnings.push_back(makeMessage(MessageCode::PosZAmbiguous,
                                         {MessageArg::num("z", mirror.position_m.z(), "m")}));
    if (noise_known && sigma > 1e-9 && r.residual_rms_nT > 10.0 * sigma)
        r.warnings.push_back(makeMessage(MessageCode::PosResidualLarge,
                                         {MessageArg::num("residual", r.residual_rms_nT, "nT"),
                                          MessageArg::num("ratio", r.residual_rms_nT / sigma)}));
    return r;
}

}  // namespace tensorcal
