// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The session details dialog: operator, site, instrument (with the instruments used before:
// choosing one fills in what was entered with it last time), array serials and notes.
#include <QDialog>

#include "session/session_details.h"

class QComboBox;
class QLineEdit;
class QPlainTextEdit;

namespace tensorcal::ui {

class SessionDialog : public QDialog {
    Q_OBJECT
  public:
    explicit SessionDialog(const SessionDetails& details, QWidget* parent = nullptr);
    SessionDetails details() const;

  private:
    void fill(const SessionDetails& d);
    void instrumentChosen(const QString& instrument);

    QLineEdit* operator_ = nullptr;
    QLineEdit* site_ = nullptr;
    QComboBox* instrument_ = nullptr;
    QLineEdit* serials_ = nullptr;
    QPlainTextEdit* notes_ = nullptr;
};

}  // namespace tensorcal::ui
