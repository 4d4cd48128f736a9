// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Loads a log on a worker thread (core readLog) with progress and cancel; the result comes
// back on the GUI thread by queued call. Errors carry the file:line from the reader.
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "tensorcal/dataset.h"

namespace tensorcal::ui {

class LogLoader : public QObject {
    Q_OBJECT
  public:
    explicit LogLoader(QObject* parent = nullptr);
    ~LogLoader() override;  // cancels and waits

    // Starts loading; a load already running is cancelled first.
    void load(const QString& path);
    void cancel();
    bool busy() const { return busy_.load(); }
    // The QSettings key of the "skip unreadable rows" option (Calibrate > Prepare data); off,
    // a bad row fails the load with its FILE:LINE:COL.
    static constexpr const char* kSkipBadRowsKey = "prepare/skipBadRows";
    // The last successful load's skipped rows and the first of their lines.
    std::int64_t lastSkippedRows() const { return skipped_rows_; }
    std::vector<std::int64_t> lastSkippedLines() const { return skipped_lines_; }

  signals:
    void progress(int percent);
    void loaded(const QString& path, std::shared_ptr<tensorcal::Dataset> log, const QString& note);
    void failed(const QString& path, const QString& message);

  private:
    void join();
    std::thread thread_;
    std::atomic<bool> cancel_{false}, busy_{false};
    std::int64_t skipped_rows_ = 0;  // GUI thread
    std::vector<std::int64_t> skipped_lines_;
};

}  // namespace tensorcal::ui
