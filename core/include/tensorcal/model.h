// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Sensor error model (paper eq. 1-2): B_m = T L A B_i + B_0, corrected by B_i = P B_m + Q.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace tensorcal {

// Affine correction of one three-axis sensor: corrected_nT = P * measured_nT + Q_nT.
struct SensorCorrection {
    Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
    Eigen::Vector3d Q_nT = Eigen::Vector3d::Zero();

    Eigen::Vector3d apply(const Eigen::Vector3d& measured_nT) const {
        return P * measured_nT + Q_nT;
    }
    static SensorCorrection identity() { return {}; }
};

// A correction for every sensor of an array (identity for sensors not calibrated).
struct ArrayCorrection {
    std::vector<SensorCorrection> sensors;

    static ArrayCorrection identity(int sensor_count);
};

// The physical errors an operator thinks in, recovered from a correction.
// The measurement matrix M = P^-1 = T L A is split as M = T K: K = L A lower triangular with
// positive diagonal (row norms = scales, angles between rows = non-orthogonality), T a
// rotation (misalignment). Angles in degrees, offsets in nT (B_0 = -M Q).
struct PhysicalErrors {
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();                 // per axis, 1 = ideal
    Eigen::Vector3d nonorthogonality_deg = Eigen::Vector3d::Zero();  // (xy, xz, yz) axis angles
    Eigen::Vector3d misalignment_deg = Eigen::Vector3d::Zero();  // rotation vector of T (x, y, z)
    Eigen::Vector3d offset_nT = Eigen::Vector3d::Zero();         // B_0
};

PhysicalErrors decompose(const SensorCorrection& correction);

// The measurement matrix M = T L A from physical errors (inverse of decompose()).
struct SensorErrors {
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    Eigen::Vector3d nonorthogonality_deg = Eigen::Vector3d::Zero();  // (xy, xz, yz)
    Eigen::Vector3d misalignment_deg = Eigen::Vector3d::Zero();      // rotation vector, degrees
    Eigen::Vector3d offset_nT = Eigen::Vector3d::Zero();

    Eigen::Matrix3d measurementMatrix() const;  // M, with B_m = M B_i + B_0
    SensorCorrection correction() const;        // P = M^-1, Q = -M^-1 B_0
};

// Which parameters a calibration estimates.
enum class ModelKind {
    Paper,   // P3, Q3, P4, Q4 relative to sensors 1 and 2 (24 parameters, the paper's)
    Full,    // sensor 1 scalar-calibrated (|B| = F), sensors 2-4 aligned to it
    Scalar,  // one sensor alone with |B| = F (offset, scale, non-orthogonality)
};

const char* toString(ModelKind kind);
bool parseModel(const std::string& text, ModelKind* out);

}  // namespace tensorcal
