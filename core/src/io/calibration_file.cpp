// SPDX-License-Identifier: GPL-3.0-or-later
// Calibration file JSON v1 (nlohmann-json): its exceptions become a Status, none leaves core.
#include "tensorcal/calibration_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/LU>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/calibration_file_terms.h"
#include "io/calibration_json.h"
#include "io/message_json.h"
#include "io/preparation_json.h"
#include "tensorcal/log_io.h"
#include "tensorcal/version.h"

namespace tensorcal {
using namespace calfile;  // json, Bad and the get/put helpers
namespace {

constexpr const char* kFormat = "tensorcal-calibration";

// Local names: the file format must not change when an enum's display name does.
const char* objectiveName(Objective o) {
    switch (o) {
        case Objective::Components:
            return "components";
        case Objective::CT:
            return "ct";
        case Objective::I1:
            return "i1";
        case Objective::Scalar:
            return "scalar";
    }
    return "components";
}
const char* pipelineName(Pipeline p) {
    switch (p) {
        case Pipeline::Default:
            return "default";
        case Pipeline::Linear:
            return "linear";
        case Pipeline::LM:
            return "lm";
        case Pipeline::DALM:
            return "da-lm";
    }
    return "linear";
}
template <typename E>
bool byName(const std::string& text, E* out, const char* (*name)(E), std::initializer_list<E> all) {
    for (E e : all)
        if (text == name(e)) {
            *out = e;
            return true;
        }
    return false;
}

bool isUtf8(const std::string& s) {
    try {
        (void)json(s).dump();
        return true;
    } catch (const json::type_error&) {
        return false;
    }
}
std::string hexBytes(const std::string& s) {
    static const char* kHex = "0123456789abcdef";
    std::string out;
    for (unsigned char c : s) {
        out += kHex[c >> 4];
        out += kHex[c & 15];
    }
    return out;
}
bool fromHex(const std::string& hex, std::string* out) {
    auto digit = [](char c) {
        return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    };
    if (hex.size() % 2) return false;
    out->clear();
    for (std::size_t k = 0; k < hex.size(); k += 2) {
        const int hi = digit(hex[k]), lo = digit(hex[k + 1]);
        if (hi < 0 || lo < 0) return false;
        out->push_back(static_cast<char>(hi * 16 + lo));
    }
    return true;
}

Message getMessage(const json& j, const std::string& path) {
    Message m;
    std::string why;
    if (!detail::messageFromJson(j, path, &m, &why)) throw Bad(why);
    return m;
}
std::vector<Message> getMessages(const json& j, const std::string& path) {
    if (!j.is_array()) throw Bad(path + " must be an array");
    std::vector<Message> out;
    for (std::size_t k = 0; k < j.size(); ++k)
        out.push_back(getMessage(j[k], path + "[" + std::to_string(k) + "]"));
    return out;
}
// "messages" (newer files) replaces the text-only verdict, warnings and reason.
void readMessages(const json& j, CalibrationFile& f) {
    if (!j.is_object()) throw Bad("messages must be an object");
    if (j.contains("pipeline_reason") && !j["pipeline_reason"].is_null())
        f.pipeline_reason = getMessage(j["pipeline_reason"], "messages.pipeline_reason");
    if (j.contains("verdict")) f.verdict = getMessages(j["verdict"], "messages.verdict");
    if (j.contains("warnings")) f.warnings = getMessages(j["warnings"], "messages.warnings");
    if (f.warnings.size() > kMaxCalibrationWarnings)
        throw Bad(std::to_string(f.warnings.size()) + " warnings; at most " +
                  std::to_string(kMaxCalibrationWarnings) + " are read");
}

// A path is bytes: one that is not UTF-8 goes in hex beside its readable form.
json logJson(const CalibrationFile& f) {
    json log = {{"path", f.log_path}, {"sha256", f.log_sha256}};
    if (!isUtf8(f.log_path)) {
        log["path"] = json(f.log_path).dump(-1, ' ', false, json::error_handler_t::replace);
        log["path"] = json::parse(log["path"].get<std::string>());  // the U+FFFD form
        log["path_bytes"] = hexBytes(f.log_path);
    }
    return log;
}

void fillProvenance(CalibrationFile& f, const CalibrationProvenance& info) {
    f.geometry = info.geometry;
    f.log_path = info.log_path;
    f.log_sha256 = info.log_sha256;
    if (f.log_sha256.empty() && !info.log_path.empty()) f.log_sha256 = sha256File(info.log_path);
    f.software_version = info.software_version.empty() ? versionString() : info.software_version;
    f.created_utc = info.created_utc.empty() ? utcNowIso8601() : info.created_utc;
    if (info.preparation && !info.preparation->trivial()) f.preparation = info.preparation;
    f.session = info.session;
}

void fitToGeometry(CalibrationFile& f) {
    const int n = f.geometry.sensorCount();
    f.correction.sensors.resize(n);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    SensorCorrection unknown;
    unknown.P.setConstant(nan);
    unknown.Q_nT.setConstant(nan);
    f.correction_sd.sensors.resize(n, unknown);
    f.physical.clear();
    for (const SensorCorrection& c : f.correction.sensors) f.physical.push_back(decompose(c));
}

}  // namespace

std::string utcNowIso8601() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buffer;
}

