// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Parameter tables per sensor: P and Q with standard deviations, and the physical errors.
#include <QWidget>

#include "tensorcal/calibration.h"

class QTableWidget;
class QLabel;

namespace tensorcal::ui {

class ParamTable : public QWidget {
    Q_OBJECT
  public:
    explicit ParamTable(QWidget* parent = nullptr);
    void setResult(const CalibrationResult* result);  // nullptr clears

    QTableWidget* correctionTable() const { return correction_; }
    QTableWidget* physicalTable() const { return physical_; }
    // The site gradient and temperature coefficients; hidden without site terms.
    QTableWidget* siteTable() const { return site_; }
    QLabel* siteNote() const { return site_note_; }
    QLabel* note() const { return note_; }

  private:
    QLabel* note_ = nullptr;
    QTableWidget* correction_ = nullptr;
    QTableWidget* physical_ = nullptr;
    QLabel* site_heading_ = nullptr;
    QLabel* site_note_ = nullptr;
    QTableWidget* site_ = nullptr;
};

}  // namespace tensorcal::ui
