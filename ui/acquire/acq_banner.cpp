// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/acq_banner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "text/retranslate.h"

namespace tensorcal::ui {

AcqBanner::AcqBanner(QWidget* parent) : QFrame(parent) {
    setObjectName("AcqBanner");
    label_ = new QLabel(this);
    label_->setWordWrap(true);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    first_ = new QPushButton(this);
    second_ = new QPushButton(this);
    auto* close = close_ = new QPushButton(this);
    close->setObjectName("bannerDismiss");
    close->setFlat(true);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 8, 4);
    layout->addWidget(label_, 1);
    layout->addWidget(first_);
    layout->addWidget(second_);
    layout->addWidget(close);
    connect(first_, &QPushButton::clicked, this, [this] {
        auto run = run1_;
        dismiss();
        if (run) run();
    });
    connect(second_, &QPushButton::clicked, this, [this] {
        auto run = run2_;
        dismiss();
        if (run) run();
    });
    connect(close, &QPushButton::clicked, this, [this] {
        auto run = std::move(on_dismiss_);
        dismiss();
        if (run) run();
    });
    setVisible(false);
    onLanguageChange(this, [this] { retranslateUi(); });
}

void AcqBanner::retranslateUi() {
    close_->setText(tr("Dismiss"));
    label_->setText(text_ ? text_() : QString());
    first_->setText(action1_ ? action1_() : QString());
    second_->setText(action2_ ? action2_() : QString());
}

void AcqBanner::post(Kind kind, const QString& text, const QString& action1,
                     std::function<void()> run1, const QString& action2,
                     std::function<void()> run2) {
    auto fixed = [](const QString& s) -> Text {
        if (s.isEmpty()) return {};
        return [s] { return s; };
    };
    post(kind, fixed(text), fixed(action1), std::move(run1), fixed(action2), std::move(run2));
}

void AcqBanner::post(Kind kind, Text text, Text action1, std::function<void()> run1, Text action2,
                     std::function<void()> run2) {
    const char* style = kind == Kind::Error     ? "background:#fde2e1; border:1px solid #e0a0a0;"
                        : kind == Kind::Warning ? "background:#fff3cd; border:1px solid #e6c870;"
                                                : "background:#e3effb; border:1px solid #a8c8e8;";
    setStyleSheet(QStringLiteral("#AcqBanner { %1 border-radius: 3px; }").arg(style));
    text_ = std::move(text);
    action1_ = std::move(action1);
    action2_ = std::move(action2);
    retranslateUi();
    first_->setVisible(bool(action1_));
    second_->setVisible(bool(action2_));
    on_dismiss_ = {};
    run1_ = std::move(run1);
    run2_ = std::move(run2);
    setVisible(true);
}

void AcqBanner::dismiss() {
    setVisible(false);
    label_->clear();
    text_ = action1_ = action2_ = {};
    run1_ = {};
    run2_ = {};
}

QString AcqBanner::text() const {
    return label_->text();
}

}  // namespace tensorcal::ui
