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

    // Renders the banner's text or a button's label in the current language: run again on
    // a language change, so a text made from a Message is made again from that Message.
    using Text = std::function<QString()>;
    // Shows `text`; each non-empty action label gets a button running its callback.
    void post(Kind kind, Text text, Text action1 = {}, std::function<void()> run1 = {},
              Text action2 = {}, std::function<void()> run2 = {});
    // Fixed words (e.g. a device's own error text): they stay as they were posted.
    void post(Kind kind, const QString& text, const QString& action1 = {},
              std::function<void()> run1 = {}, const QString& action2 = {},
              std::function<void()> run2 = {});
    void dismiss();
    // What the operator's Dismiss does besides hiding, for the banner posted last (post()
    // clears it; dismiss() from code does not run it).
    void setOnDismiss(std::function<void()> run) { on_dismiss_ = std::move(run); }
    QString text() const;
    QPushButton* button(int index) const { return index == 0 ? first_ : second_; }

  private:
    void retranslateUi();

    QLabel* label_ = nullptr;
    QPushButton* close_ = nullptr;
    Text text_, action1_, action2_;
    QPushButton* first_ = nullptr;
    QPushButton* second_ = nullptr;
    std::function<void()> run1_, run2_, on_dismiss_;
};

}  // namespace tensorcal::ui
