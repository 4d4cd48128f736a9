// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// JSON helpers shared by the calibration file's modules. Readers throw Bad with the JSON path;
// calibration_file.cpp catches it and returns a Status, so nothing escapes the core API.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "tensorcal/calibration.h"

namespace tensorcal::calfile {

using json = nlohmann::ordered_json;  // keeps "format" and "version" first

struct Bad : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Writing. NaN (an undetermined standard deviation) is written as null.
json num(double v);
json vec(const Eigen::Vector3d& v);
json mat(const Eigen::Matrix3d& m);
json stats(const ResidualStats& s);

// Reading. `nullable` lets null stand for NaN.
const json& field(const json& j, const char* key, const std::string& path);
double getNum(const json& j, const std::string& path, bool nullable);
Eigen::Vector3d getVec(const json& j, const std::string& path, bool nullable);
Eigen::Matrix3d getMat(const json& j, const std::string& path, bool nullable);
ResidualStats getStats(const json& j, const std::string& path);
std::string getString(const json& j, const char* key, const std::string& fallback = {});

}  // namespace tensorcal::calfile
