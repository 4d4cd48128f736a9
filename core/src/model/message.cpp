// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/message.h"

#include <array>
#include <cstdio>

namespace tensorcal {
namespace {

constexpr MessageSpec kCatalogue[] = {
    {MessageCode::Generic, "generic", Severity::Warning, "{text}"},
#define TENSORCAL_MESSAGE(code, id, severity, english) {MessageCode::code, id, severity, english},
#include "tensorcal/message_codes.inc"
#undef TENSORCAL_MESSAGE
};

}  // namespace

std::string formatArg(const MessageArg& a) {
    char buf[64];
    switch (a.kind) {
        case MessageArg::Kind::Number:
            std::snprintf(buf, sizeof buf, "%.*g", a.digits, a.number);
            return buf;
        case MessageArg::Kind::Integer:
            std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(a.integer));
            return buf;
        case MessageArg::Kind::Text:
            return a.text;
        case MessageArg::Kind::Fixed:
            std::snprintf(buf, sizeof buf, "%.*f", a.digits, a.number);
            return buf;
        case MessageArg::Kind::Messages:
            return joinEnglish(a.parts);
    }
    return {};
}

MessageArg MessageArg::num(std::string name, double v, std::string unit, int digits) {
    MessageArg a;
    a.name = std::move(name);
    a.kind = Kind::Number;
    a.number = v;
    a.unit = std::move(unit);
    a.digits = digits;
    return a;
}

MessageArg MessageArg::count(std::string name, std::int64_t v) {
    MessageArg a;
    a.name = std::move(name);
    a.kind = Kind::Integer;
    a.integer = v;
    return a;
}

MessageArg MessageArg::str(std::string name, std::string v) {
    MessageArg a;
    a.name = std::move(name);
    a.kind = Kind::Text;
    a.text = std::move(v);
    return a;
}

MessageArg MessageArg::fixed(std::string name, double v, std::string unit, int decimals) {
    MessageArg a = num(std::move(name), v, std::move(unit), decimals);
    a.kind = Kind::Fixed;
    return a;
}

MessageArg MessageArg::nested(std::string name, std::vector<Message> parts) {
    MessageArg a;
    a.name = std::move(name);
    a.kind = Kind::Messages;
    a.parts = std::move(parts);
    return a;
}

const MessageArg* Message::arg(std::string_view name) const {
    for (const MessageArg& a : args)
        if (a.name == name) return &a;
    return nullptr;
}

std::span<const MessageSpec> messageCatalogue() {
    return kCatalogue;
}

const MessageSpec* findSpec(MessageCode code) {
    for (const MessageSpec& s : kCatalogue)
        if (s.code == code) return &s;
    return nullptr;
}

const char* codeId(MessageCode code) {
    const MessageSpec* s = findSpec(code);
    return s ? s->id : "generic";
}

std::optional<MessageCode> codeFromId(std::string_view id) {
    for (const MessageSpec& s : kCatalogue)
        if (id == s.id) return s.code;
    return std::nullopt;
}

const char* toString(Severity s) {
    switch (s) {
        case Severity::Info:
            return "info";
        case Severity::Warning:
            return "warning";
        case Severity::Error:
            return "error";
    }
    return "warning";
}

Message makeMessage(MessageCode code, std::vector<MessageArg> args) {
    const MessageSpec* s = findSpec(code);
    return {code, s ? s->severity : Severity::Warning, std::move(args)};
}

Message genericMessage(std::string text, Severity severity) {
    return {MessageCode::Generic, severity, {MessageArg::str("text", std::move(text))}};
}

namespace {
// The '}' that closes the '{' at `open`, past any {..} nested in a plural form.
std::size_t closingBrace(std::string_view text, std::size_t open) {
    int depth = 0;
    for (std::size_t k = open; k < text.size(); ++k) {
        if (text[k] == '{') ++depth;
        if (text[k] == '}' && --depth == 0) return k;
    }
    return std::string_view::npos;
}
}  // namespace

std::string renderTemplate(std::string_view text, const Message& m) {
    std::string out;
    out.reserve(text.size() + 32);
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t open = text.find('{', i);
        const std::size_t close = open == std::string_view::npos ? open : closingBrace(text, open);
        if (close == std::string_view::npos) {
            out.append(text.substr(i));
            break;
        }
        out.append(text.substr(i, open - i));
        const std::string_view field = text.substr(open + 1, close - open - 1);
        const std::size_t bar = field.find('|');
        const MessageArg* a = m.arg(field.substr(0, bar));
        if (!a) {
            out.append(text.substr(open, close - open + 1));
        } else if (bar == std::string_view::npos) {
            out += formatArg(*a);
        } else {  // {n|singular|plural}, a form may hold placeholders: "{n|one step|all {n} steps}"
            const std::string_view forms = field.substr(bar + 1);
            const std::size_t bar2 = forms.find('|');
            const bool one =
                a->kind == MessageArg::Kind::Integer ? a->integer == 1 : a->number == 1;
            out += renderTemplate(one || bar2 == std::string_view::npos ? forms.substr(0, bar2)
                                                                        : forms.substr(bar2 + 1),
                                  m);
        }
        i = close + 1;
    }
    return out;
}

std::string renderEnglish(const Message& m) {
    const MessageSpec* s = findSpec(m.code);
    return renderTemplate(s ? s->english : "{text}", m);
}

std::vector<std::string> renderEnglish(const std::vector<Message>& messages) {
    std::vector<std::string> out;
    out.reserve(messages.size());
    for (const Message& m : messages) out.push_back(renderEnglish(m));
    return out;
}

bool isContinuation(MessageCode code) {
    const MessageSpec* s = findSpec(code);
    return s && s->english[0] == ' ';
}

std::string joinEnglish(const std::vector<Message>& clauses) {
    std::string out;
    for (std::size_t k = 0; k < clauses.size(); ++k) {
        if (k > 0 && !isContinuation(clauses[k].code)) out += "; ";
        out += renderEnglish(clauses[k]);
    }
    return out;
}

}  // namespace tensorcal
