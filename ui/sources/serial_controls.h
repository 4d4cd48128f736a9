// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Serial port settings: the port list (refreshed on plug and unplug), a typed path for
// pseudo-terminals, baud, parity, flow control and the line protocol.
#include <QStringList>
#include <QWidget>

#include "sources/serial_source.h"

class QComboBox;
class QTimer;

namespace tensorcal::ui {

class SerialControls : public QWidget {
    Q_OBJECT
  public:
    explicit SerialControls(QWidget* parent = nullptr);
    SerialSettings settings() const;
    void setPort(const QString& port);
    void refreshPorts();  // what the timer calls
    // After a connection: the port (typed paths too), baud and protocol come back next time.
    void remember(const SerialSettings& settings);

  signals:
    void portsChanged(const QStringList& ports);

  private:
    QComboBox* port_ = nullptr;
    QComboBox* baud_ = nullptr;
    QComboBox* parity_ = nullptr;
    QComboBox* flow_ = nullptr;
    QComboBox* mode_ = nullptr;
    QStringList known_;
};

}  // namespace tensorcal::ui
