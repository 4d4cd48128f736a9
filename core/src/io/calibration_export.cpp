// SPDX-License-Identifier: GPL-3.0-or-later
// Calibration exports: C header, CSV, compact JSON. Numbers use std::to_chars' shortest form,
// which reads back bit-identical (as a C literal too, once it has a '.' or an exponent).
#include "tensorcal/calibration_export.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "tensorcal/log_io.h"
#include "tensorcal/message.h"
#include "tensorcal/version.h"

namespace tensorcal {
namespace {

// A C floating literal: "1" -> "1.0", "1e-05" stays; `suffix` "f" for float.
template <typename T>
std::string cLiteral(T v, const char* suffix) {
    char buf[64];
    std::string s(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s + suffix;
}

// Comment text cannot end the comment or carry control characters.
std::string commentSafe(std::string s) {
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    for (std::size_t k = s.find("*/"); k != std::string::npos; k = s.find("*/", k)) s[k + 1] = ' ';
    return s;
}

std::string shortNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

bool isIdentity(const SensorCorrection& c) {
    return c.P == Eigen::Matrix3d::Identity() && c.Q_nT == Eigen::Vector3d::Zero();
}

// Sensor i's temperature coefficients, zero where the term is absent or not estimated.
Eigen::Vector3d qTemp(const CalibrationFile& f, std::size_t i) {
    const auto& t = f.temperature;
    if (!t || i >= t->estimated.size() || !t->estimated[i] || i >= t->Q_temp_nT_per_C.size())
        return Eigen::Vector3d::Zero();
    return t->Q_temp_nT_per_C[i];
}
Eigen::Matrix3d pTemp(const CalibrationFile& f, std::size_t i) {
    const auto& t = f.temperature;
    if (!t || !t->scale || i >= t->estimated.size() || !t->estimated[i] ||
        i >= t->P_temp_per_C.size())
        return Eigen::Matrix3d::Zero();
    return t->P_temp_per_C[i];
}

// "offset+scale", "offset" or "none": which temperature terms the correction carries.
const char* temperatureKind(const CalibrationFile& f) {
    if (!f.temperature) return "none";
    return f.temperature->scale ? "offset+scale" : "offset";
}

// ",value", or "," alone for an unknown (NaN) value.
void appendCell(std::string& out, double v) {
    out += ',';
    if (std::isfinite(v)) out += formatNumber(v);
}

// Every value the C header holds must be a finite float too.
Status checkFinite(const CalibrationFile& f) {
    if (f.correction.sensors.empty())
        return Status::error(StatusCode::BadInput, "the calibration holds no sensors");
    for (std::size_t i = 0; i < f.correction.sensors.size(); ++i) {
        const SensorCorrection& c = f.correction.sensors[i];
        for (int r = 0; r < 3; ++r) {
            for (int k = 0; k < 3; ++k)
                if (!std::isfinite(static_cast<float>(c.P(r, k))))
                    return Status::error(StatusCode::BadInput, "sensor " + std::to_string(i + 1) +
                                                                   ": P[" + std::to_string(r) +
                                                                   "][" + std::to_string(k) +
                                                                   "] is not a finite float");
            if (!std::isfinite(static_cast<float>(c.Q_nT(r))))
                return Status::error(StatusCode::BadInput, "sensor " + std::to_string(i + 1) +
                                                               ": Q[" + std::to_string(r) +
                                                               "] is not a finite float");
        }
    }
    if (f.temperature) {
        if (!std::isfinite(f.temperature->ref_C))
            return Status::error(StatusCode::BadInput, "the temperature reference is not finite");
        for (std::size_t i = 0; i < f.correction.sensors.size(); ++i)
            if (!qTemp(f, i).allFinite() || !pTemp(f, i).allFinite())
                return Status::error(StatusCode::BadInput,
                                     "sensor " + std::to_string(i + 1) +
                                         ": a temperature coefficient is not finite");
    }
    return Status::success();
}

std::string exportedAt(const CalibrationExportSource& source) {
    return source.exported_utc.empty() ? utcNowIso8601() : source.exported_utc;
}

// One C array of per-sensor 3x3 matrices, `at(i)` sensor i's, written as type T.
template <typename T, typename At>
std::string cMatrices(std::size_t n, const std::string& decl, const char* suffix, const char* unit,
                      At at) {
    std::string out = decl + "[" + std::to_string(n) + "][3][3] = {\n";
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Matrix3d P = at(i);
        out += "    {";
        for (int r = 0; r < 3; ++r) {
            out += r ? ", {" : "{";
            for (int k = 0; k < 3; ++k)
                out += (k ? ", " : "") + cLiteral(static_cast<T>(P(r, k)), suffix);
            out += "}";
        }
        out += std::string(i + 1 < n ? "}," : "}") + " /* sensor " + std::to_string(i + 1) + unit +
               " */\n";
    }
    return out + "};\n";
}

// One C array of per-sensor 3-vectors, `at(i)` sensor i's, written as type T.
template <typename T, typename At>
std::string cVectors(std::size_t n, const std::string& decl, const char* suffix, const char* unit,
                     At at) {
    std::string out = decl + "[" + std::to_string(n) + "][3] = {\n";
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d Q = at(i);
        out += "    {";
        for (int k = 0; k < 3; ++k) out += (k ? ", " : "") + cLiteral(static_cast<T>(Q(k)), suffix);
        out += std::string(i + 1 < n ? "}," : "}") + " /* sensor " + std::to_string(i + 1) + unit +
               " */\n";
    }
    return out + "};\n";
}

template <typename T>
std::string cArrays(const CalibrationFile& f, const char* type, const char* suffix,
                    const char* name_suffix) {
    const std::size_t n = f.correction.sensors.size();
    const std::string decl = std::string("static const ") + type + " tensorcal_";
    return cMatrices<T>(n, decl + "P" + name_suffix, suffix, "",
                        [&](std::size_t i) { return f.correction.sensors[i].P; }) +
           cVectors<T>(n, decl + "Q" + name_suffix, suffix, ", nT",
                       [&](std::size_t i) { return f.correction.sensors[i].Q_nT; });
}

// The temperature arrays: always present, zeros without a temperature model, so firmware
// compiles one formula whatever the calibration held.
std::string cTemperatureArrays(const CalibrationFile& f) {
    const std::size_t n = f.correction.sensors.size();
    const double ref_C = f.temperature ? f.temperature->ref_C : 0.0;
    std::string out = "/* Temperature terms: " + std::string(temperatureKind(f)) +
                      ". corrected = (P + P_temp dT) m + Q + Q_temp dT, dT = T - T_ref. */\n";
    out += "#define TENSORCAL_HAS_TEMPERATURE " + std::string(f.temperature ? "1" : "0") + "\n";
    out += "static const double tensorcal_temp_ref_C = " + cLiteral(ref_C, "") + ";\n";
    out += cVectors<double>(n, "static const double tensorcal_Q_temp", "", ", nT per degC",
                            [&](std::size_t i) { return qTemp(f, i); });
    out += cMatrices<double>(n, "static const double tensorcal_P_temp", "", ", per degC",
                             [&](std::size_t i) { return pTemp(f, i); });
    return out;
}

}  // namespace

