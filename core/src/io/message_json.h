// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A Message in a JSON file: its code id, severity, typed arguments and the English text, so a
// reader that knows the code renders it in its language and any other reader shows the text.
#include <nlohmann/json.hpp>
#include <string>

#include "tensorcal/message.h"

namespace tensorcal::detail {

nlohmann::ordered_json messageJson(const Message& m);

// The message of a messageJson() object. A code this version does not know (a newer file)
// becomes a Generic message with the stored text. Returns false with `why` (naming `path`)
// when the object is malformed.
bool messageFromJson(const nlohmann::ordered_json& j, const std::string& path, Message* out,
                     std::string* why);

}  // namespace tensorcal::detail
