// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Calibration files with known numbers for the register tests, and a scratch folder.
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tensorcal/calibration_file.h"
#include "tensorcal/model.h"
#include "tensorcal/register.h"

namespace tensorcal::test {

// A fresh folder under the system's temporary folder, removed at the end.
struct ScratchDir {
    std::filesystem::path path;
    explicit ScratchDir(const std::string& name) {
        path = std::filesystem::temp_directory_path() /
               ("tensorcal-" + name + "-" + std::to_string(::getpid()));
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~ScratchDir() { std::filesystem::remove_all(path); }
    std::string file(const std::string& name) const { return (path / name).string(); }
};

// Four sensors, identity except sensor 3 (P3, Q3 as given); every sd of sensors 3 and 4 is
// sd_P for P entries and sd_Q for Q entries, the references' sds 0.
struct CalSpec {
    Eigen::Matrix3d P3 = Eigen::Matrix3d::Identity();
    Eigen::Vector3d Q3 = Eigen::Vector3d::Zero();
    double sd_P = 1e-4, sd_Q = 0.1;
    std::string created_utc = "2026-01-01T00:00:00Z";
    nlohmann::json session;  // null: no "session" object
};

inline std::string calibrationBytes(const CalSpec& spec) {
    ArrayCorrection c = ArrayCorrection::identity(4);
    c.sensors[2].P = spec.P3;
    c.sensors[2].Q_nT = spec.Q3;
    CalibrationProvenance info;
    info.created_utc = spec.created_utc;
    info.software_version = "test";
    info.log_path = "run.csv";
    info.log_sha256 = std::string(64, '0');
    CalibrationFile f = makeTruthCalibrationFile(c, info);
    f.model = ModelKind::Paper;
    for (int i = 2; i < 4; ++i) {
        f.correction_sd.sensors[i].P.setConstant(spec.sd_P);
        f.correction_sd.sensors[i].Q_nT.setConstant(spec.sd_Q);
    }
    nlohmann::json j = nlohmann::json::parse(calibrationFileText(f));
    if (!spec.session.is_null()) j["session"] = spec.session;
    return j.dump(2) + "\n";
}

inline const RegisterParameter* findParameter(const RegisterEntry& e, const std::string& name) {
    for (const RegisterParameter& p : e.parameters)
        if (p.name == name) return &p;
    return nullptr;
}

}  // namespace tensorcal::test