const char* toString(CalibrationExportFormat format) {
    switch (format) {
        case CalibrationExportFormat::CHeader:
            return "c-header";
        case CalibrationExportFormat::Csv:
            return "csv";
        case CalibrationExportFormat::Json:
            return "json";
    }
    return "json";
}

bool parseCalibrationExportFormat(const std::string& text, CalibrationExportFormat* out) {
    for (CalibrationExportFormat f : {CalibrationExportFormat::CHeader,
                                      CalibrationExportFormat::Csv, CalibrationExportFormat::Json})
        if (text == toString(f)) {
            *out = f;
            return true;
        }
    return false;
}

CalibrationOutcome exportedOutcome(const CalibrationFile& f) {
    // A file older than the "outcome" key reads as calibrated: its identifiable flag decides.
    if (f.outcome == CalibrationOutcome::Calibrated && !f.identifiable)
        return CalibrationOutcome::NotIdentifiable;
    return f.outcome;
}

std::string calibrationOutcome(const CalibrationFile& f) {
    const std::string ct = "C_T RMS " + shortNumber(f.ct_before.rms) + " -> " +
                           shortNumber(f.ct_after.rms) + " nT/m, max " +
                           shortNumber(f.ct_before.max) + " -> " + shortNumber(f.ct_after.max) +
                           " nT/m";
    const std::string stats =
        f.samples > 0 ? ct : "no fit statistics: " + commentSafe(joinEnglish(f.verdict));
    switch (exportedOutcome(f)) {
        case CalibrationOutcome::Calibrated:
            return "calibrated; " + stats;
        case CalibrationOutcome::NotIdentifiable:
            return "NOT identifiable (the data do not determine the fit; do not use it); " + stats;
        case CalibrationOutcome::NotConverged:
            return "NOT converged (the solver stopped short; do not use it); " + stats;
        case CalibrationOutcome::MadeWorse:
            return "MADE WORSE (the residual grew; do not use it); " + stats;
        case CalibrationOutcome::Cancelled:
            return "CANCELLED (the fit was stopped; do not use it); " + stats;
        case CalibrationOutcome::Failed:
            return "FAILED (no fit ran; do not use it); " + stats;
    }
    return "FAILED; " + stats;
}

