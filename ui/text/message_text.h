// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Core's messages (warnings, verdicts, guide instructions, positioning statuses) in the
// interface language. One table maps each code to a tr() template (context "Messages") with
// the same {placeholders} and {n|one|many} forms as core's English catalogue; the arguments are
// core's typed values, so nothing is parsed back out of English. A code the table does not know
// (a newer core) and Generic free text show core's English.
#include <QString>
#include <QStringList>
#include <vector>

#include "tensorcal/message.h"
#include "tensorcal/status.h"

namespace tensorcal::ui {

QString messageText(const Message& message);
// A verdict's clauses joined in the language's punctuation (joinEnglish() in English).
QString clausesText(const std::vector<Message>& clauses);
QStringList messageLines(const std::vector<Message>& messages);  // one line each
// A status's detail when it has one, else its English message.
QString statusText(const Status& status);

// The table, for tests: the tr() source of a code (nullptr when missing) and every code in it.
const char* messageSource(MessageCode code);
std::vector<MessageCode> translatedCodes();

}  // namespace tensorcal::ui
