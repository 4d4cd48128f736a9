// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration file's "session": who recorded the log, where, with what and when, taken
// from the log's metadata so that a calibration names the session it came from.
#include <algorithm>
#include <iterator>

#include "io/calibration_file_terms.h"
#include "tensorcal/dataset.h"

namespace tensorcal {

namespace {
// The file's keys: "operator" for operator_name, the log's keys otherwise.
constexpr int kSessionFields = static_cast<int>(std::size(kSessionKeys));
constexpr std::size_t kMaxSessionText = 4096;  // a note is a few lines
}  // namespace

bool SessionInfo::empty() const {
    for (int k = 0; k < kSessionFields; ++k)
        if (!sessionField(*this, k).empty()) return false;
    return true;
}

std::string& sessionField(SessionInfo& s, int k) {
    std::string* fields[] = {&s.operator_name,
                             &s.site,
                             &s.instrument,
                             &s.array_serials,
                             &s.notes,
                             &s.acquisition_start_utc,
                             &s.acquisition_end_utc,
                             &s.software_version};
    return *fields[std::clamp(k, 0, kSessionFields - 1)];
}

const std::string& sessionField(const SessionInfo& s, int k) {
    return sessionField(const_cast<SessionInfo&>(s), k);
}

SessionInfo sessionInfoOf(const Dataset& log) {
    SessionInfo s;
    for (int k = 0; k < kSessionFields; ++k)
        if (const std::string* v = log.meta(kSessionKeys[k])) sessionField(s, k) = *v;
    return s;
}

namespace calfile {

void writeSession(json& j, const CalibrationFile& f) {
    if (f.session.empty()) return;
    json o = json::object();
    for (int k = 0; k < kSessionFields; ++k)
        if (const std::string& v = sessionField(f.session, k); !v.empty()) o[kSessionKeys[k]] = v;
    j["session"] = o;
}

void readSession(const json& j, CalibrationFile& f) {
    if (!j.contains("session") || j["session"].is_null()) return;
    const json& o = j["session"];
    if (!o.is_object()) throw Bad("session must be an object");
    for (int k = 0; k < kSessionFields; ++k) {
        if (!o.contains(kSessionKeys[k])) continue;
        if (!o[kSessionKeys[k]].is_string())
            throw Bad(std::string("session.") + kSessionKeys[k] + " must be text");
        std::string v = o[kSessionKeys[k]].get<std::string>();
        if (v.size() > kMaxSessionText)
            throw Bad(std::string("session.") + kSessionKeys[k] + " is over " +
                      std::to_string(kMaxSessionText) + " bytes");
        sessionField(f.session, k) = std::move(v);
    }
}

}  // namespace calfile
}  // namespace tensorcal
