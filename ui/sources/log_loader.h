// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Loads a log on a worker thread (core readLog) with progress and cancel; the result comes
// back on the GUI thread by queued call. Errors carry the file:line from the reader.
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <thread>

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

  signals:
    void progress(int percent);
    void loaded(const QString& path, std::shared_ptr<tensorcal::Dataset> log, const QString& note);
    void failed(const QString& path, const QString& message);

  private:
    void join();
    std::thread thread_;
    std::atomic<bool> cancel_{false}, busy_{false};
};

}  // namespace tensorcal::ui