CalibrationFile makeCalibrationFile(const CalibrationResult& r, const CalibrationProvenance& info) {
    CalibrationFile f;
    fillProvenance(f, info);
    f.correction = r.correction;
    f.correction_sd = r.correction_sd;
    f.model = r.model;
    f.objective = r.objective;
    f.pipeline = r.pipeline_used;
    f.pipeline_reason = r.pipeline_reason;
    f.seed = info.seed.value_or(r.seed);
    f.identifiable = r.identifiable;
    f.outcome = r.outcome;
    f.verdict = r.verdict;
    f.warnings = r.warnings;
    f.loss = r.loss;
    f.robust_scale = r.robust_scale;
    f.outliers = int(r.outliers.size());
    f.balance = r.balance;
    f.validation = r.validation;
    f.stages = r.stages;
    f.invariant_constant = r.invariant_constant;
    f.ct_residual = r.ct_residual;
    f.ct_before = r.ct_before;
    f.ct_after = r.ct_after;
    f.field_before = r.field_before;
    f.field_after = r.field_after;
    f.field = r.field;
    f.final_cost = r.final_cost;
    f.noise_sigma = r.noise_sigma;
    f.condition_number = r.condition_number;
    f.samples = r.samples;
    f.site_gradient = r.site_gradient;
    f.temperature = r.temperature;
    fitToGeometry(f);
    return f;
}

CalibrationFile makeTruthCalibrationFile(const ArrayCorrection& truth,
                                         const CalibrationProvenance& info) {
    CalibrationFile f;
    fillProvenance(f, info);
    f.correction = truth;
    f.model = ModelKind::Full;
    f.seed = info.seed.value_or(0);
    f.verdict = {makeMessage(MessageCode::CalTruthVerdict)};
    fitToGeometry(f);
    for (auto& sd : f.correction_sd.sensors) {  // exact by construction
        sd.P.setZero();
        sd.Q_nT.setZero();
    }
    return f;
}

