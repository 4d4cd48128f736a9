// SPDX-License-Identifier: GPL-3.0-or-later
#include "xyz_output.h"

#include <iostream>
#include <vector>

#include "command.h"
#include "tensorcal/calibration_export.h"
#include "tensorcal/log_io.h"
#include "tensorcal/message.h"
#include "tensorcal/xyz_export.h"

namespace tensorcal::cli {

int writeXyzOutput(const std::string& out, const Dataset& corrected, const CalibrationFile& cal,
                   const std::string& log_path) {
    // The log's metadata (calibration, calibration_sha256, corrected) follows these lines.
    const std::vector<std::string> provenance = {
        "source_log=" + log_path,
        "source_log_sha256=" + sha256File(log_path),
        "calibration_created_utc=" + cal.created_utc + " by TensorCal " + cal.software_version,
        "calibration_fitted_to_log_sha256=" + cal.log_sha256,
        "calibration_outcome=" + calibrationOutcome(cal),
        "correction=B = P B_measured + Q per sensor (nT); tensor completed by curl and "
        "divergence"};
    const XyzWriteResult r = writeGeosoftXyz(out, corrected, provenance);
    if (!r.status.ok()) {
        std::cerr << "apply: " << r.status.message << "\n";
        return kBadInput;
    }
    if (corrected.geometry.hasTensor() && r.tensor_rows == 0)
        std::cerr << "apply: warning: "
                  << renderEnglish(makeMessage(MessageCode::XyzNoTensorRows,
                                               {MessageArg::str("file", log_path)}))
                  << "\n";
    std::cerr << "apply: wrote " << r.rows << " corrected samples (" << r.tensor_rows
              << " with a tensor) to " << out << " (Geosoft XYZ)\n";
    return kOk;
}

}  // namespace tensorcal::cli
