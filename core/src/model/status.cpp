// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/status.h"
#include "tensorcal/version.h"

namespace tensorcal {

const char* toString(StatusCode code) {
    switch (code) {
        case StatusCode::Ok:
            return "ok";
        case StatusCode::BadInput:
            return "bad input";
        case StatusCode::NotIdentifiable:
            return "not identifiable";
        case StatusCode::NotConverged:
            return "not converged";
        case StatusCode::Cancelled:
            return "cancelled";
        case StatusCode::IoError:
            return "i/o error";
    }
    return "unknown";
}

Message messageOf(const Status& status) {
    if (status.detail) return *status.detail;
    return genericMessage(status.message, status.ok() ? Severity::Info : Severity::Warning);
}

const char* versionString() {
    return TENSORCAL_VERSION;
}

}  // namespace tensorcal
