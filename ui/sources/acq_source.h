// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A source of samples (demo simulator, serial device) behind one small interface, so the
// panel, the tests and the benchmark treat them alike. Samples go to an AcqPipeline.
#include <QObject>
#include <QString>

namespace tensorcal::ui {

class AcqPipeline;

struct SourceStatus {
    double rate_Hz = 0.0;  // samples per second over the last second
    quint64 samples = 0, checksum_errors = 0, seq_gaps = 0, seq_missing = 0, malformed = 0;
};

class AcqSource : public QObject {
    Q_OBJECT
  public:
    using QObject::QObject;
    // Starts streaming into `sink`; false with *error in plain words.
    virtual bool start(AcqPipeline* sink, QString* error) = 0;
    // Stops and waits until no more samples will be pushed.
    virtual void stop() = 0;
    virtual bool running() const = 0;
    virtual QString name() const = 0;

  signals:
    void statusChanged(const tensorcal::ui::SourceStatus& status);
    // The source stopped by itself (end of the demo, device unplugged): why, in plain words.
    void finished(const QString& reason, bool error);
};

}  // namespace tensorcal::ui
