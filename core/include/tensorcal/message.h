// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Messages as data: core reports warnings, verdicts, guide instructions and positioning
// statuses as a code, a severity and typed arguments. The English catalogue here renders them
// for the CLI and the files; the GUI renders the same codes through tr(). Nobody parses
// English back.
//
// Texts use named placeholders, "{name}", filled from the arguments of the same name. A
// number argument is printed with `digits` significant digits (%.*g), an integer in full,
// a text as it is. "{n|sample|samples}" picks the singular or plural word by the integer n.
// A Fixed number is printed with `digits` decimals (%.*f), for texts that always printed so.
// A Messages argument holds whole messages (a verdict's clauses, the step an instruction
// names), printed by joinEnglish(): each language renders the inner messages in its own words.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tensorcal {

enum class Severity { Info, Warning, Error };

// Stable: the calibration file stores codeId(), so never renumber meaning into an old id.
struct Message;

enum class MessageCode {
    Generic,  // free text from outside core (e.g. a solver library's own words): arg "text"
#define TENSORCAL_MESSAGE(code, id, severity, english) code,
#include "tensorcal/message_codes.inc"
#undef TENSORCAL_MESSAGE
};

struct MessageArg {
    enum class Kind { Number, Integer, Text, Fixed, Messages };
    std::string name;
    Kind kind = Kind::Text;
    double number = 0;
    std::int64_t integer = 0;
    std::string text;
    std::string unit;            // "nT", "nT/m", "m", ... or empty
    int digits = 3;              // significant digits of a Number, decimals of a Fixed
    std::vector<Message> parts;  // of a Messages argument

    static MessageArg num(std::string name, double v, std::string unit = {}, int digits = 3);
    static MessageArg count(std::string name, std::int64_t v);
    static MessageArg str(std::string name, std::string v);
    static MessageArg fixed(std::string name, double v, std::string unit = {}, int decimals = 6);
    static MessageArg nested(std::string name, std::vector<Message> parts);
    bool operator==(const MessageArg&) const = default;
};

struct Message {
    MessageCode code = MessageCode::Generic;
    Severity severity = Severity::Warning;
    std::vector<MessageArg> args;

    const MessageArg* arg(std::string_view name) const;
    bool operator==(const Message&) const = default;
};

// A message of the catalogue's severity for `code`.
Message makeMessage(MessageCode code, std::vector<MessageArg> args = {});
// Free text (Generic), for words that come from outside core.
Message genericMessage(std::string text, Severity severity = Severity::Warning);

struct MessageSpec {
    MessageCode code;
    const char* id;  // snake_case, stored in files
    Severity severity;
    const char* english;  // with {placeholders}
};
std::span<const MessageSpec> messageCatalogue();
const MessageSpec* findSpec(MessageCode code);
const char* codeId(MessageCode code);
std::optional<MessageCode> codeFromId(std::string_view id);
const char* toString(Severity s);

// Fills a template's {placeholders} from m's arguments. Unknown placeholders stay visible
// as "{name}" so a missing argument is seen, not hidden.
std::string renderTemplate(std::string_view text, const Message& m);
// The English text of m, from the catalogue.
std::string renderEnglish(const Message& m);
// An argument as renderTemplate prints it.
std::string formatArg(const MessageArg& a);
// One English line per message (the CLI's warning lines).
std::vector<std::string> renderEnglish(const std::vector<Message>& messages);

// Clauses of one sentence (a verdict) are joined by "; ", except that a continuation (its
// text starts with a space, e.g. " (rank {rank} of {p})") follows its predecessor directly.
bool isContinuation(MessageCode code);
std::string joinEnglish(const std::vector<Message>& clauses);

}  // namespace tensorcal
