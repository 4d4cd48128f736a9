// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Result status shared by every core API: no exceptions cross the core boundary.
#include <string>

namespace tensorcal {

enum class StatusCode {
    Ok = 0,
    BadInput,         // malformed file, invalid options, missing columns
    NotIdentifiable,  // the data cannot determine the parameters
    NotConverged,     // the solver stopped before its tolerances
    Cancelled,        // the caller's cancel flag was raised
    IoError,          // the file system refused
};

struct Status {
    StatusCode code = StatusCode::Ok;
    std::string message;

    bool ok() const { return code == StatusCode::Ok; }
    static Status success() { return {}; }
    static Status error(StatusCode c, std::string msg) { return {c, std::move(msg)}; }
};

const char* toString(StatusCode code);

}  // namespace tensorcal