CalibrationExportText calibrationCHeader(const CalibrationFile& f,
                                         const CalibrationExportSource& source) {
    CalibrationExportText out;
    out.status = checkFinite(f);
    if (!out.status.ok()) return out;
    const std::size_t n = f.correction.sensors.size();
    std::string& h = out.text;
    h = "/* TensorCal calibration for on-device correction, per sensor i:\n"
        " *   corrected = (tensorcal_P[i] + tensorcal_P_temp[i] dT) * measured\n"
        " *               + tensorcal_Q[i] + tensorcal_Q_temp[i] dT   (field in nT)\n"
        " * with dT = T - tensorcal_temp_ref_C (degC); the temperature arrays are zero when\n"
        " * the calibration has no temperature model (TENSORCAL_HAS_TEMPERATURE 0).\n"
        " * Sensors in id order (index 0 = sensor 1); an uncalibrated or reference sensor\n"
        " * has the identity. The _f arrays are the same values rounded to float.\n";
    for (std::size_t i = 0; i < n; ++i)
        if (isIdentity(f.correction.sensors[i]))
            h += " * Sensor " + std::to_string(i + 1) + ": identity.\n";
    h += " *\n";
    h += " * Exported " + exportedAt(source) + " by tensorcal-cli export, TensorCal " +
         versionString() + ".\n";
    h += " * Calibration file: " + commentSafe(source.calibration_path) + "\n";
    if (!source.calibration_sha256.empty()) h += " *   SHA-256 " + source.calibration_sha256 + "\n";
    h += " * Created " + commentSafe(f.created_utc) + " by TensorCal " +
         commentSafe(f.software_version) + "\n";
    h += " * Source log: " + (f.log_path.empty() ? "(not recorded)" : commentSafe(f.log_path)) +
         "\n";
    h += " *   SHA-256 " + (f.log_sha256.empty() ? "(not recorded)" : commentSafe(f.log_sha256)) +
         "\n";
    h += " * Fit: model " + std::string(toString(f.model)) + ", objective " +
         toString(f.objective) +
         (f.ct_residual ? std::string(" (") + toString(*f.ct_residual) + ")" : std::string()) +
         ", pipeline " + toString(f.pipeline) + ", seed " + std::to_string(f.seed) + ", " +
         std::to_string(f.samples) + " samples\n";
    h += " * Outcome: " + calibrationOutcome(f) + "\n";
    if (!f.verdict.empty()) h += " * Verdict: " + commentSafe(joinEnglish(f.verdict)) + "\n";
    for (const Message& w : f.warnings) h += " * Warning: " + commentSafe(renderEnglish(w)) + "\n";
    h += std::string(" * Temperature terms: ") + temperatureKind(f) +
         (f.temperature ? " about " + shortNumber(f.temperature->ref_C) + " degC" : "") +
         " (tensorcal_temp_ref_C, tensorcal_Q_temp, tensorcal_P_temp)\n";
    h += " */\n"
         "#ifndef TENSORCAL_CALIBRATION_H\n"
         "#define TENSORCAL_CALIBRATION_H\n\n";
    // The macro for array sizes (a static const int is not a constant expression in C).
    h += "#define TENSORCAL_SENSOR_COUNT " + std::to_string(n) + "\n";
    h += "static const int tensorcal_sensor_count = TENSORCAL_SENSOR_COUNT;\n";
    h += std::string("/* 0: the data did not determine this calibration; do not rely on it. */\n") +
         "static const int tensorcal_identifiable = " + (f.identifiable ? "1" : "0") + ";\n";
    const CalibrationOutcome outcome = exportedOutcome(f);
    h += std::string(
             "/* 1 only for the outcome \"calibrated\"; 0: do not use this calibration. */\n") +
         "static const int tensorcal_calibrated = " +
         (outcome == CalibrationOutcome::Calibrated ? "1" : "0") + ";\n" +
         "static const char tensorcal_outcome[] = \"" + toString(outcome) + "\";\n\n";
    h += cArrays<double>(f, "double", "", "");
    h += "\n";
    h += cArrays<float>(f, "float", "f", "_f");
    h += "\n" + cTemperatureArrays(f);
    h += "\n#endif /* TENSORCAL_CALIBRATION_H */\n";
    return out;
}

