// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/acq_banner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace tensorcal::ui {

AcqBanner::AcqBanner(QWidget* parent) : QFrame(parent) {
    setObjectName("AcqBanner");
    label_ = new QLabel(this);
    label_->setWordWrap(true);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    first_ = new QPushButton(this);
    second_ = new QPushButton(this);
    auto* close = new QPushButton(tr("Dismiss"), this);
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
}

void AcqBanner::post(Kind kind, const QString& text, const QString& action1,
                     std::function<void()> run1, const QString& action2,
                     std::function<void()> run2) {
    const char* style = kind == Kind::Error     ? "background:#fde2e1; border:1px solid #e0a0a0;"
                        : kind == Kind::Warning ? "background:#fff3cd; border:1px solid #e6c870;"
                                                : "background:#e3effb; border:1px solid #a8c8e8;";
    setStyleSheet(QStringLiteral("#AcqBanner { %1 border-radius: 3px; }").arg(style));
    label_->setText(text);
    first_->setText(action1);
    first_->setVisible(!action1.isEmpty());
    second_->setText(action2);
    second_->setVisible(!action2.isEmpty());
    on_dismiss_ = {};
    run1_ = std::move(run1);
    run2_ = std::move(run2);
    setVisible(true);
}

void AcqBanner::dismiss() {
    setVisible(false);
    label_->clear();
    run1_ = {};
    run2_ = {};
}

QString AcqBanner::text() const {
    return label_->text();
}

}  // namespace tensorcal::ui
