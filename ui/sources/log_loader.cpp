// SPDX-License-Identifier: GPL-3.0-or-later
#include "sources/log_loader.h"

#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStringList>

#include "tensorcal/csv_import.h"
#include "tensorcal/log_io.h"

namespace tensorcal::ui {
namespace {

// A regular file whose first line is not a tensorcal log's: another program's CSV, to import
// (a pipe is read once, so it is never peeked at and goes to the log reader).
bool foreignCsv(const QString& path) {
    const QFileInfo info(path);
    if (!info.isFile()) return false;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return false;
    return !f.read(16).startsWith("# tensorcal-log");
}

}  // namespace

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
        LogReadResult r;
        QString imported;
        if (foreignCsv(path)) {
            CsvImportOptions io;
            io.skip_bad_rows = skip;
            CsvImportResult ir = importCsv(path.toStdString(), io);
            r.status = ir.status;
            if (!ir.status.ok())
                r.status.message =
                    tr("%1 is not a TensorCal log, and reading it as another program's CSV "
                       "failed: %2. Name its columns, unit or rate with: tensorcal-cli import "
                       "FILE --field X,Y,Z --unit uT --rate-Hz 100 -o log.csv")
                        .arg(QFileInfo(path).fileName(), QString::fromStdString(ir.status.message))
                        .toStdString();
            r.log = std::move(ir.log);
            r.skipped_rows = ir.skipped_rows;
            r.first_skipped = ir.first_skipped;
            imported = tr("Imported from another program's CSV: %1.")
                           .arg(QString::fromStdString(ir.mapping));
        } else {
            r = readLog(path.toStdString(), options);
        }
        const bool cancelled = cancel_.load();
        auto log = std::make_shared<Dataset>(std::move(r.log));
        const Status status = r.status;
        QString note = imported;
        if (r.skipped_rows > 0) {
            QStringList where;
            const QString name = QFileInfo(path).fileName();
            for (std::int64_t line : r.skipped_lines) where << QString("%1:%2").arg(name).arg(line);
            if (static_cast<std::int64_t>(r.skipped_lines.size()) < r.skipped_rows) where << "...";
            const QString first = QString::fromStdString(r.first_skipped);
            note += (note.isEmpty() ? "" : " ") +
                    (r.skipped_rows == 1
                         ? tr("1 unreadable row skipped: %1 (%2).").arg(where.join(", "), first)
                         : tr("%1 unreadable rows skipped: %2 (first: %3).")
                               .arg(QString::number(r.skipped_rows), where.join(", "), first));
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
