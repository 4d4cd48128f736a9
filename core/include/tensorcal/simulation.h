// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Simulated arrays with known truth: used by the tests, the CLI, the demo and tensorcal-sim.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/geometry.h"
#include "tensorcal/model.h"
#include "tensorcal/site_model.h"

namespace tensorcal {

// Earth field from total intensity F, inclination I (positive down) and declination D:
// B = (F cos I sin D, F cos I cos D, -F sin I) in the world frame (x east, y north, z up).
Eigen::Vector3d earthField_nT(double F_nT, double inclination_deg, double declination_deg);

struct DipoleTarget {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // world frame
    Eigen::Vector3d moment_Am2 = Eigen::Vector3d::Zero();
};

// Dipole field (mu0/4pi)[3(m.r)r/r^5 - m/r^3] at `at_m`, in nT.
Eigen::Vector3d dipoleField_nT(const DipoleTarget& target, const Eigen::Vector3d& at_m);

enum class AttitudeSchedule {
    PaperAxes,  // N orientations about each of x, y, z (paper 3.1: 120 each = 360)
    Random,     // uniformly random rotations
    Turntable,  // vertical axis tilted in steps, horizontal axis turned in steps, with dwell
    ZOnly,      // rotation about z only (degenerate: for identifiability tests)
};

struct SimulationOptions {
    ArrayGeometry geometry = crossGeometry(0.2);
    double F_nT = 55000.0, inclination_deg = -5.0, declination_deg = 60.0;
    // Linear background gradient (world frame, nT/m), made symmetric and traceless.
    Eigen::Matrix3d gradient_nT_m = Eigen::Matrix3d::Zero();
    std::optional<DipoleTarget> target;
    AttitudeSchedule schedule = AttitudeSchedule::PaperAxes;
    int orientations = 360;           // total number of attitudes
    int samples_per_orientation = 1;  // dwell: repeated samples at each attitude
    double sample_rate_Hz = 10.0;
    double noise_nT = 0.0;  // Gaussian, per component
    std::uint64_t seed = 1;
    // Sensor errors: the measured reading is B_m = M B_true + B_0 with M, B_0 from `errors`.
    std::vector<SensorErrors> errors;  // empty = ideal sensors
    // Explicit true corrections per sensor (B_m = P^-1 (B_true - Q)); overrides `errors`.
    std::vector<SensorCorrection> truth;
    bool log_f_ref = false;  // write |B| at the array centre as f_ref
    bool two_pass = false;   // paper 3.2 rig: pass A (1 & 3), then pass B (2 & 4)
    // Explicit array -> world attitudes, one per orientation; overrides `schedule`.
    std::vector<Eigen::Quaterniond> attitudes;
    bool log_attitude = false;  // write the attitude as qw,qx,qy,qz (the logged, nominal one)
    // The true attitude differs from the logged one by a random rotation of this RMS angle
    // per orientation (encoder, IMU or turntable placement error); its own random stream.
    double attitude_error_deg = 0.0;
    // Temperature ramp over the run (degC, linear in the sample index; NaN = none), written as
    // temp_C. Sensor i's offsets drift by temp_drift_nT_per_C[i] (measurement frame) per degC
    // about the ramp's mean: B_m = M B + B_0 + D_i (T - T_mean).
    double temp_start_C = std::numeric_limits<double>::quiet_NaN();
    double temp_end_C = std::numeric_limits<double>::quiet_NaN();
    std::vector<Eigen::Vector3d> temp_drift_nT_per_C;
};

struct RandomErrorRanges {
    double scale = 0.02;       // +- fraction
    double angle_deg = 1.0;    // +- non-orthogonality and misalignment
    double offset_nT = 500.0;  // +-
};

// Errors drawn uniformly within the ranges for each sensor, deterministic for a seed.
std::vector<SensorErrors> randomErrors(int sensors, const RandomErrorRanges& ranges,
                                       std::uint64_t seed);

// The paper's Table 1 preset: sensors 1 and 2 ideal, sensors 3 and 4 with P3, Q3, P4, Q4.
ArrayCorrection paperTable1Correction();
// The paper's simulation (section 3.1): uniform field, 120 orientations about each axis.
SimulationOptions paperScenario();
// The paper's Table 2 target: 2 A m^2 at (1.25, 1.285, -0.75) m; moment along +z.
DipoleTarget paperTable2Target();

struct SimulationResult {
    Dataset log;                               // what the instrument would write
    std::vector<Eigen::Quaterniond> attitude;  // per sample: world -> array rotation
    std::vector<Readings> true_nT;             // per sample, error-free and noise-free
    ArrayCorrection truth;                     // per-sensor correction that undoes the errors
    Eigen::Matrix3d site_gradient_nT_m = Eigen::Matrix3d::Zero();  // world frame, as simulated
    // Correction-frame temperature terms that undo the drift (Q_temp = -P D), about the mean.
    std::optional<TemperatureTerms> temperature;
};

SimulationResult simulate(const SimulationOptions& options);

// What the paper model can estimate when the reference sensors carry errors too: sensors 1
// and 2 identity, sensor 3 mapped into sensor 1's measured frame, sensor 4 into sensor 2's.
ArrayCorrection relativeTruth(const ArrayCorrection& truth);

}  // namespace tensorcal
