// SPDX-License-Identifier: GPL-3.0-or-later
#include "sources/log_loader.h"

#include <QFileInfo>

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
    thread_ = std::thread([this, path] {
        LogReadOptions options;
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
        if (r.skipped_rows > 0)
            note = tr("%1 unreadable rows skipped (first: %2).")
                       .arg(r.skipped_rows)
                       .arg(QString::fromStdString(r.first_skipped));
        QMetaObject::invokeMethod(
            this,
            [this, path, log, status, note, cancelled] {
                busy_ = false;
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
