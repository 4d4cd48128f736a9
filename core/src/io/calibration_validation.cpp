// SPDX-License-Identifier: GPL-3.0-or-later
// The physical sanity of a calibration file's contents, one set of rules for the writers and
// the reader: the sensor corrections and the temperature coefficients.
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"

namespace tensorcal {
namespace {

Status checkEntries(const SensorCorrection& c, const std::string& p, double max_entry,
                    double max_offset_nT, const char* what) {
    auto bad = [&](const std::string& m) { return Status::error(StatusCode::BadInput, p + m); };
    if (!c.P.allFinite()) return bad("P must be finite");
    if (!c.Q_nT.allFinite()) return bad("Q must be finite");
    if (const double big = c.P.cwiseAbs().maxCoeff(); !(big <= max_entry)) {
        std::ostringstream m;
        m << "P has an entry of magnitude " << big << ", over " << max_entry << what;
        return bad(m.str());
    }
    if (!(c.Q_nT.norm() <= max_offset_nT)) {
        std::ostringstream m;
        m << "Q has norm " << c.Q_nT.norm() << " nT, over " << max_offset_nT << " nT"
          << (max_offset_nT == kMaxCorrectionOffset_nT ? ": not a sensor offset" : what);
        return bad(m.str());
    }
    return Status::success();
}

Status checkIdentifiable(const SensorCorrection& c, const std::string& p) {
    auto bad = [&](const std::string& m) { return Status::error(StatusCode::BadInput, p + m); };
    const double det = c.P.determinant();
    if (std::fabs(det) < 1e-12) return bad("P is singular");
    if (!(det >= kMinCorrectionDet && det <= kMaxCorrectionDet)) {
        std::ostringstream m;
        m << "P has determinant " << det << ", outside [" << kMinCorrectionDet << ", "
          << kMaxCorrectionDet << "]: not a sensor correction";
        return bad(m.str());
    }
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(c.P).singularValues();
    const double cond = sv(2) > 0 ? sv(0) / sv(2) : std::numeric_limits<double>::infinity();
    if (!(cond <= kMaxCorrectionCondition)) {
        std::ostringstream m;
        m << "P has condition number " << cond << ", over " << kMaxCorrectionCondition
          << ": not a sensor correction";
        return bad(m.str());
    }
    return Status::success();
}

}  // namespace

Status validateCorrection(const ArrayCorrection& correction, bool identifiable) {
    for (std::size_t k = 0; k < correction.sensors.size(); ++k) {
        const SensorCorrection& c = correction.sensors[k];
        const std::string p = "sensors[" + std::to_string(k) + "].";
        const Status s = identifiable
                             ? checkEntries(c, p, kMaxCorrectionEntry, kMaxCorrectionOffset_nT,
                                            ": not a sensor correction")
                             : checkEntries(c, p, kMaxUndeterminedEntry, kMaxUndeterminedEntry,
                                            ", even for a fit marked not identifiable");
        if (!s.ok()) return s;
        if (identifiable)
            if (Status i = checkIdentifiable(c, p); !i.ok()) return i;
    }
    return Status::success();
}

Status validateTemperatureTerms(const TemperatureTerms& t) {
    auto bad = [](const std::string& m) { return Status::error(StatusCode::BadInput, m); };
    if (!(t.ref_C >= kMinLogTemp_C && t.ref_C <= kMaxLogTemp_C)) {
        std::ostringstream m;
        m << "temp_ref_C " << t.ref_C << " is outside -273.15..1000 degC";
        return bad(m.str());
    }
    for (std::size_t k = 0; k < t.estimated.size(); ++k) {
        if (!t.estimated[k]) continue;
        const std::string p = "sensors[" + std::to_string(k) + "].";
        const Eigen::Vector3d q =
            k < t.Q_temp_nT_per_C.size() ? t.Q_temp_nT_per_C[k] : Eigen::Vector3d::Zero();
        const Eigen::Matrix3d P =
            t.scale && k < t.P_temp_per_C.size() ? t.P_temp_per_C[k] : Eigen::Matrix3d::Zero();
        if (!q.allFinite()) return bad(p + "Q_temp_nT_per_C must be finite");
        if (!P.allFinite()) return bad(p + "P_temp_per_C must be finite");
        if (!t.identifiable) continue;
        if (!(q.norm() <= kMaxTempOffsetDrift_nT_per_C)) {
            std::ostringstream m;
            m << p << "Q_temp_nT_per_C has norm " << q.norm() << " nT/degC, over "
              << kMaxTempOffsetDrift_nT_per_C << " nT/degC: not a sensor's offset drift";
            return bad(m.str());
        }
        if (const double big = P.cwiseAbs().maxCoeff(); !(big <= kMaxTempScaleDrift_per_C)) {
            std::ostringstream m;
            m << p << "P_temp_per_C has an entry of magnitude " << big << " per degC, over "
              << kMaxTempScaleDrift_per_C << " per degC: not a sensor's scale drift";
            return bad(m.str());
        }
    }
    return Status::success();
}

}  // namespace tensorcal
