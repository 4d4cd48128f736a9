// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/guide_panel.h"

#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QTimer>
#include <QVBoxLayout>

#include "acquire/coverage_map.h"
#include "acquire/guide_text.h"
#include "session/session_store.h"

namespace tensorcal::ui {

GuidePanel::GuidePanel(SessionStore* store, QWidget* parent) : QWidget(parent), store_(store) {
    setObjectName("GuidePanel");
    plan_ = turntablePlan();
    mode_ = new QComboBox(this);
    mode_->setObjectName("guideMode");
    mode_->addItem(tr("One pass: four sensors"), false);
    mode_->addItem(tr("Two-pass rig: 1 & 3, then 2 & 4"), true);
    instruction_ = new QLabel(this);
    instruction_->setObjectName("guideInstruction");
    instruction_->setWordWrap(true);
    instruction_->setMinimumHeight(instruction_->fontMetrics().height() * 3);
    QFont big = instruction_->font();
    big.setPointSizeF(big.pointSizeF() * 1.15);
    big.setBold(true);
    instruction_->setFont(big);
    motion_ = new QLabel(this);
    motion_->setWordWrap(true);
    steps_bar_ = new QProgressBar(this);
    steps_bar_->setFormat(tr("%v of %m steps"));
    counts_ = new QLabel(this);
    counts_->setWordWrap(true);
    coverage_label_ = new QLabel(this);
    coverage_label_->setWordWrap(true);
    map_ = new CoverageMapView(this);
    verdict_ = new QLabel(this);
    verdict_->setObjectName("guideVerdict");
    verdict_->setWordWrap(true);
    verdict_->setMargin(6);
    steps_ = new QListWidget(this);
    steps_->setObjectName("guideSteps");
    steps_->setMinimumHeight(90);
    steps_->setWordWrap(true);
    steps_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 0, 0, 0);
    layout->addWidget(mode_);
    layout->addWidget(instruction_);
    layout->addWidget(motion_);
    layout->addWidget(steps_bar_);
    layout->addWidget(counts_);
    // A short title: a long one sets the whole guide's minimum width (and the window's).
    auto* cov = new QGroupBox(tr("Attitude coverage"), this);
    cov->setToolTip(tr("The field direction in the array frame (azimuth, elevation)."));
    auto* cov_layout = new QVBoxLayout(cov);
    cov_layout->setContentsMargins(4, 4, 4, 4);
    cov_layout->addWidget(map_, 1);
    cov_layout->addWidget(coverage_label_);
    layout->addWidget(cov, 2);
    layout->addWidget(verdict_);
    layout->addWidget(steps_, 1);

    connect(mode_, &QComboBox::currentIndexChanged, this,
            [this] { setTwoPass(mode_->currentData().toBool()); });
    connect(store_, &SessionStore::datasetReplaced, this, &GuidePanel::restart);
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &GuidePanel::poll);
    timer_->start(250);
    fillSteps();
    restart();
}

void GuidePanel::setTwoPass(bool two_pass) {
    if (plan_.two_pass == two_pass) return;
    plan_.two_pass = two_pass;
    const QSignalBlocker block(mode_);
    mode_->setCurrentIndex(two_pass ? 1 : 0);
    fillSteps();
    restart();
}

void GuidePanel::setPlan(const ProcedurePlan& plan) {
    plan_ = plan;
    const QSignalBlocker block(mode_);
    mode_->setCurrentIndex(plan.two_pass ? 1 : 0);
    fillSteps();
    restart();
}

void GuidePanel::fillSteps() {
    steps_->clear();
    for (int k = 0; k < plan_.totalSteps(); ++k) steps_->addItem(guideStepText(plan_, k));
    steps_bar_->setRange(0, plan_.totalSteps());
    shown_step_ = -1;
}

void GuidePanel::restart() {
    tracker_.reset();
    consumed_ = 0;
    seen_revision_ = ~std::uint64_t(0);
    assessed_segments_ = ~std::size_t(0);
    poll();
}