std::string calibrationFileText(const CalibrationFile& f) {
    json sensors = json::array();
    for (std::size_t i = 0; i < f.correction.sensors.size(); ++i) {
        const SensorCorrection& c = f.correction.sensors[i];
        const SensorCorrection sd =
            i < f.correction_sd.sensors.size() ? f.correction_sd.sensors[i] : SensorCorrection{};
        const PhysicalErrors e = i < f.physical.size() ? f.physical[i] : decompose(c);
        sensors.push_back({{"id", i + 1},
                           {"P", mat(c.P)},
                           {"Q", vec(c.Q_nT)},
                           {"P_sd", mat(sd.P)},
                           {"Q_sd", vec(sd.Q_nT)},
                           {"scale", vec(e.scale)},
                           {"nonorthogonality_deg", vec(e.nonorthogonality_deg)},
                           {"misalignment_deg", vec(e.misalignment_deg)},
                           {"offset_nT", vec(e.offset_nT)}});
        writeSensorTemperature(sensors.back(), f, i);
    }
    json positions = json::array();
    for (const auto& p : f.geometry.positions_m) positions.push_back(vec(p));
    json warnings = json::array(), warning_messages = json::array(), verdict = json::array();
    for (const Message& m : f.warnings) {
        warnings.push_back(renderEnglish(m));
        warning_messages.push_back(detail::messageJson(m));
    }
    for (const Message& m : f.verdict) verdict.push_back(detail::messageJson(m));
    json j = {
        {"format", kFormat},
        {"version", kCalibrationFileVersion},
        {"software_version", f.software_version},
        {"created_utc", f.created_utc},
        {"log", logJson(f)},
        {"geometry",
         {{"layout", toString(f.geometry.layout)},
          {"baseline_m", f.geometry.baseline_m},
          {"positions_m", positions}}},
        {"model", toString(f.model)},
        {"objective", objectiveName(f.objective)},
        {"pipeline", pipelineName(f.pipeline)},
        {"pipeline_reason", f.pipeline_reason ? renderEnglish(*f.pipeline_reason) : ""},
        {"ct_residual", f.ct_residual ? json(toString(*f.ct_residual)) : json(nullptr)},
        {"seed", f.seed},
        {"identifiable", f.identifiable},
        {"outcome", toString(f.outcome)},
        {"verdict", joinEnglish(f.verdict)},
        {"warnings", warnings},
        {"messages",
         {{"pipeline_reason",
           f.pipeline_reason ? detail::messageJson(*f.pipeline_reason) : json(nullptr)},
          {"verdict", verdict},
          {"warnings", warning_messages}}},
        {"stages", stagesJson(f.stages)},
        {"invariant_constant", f.invariant_constant ? num(*f.invariant_constant) : json(nullptr)},
        {"residuals",
         {{"ct_before_nT_m", stats(f.ct_before)},
          {"ct_after_nT_m", stats(f.ct_after)},
          {"field_before_nT", stats(f.field_before)},
          {"field_after_nT", stats(f.field_after)}}},
        {"fit",
         {{"final_cost", num(f.final_cost)},
          {"noise_sigma", num(f.noise_sigma)},
          {"condition_number", num(f.condition_number)},
          {"samples", f.samples},
          {"loss", toString(f.loss)},
          {"balance", toString(f.balance)},
          {"robust_scale", num(f.robust_scale)},
          {"outliers", f.outliers}}},
        {"validation", validationJson(f.validation)},
        {"preparation", f.preparation ? detail::preparationJson(*f.preparation) : json(nullptr)},
        {"sensors", sensors},
    };
    writeSiteAndTemperature(j, f);
    writeSession(j, f);
    // Other text not UTF-8 (a warning quoting a column, say) is written with U+FFFD.
    return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

Status writeCalibrationFile(const std::string& path, const CalibrationFile& file) {
    if (Status s = validateCorrection(file.correction, file.identifiable); !s.ok()) {
        s.message = path + ": not written: " + s.message;
        return s;
    }
    // The reader's own rules on the very text (a few kB): what TensorCal writes reads back.
    const std::string text = calibrationFileText(file);
    if (CalibrationFileResult back = parseCalibrationFile(text, path); !back.status.ok()) {
        std::string why = back.status.message;
        if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);
        return Status::error(StatusCode::BadInput,
                             path + ": not written: no reader would take it back: " + why);
    }
    return writeFileAtomically(path, text);
}

Status writeCalibrationFile(const std::string& path, const CalibrationResult& result,
                            const CalibrationProvenance& info) {
    return writeCalibrationFile(path, makeCalibrationFile(result, info));
}

