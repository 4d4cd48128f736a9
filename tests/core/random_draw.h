// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The random-draw scenario the calibration tests share: the paper's field, random attitudes,
// random sensor errors (the test ranges: scale +-2 %, angles +-1 deg, offsets +-500 nT) and
// 0.1 nT noise, with the data the solvers take.
#include <Eigen/QR>
#include <algorithm>
#include <cstdint>

#include "tensorcal/calibration.h"
#include "tensorcal/dataset.h"
#include "tensorcal/simulation.h"

namespace tensorcal::testing {

inline SimulationResult simulateRandomDraw(int orientations, std::uint64_t error_seed,
                                           std::uint64_t noise_seed = paperScenario().seed) {
    SimulationOptions so = paperScenario();
    so.truth.clear();
    so.errors = randomErrors(4, RandomErrorRanges{}, error_seed);
    so.schedule = AttitudeSchedule::Random;
    so.orientations = orientations;
    so.noise_nT = 0.1;
    so.seed = noise_seed;
    return simulate(so);
}

// Largest offset error of the paper model's estimated sensors 3 and 4 against the truth (nT).
inline double offsetError(const CalibrationResult& r, const ArrayCorrection& truth) {
    double e = 0.0;
    for (int s = 2; s < 4; ++s)
        e = std::max(e,
                     (r.correction.sensors[s].Q_nT - truth.sensors[s].Q_nT).cwiseAbs().maxCoeff());
    return e;
}

// The data the solvers take from any simulation: its complete readings, no f_ref.
inline CalibrationData calibrationData(const SimulationResult& sim) {
    CalibrationData d;
    d.geometry = sim.log.geometry;
    d.measured_nT = completeReadings(sim.log);
    return d;
}

// The full model reports sensor 1 upper triangular (its own x axis and x-y plane), so its true
// frame is R^T with P1_true = R U (U upper triangular, positive diagonal): the true corrections
// of sensors 2-4 in that frame are R^T P and R^T Q.
inline ArrayCorrection truthInSensor1Frame(const ArrayCorrection& truth) {
    const Eigen::HouseholderQR<Eigen::Matrix3d> qr(truth.sensors[0].P);
    Eigen::Matrix3d R = qr.householderQ();
    const Eigen::Matrix3d U = qr.matrixQR().triangularView<Eigen::Upper>();
    for (int k = 0; k < 3; ++k)
        if (U(k, k) < 0) R.col(k) = -R.col(k);
    ArrayCorrection out = truth;
    for (auto& s : out.sensors) {
        s.P = R.transpose() * s.P;
        s.Q_nT = R.transpose() * s.Q_nT;
    }
    return out;
}

}  // namespace tensorcal::testing
