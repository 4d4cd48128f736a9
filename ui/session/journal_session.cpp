// SPDX-License-Identifier: GPL-3.0-or-later
#include "session/journal_session.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>
#include <cerrno>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace tensorcal::ui {
namespace {
// True when another open file description holds the journal's lock: a running instance.
bool heldElsewhere(const QString& path) {
    const int fd = ::open(QFile::encodeName(path).constData(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(fd);  // releases the shared lock taken for the test
    return held;
}
}  // namespace

JournalSession::JournalSession(QString directory) : dir_(std::move(directory)) {
    if (dir_.isEmpty())
        dir_ = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/journal";
}

JournalSession::~JournalSession() {
    end();
}

bool JournalSession::begin(const Dataset& header, QString* error) {
    end();
    if (!QDir().mkpath(dir_)) {
        if (error) *error = QObject::tr("Cannot create the journal folder %1.").arg(dir_);
        return false;
    }
    const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss-zzz");
    current_ = dir_ + "/session-" + stamp + ".journal.csv";
    writer_ = std::make_unique<JournalWriter>();
    JournalOptions options;
    options.segment_column = true;  // the operator may mark background and target
    const Status s = writer_->open(current_.toStdString(), header, options);
    if (!s.ok()) {
        if (error) *error = QString::fromStdString(s.message);
        writer_.reset();
        current_.clear();
        return false;
    }
    lock_fd_ = ::open(QFile::encodeName(current_).constData(), O_RDONLY | O_CLOEXEC);
    if (lock_fd_ >= 0 && ::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
        ::close(lock_fd_);
        lock_fd_ = -1;
    }
    return true;
}

void JournalSession::end() {
    if (!writer_) return;
    writer_->close();
    writer_.reset();
    if (lock_fd_ >= 0) ::close(lock_fd_);
    lock_fd_ = -1;
    retire(current_, QStringLiteral(".csv"));
    current_.clear();
}

QStringList JournalSession::unfinished() const {
    QStringList out;
    const QFileInfoList files =
        QDir(dir_).entryInfoList({"*.journal.csv"}, QDir::Files, QDir::Time);
    for (const QFileInfo& f : files)
        if (f.absoluteFilePath() != QFileInfo(current_).absoluteFilePath() &&
            !heldElsewhere(f.absoluteFilePath()))
            out << f.absoluteFilePath();
    return out;
}

bool JournalSession::writeDetails(const std::vector<std::pair<std::string, std::string>>& details) {
    if (current_.isEmpty()) return false;
    QSaveFile f(current_ + ".details");
    if (!f.open(QIODevice::WriteOnly)) return false;
    for (const auto& [key, value] : details) {
        // One key=value per line: a line break inside a note would start a false key.
        QString v = QString::fromStdString(value);
        v.replace(QLatin1Char('\n'), QLatin1Char(' ')).replace(QLatin1Char('\r'), QLatin1Char(' '));
        f.write((QString::fromStdString(key) + QLatin1Char('=') + v + QLatin1Char('\n')).toUtf8());
    }
    return f.commit();
}

JournalRecovery JournalSession::recover(const QString& path) {
    JournalRecovery r = recoverJournal(path.toStdString());
    QFile details(path + ".details");
    if (r.status.ok() && details.open(QIODevice::ReadOnly)) {
        for (const QByteArray& line : details.readAll().split('\n')) {
            const int eq = line.indexOf('=');
            if (eq > 0) r.log.setMeta(line.left(eq).toStdString(), line.mid(eq + 1).toStdString());
        }
    }
    return r;
}

void JournalSession::retire(const QString& path, const QString& suffix) {
    if (!path.endsWith(".journal.csv")) return;
    QString target = path.chopped(int(qstrlen(".journal.csv"))) + suffix;
    for (int k = 2; QFile::exists(target); ++k)
        target = path.chopped(int(qstrlen(".journal.csv"))) + QString("-%1").arg(k) + suffix;
    QFile::rename(path, target);
    if (QFile::exists(path + ".details")) QFile::rename(path + ".details", target + ".details");
}

}  // namespace tensorcal::ui