CalibrationFileResult parseCalibrationFile(std::string_view text, const std::string& name) {
    CalibrationFileResult out;
    json j;
    try {
        j = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        // Report FILE:LINE:COL like the log reader; nlohmann gives the byte offset.
        std::size_t line = 1, col = 1;
        for (std::size_t k = 0; k + 1 < e.byte && k < text.size(); ++k, ++col)
            if (text[k] == '\n') {
                ++line;
                col = 0;
            }
        std::string what = e.what();
        const auto colon = what.find(": ");
        if (colon != std::string::npos) what = what.substr(colon + 2);
        out.status = Status::error(StatusCode::BadInput, name + ":" + std::to_string(line) + ":" +
                                                             std::to_string(col) +
                                                             ": not valid JSON: " + what);
        return out;
    } catch (const json::exception& e) {  // e.g. a number too large for a double
        out.status = Status::error(StatusCode::BadInput, name + ": not valid JSON: " + e.what());
        return out;
    }
    CalibrationFile& f = out.file;
    try {
        if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
            throw Bad("not a TensorCal calibration file (expected \"format\": \"" +
                      std::string(kFormat) + "\")");
        const json& v = field(j, "version", "");
        if (!v.is_number()) throw Bad("version must be a number");
        const double version = v.get<double>();
        if (!std::isfinite(version) || std::floor(version) != kCalibrationFileVersion) {
            std::ostringstream msg;
            msg << "calibration file version " << v.dump() << " is not supported (this TensorCal "
                << versionString() << " reads version " << kCalibrationFileVersion << ")";
            throw Bad(msg.str());
        }
        f.version = kCalibrationFileVersion;
        f.software_version = getString(j, "software_version");
        f.created_utc = getString(j, "created_utc");
        if (j.contains("log") && j["log"].is_object()) {
            f.log_path = getString(j["log"], "path");
            f.log_sha256 = getString(j["log"], "sha256");
            if (const std::string hex = getString(j["log"], "path_bytes"); !hex.empty())
                if (!fromHex(hex, &f.log_path)) throw Bad("log.path_bytes must be hex digits");
        }
        readSession(j, f);
        const json& g = field(j, "geometry", "");
        Layout layout = Layout::Cross;
        const std::string layout_text = getString(g, "layout", "cross");
        if (!parseLayout(layout_text, &layout))
            throw Bad("geometry.layout '" + layout_text + "' is not cross or single");
        if (layout == Layout::Cross) {
            const double b =
                getNum(field(g, "baseline_m", "geometry."), "geometry.baseline_m", false);
            if (b <= 0.0) throw Bad("geometry.baseline_m must be positive");
            if (!baselineInRange(b))
                throw Bad(std::string("geometry.baseline_m must be within ") + kBaselineRangeText);
            f.geometry = crossGeometry(b);
        } else {
            f.geometry = singleGeometry();
        }
        const std::string model = getString(j, "model", "paper");
        if (!parseModel(model, &f.model)) throw Bad("unknown model '" + model + "'");
        const std::string objective = getString(j, "objective", "components");
        if (!byName(objective, &f.objective, objectiveName,
                    {Objective::Components, Objective::CT, Objective::I1, Objective::Scalar}))
            throw Bad("unknown objective '" + objective + "'");
        const std::string pipeline = getString(j, "pipeline", "linear");
        if (!byName(pipeline, &f.pipeline, pipelineName,
                    {Pipeline::Default, Pipeline::Linear, Pipeline::LM, Pipeline::DALM}))
            throw Bad("unknown pipeline '" + pipeline + "'");
        if (const std::string reason = getString(j, "pipeline_reason"); !reason.empty())
            f.pipeline_reason = genericMessage(reason, Severity::Info);
        if (j.contains("ct_residual") && !j["ct_residual"].is_null()) {
            const std::string ctr = getString(j, "ct_residual");
            CtResidual parsed;
            if (!parseCtResidual(ctr, &parsed)) throw Bad("unknown ct_residual '" + ctr + "'");
            f.ct_residual = parsed;
        }
        if (j.contains("seed") && j["seed"].is_number_unsigned())
            f.seed = j["seed"].get<std::uint64_t>();
        const json& ident = field(j, "identifiable", "");
        if (!ident.is_boolean()) throw Bad("identifiable must be true or false");
        f.identifiable = ident.get<bool>();
        if (const std::string verdict = getString(j, "verdict"); !verdict.empty())
            f.verdict = {genericMessage(verdict, Severity::Info)};
        f.outcome =
            f.identifiable ? CalibrationOutcome::Calibrated : CalibrationOutcome::NotIdentifiable;
        if (j.contains("outcome")) {
            const std::string outcome = getString(j, "outcome");
            if (!parseOutcome(outcome, &f.outcome)) throw Bad("unknown outcome '" + outcome + "'");
        }
        if (j.contains("warnings")) {
            if (!j["warnings"].is_array()) throw Bad("warnings must be an array of strings");
            if (j["warnings"].size() > kMaxCalibrationWarnings)
                throw Bad(std::to_string(j["warnings"].size()) + " warnings; at most " +
                          std::to_string(kMaxCalibrationWarnings) + " are read");
            for (const json& w : j["warnings"]) {
                if (!w.is_string()) throw Bad("warnings must be an array of strings");
                f.warnings.push_back(genericMessage(w.get<std::string>()));
            }
        }
        if (j.contains("messages")) readMessages(j["messages"], f);
        if (j.contains("stages")) f.stages = readStages(j["stages"]);
        if (j.contains("invariant_constant") && !j["invariant_constant"].is_null())
            f.invariant_constant = getNum(j["invariant_constant"], "invariant_constant", false);
        if (j.contains("residuals") && j["residuals"].is_object()) {
            const json& r = j["residuals"];
            auto opt = [&](const char* key) { return r.contains(key) ? r[key] : json(nullptr); };
            f.ct_before = getStats(opt("ct_before_nT_m"), "residuals.ct_before_nT_m");
            f.ct_after = getStats(opt("ct_after_nT_m"), "residuals.ct_after_nT_m");
            f.field_before = getStats(opt("field_before_nT"), "residuals.field_before_nT");
            f.field_after = getStats(opt("field_after_nT"), "residuals.field_after_nT");
        }
        if (j.contains("fit") && j["fit"].is_object()) {
            const json& fit = j["fit"];
            auto opt = [&](const char* key) {
                return fit.contains(key) ? getNum(fit[key], std::string("fit.") + key, true) : 0.0;
            };
            f.final_cost = opt("final_cost");
            f.noise_sigma = opt("noise_sigma");
            f.condition_number = opt("condition_number");
            if (fit.contains("samples") && fit["samples"].is_number_integer())
                f.samples = fit["samples"].get<int>();
            f.robust_scale = opt("robust_scale");
            if (fit.contains("outliers")) {
                const json& o = fit["outliers"];
                if (!o.is_number_integer() || o.get<long long>() < 0 ||
                    o.get<long long>() > std::numeric_limits<int>::max())
                    throw Bad("fit.outliers must be a count");
                f.outliers = int(o.get<long long>());
            }
            if (fit.contains("loss")) {
                const std::string loss = getString(fit, "loss");
                if (!parseRobustLoss(loss, &f.loss)) throw Bad("unknown fit.loss '" + loss + "'");
            }
            if (fit.contains("balance")) {
                const std::string b = getString(fit, "balance");
                if (!parseBalance(b, &f.balance)) throw Bad("unknown fit.balance '" + b + "'");
            }
        }
        if (j.contains("preparation") && !j["preparation"].is_null()) {
            std::string why;
            f.preparation.emplace();
            if (!detail::preparationFromJson(j["preparation"], &*f.preparation, &why))
                throw Bad(why);
        }
        if (j.contains("validation") && !j["validation"].is_null())
            f.validation = readValidation(j["validation"]);
        const json& sensors = field(j, "sensors", "");
        const int n = f.geometry.sensorCount();
        if (!sensors.is_array() || static_cast<int>(sensors.size()) != n)
            throw Bad("sensors must be an array of " + std::to_string(n) + " entries (layout " +
                      layout_text + ")");
        f.correction.sensors.assign(n, SensorCorrection{});
        f.correction_sd.sensors.assign(n, SensorCorrection{});
        std::vector<bool> seen(n, false);
        for (std::size_t k = 0; k < sensors.size(); ++k) {
            const json& s = sensors[k];
            const std::string p = "sensors[" + std::to_string(k) + "].";
            const json& id = field(s, "id", p);
            if (!id.is_number_integer() || id.get<int>() < 1 || id.get<int>() > n)
                throw Bad(p + "id must be 1.." + std::to_string(n));
            const int i = id.get<int>() - 1;
            if (seen[i]) throw Bad(p + "id " + std::to_string(i + 1) + " appears twice");
            seen[i] = true;
            SensorCorrection& c = f.correction.sensors[i];
            c.P = getMat(field(s, "P", p), p + "P", false);
            c.Q_nT = getVec(field(s, "Q", p), p + "Q", false);
            SensorCorrection& sd = f.correction_sd.sensors[i];
            sd.P = s.contains("P_sd") ? getMat(s["P_sd"], p + "P_sd", true)
                                      : Eigen::Matrix3d::Constant(std::nan(""));
            sd.Q_nT = s.contains("Q_sd") ? getVec(s["Q_sd"], p + "Q_sd", true)
                                         : Eigen::Vector3d::Constant(std::nan(""));
        }
        readSiteAndTemperature(j, sensors, f);
        if (Status v = validateCorrection(f.correction, f.identifiable); !v.ok())
            throw Bad(v.message);
        // Physical errors are derived data: recomputed, so they always match P and Q.
        for (const SensorCorrection& c : f.correction.sensors) f.physical.push_back(decompose(c));
    } catch (const Bad& e) {
        out.status = Status::error(StatusCode::BadInput, name + ": " + e.what());
    } catch (const json::exception& e) {
        out.status =
            Status::error(StatusCode::BadInput, name + ": unexpected content: " + e.what());
    }
    return out;
}

