// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/calibration_file_terms.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/message_json.h"

namespace tensorcal::calfile {

json stagesJson(const std::vector<StageSummary>& stages) {
    json out = json::array();
    for (const StageSummary& st : stages) {
        json e = {{"stage", st.stage},
                  // A solver that failed before its first iteration counts -1 of them.
                  {"iterations", std::max(0, st.iterations)},
                  {"evaluations", st.evaluations},
                  {"initial_cost", num(st.initial_cost)},
                  {"final_cost", num(st.final_cost)},
                  {"seconds", num(st.seconds)},
                  {"converged", st.converged},
                  {"message", st.message}};
        if (st.stop) e["stop"] = detail::messageJson(*st.stop);  // why it stopped, coded
        out.push_back(std::move(e));
    }
    return out;
}

std::vector<StageSummary> readStages(const json& j) {
    std::vector<StageSummary> out;
    if (!j.is_array()) throw Bad("stages must be an array");
    if (j.size() > kMaxCalibrationStages)
        throw Bad(std::to_string(j.size()) + " stages; at most " +
                  std::to_string(kMaxCalibrationStages) + " are read");
    for (std::size_t k = 0; k < j.size(); ++k) {
        const json& e = j[k];
        const std::string path = "stages[" + std::to_string(k) + "]";
        if (!e.is_object()) throw Bad(path + " must be an object");
        StageSummary st;
        st.stage = getString(e, "stage");
        auto count = [&](const char* key) {
            const json& v = field(e, key, path + ".");
            if (!v.is_number_integer() || v.get<long long>() < 0 ||
                v.get<long long>() > std::numeric_limits<int>::max())
                throw Bad(path + "." + key + " must be a count");
            return static_cast<int>(v.get<long long>());
        };
        st.iterations = count("iterations");
        st.evaluations = count("evaluations");
        st.initial_cost =
            getNum(field(e, "initial_cost", path + "."), path + ".initial_cost", true);
        st.final_cost = getNum(field(e, "final_cost", path + "."), path + ".final_cost", true);
        st.seconds = getNum(field(e, "seconds", path + "."), path + ".seconds", true);
        st.message = getString(e, "message");
        if (e.contains("stop") && !e["stop"].is_null()) {  // older files have none
            Message stop;
            std::string why;
            if (!detail::messageFromJson(e["stop"], path + ".stop", &stop, &why)) throw Bad(why);
            st.stop = std::move(stop);
        }
        if (e.contains("converged")) {
            if (!e["converged"].is_boolean()) throw Bad(path + ".converged must be true or false");
            st.converged = e["converged"].get<bool>();
        }
        out.push_back(st);
    }
    return out;
}

json validationJson(const std::optional<ValidationSummary>& v) {
    if (!v) return nullptr;
    return {{"method", v->method},
            {"folds", v->folds},
            {"cells", v->cells},
            {"unit", v->unit},
            {"in_sample_rms", num(v->in_sample_rms)},
            {"held_out_rms", num(v->held_out_rms)},
            {"quantity", v->quantity},
            {"quantity_unit", v->quantity_unit},
            {"held_out_quantity_rms", num(v->held_out_quantity_rms)},
            {"noise_floor", num(v->noise_floor)}};
}

ValidationSummary readValidation(const json& v) {
    if (!v.is_object()) throw Bad("validation must be an object or null");
    ValidationSummary vs;
    auto vnum = [&](const char* key) {
        return getNum(field(v, key, "validation."), std::string("validation.") + key, true);
    };
    vs.method = getString(v, "method");
    const json& folds = field(v, "folds", "validation.");
    if (!folds.is_number_integer() || folds.get<long long>() < 0 || folds.get<long long>() > 1000)
        throw Bad("validation.folds must be a count");
    vs.folds = int(folds.get<long long>());
    if (v.contains("cells") && v["cells"].is_number_integer())
        vs.cells = int(std::clamp<long long>(v["cells"].get<long long>(), 0, 1 << 30));
    vs.unit = getString(v, "unit");
    vs.in_sample_rms = vnum("in_sample_rms");
    vs.held_out_rms = vnum("held_out_rms");
    vs.quantity = getString(v, "quantity");
    vs.quantity_unit = getString(v, "quantity_unit");
    if (v.contains("held_out_quantity_rms"))
        vs.held_out_quantity_rms = vnum("held_out_quantity_rms");
    if (v.contains("noise_floor")) vs.noise_floor = vnum("noise_floor");
    return vs;
}

void writeSensorTemperature(json& o, const CalibrationFile& f, std::size_t i) {
    const TemperatureTerms* t = f.temperature ? &*f.temperature : nullptr;
    if (t && i < t->estimated.size() && i < t->Q_temp_nT_per_C.size()) {
        const bool est = t->estimated[i];
        const Eigen::Vector3d nan3 = Eigen::Vector3d::Constant(NAN);
        const Eigen::Matrix3d nan33 = Eigen::Matrix3d::Constant(NAN);
        o["Q_temp_nT_per_C"] = est ? vec(t->Q_temp_nT_per_C[i]) : json(nullptr);
        o["Q_temp_sd_nT_per_C"] = est ? vec(t->Q_temp_sd_nT_per_C[i]) : vec(nan3);
        if (t->scale) {
            o["P_temp_per_C"] = est ? mat(t->P_temp_per_C[i]) : json(nullptr);
            o["P_temp_sd_per_C"] = est ? mat(t->P_temp_sd_per_C[i]) : mat(nan33);
        }
    }
}

void writeSiteAndTemperature(json& j, const CalibrationFile& f) {
    if (f.field) {
        j["field"] = {{"source", toString(f.field->source)}, {"F_nT", num(f.field->F_nT)}};
        if (const auto& q = f.field->igrf)
            j["field"]["igrf"] = {{"model", "IGRF-14"},
                                  {"lat_deg", num(q->lat_deg)},
                                  {"lon_deg", num(q->lon_deg)},
                                  {"alt_m", num(q->alt_m)},
                                  {"date", igrfDateText(*q)}};
    }
    if (f.site_gradient) {
        j["site_gradient_nT_m"] = mat(f.site_gradient->G_lab_nT_m);
        j["site_gradient_sd_nT_m"] = mat(f.site_gradient->sd_nT_m);
        j["site_gradient_ct_nT_m"] = num(f.site_gradient->ct_nT_m);
        j["residuals"]["ct_after_is"] =
            "C_T of the measured tensor minus the modelled site gradient";
    }
    if (f.temperature) {
        j["temperature_model"] = f.temperature->scale ? "offset+scale" : "offset";
        j["temp_ref_C"] = num(f.temperature->ref_C);
        j["temp_span_C"] = num(f.temperature->span_C);
        j["temperature_identifiable"] = f.temperature->identifiable;
    }
}

namespace {

// field.igrf of a field whose source is igrf: the place and date IGRF-14 was evaluated at.
IgrfQuery readIgrfPlace(const json& fj) {
    const json& g = field(fj, "igrf", "field.");
    if (!g.is_object())
        throw Bad("field.igrf must be an object with lat_deg, lon_deg, alt_m, date");
    IgrfQuery q;
    q.lat_deg = getNum(field(g, "lat_deg", "field.igrf."), "field.igrf.lat_deg", false);
    q.lon_deg = getNum(field(g, "lon_deg", "field.igrf."), "field.igrf.lon_deg", false);
    q.alt_m = getNum(field(g, "alt_m", "field.igrf."), "field.igrf.alt_m", false);
    if (q.lat_deg < -90.0 || q.lat_deg > 90.0)
        throw Bad("field.igrf.lat_deg must be in -90..90 degrees");
    const json& date = field(g, "date", "field.igrf.");
    std::string why;
    if (!date.is_string() || !parseIgrfDate(date.get<std::string>(), &q, &why))
        throw Bad("field.igrf.date: " + (date.is_string() ? why : "must be a YYYY-MM-DD string"));
    return q;
}

}  // namespace

void readSiteAndTemperature(const json& j, const json& sensors, CalibrationFile& f) {
    const int n = f.geometry.sensorCount();
    if (j.contains("field") && !j["field"].is_null()) {
        const json& fj = j["field"];
        if (!fj.is_object()) throw Bad("field must be an object with source and F_nT");
        FieldUsed used;
        const std::string source = getString(fj, "source");
        if (!parseFieldSource(source, &used.source))
            throw Bad("field.source '" + source + "' is not given, f_ref, ellipsoid or igrf");
        used.F_nT = getNum(field(fj, "F_nT", "field."), "field.F_nT", false);
        if (!(used.F_nT > 0.0)) throw Bad("field.F_nT must be positive");
        if (used.source == FieldSource::Igrf) used.igrf = readIgrfPlace(fj);
        f.field = used;
    }
    if (j.contains("site_gradient_nT_m") && !j["site_gradient_nT_m"].is_null()) {
        SiteGradient g;
        g.G_lab_nT_m = getMat(j["site_gradient_nT_m"], "site_gradient_nT_m", false);
        if (j.contains("site_gradient_sd_nT_m"))
            g.sd_nT_m = getMat(j["site_gradient_sd_nT_m"], "site_gradient_sd_nT_m", true);
        g.ct_nT_m = g.G_lab_nT_m.norm();
        f.site_gradient = g;
    }
    if (j.contains("temp_ref_C") && !j["temp_ref_C"].is_null()) {
        TemperatureTerms t;
        const std::string model = getString(j, "temperature_model", "offset");
        if (model != "offset" && model != "offset+scale")
            throw Bad("temperature_model '" + model + "' is not offset or offset+scale");
        t.scale = model == "offset+scale";
        t.ref_C = getNum(j["temp_ref_C"], "temp_ref_C", false);
        if (j.contains("temp_span_C")) t.span_C = getNum(j["temp_span_C"], "temp_span_C", true);
        if (j.contains("temperature_identifiable") && j["temperature_identifiable"].is_boolean())
            t.identifiable = j["temperature_identifiable"].get<bool>();
        t.estimated.assign(n, false);
        t.Q_temp_nT_per_C.assign(n, Eigen::Vector3d::Zero());
        t.Q_temp_sd_nT_per_C.assign(n, Eigen::Vector3d::Constant(NAN));
        t.P_temp_per_C.assign(n, Eigen::Matrix3d::Zero());
        t.P_temp_sd_per_C.assign(n, Eigen::Matrix3d::Constant(NAN));
        for (std::size_t k = 0; k < sensors.size(); ++k) {
            const json& s = sensors[k];
            const std::string p = "sensors[" + std::to_string(k) + "].";
            const auto i = static_cast<std::size_t>(s["id"].get<int>() - 1);
            if (!s.contains("Q_temp_nT_per_C") || s["Q_temp_nT_per_C"].is_null()) continue;
            t.estimated[i] = true;
            t.Q_temp_nT_per_C[i] = getVec(s["Q_temp_nT_per_C"], p + "Q_temp_nT_per_C", false);
            if (s.contains("Q_temp_sd_nT_per_C"))
                t.Q_temp_sd_nT_per_C[i] =
                    getVec(s["Q_temp_sd_nT_per_C"], p + "Q_temp_sd_nT_per_C", true);
            if (t.scale && s.contains("P_temp_per_C") && !s["P_temp_per_C"].is_null()) {
                t.P_temp_per_C[i] = getMat(s["P_temp_per_C"], p + "P_temp_per_C", false);
                if (s.contains("P_temp_sd_per_C"))
                    t.P_temp_sd_per_C[i] =
                        getMat(s["P_temp_sd_per_C"], p + "P_temp_sd_per_C", true);
            }
        }
        if (Status v = validateTemperatureTerms(t); !v.ok()) throw Bad(v.message);
        f.temperature = t;
    }
}

}  // namespace tensorcal::calfile
