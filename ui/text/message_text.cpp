// SPDX-License-Identifier: GPL-3.0-or-later
#include "text/message_text.h"

#include <QCoreApplication>

#include "text/message_table.h"
#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {

// Text arguments that are ids of core's enums ("ct", "da-lm"): English keeps the id, a
// translation names the thing.
bool isId(const std::string& name) {
    return name == "objective" || name == "pipeline" || name == "attitude" || name == "model" ||
           name == "stage";
}

QString argText(const MessageArg& a) {
    switch (a.kind) {
        case MessageArg::Kind::Messages:
            return clausesText(a.parts);
        case MessageArg::Kind::Text:
            if (isId(a.name)) return QCoreApplication::translate("Ids", a.text.c_str());
            return QString::fromStdString(a.text);
        default:
            return QString::fromStdString(formatArg(a));
    }
}

// renderTemplate() of core, on the translated template and with translated inner messages.
QString fill(const QString& text, const Message& m) {
    QString out;
    int i = 0;
    while (i < text.size()) {
        const int open = text.indexOf(QLatin1Char('{'), i);
        int close = -1;  // the '}' closing it, past any {..} nested in a plural form
        for (int k = open, depth = 0; open >= 0 && k < text.size() && close < 0; ++k) {
            if (text[k] == QLatin1Char('{')) ++depth;
            if (text[k] == QLatin1Char('}') && --depth == 0) close = k;
        }
        if (close < 0) {
            out += text.mid(i);
            break;
        }
        out += text.mid(i, open - i);
        const QString field = text.mid(open + 1, close - open - 1);
        const QStringList forms = field.split(QLatin1Char('|'));
        const MessageArg* a = m.arg(forms[0].toStdString());
        if (!a) {
            out += text.mid(open, close - open + 1);  // a missing argument stays visible
        } else if (forms.size() == 1) {
            out += argText(*a);
        } else {  // {n|singular|plural}, a form may hold placeholders
            const bool one =
                a->kind == MessageArg::Kind::Integer ? a->integer == 1 : a->number == 1;
            out += fill(one || forms.size() < 3 ? forms[1] : forms[2], m);
        }
        i = close + 1;
    }
    return out;
}

}  // namespace

const char* messageSource(MessageCode code) {
    for (const MessageEntry& e : messageTable())
        if (e.code == code) return e.source;
    return nullptr;
}

std::vector<MessageCode> translatedCodes() {
    std::vector<MessageCode> out;
    for (const MessageEntry& e : messageTable()) out.push_back(e.code);
    return out;
}

QString messageText(const Message& m) {
    const char* source = messageSource(m.code);
    if (!source) return QString::fromStdString(renderEnglish(m));  // Generic, or a newer code
    return fill(QCoreApplication::translate("Messages", source), m);
}

QString clausesText(const std::vector<Message>& clauses) {
    QString out;
    for (std::size_t k = 0; k < clauses.size(); ++k) {
        if (k > 0 && !isContinuation(clauses[k].code))
            out += QCoreApplication::translate("Messages", "; ");
        out += messageText(clauses[k]);
    }
    return out;
}

QStringList messageLines(const std::vector<Message>& messages) {
    QStringList out;
    for (const Message& m : messages) out << messageText(m);
    return out;
}

QString statusText(const Status& status) {
    return status.detail ? messageText(*status.detail) : QString::fromStdString(status.message);
}

}  // namespace tensorcal::ui

// English plural forms ("1 iteration", "2 iterations") come from the en translation, so it is
// installed as soon as a QCoreApplication of a program of this library starts (the GUI's main,
// or View > Language, puts the chosen language over it): tests and tensorcal-report too.
static void installEnglishByDefault() {
    if (!tensorcal::ui::setLanguage(QStringLiteral("en"), false))
        qWarning("tensorcal: no English translation: plural forms read \"(s)\"");
}
Q_COREAPP_STARTUP_FUNCTION(installEnglishByDefault)
