// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/guarded_application.h"

#include <QMessageBox>
#include <cstdio>
#include <exception>

namespace tensorcal::ui {
namespace {
std::function<QString()>& journalProvider() {
    static std::function<QString()> provider;
    return provider;
}
std::function<void(const QString&)>& reporter() {
    static std::function<void(const QString&)> r;
    return r;
}
int& caughtCount() {
    static int n = 0;
    return n;
}
bool reporting = false;  // an exception while the dialog is up is not reported again

void onTerminate() {
    QString journal;
    try {
        if (journalProvider()) journal = journalProvider()();
    } catch (...) {
    }
    std::fprintf(stderr,
                 "tensorcal: fatal internal error; the program stops. The session journal %s is "
                 "kept: the next start offers to recover it.\n",
                 journal.isEmpty() ? "(none open)" : qPrintable(journal));
    std::abort();
}
}  // namespace

GuardedApplication::GuardedApplication(int& argc, char** argv) : QApplication(argc, argv) {
    std::set_terminate(onTerminate);
}

void GuardedApplication::setJournalPathProvider(std::function<QString()> provider) {
    journalProvider() = std::move(provider);
}

void GuardedApplication::setReporter(std::function<void(const QString&)> r) {
    reporter() = std::move(r);
}

int GuardedApplication::caught() {
    return caughtCount();
}

QString GuardedApplication::describe(const QString& what) {
    const QString journal = journalProvider() ? journalProvider()() : QString();
    const QString first = tr("An internal error stopped the last action: %1.").arg(what);
    return first + QLatin1Char(' ') +
           (journal.isEmpty()
                ? tr("No acquisition was running. Please report this error.")
                : tr("The samples acquired so far are safe in the session journal %1. Save the "
                     "session (File > Save session log), then restart TensorCal; please "
                     "report this error.")
                      .arg(journal));
}

bool GuardedApplication::notify(QObject* receiver, QEvent* event) {
    QString what;
    try {
        return QApplication::notify(receiver, event);
    } catch (const std::exception& e) {
        what = QString::fromLocal8Bit(e.what());
    } catch (...) {
        what = tr("an unknown exception");
    }
    ++caughtCount();
    if (reporting) return false;
    reporting = true;
    const QString text = describe(what);
    std::fprintf(stderr, "tensorcal: %s\n", qPrintable(text));
    if (reporter())
        reporter()(text);
    else
        QMessageBox::warning(activeWindow(), tr("TensorCal: internal error"), text);
    reporting = false;
    return false;
}

}  // namespace tensorcal::ui
