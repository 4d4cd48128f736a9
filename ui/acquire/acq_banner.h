// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One line of what needs the operator's attention, with up to two actions
// (Reconnect, Recover / Discard, Dismiss). Errors are a banner, never a modal dialog.
#include <QFrame>
#include <functional>

class QLabel;
class QPushButton;

namespace tensorcal::ui {

class AcqBanner : public QFrame {
    Q_OBJECT
  public:
    enum class Kind { Info, Warning, Error };
    explicit AcqBanner(QWidget* parent = nullptr);

    // Shows `text`; each non-empty action label gets a button running its callback.
    void post(Kind kind, const QString& text, const QString& action1 = {},
              std::function<void()> run1 = {}, const QString& action2 = {},
              std::function<void()> run2 = {});
    void dismiss();
    QString text() const;
    QPushButton* button(int index) const { return index == 0 ? first_ : second_; }

  private:
    QLabel* label_ = nullptr;
    QPushButton* first_ = nullptr;
    QPushButton* second_ = nullptr;
    std::function<void()> run1_, run2_;
};

}  // namespace tensorcal::ui
