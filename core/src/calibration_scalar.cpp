// The scalar and full models (in progress).
#include "calibration_internal.h"

namespace tensorcal::detail {
CalibrationResult calibrateScalar(const CalibrationData&, const CalibrationOptions&) {
    CalibrationResult r;
    r.status = Status::error(StatusCode::BadInput, "scalar model not available yet");
    return r;
}
CalibrationResult calibrateFull(const CalibrationData&, const CalibrationOptions&) {
    CalibrationResult r;
    r.status = Status::error(StatusCode::BadInput, "full model not available yet");
    return r;
}
}  // namespace tensorcal::detail