CalibrationExportText calibrationCsv(const CalibrationFile& f) {
    CalibrationExportText out;
    if (f.correction.sensors.empty()) {
        out.status = Status::error(StatusCode::BadInput, "the calibration holds no sensors");
        return out;
    }
    static const char* kAxis = "xyz";
    std::string& s = out.text;
    s = "sensor";
    for (const char* what : {"P", "P_sd"}) {
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) s += std::string(",") + what + "_" + kAxis[r] + kAxis[k];
        for (int r = 0; r < 3; ++r)
            s += std::string(",") + (what[1] ? "Q_sd_" : "Q_") + kAxis[r] + "_nT";
    }
    for (int r = 0; r < 3; ++r) s += std::string(",scale_") + kAxis[r];
    s += ",nonorthogonality_xy_deg,nonorthogonality_xz_deg,nonorthogonality_yz_deg";
    for (int r = 0; r < 3; ++r) s += std::string(",misalignment_") + kAxis[r] + "_deg";
    for (int r = 0; r < 3; ++r) s += std::string(",offset_") + kAxis[r] + "_nT";
    s += ",temperature_terms,temp_ref_C";
    for (int r = 0; r < 3; ++r) s += std::string(",Q_temp_") + kAxis[r] + "_nT_per_C";
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) s += std::string(",P_temp_") + kAxis[r] + kAxis[k] + "_per_C";
    s += ",outcome\n";
    const std::string outcome = toString(exportedOutcome(f));
    for (std::size_t i = 0; i < f.correction.sensors.size(); ++i) {
        const SensorCorrection& c = f.correction.sensors[i];
        const SensorCorrection sd =
            i < f.correction_sd.sensors.size()
                ? f.correction_sd.sensors[i]
                : SensorCorrection{Eigen::Matrix3d::Constant(NAN), Eigen::Vector3d::Constant(NAN)};
        const PhysicalErrors e = i < f.physical.size() ? f.physical[i] : decompose(c);
        s += std::to_string(i + 1);
        for (const SensorCorrection* m : {&c, &sd}) {
            for (int r = 0; r < 3; ++r)
                for (int k = 0; k < 3; ++k) appendCell(s, m->P(r, k));
            for (int r = 0; r < 3; ++r) appendCell(s, m->Q_nT(r));
        }
        for (const Eigen::Vector3d* v :
             {&e.scale, &e.nonorthogonality_deg, &e.misalignment_deg, &e.offset_nT})
            for (int r = 0; r < 3; ++r) appendCell(s, (*v)(r));
        s += std::string(",") + temperatureKind(f);
        appendCell(s, f.temperature ? f.temperature->ref_C : 0.0);
        const Eigen::Vector3d qt = qTemp(f, i);
        const Eigen::Matrix3d pt = pTemp(f, i);
        for (int r = 0; r < 3; ++r) appendCell(s, qt(r));
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) appendCell(s, pt(r, k));
        s += "," + outcome + '\n';
    }
    return out;
}

