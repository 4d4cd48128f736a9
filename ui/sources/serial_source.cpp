// SPDX-License-Identifier: GPL-3.0-or-later
#include "sources/serial_source.h"

#include <QDateTime>
#include <QThread>
#include <QTimer>

#include "acquire/acq_pipeline.h"

namespace tensorcal::ui {
namespace {
constexpr qint64 kChunkBytes = 64 * 1024;  // bounded work per pass of the event loop
}

QString describeSerialError(QSerialPort::SerialPortError error, const QString& port,
                            const QString& detail) {
    switch (error) {
        case QSerialPort::DeviceNotFoundError:
            return QObject::tr("%1: no such device (unplugged, or the path is wrong).").arg(port);
        case QSerialPort::PermissionError:
            return QObject::tr(
                       "%1: permission denied, or the port is open in another program "
                       "(on Linux, add yourself to the 'dialout' group).")
                .arg(port);
        case QSerialPort::OpenError:
            return QObject::tr("%1: already open.").arg(port);
        case QSerialPort::ResourceError:
            return QObject::tr("%1: the device disappeared (unplugged or hung up).").arg(port);
        case QSerialPort::ReadError:  // the system's words ("Inappropriate ioctl") say nothing
            return QObject::tr("%1: the device stopped answering (unplugged or hung up).")
                .arg(port);
        case QSerialPort::UnsupportedOperationError:
            return QObject::tr("%1: the device refused the settings (%2).").arg(port, detail);
        case QSerialPort::TimeoutError:
            return QObject::tr("%1: timed out.").arg(port);
        default:
            return QObject::tr("%1: %2").arg(port, detail);
    }
}

SerialSource::SerialSource(const SerialSettings& settings, QObject* parent)
    : AcqSource(parent), settings_(settings), parser_(settings.mode, settings.sensors) {}

SerialSource::~SerialSource() {
    stop();
}

QString SerialSource::name() const {
    return tr("Serial %1, %2 baud, %3")
        .arg(settings_.port)
        .arg(settings_.baud)
        .arg(settings_.mode == LineMode::TCS ? QStringLiteral("$TCS") : QStringLiteral("CSV"));
}

ParserCounters SerialSource::counters() const {
    std::lock_guard lock(counters_mutex_);
    return counters_;
}

bool SerialSource::start(AcqPipeline* sink, QString* error) {
    if (running_.load()) return true;
    if (settings_.port.trimmed().isEmpty()) {
        if (error) *error = tr("No serial port chosen: pick one from the list or type a path.");
        return false;
    }
    sink_ = sink;
    thread_ = new QThread;
    thread_->setObjectName("serial");
    context_ = new QObject;
    context_->moveToThread(thread_);
    connect(thread_, &QThread::finished, context_, &QObject::deleteLater);
    thread_->start();
    bool ok = false;
    QString why;
    QMetaObject::invokeMethod(
        context_, [&] { ok = openPort(&why); }, Qt::BlockingQueuedConnection);
    if (!ok) {
        stop();
        if (error) *error = why;
        return false;
    }
    running_ = true;
    return true;
}

bool SerialSource::openPort(QString* error) {
    parser_.reset();
    port_ = new QSerialPort(context_);
    port_->setPortName(settings_.port.trimmed());
    port_->setBaudRate(settings_.baud);
    port_->setParity(settings_.parity);
    port_->setFlowControl(settings_.flow);
    port_->setDataBits(QSerialPort::Data8);
    port_->setStopBits(QSerialPort::OneStop);
    port_->setReadBufferSize(4 * kChunkBytes);
    if (!port_->open(QIODevice::ReadOnly)) {
        *error = describeSerialError(port_->error(), settings_.port, port_->errorString());
        delete port_;
        port_ = nullptr;
        return false;
    }
    QObject::connect(port_, &QSerialPort::readyRead, context_, [this] { readAvailable(); });
    QObject::connect(port_, &QSerialPort::errorOccurred, context_,
                     [this](QSerialPort::SerialPortError e) { portError(e); });
    auto* timer = new QTimer(context_);
    QObject::connect(timer, &QTimer::timeout, context_, [this] { emitStatus(); });
    timer->start(1000);
    status_ms_ = QDateTime::currentMSecsSinceEpoch();
    return true;
}

void SerialSource::readAvailable() {
    if (!port_) return;
    // Bounded chunks: each pass parses at most kChunkBytes, then yields to the event loop.
    const QByteArray bytes = port_->read(kChunkBytes);
    if (!bytes.isEmpty()) {
        batch_.clear();
        parser_.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                     batch_);
        sink_->push(batch_);
        std::lock_guard lock(counters_mutex_);
        counters_ = parser_.counters();
    }
    if (port_->bytesAvailable() > 0)
        QMetaObject::invokeMethod(
            context_, [this] { readAvailable(); }, Qt::QueuedConnection);
}

void SerialSource::portError(QSerialPort::SerialPortError error) {
    if (error == QSerialPort::NoError || !port_) return;
    if (error != QSerialPort::ResourceError && error != QSerialPort::DeviceNotFoundError &&
        error != QSerialPort::ReadError)
        return;  // transient (timeouts, framing): the parser counts the damage
    while (port_->bytesAvailable() > 0) {  // keep what arrived before the hang-up
        const qint64 before = port_->bytesAvailable();
        readAvailable();
        if (port_->bytesAvailable() >= before) break;
    }
    const QString why = describeSerialError(error, settings_.port, port_->errorString());
    closePort();
    running_ = false;
    emitStatus();
    const quint64 n = parser_.counters().samples;
    emit finished(
        tr("%1 The port was closed; %n sample(s) acquired kept.", nullptr, int(n)).arg(why), true);
}

void SerialSource::closePort() {
    if (!port_) return;
    port_->disconnect(context_);
    port_->close();
    port_->deleteLater();
    port_ = nullptr;
}

void SerialSource::emitStatus() {
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    const ParserCounters c = parser_.counters();
    SourceStatus st;
    st.samples = c.samples;
    st.checksum_errors = c.checksum_errors;
    st.seq_gaps = c.seq_gaps;
    st.seq_missing = c.seq_missing;
    st.malformed = c.malformed;
    const double dt = static_cast<double>(now - status_ms_) / 1000.0;
    st.rate_Hz = dt > 0.0 ? static_cast<double>(c.samples - samples_at_status_) / dt : 0.0;
    samples_at_status_ = c.samples;
    status_ms_ = now;
    emit statusChanged(st);
}

void SerialSource::stop() {
    if (thread_) {
        if (context_) {
            QMetaObject::invokeMethod(
                context_,
                [this] {
                    if (port_) readAvailable();
                    closePort();
                },
                Qt::BlockingQueuedConnection);
        }
        thread_->quit();
        thread_->wait();  // the context (with its timer) is deleted as the thread finishes
        delete thread_;
        thread_ = nullptr;
        context_ = nullptr;
    }
    running_ = false;
}

}  // namespace tensorcal::ui
