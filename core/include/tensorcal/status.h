// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Result status shared by every core API: no exceptions cross the core boundary.
#include <optional>
#include <string>

#include "tensorcal/message.h"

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
    std::string message;            // English (renderEnglish of detail when there is one)
    std::optional<Message> detail;  // the message as data, for other languages

    bool ok() const { return code == StatusCode::Ok; }
    static Status success() { return {}; }
    static Status error(StatusCode c, std::string msg) { return {c, std::move(msg), {}}; }
    static Status error(StatusCode c, Message m) {
        std::string text = renderEnglish(m);
        return {c, std::move(text), std::move(m)};
    }
};

// The status's message as data: its detail, or its English words as a Generic message.
Message messageOf(const Status& status);

const char* toString(StatusCode code);

}  // namespace tensorcal
