// SPDX-License-Identifier: GPL-3.0-or-later
#include "session/journal_session.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

namespace tensorcal::ui {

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
    const Status s = writer_->open(current_.toStdString(), header);
    if (!s.ok()) {
        if (error) *error = QString::fromStdString(s.message);
        writer_.reset();
        current_.clear();
        return false;
    }
    return true;
}

void JournalSession::end() {
    if (!writer_) return;
    writer_->close();
    writer_.reset();
    retire(current_, QStringLiteral(".csv"));
    current_.clear();
}

QStringList JournalSession::unfinished() const {
    QStringList out;
    const QFileInfoList files =
        QDir(dir_).entryInfoList({"*.journal.csv"}, QDir::Files, QDir::Time);
    for (const QFileInfo& f : files)
        if (f.absoluteFilePath() != QFileInfo(current_).absoluteFilePath())
            out << f.absoluteFilePath();
    return out;
}

JournalRecovery JournalSession::recover(const QString& path) {
    return recoverJournal(path.toStdString());
}

void JournalSession::retire(const QString& path, const QString& suffix) {
    if (!path.endsWith(".journal.csv")) return;
    QString target = path.chopped(int(qstrlen(".journal.csv"))) + suffix;
    for (int k = 2; QFile::exists(target); ++k)
        target = path.chopped(int(qstrlen(".journal.csv"))) + QString("-%1").arg(k) + suffix;
    QFile::rename(path, target);
}

}  // namespace tensorcal::ui