static nlohmann::ordered_json temperatureJson(const CalibrationFile& f) {
    if (!f.temperature) return nullptr;
    return {{"kind", temperatureKind(f)},
            {"ref_C", f.temperature->ref_C},
            {"span_C", f.temperature->span_C},
            {"identifiable", f.temperature->identifiable}};
}

CalibrationExportText calibrationCorrectionJson(const CalibrationFile& f,
                                                const CalibrationExportSource& source) {
    using json = nlohmann::ordered_json;
    CalibrationExportText out;
    out.status = checkFinite(f);
    if (!out.status.ok()) return out;
    json sensors = json::array();
    for (std::size_t i = 0; i < f.correction.sensors.size(); ++i) {
        const SensorCorrection& c = f.correction.sensors[i];
        json P = json::array();
        for (int r = 0; r < 3; ++r) P.push_back({c.P(r, 0), c.P(r, 1), c.P(r, 2)});
        json sensor = {{"id", i + 1}, {"P", P}, {"Q_nT", {c.Q_nT(0), c.Q_nT(1), c.Q_nT(2)}}};
        if (f.temperature) {
            const Eigen::Vector3d qt = qTemp(f, i);
            const Eigen::Matrix3d pt = pTemp(f, i);
            json Pt = json::array();
            for (int r = 0; r < 3; ++r) Pt.push_back({pt(r, 0), pt(r, 1), pt(r, 2)});
            sensor["Q_temp_nT_per_C"] = {qt(0), qt(1), qt(2)};
            sensor["P_temp_per_C"] = Pt;
        }
        sensors.push_back(sensor);
    }
    const json j = {
        {"format", "tensorcal-correction"},
        {"version", 1},
        {"correction",
         f.temperature ? "corrected = (P + P_temp_per_C dT) * measured + Q_nT + Q_temp_nT_per_C "
                         "dT, dT = T - temperature_terms.ref_C, per sensor"
                       : "corrected = P * measured + Q_nT, per sensor"},
        {"provenance",
         {{"exported_utc", exportedAt(source)},
          {"exported_by", std::string("TensorCal ") + versionString()},
          {"calibration_path", source.calibration_path},
          {"calibration_sha256", source.calibration_sha256},
          {"created_utc", f.created_utc},
          {"software_version", f.software_version},
          {"log_path", f.log_path},
          {"log_sha256", f.log_sha256},
          {"identifiable", f.identifiable},
          {"outcome", toString(exportedOutcome(f))},
          {"outcome_text", calibrationOutcome(f)}}},
        {"temperature_terms", temperatureJson(f)},
        {"sensors", sensors},
    };
    out.text = j.dump(2) + "\n";
    return out;
}

CalibrationExportText exportCalibration(const CalibrationFile& file, CalibrationExportFormat format,
                                        const CalibrationExportSource& source) {
    switch (format) {
        case CalibrationExportFormat::CHeader:
            return calibrationCHeader(file, source);
        case CalibrationExportFormat::Csv:
            return calibrationCsv(file);
        case CalibrationExportFormat::Json:
            return calibrationCorrectionJson(file, source);
    }
    return calibrationCorrectionJson(file, source);
}

}  // namespace tensorcal
