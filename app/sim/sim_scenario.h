// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// tensorcal-sim's data: a core simulation scenario or a replayed log, as one Dataset.
#include <optional>
#include <string>

#include "tensorcal/dataset.h"
#include "tensorcal/model.h"
#include "tensorcal/status.h"

namespace tensorcal::sim {

struct ScenarioConfig {
    std::string scenario = "paper";  // paper | random | turntable
    std::string replay_path;         // non-empty: replay this log instead of simulating
    std::string errors;              // paper | random | none; empty = the scenario's own
    std::uint64_t seed = 1;
    double noise_nT = 0.0;
    double rate_Hz = 10.0;
    int orientations = 0;    // 0 = the scenario's default
    double dwell_s = 0.0;    // time at each attitude; 0 = one sample (paper, random), 2 s for
                             // turntable (the guided procedure's hold time)
    double move_s = 1.0;     // turntable: time to move between attitudes
    bool two_pass = false;   // turntable: pass A (sensors 1 & 3), then pass B (2 & 4)
    std::string gradient;    // "g" (nT/m, preset shape) or "gxx,gxy,gxz,gyy,gyz"
    std::string target;      // "paper" or "x,y,z,mx,my,mz" (m, A m^2)
    bool f_ref = false;      // log |B| at the centre as a scalar magnetometer would
    bool attitude = false;   // send each sample's attitude as $TCA
    std::string temp_ramp;   // "start,end" degC over the run, sent as $TCT (paper, random)
    std::string temp_drift;  // "k" or "lo,hi" nT/degC offset drift of sensors 3 and 4
};

struct ScenarioData {
    Status status;
    Dataset log;
    std::optional<ArrayCorrection> truth;  // unset for a replay
};

ScenarioData buildScenario(const ScenarioConfig& config);

}  // namespace tensorcal::sim
