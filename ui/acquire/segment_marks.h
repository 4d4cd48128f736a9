// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Two buttons that mark what the array sees while acquiring: "background" (no target near)
// and "target". Each starts or stops its mark; samples arriving meanwhile get that name in the
// session log's `segment` column, which positioning reads ("Locate in session data").
#include <QWidget>

class QLabel;
class QPushButton;

namespace tensorcal::ui {

class AcqPipeline;

class SegmentMarks : public QWidget {
    Q_OBJECT
  public:
    SegmentMarks(AcqPipeline* pipeline, QWidget* parent = nullptr);

    // "background", "target" or empty: what is being marked now.
    QString current() const { return current_; }
    void mark(const QString& name);  // starts it (stopping the other); empty stops
    QPushButton* backgroundButton() const { return background_; }
    QPushButton* targetButton() const { return target_; }

  private:
    void updateButtons();

    AcqPipeline* pipeline_;
    QPushButton* background_ = nullptr;
    QPushButton* target_ = nullptr;
    QLabel* state_ = nullptr;
    QString current_;
};

}  // namespace tensorcal::ui
