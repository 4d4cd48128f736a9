// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Where session journals live and what happens to them: one journal per acquisition, named
// session-<time>.journal.csv; a clean end renames it to session-<time>.csv (kept as the
// session's record). A *.journal.csv found at start was not closed: the program died.
#include <QDateTime>
#include <QString>
#include <QStringList>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tensorcal/journal.h"

namespace tensorcal::ui {

class JournalSession {
  public:
    explicit JournalSession(QString directory = QString());  // empty: the app data folder
    ~JournalSession();

    QString directory() const { return dir_; }
    // Starts a new journal for samples described by `header` (geometry, columns, metadata).
    bool begin(const Dataset& header, QString* error);
    // Flushes, closes and archives the journal (renamed to .csv).
    void end();
    JournalWriter* writer() { return writer_ && writer_->isOpen() ? writer_.get() : nullptr; }
    QString currentPath() const { return current_; }
    // Session details entered after the journal began (its header is already written): kept
    // beside it in <journal>.details, atomically; recover() adds them to the log's metadata.
    bool writeDetails(const std::vector<std::pair<std::string, std::string>>& details);

    // Journals left open by an earlier run, newest first: not the current one, nor one that
    // another running instance holds (each instance holds a lock on its open journal).
    QStringList unfinished() const;
    static JournalRecovery recover(const QString& path);
    // After a recovery or a refusal the journal is renamed, never deleted.
    static void retire(const QString& path, const QString& suffix);

  private:
    QString dir_;
    QString current_;
    std::unique_ptr<JournalWriter> writer_;
    int lock_fd_ = -1;  // flock(2) on the open journal, released with it (or by the OS on a crash)
};

}  // namespace tensorcal::ui
