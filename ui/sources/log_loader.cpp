// SPDX-License-Identifier: GPL-3.0-or-later
#include "sources/log_loader.h"

#include <QFileInfo>
#include <QSettings>
#include <QStringList>

#include "tensorcal/log_io.h"

namespace tensorcal::ui {

LogLoader::LogLoader(QObject* parent) : QObject(parent) {}

LogLoader::~LogLoader() {
    cancel();
    join();
}

void LogLoader::cancel() {
    cancel_ = true;
}

void LogLoader::join() {
    if (thread_.joinable()) thread_.join();
}

void LogLoader::load(const QString& path) {
    cancel();
    join();
    cancel_ = false;
    busy_ = true;
    emit progress(0);
    const bool skip = QSettings().value(kSkipBadRowsKey, false).toBool();
    thread_ = std::thread([this, path, skip] {
        LogReadOptions options;
        options.skip_bad_rows = skip;
        int last_percent = -1;
        options.progress = [&](std::uint64_t done, std::uint64_t total) {
            const int percent = total ? static_cast<int>(100 * done / total) : 0;
            if (percent != last_percent) {
                last_percent = percent;
                QMetaObject::invokeMethod(
                    this, [this, percent] { emit progress(percent); }, Qt::QueuedConnection);
            }
            return !cancel_.load();
        };
        LogReadResult r = readLog(path.toStdString(), options);
        const bool cancelled = cancel_.load();
        auto log = std::make_shared<Dataset>(std::move(r.log));
        const Status status = r.status;
        QString note;
        if (r.skipped_rows > 0) {
            QStringList where;
            const QString name = QFileInfo(path).fileName();
            for (std::int64_t line : r.skipped_lines) where << QString("%1:%2").arg(name).arg(line);
            if (static_cast<std::int64_t>(r.skipped_lines.size()) < r.skipped_rows) where << "...";
            const QString first = QString::fromStdString(r.first_skipped);
            note = r.skipped_rows == 1
                       ? tr("1 unreadable row skipped: %1 (%2).").arg(where.join(", "), first)
                       : tr("%1 unreadable rows skipped: %2 (first: %3).")
                             .arg(QString::number(r.skipped_rows), where.join(", "), first);
        }
        const std::int64_t skipped = r.skipped_rows;
        std::vector<std::int64_t> lines = r.skipped_lines;
        QMetaObject::invokeMethod(
            this,
            [this, path, log, status, note, cancelled, skipped, lines] {
                busy_ = false;
                skipped_rows_ = skipped;
                skipped_lines_ = lines;
                if (cancelled)
                    emit failed(path, tr("Loading %1 was cancelled.").arg(path));
                else if (!status.ok())
                    emit failed(path, QString::fromStdString(status.message));
                else
                    emit loaded(path, log, note);
            },
            Qt::QueuedConnection);
    });
}

}  // namespace tensorcal::ui
