// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The GUI's last resort: an exception escaping an event handler is caught in notify(), shown
// to the operator in a dialog naming the session journal (which stays on disk, so nothing
// acquired is lost), and the program goes on. std::terminate (an exception on another
// thread) says the same on stderr before it aborts: never a silent end.
#include <QApplication>
#include <QString>
#include <functional>

namespace tensorcal::ui {

class GuardedApplication : public QApplication {
    Q_OBJECT
  public:
    GuardedApplication(int& argc, char** argv);
    bool notify(QObject* receiver, QEvent* event) override;

    // Where the current session's journal is (empty when none is open).
    static void setJournalPathProvider(std::function<QString()> provider);
    // What the operator is told; the default is a modal warning dialog (tests replace it).
    static void setReporter(std::function<void(const QString& text)> reporter);
    static QString describe(const QString& what);  // the dialog's text for an error `what`
    static int caught();                           // exceptions caught so far
};

}  // namespace tensorcal::ui
