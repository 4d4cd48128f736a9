// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/segment_marks.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "acquire/acq_pipeline.h"
#include "session/session_store.h"
#include "text/retranslate.h"

namespace tensorcal::ui {

SegmentMarks::SegmentMarks(AcqPipeline* pipeline, QWidget* parent)
    : QWidget(parent), pipeline_(pipeline) {
    setObjectName("segmentMarks");
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    background_ = new QPushButton(this);
    background_->setObjectName("markBackground");
    background_->setCheckable(true);
    target_ = new QPushButton(this);
    target_->setObjectName("markTarget");
    target_->setCheckable(true);
    state_ = new QLabel(this);
    state_->setObjectName("markState");
    layout->addWidget(state_);
    layout->addWidget(background_);
    layout->addWidget(target_);
    connect(background_, &QPushButton::clicked, this,
            [this](bool on) { mark(on ? QStringLiteral("background") : QString()); });
    connect(target_, &QPushButton::clicked, this,
            [this](bool on) { mark(on ? QStringLiteral("target") : QString()); });
    // A new data set (another log, a new session) ends the mark: its names are its own.
    connect(pipeline_->store(), &SessionStore::datasetReplaced, this, [this] { mark(QString()); });
    onLanguageChange(this, [this] {
        background_->setToolTip(
            tr("Mark the samples from now on as background (no target near the array); press "
               "again to stop. Positioning subtracts the background."));
        target_->setToolTip(
            tr("Mark the samples from now on as target (the magnet near the "
               "array); press again to stop. Positioning locates it."));
        updateButtons();
    });
}

void SegmentMarks::mark(const QString& name) {
    current_ = name;
    // The journal learns the name before a sample carries it: a crash keeps the marks.
    pipeline_->markSegment(name.toStdString());
    updateButtons();
}

void SegmentMarks::updateButtons() {
    const bool bg = current_ == QLatin1String("background"),
               tg = current_ == QLatin1String("target");
    background_->setChecked(bg);
    target_->setChecked(tg);
    background_->setText(bg ? tr("Stop background") : tr("Mark background"));
    target_->setText(tg ? tr("Stop target") : tr("Mark target"));
    state_->setText(bg ? tr("Marking: background") : tg ? tr("Marking: target") : QString());
}

}  // namespace tensorcal::ui