void GuidePanel::poll() {
    const std::uint64_t revision = store_->revision();
    if (revision == seen_revision_) return;
    seen_revision_ = revision;
    std::vector<Sample> fresh;
    if (store_->size() < consumed_) {  // cleared underneath us
        tracker_.reset();
        consumed_ = 0;
    }
    consumed_ += store_->copySamples(consumed_, std::size_t(1) << 22, fresh);
    tracker_.add(fresh);
    state_ = guideState(plan_, tracker_);
    instruction_->setText(guideInstructionText(plan_, state_));
    motion_->setText(tracker_.sampleCount() == 0 ? tr("Waiting for data.")
                     : tracker_.runSeconds() > 0.3
                         ? tr("Array still for %1 s.").arg(tracker_.runSeconds(), 0, 'f', 1)
                         : tr("Array moving."));
    steps_bar_->setValue(state_.step);
    if (state_.step != shown_step_) {
        shown_step_ = state_.step;
        for (int k = 0; k < steps_->count(); ++k) {
            QListWidgetItem* item = steps_->item(k);
            QFont f = item->font();
            f.setBold(k == state_.step);
            item->setFont(f);
            item->setForeground(k < state_.step ? QColor(0, 120, 0) : palette().text().color());
            const QString text = guideStepText(plan_, k);
            item->setText(k < state_.step ? QStringLiteral("\u2713 ") + text : text);
        }
        if (state_.step < steps_->count())
            steps_->scrollToItem(steps_->item(state_.step), QAbstractItemView::PositionAtCenter);
    }
    assess();
}

void GuidePanel::assess() {
    const std::vector<StaticSegment> segments = tracker_.segments();
    if (segments.size() == assessed_segments_) return;  // a calibration only on news
    assessed_segments_ = segments.size();
    ProcedureOptions options;
    options.geometry = store_->geometry();
    options.two_pass = plan_.two_pass;
    const bool was = assessment_.enough;
    assessment_ = assessProcedure(segments, options);
    const auto& a = assessment_;
    QString counts = plan_.two_pass ? tr("Pass A: %1, pass B: %2 orientations (%3 paired).")
                                          .arg(a.pass_a)
                                          .arg(a.pass_b)
                                          .arg(a.orientations)
                                    : tr("%1 orientations recorded.").arg(a.orientations);
    counts += QLatin1Char(' ') + tr("Reached by turning about x: %1, y: %2, z: %3.")
                                     .arg(a.per_axis[0])
                                     .arg(a.per_axis[1])
                                     .arg(a.per_axis[2]);
    counts_->setText(counts);
    std::vector<Eigen::Vector3d> dirs;
    for (const StaticSegment& s : segments)
        if (s.new_orientation) dirs.push_back(s.direction);
    map_->setCoverage(a.coverage, dirs);
    coverage_label_->setText(tr("%1 of %2 equal-area cells hold a direction (%3 %).")
                                 .arg(a.coverage.covered())
                                 .arg(a.coverage.counts.size())
                                 .arg(qRound(100 * a.coverage.fraction())));
    verdict_->setText(guideVerdictText(a));
    verdict_->setStyleSheet(a.enough ? "background:#d9f2d9; border:1px solid #7cc47c; "
                                       "border-radius:3px; font-weight:bold;"
                                     : "background:#f4f4f4; border:1px solid #cfcfcf; "
                                       "border-radius:3px;");
    if (was != a.enough) emit enoughChanged(a.enough);
}

QString GuidePanel::instructionText() const {
    return instruction_->text();
}
QString GuidePanel::verdictText() const {
    return verdict_->text();
}
QStringList GuidePanel::stepTexts() const {
    QStringList out;
    for (int k = 0; k < steps_->count(); ++k) out << steps_->item(k)->text();
    return out;
}

}  // namespace tensorcal::ui
