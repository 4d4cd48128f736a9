// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A serial device ($TCS or CSV lines) read on a worker thread: the port lives there, bytes
// are parsed by core's StreamParser in bounded chunks and pushed to the pipeline. On an
// unplug (ResourceError) the port is closed, every sample already parsed is kept, and
// finished() says so; the panel offers to reconnect.
#include <QSerialPort>
#include <QString>
#include <atomic>
#include <mutex>

#include "sources/acq_source.h"
#include "tensorcal/protocol.h"

class QThread;
class QTimer;

namespace tensorcal::ui {

struct SerialSettings {
    QString port;  // a name from the list (ttyUSB0) or a typed path (/dev/pts/3)
    qint32 baud = 115200;
    QSerialPort::Parity parity = QSerialPort::NoParity;
    QSerialPort::FlowControl flow = QSerialPort::NoFlowControl;
    LineMode mode = LineMode::TCS;
    int sensors = 4;
};

class SerialSource : public AcqSource {
    Q_OBJECT
  public:
    explicit SerialSource(const SerialSettings& settings, QObject* parent = nullptr);
    ~SerialSource() override;

    bool start(AcqPipeline* sink, QString* error) override;
    void stop() override;
    bool running() const override { return running_.load(); }
    QString name() const override;
    const SerialSettings& settings() const { return settings_; }
    ParserCounters counters() const;  // any thread

  private:
    // These run on the worker thread.
    bool openPort(QString* error);
    void readAvailable();
    void portError(QSerialPort::SerialPortError error);
    void closePort();
    void emitStatus();

    SerialSettings settings_;
    AcqPipeline* sink_ = nullptr;
    QThread* thread_ = nullptr;
    QObject* context_ = nullptr;  // lives on the worker thread, parent of port and timer
    QSerialPort* port_ = nullptr;
    StreamParser parser_;
    std::vector<Sample> batch_;
    mutable std::mutex counters_mutex_;
    ParserCounters counters_;
    std::atomic<bool> running_{false};
    quint64 samples_at_status_ = 0;
    qint64 status_ms_ = 0;
};

// Plain words for a QSerialPort error, naming the port.
QString describeSerialError(QSerialPort::SerialPortError error, const QString& port,
                            const QString& detail);

}  // namespace tensorcal::ui
