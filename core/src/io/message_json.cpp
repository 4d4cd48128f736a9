// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/message_json.h"

#include <cmath>
#include <limits>

namespace tensorcal::detail {
namespace {

using json = nlohmann::ordered_json;

const char* kindName(MessageArg::Kind k) {
    switch (k) {
        case MessageArg::Kind::Number:
            return "number";
        case MessageArg::Kind::Integer:
            return "integer";
        case MessageArg::Kind::Text:
            return "text";
        case MessageArg::Kind::Fixed:
            return "fixed";
        case MessageArg::Kind::Messages:
            return "messages";
    }
    return "text";
}

bool kindFromName(const std::string& name, MessageArg::Kind* out) {
    for (MessageArg::Kind k :
         {MessageArg::Kind::Number, MessageArg::Kind::Integer, MessageArg::Kind::Text,
          MessageArg::Kind::Fixed, MessageArg::Kind::Messages})
        if (name == kindName(k)) {
            *out = k;
            return true;
        }
    return false;
}

bool severityFromName(const std::string& name, Severity* out) {
    for (Severity s : {Severity::Info, Severity::Warning, Severity::Error})
        if (name == toString(s)) {
            *out = s;
            return true;
        }
    return false;
}

bool readMessage(const json& j, const std::string& path, Message* out, std::string* why, int depth);

json argJson(const MessageArg& a) {
    json j = {{"name", a.name}, {"kind", kindName(a.kind)}};
    switch (a.kind) {
        case MessageArg::Kind::Number:
        case MessageArg::Kind::Fixed:
            // NaN and infinities have no JSON number: null, read back as NaN.
            j["value"] = std::isfinite(a.number) ? json(a.number) : json(nullptr);
            j["digits"] = a.digits;
            break;
        case MessageArg::Kind::Integer:
            j["value"] = a.integer;
            break;
        case MessageArg::Kind::Text:
            j["value"] = a.text;
            break;
        case MessageArg::Kind::Messages: {
            json parts = json::array();
            for (const Message& m : a.parts) parts.push_back(messageJson(m));
            j["value"] = parts;
            break;
        }
    }
    if (!a.unit.empty()) j["unit"] = a.unit;
    return j;
}

bool argFromJson(const json& j, const std::string& path, MessageArg* a, std::string* why,
                 int depth) {
    auto bad = [&](const std::string& what) {
        *why = path + ": " + what;
        return false;
    };
    if (!j.is_object()) return bad("must be an object");
    if (!j.contains("name") || !j["name"].is_string()) return bad("name must be a string");
    if (!j.contains("kind") || !j["kind"].is_string() ||
        !kindFromName(j["kind"].get<std::string>(), &a->kind))
        return bad("kind must be number, integer, text, fixed or messages");
    a->name = j["name"].get<std::string>();
    if (j.contains("unit")) {
        if (!j["unit"].is_string()) return bad("unit must be a string");
        a->unit = j["unit"].get<std::string>();
    }
    const json v = j.contains("value") ? j["value"] : json(nullptr);
    switch (a->kind) {
        case MessageArg::Kind::Number:
        case MessageArg::Kind::Fixed:
            if (v.is_null())
                a->number = std::numeric_limits<double>::quiet_NaN();
            else if (v.is_number())
                a->number = v.get<double>();
            else
                return bad("value must be a number or null");
            if (!j.contains("digits") || !j["digits"].is_number_integer() ||
                j["digits"].get<long long>() < 0 || j["digits"].get<long long>() > 17)
                return bad("digits must be an integer 0..17");
            a->digits = j["digits"].get<int>();
            return true;
        case MessageArg::Kind::Integer:
            if (!v.is_number_integer()) return bad("value must be an integer");
            a->integer = v.get<std::int64_t>();
            return true;
        case MessageArg::Kind::Text:
            if (!v.is_string()) return bad("value must be a string");
            a->text = v.get<std::string>();
            return true;
        case MessageArg::Kind::Messages:
            if (!v.is_array()) return bad("value must be an array of messages");
            if (depth > 8) return bad("messages nested too deeply");  // a hostile file's stack
            for (std::size_t k = 0; k < v.size(); ++k) {
                Message m;
                if (!readMessage(v[k], path + ".value[" + std::to_string(k) + "]", &m, why,
                                 depth + 1))
                    return false;
                a->parts.push_back(std::move(m));
            }
            return true;
    }
    return true;
}

bool readMessage(const json& j, const std::string& path, Message* out, std::string* why,
                 int depth) {
    auto bad = [&](const std::string& what) {
        *why = path + ": " + what;
        return false;
    };
    if (!j.is_object()) return bad("must be an object");
    if (!j.contains("code") || !j["code"].is_string()) return bad("code must be a string");
    if (!j.contains("text") || !j["text"].is_string()) return bad("text must be a string");
    const std::string text = j["text"].get<std::string>();
    Severity severity = Severity::Warning;
    if (j.contains("severity") && (!j["severity"].is_string() ||
                                   !severityFromName(j["severity"].get<std::string>(), &severity)))
        return bad("severity must be info, warning or error");
    const std::optional<MessageCode> code = codeFromId(j["code"].get<std::string>());
    if (!code) {  // a newer code: its English words are all this version can show
        *out = genericMessage(text, severity);
        return true;
    }
    Message m{*code, severity, {}};
    if (j.contains("args")) {
        if (!j["args"].is_array()) return bad("args must be an array");
        for (std::size_t k = 0; k < j["args"].size(); ++k) {
            MessageArg a;
            if (!argFromJson(j["args"][k], path + ".args[" + std::to_string(k) + "]", &a, why,
                             depth))
                return false;
            m.args.push_back(std::move(a));
        }
    }
    *out = std::move(m);
    return true;
}

}  // namespace

json messageJson(const Message& m) {
    json args = json::array();
    for (const MessageArg& a : m.args) args.push_back(argJson(a));
    return {{"code", codeId(m.code)},
            {"severity", toString(m.severity)},
            {"args", args},
            {"text", renderEnglish(m)}};
}

bool messageFromJson(const json& j, const std::string& path, Message* out, std::string* why) {
    return readMessage(j, path, out, why, 0);
}

}  // namespace tensorcal::detail
