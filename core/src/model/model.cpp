// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/model.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

namespace tensorcal {
namespace {
constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d rotationFromVector_deg(const Eigen::Vector3d& v_deg) {
    const double angle = v_deg.norm() * kDeg;
    if (angle == 0.0) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, v_deg.normalized()).toRotationMatrix();
}
}  // namespace

ArrayCorrection ArrayCorrection::identity(int sensor_count) {
    ArrayCorrection c;
    c.sensors.assign(static_cast<std::size_t>(sensor_count), SensorCorrection{});
    return c;
}

Eigen::Matrix3d SensorErrors::measurementMatrix() const {
    const double sa = std::sin(nonorthogonality_deg.x() * kDeg);
    const double sb = std::sin(nonorthogonality_deg.y() * kDeg);
    const double sg = std::sin(nonorthogonality_deg.z() * kDeg);
    const double ca = std::sqrt(1.0 - sa * sa);
    // Rows are the sensor axes: x exact, y in the x-y plane, z anywhere; a_i . a_j = sin(angle).
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    A(0, 0) = 1.0;
    A(1, 0) = sa;
    A(1, 1) = ca;
    A(2, 0) = sb;
    A(2, 1) = (sg - sa * sb) / ca;
    A(2, 2) = std::sqrt(std::max(0.0, 1.0 - A(2, 0) * A(2, 0) - A(2, 1) * A(2, 1)));
    return rotationFromVector_deg(misalignment_deg) * scale.asDiagonal() * A;
}

SensorCorrection SensorErrors::correction() const {
    const Eigen::Matrix3d M = measurementMatrix();
    SensorCorrection c;
    c.P = M.inverse();
    c.Q_nT = -c.P * offset_nT;
    return c;
}

PhysicalErrors decompose(const SensorCorrection& correction) {
    PhysicalErrors e;
    const Eigen::Matrix3d M = correction.P.inverse();
    e.offset_nT = -M * correction.Q_nT;
    // M = T K with T a rotation and K lower triangular: K^T K = M^T M. Flipping rows and
    // columns (J) turns that into an ordinary Cholesky factorisation.
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    J(0, 2) = J(1, 1) = J(2, 0) = 1.0;
    const Eigen::Matrix3d S = J * (M.transpose() * M) * J;
    Eigen::LLT<Eigen::Matrix3d> llt(S);
    if (llt.info() != Eigen::Success) return e;
    const Eigen::Matrix3d Lc = llt.matrixL();
    const Eigen::Matrix3d K = J * Lc.transpose() * J;
    const Eigen::Matrix3d T = M * K.inverse();
    for (int k = 0; k < 3; ++k) e.scale(k) = K.row(k).norm();
    const Eigen::Matrix3d A = e.scale.cwiseInverse().asDiagonal() * K;
    auto angle_deg = [&](int i, int j) { return std::asin(A.row(i).dot(A.row(j))) / kDeg; };
    e.nonorthogonality_deg = {angle_deg(0, 1), angle_deg(0, 2), angle_deg(1, 2)};
    const Eigen::AngleAxisd aa(T);
    e.misalignment_deg = aa.axis() * (aa.angle() / kDeg);
    return e;
}

const char* toString(ModelKind kind) {
    switch (kind) {
        case ModelKind::Paper:
            return "paper";
        case ModelKind::Full:
            return "full";
        case ModelKind::Scalar:
            return "scalar";
    }
    return "paper";
}

bool parseModel(const std::string& text, ModelKind* out) {
    if (text == "paper")
        *out = ModelKind::Paper;
    else if (text == "full")
        *out = ModelKind::Full;
    else if (text == "scalar")
        *out = ModelKind::Scalar;
    else
        return false;
    return true;
}

}  // namespace tensorcal