CalibrationFileResult readCalibrationFile(const std::string& path) {
    CalibrationFileResult out;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        out.status = Status::error(StatusCode::IoError, path + ": cannot open");
        return out;
    }
    struct stat st {};
    const std::string limit = std::to_string(kMaxCalibrationFileBytes >> 20) + " MiB";
    if (::fstat(fd, &st) != 0 || !(S_ISREG(st.st_mode) || S_ISFIFO(st.st_mode))) {
        ::close(fd);
        out.status = Status::error(StatusCode::BadInput,
                                   path +
                                       ": not a regular file or a pipe (a calibration file "
                                       "is JSON text)");
        return out;
    }
    if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > kMaxCalibrationFileBytes) {
        ::close(fd);
        out.status = Status::error(StatusCode::BadInput,
                                   path + ": " + std::to_string(st.st_size) +
                                       " bytes; a calibration file is at most " + limit);
        return out;
    }
    // Bounded: a pipe that never ends stops one byte past the limit.
    std::string text;
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            out.status =
                Status::error(StatusCode::IoError, path + ": read failed: " + std::strerror(errno));
            ::close(fd);
            return out;
        }
        if (n == 0) break;
        text.append(buffer, static_cast<std::size_t>(n));
        if (text.size() > kMaxCalibrationFileBytes) {
            ::close(fd);
            out.status =
                Status::error(StatusCode::BadInput, path + ": more than " + limit +
                                                        "; a calibration file is at most " + limit);
            return out;
        }
    }
    ::close(fd);
    out = parseCalibrationFile(text, path);
    out.sha256 = sha256(text);
    return out;
}

}  // namespace tensorcal
