// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The random-draw scenario the calibration tests share: the paper's field, random attitudes,
// random sensor errors (issue 3's ranges: scale +-2 %, angles +-1 deg, offsets +-500 nT) and
// 0.1 nT noise, with the data the solvers take.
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

// The data the solvers take from any simulation: its complete readings, no f_ref.
inline CalibrationData calibrationData(const SimulationResult& sim) {
    CalibrationData d;
    d.geometry = sim.log.geometry;
    d.measured_nT = completeReadings(sim.log);
    return d;
}

}  // namespace tensorcal::testing
