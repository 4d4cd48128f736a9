// SPDX-License-Identifier: GPL-3.0-or-later
#include "sources/serial_controls.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSerialPortInfo>
#include <QSettings>
#include <QTimer>

#include "text/retranslate.h"

namespace tensorcal::ui {

SerialControls::SerialControls(QWidget* parent) : QWidget(parent) {
    port_ = new QComboBox(this);
    port_->setObjectName("serialPort");
    port_->setEditable(true);
    port_->setInsertPolicy(QComboBox::NoInsert);
    port_->setMinimumContentsLength(16);
    port_->lineEdit()->setPlaceholderText(tr("port or path, e.g. /dev/pts/3"));
    port_->setToolTip(tr("Pick a port (the list follows plug and unplug) or type a device path."));
    baud_ = new QComboBox(this);
    baud_->setObjectName("serialBaud");
    baud_->setEditable(true);
    for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600})
        baud_->addItem(QString::number(b));
    baud_->setCurrentText("115200");
    parity_ = new QComboBox(this);
    parity_->addItem(tr("no parity"), QSerialPort::NoParity);
    parity_->addItem(tr("even"), QSerialPort::EvenParity);
    parity_->addItem(tr("odd"), QSerialPort::OddParity);
    flow_ = new QComboBox(this);
    flow_->addItem(tr("no flow control"), QSerialPort::NoFlowControl);
    flow_->addItem(tr("RTS/CTS"), QSerialPort::HardwareControl);
    flow_->addItem(tr("XON/XOFF"), QSerialPort::SoftwareControl);
    mode_ = new QComboBox(this);
    mode_->setObjectName("serialMode");
    mode_->addItem(QStringLiteral("$TCS"), static_cast<int>(LineMode::TCS));
    mode_->addItem(QStringLiteral("CSV"), static_cast<int>(LineMode::CSV));
    mode_->setToolTip(tr("$TCS: NMEA-style lines with checksum; CSV: the log's columns."));

    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* port_label = new QLabel(this);
    layout->addWidget(port_label);
    layout->addWidget(port_, 1);
    layout->addWidget(baud_);
    layout->addWidget(parity_);
    layout->addWidget(flow_);
    layout->addWidget(mode_);
    onLanguageChange(this, [this, port_label] {
        port_->lineEdit()->setPlaceholderText(tr("port or path, e.g. /dev/pts/3"));
        port_->setToolTip(
            tr("Pick a port (the list follows plug and unplug) or type a device path."));
        parity_->setItemText(0, tr("no parity"));
        parity_->setItemText(1, tr("even"));
        parity_->setItemText(2, tr("odd"));
        flow_->setItemText(0, tr("no flow control"));
        flow_->setItemText(1, tr("RTS/CTS"));
        flow_->setItemText(2, tr("XON/XOFF"));
        mode_->setToolTip(tr("$TCS: NMEA-style lines with checksum; CSV: the log's columns."));
        port_label->setText(tr("Port:"));
    });

    auto* timer = new QTimer(this);
    connect(timer, &QTimer::timeout, this, &SerialControls::refreshPorts);
    timer->start(1000);
    refreshPorts();
    const QSettings remembered;
    const QString port = remembered.value("serial/port").toString();
    if (!port.isEmpty()) setPort(port);
    const QString baud = remembered.value("serial/baud").toString();
    if (!baud.isEmpty()) baud_->setCurrentText(baud);
    const int mode = mode_->findData(remembered.value("serial/mode", -1).toInt());
    if (mode >= 0) mode_->setCurrentIndex(mode);
}

void SerialControls::remember(const SerialSettings& settings) {
    QSettings s;
    s.setValue("serial/port", settings.port);
    s.setValue("serial/baud", QString::number(settings.baud));
    s.setValue("serial/mode", static_cast<int>(settings.mode));
}

void SerialControls::refreshPorts() {
    QStringList names;
    const auto ports = QSerialPortInfo::availablePorts();
    for (const QSerialPortInfo& p : ports) names << p.systemLocation();
    if (names == known_) return;
    known_ = names;
    const QString typed = port_->currentText();
    const QSignalBlocker block(port_);
    port_->clear();
    for (const QSerialPortInfo& p : ports) {
        const QString what = p.description().isEmpty() ? p.manufacturer() : p.description();
        port_->addItem(what.isEmpty() ? p.systemLocation()
                                      : QStringLiteral("%1  (%2)").arg(p.systemLocation(), what),
                       p.systemLocation());
    }
    port_->setEditText(typed.isEmpty() && !names.isEmpty() ? names.front() : typed);
    emit portsChanged(names);
}

void SerialControls::setPort(const QString& port) {
    port_->setEditText(port);
}

SerialSettings SerialControls::settings() const {
    SerialSettings s;
    // A listed entry carries its path as data; a typed one is used as written.
    const int index = port_->findText(port_->currentText());
    s.port = index >= 0 ? port_->itemData(index).toString() : port_->currentText().trimmed();
    s.baud = baud_->currentText().toInt();
    if (s.baud <= 0) s.baud = 115200;
    s.parity = static_cast<QSerialPort::Parity>(parity_->currentData().toInt());
    s.flow = static_cast<QSerialPort::FlowControl>(flow_->currentData().toInt());
    s.mode = static_cast<LineMode>(mode_->currentData().toInt());
    return s;
}

}  // namespace tensorcal::ui
