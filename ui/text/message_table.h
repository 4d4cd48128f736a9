// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Each message code with core's English template, word for word (the .ts files key on it),
// marked for translation: message_text.cpp renders them.
#include <span>

#include "tensorcal/message.h"

namespace tensorcal::ui {

struct MessageEntry {
    MessageCode code;
    const char* source;
};

std::span<const MessageEntry> messageTable();

}  // namespace tensorcal::ui
