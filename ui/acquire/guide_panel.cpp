// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/guide_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include "acquire/coverage_map.h"
#include "acquire/guide_text.h"
#include "session/session_store.h"
#include "text/message_text.h"
#include "text/retranslate.h"

namespace tensorcal::ui {

ProcedurePlan oneSensorPlan() {
    PlanOptions o;
    o.tilts_x_deg.clear();
    for (int k = 0; k < 12; ++k) o.tilts_x_deg.push_back(k <= 6 ? 30.0 * k : 30.0 * k - 360.0);
    o.tilts_y_deg.clear();
    o.heading_step_deg = 60.0;
    return turntablePlan(o);
}

GuidePanel::GuidePanel(SessionStore* store, QWidget* parent) : QWidget(parent), store_(store) {
    setObjectName("GuidePanel");
    plan_ = turntablePlan();
    mode_ = new QComboBox(this);
    mode_->setObjectName("guideMode");
    mode_->addItem(QString(), false);
    mode_->addItem(QString(), true);
    nameModes();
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
    temperature_ = new QLabel(this);
    temperature_->setObjectName("guideTemperature");
    temperature_->setWordWrap(true);
    temperature_->setVisible(false);
    repeat_ = new QPushButton(tr("Repeat the rotation at another temperature"), this);
    repeat_->setObjectName("guideRepeatRotation");
    repeat_->setToolTip(
        tr("Follow the plan once more after the array has warmed or cooled: with both "
           "rotations the temperature term (Calibrate > Site) can tell the offsets' drift "
           "from the offsets."));
    repeat_->setVisible(false);
    steps_ = new QListWidget(this);
    steps_->setObjectName("guideSteps");
    steps_->setMinimumHeight(90);
    steps_->setWordWrap(true);
    steps_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

    plan_label_ = new QLabel(this);
    plan_label_->setObjectName("guidePlan");
    plan_label_->setWordWrap(true);
    auto* load = new QPushButton(tr("Load plan..."), this);
    load->setObjectName("guideLoadPlan");
    load->setToolTip(tr("A custom turntable plan from a plan file (see the manual)."));
    auto* builtin = new QPushButton(tr("Default plan"), this);
    builtin->setObjectName("guideDefaultPlan");
    auto* plan_row = new QHBoxLayout;
    plan_row->setContentsMargins(0, 0, 0, 0);
    plan_row->addWidget(plan_label_, 1);
    plan_row->addWidget(load);
    plan_row->addWidget(builtin);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 0, 0, 0);
    layout->addWidget(mode_);
    layout->addLayout(plan_row);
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
    layout->addWidget(temperature_);
    layout->addWidget(repeat_);
    layout->addWidget(steps_, 1);

    connect(mode_, &QComboBox::currentIndexChanged, this,
            [this] { setTwoPass(mode_->currentData().toBool()); });
    connect(load, &QPushButton::clicked, this, &GuidePanel::choosePlanFile);
    connect(repeat_, &QPushButton::clicked, this, &GuidePanel::repeatRotation);
    connect(builtin, &QPushButton::clicked, this, &GuidePanel::useDefaultPlan);
    connect(store_, &SessionStore::datasetReplaced, this, &GuidePanel::restart);
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &GuidePanel::poll);
    timer_->start(250);
    fillSteps();
    restart();
    onLanguageChange(this, [this] { retranslateUi(); });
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

bool GuidePanel::loadPlan(const QString& path, QString* error) {
    ProcedurePlan plan;
    const Status st = loadPlanFile(path.toStdString(), &plan);
    if (!st.ok()) {
        if (error) *error = messageText(messageOf(st));
        return false;
    }
    plan_path_ = path;
    setPlan(plan);
    return true;
}

void GuidePanel::useDefaultPlan() {
    PlanOptions o;
    o.two_pass = plan_.two_pass;
    plan_path_.clear();
    setPlan(one_sensor_ ? oneSensorPlan() : turntablePlan(o));
}

// The mode's words: one sensor has no pass to choose, so the choice is shown but disabled.
void GuidePanel::nameModes() {
    mode_->setItemText(0, one_sensor_ ? tr("One sensor: attitudes over the whole sphere")
                                      : tr("One pass: four sensors"));
    mode_->setItemText(1, tr("Two-pass rig: 1 & 3, then 2 & 4"));
    mode_->setEnabled(!one_sensor_);
    mode_->setToolTip(one_sensor_ ? tr("A one-sensor log has no gradient tensor: only the "
                                       "scalar calibration (|B| = F) applies, one pass.")
                                  : QString());
}

// A log with one sensor, or back to four: the built-in plan that suits it (a plan file the
// operator chose stays).
void GuidePanel::followSensorCount() {
    const bool one = store_->geometry().sensorCount() == 1;
    if (one == one_sensor_) return;
    one_sensor_ = one;
    if (one) plan_.two_pass = false;
    if (plan_path_.isEmpty()) {
        PlanOptions o;
        o.two_pass = plan_.two_pass;
        plan_ = one ? oneSensorPlan() : turntablePlan(o);
    }
    const QSignalBlocker block(mode_);
    mode_->setCurrentIndex(plan_.two_pass ? 1 : 0);
    nameModes();
    fillSteps();
}

void GuidePanel::choosePlanFile() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Load plan"), QFileInfo(plan_path_).absolutePath(),
                                     tr("Plan files (*.plan *.txt);;All files (*)"));
    if (path.isEmpty()) return;
    QString error;
    if (!loadPlan(path, &error)) QMessageBox::warning(this, tr("Load plan"), error);
}

void GuidePanel::showPlanName() {
    plan_label_->setText(
        !plan_path_.isEmpty() ? tr("Plan: %1, %n step(s).", nullptr, plan_.totalSteps())
                                    .arg(QFileInfo(plan_path_).fileName())
        : one_sensor_
            ? tr("Plan: the one-sensor plan, the field over the whole sphere for the scalar "
                 "calibration, %n step(s).",
                 nullptr, plan_.totalSteps())
            : tr("Plan: the default turntable plan, %n step(s).", nullptr, plan_.totalSteps()));
    // The plan's own tolerance: what "matches a step" means.
    plan_label_->setText(plan_label_->text() + QLatin1Char(' ') +
                         tr("A hold records a step within %1\u00b0 of its attitude.")
                             .arg(plan_.tolerance_deg, 0, 'g', 3));
    plan_label_->setToolTip(plan_path_);
}

QString GuidePanel::planText() const {
    return plan_label_->text();
}

void GuidePanel::fillSteps() {
    steps_->clear();
    for (int k = 0; k < plan_.totalSteps(); ++k) steps_->addItem(guideStepText(plan_, k));
    steps_bar_->setRange(0, plan_.totalSteps());
    shown_step_ = -1;
    showPlanName();
}

void GuidePanel::repeatRotation() {
    rotation_.rotation = 2;
    rotation_.first_sample = tracker_.sampleCount();
    shown_step_ = -1;  // the step list starts again
    seen_revision_ = ~std::uint64_t(0);
    poll();
}

QString GuidePanel::temperatureText() const {
    return temperature_->text();
}

void GuidePanel::restart() {
    followSensorCount();
    rotation_ = GuideRotation{};
    tracker_.reset();
    consumed_ = 0;
    seen_revision_ = ~std::uint64_t(0);
    assessed_segments_ = ~std::size_t(0);
    assessed_swept_ = ~std::size_t(0);
    assessed_clock_.invalidate();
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
    state_ = guideState(plan_, tracker_, rotation_);
    showInstruction();
    temperature_->setVisible(state_.has_temperature);
    temperature_->setText(state_.has_temperature ? messageText(state_.temperature) : QString());
    temperature_->setStyleSheet(
        state_.has_temperature && !state_.temp_span_enough ? "color:#8a5a00;" : QString());
    repeat_->setVisible(state_.offer_repeat);
    QString motion = tracker_.sampleCount() == 0 ? tr("Waiting for data.")
                     : !tracker_.moving()
                         ? tr("Array still for %1 s.").arg(tracker_.runSeconds(), 0, 'f', 1)
                         : tr("Array moving.");
    // How a hold is told from a turn, from the data; before the first hold the estimate is
    // the turning itself, not the noise: not worth a number.
    const bool any_hold = tracker_.sampleCount() > 0 && !tracker_.segments().empty();
    if (tracker_.sampleCount() > 0 && !any_hold)
        motion +=
            QLatin1Char(' ') + tr("No hold yet: orientations are counted as the array turns.");
    if (any_hold && tracker_.noise_nT() > 0.0 && tracker_.rate_Hz() > 0.0)
        motion +=
            QLatin1Char(' ') + tr("Still means within the noise (%1 nT) for %2 samples "
                                  "(%3 s at %4 Hz).")
                                   .arg(tracker_.noise_nT(), 0, 'g', 2)
                                   .arg(tracker_.windowSamples())
                                   .arg(tracker_.windowSamples() / tracker_.rate_Hz(), 0, 'g', 2)
                                   .arg(tracker_.rate_Hz(), 0, 'g', 3);
    motion_->setText(motion);
    steps_bar_->setValue(state_.recorded);
    if (state_.step != shown_step_ || state_.done != shown_done_) {
        shown_step_ = state_.step;
        shown_done_ = state_.done;
        for (int k = 0; k < steps_->count(); ++k) {
            // Ticked only when a hold matched the step's attitude (matchPlan).
            const bool done = k < static_cast<int>(state_.done.size()) &&
                              state_.done[static_cast<std::size_t>(k)];
            QListWidgetItem* item = steps_->item(k);
            QFont f = item->font();
            f.setBold(k == state_.step);
            item->setFont(f);
            item->setForeground(done ? QColor(0, 120, 0) : palette().text().color());
            const QString text = guideStepText(plan_, k);
            item->setText(done ? QStringLiteral("\u2713 ") + text : text);
            item->setData(Qt::UserRole, done);
        }
        if (state_.step < steps_->count())
            steps_->scrollToItem(steps_->item(state_.step), QAbstractItemView::PositionAtCenter);
    }
    assess();
}

// All steps matched but the verdict still misses something: the instruction says so rather
// than sending the operator to Calibrate (the bar and the verdict box never disagree).
void GuidePanel::showInstruction() {
    if (state_.finished && !assessment_.enough && plan_.totalSteps() > 0)
        instruction_->setText(messageText(makeMessage(
            MessageCode::GuideAllRecordedNotEnough, {MessageArg::count("n", plan_.totalSteps())})));
    else
        instruction_->setText(guideInstructionText(plan_, state_));
}

void GuidePanel::refresh() {
    poll();
    assessed_clock_.invalidate();
    assess();
}

void GuidePanel::assess() {
    const std::vector<StaticSegment> segments = tracker_.segments();
    // A calibration only on news: a new hold, or new swept directions at most once a second.
    const std::size_t swept = tracker_.sweptCandidates();
    const bool new_holds = segments.size() != assessed_segments_;
    const bool new_swept = swept != assessed_swept_ &&
                           (!assessed_clock_.isValid() || assessed_clock_.elapsed() >= 1000);
    if (!new_holds && !new_swept) return;
    assessed_segments_ = segments.size();
    assessed_swept_ = swept;
    assessed_clock_.start();
    ProcedureOptions options;
    options.geometry = store_->geometry();
    options.two_pass = plan_.two_pass;
    const bool was = assessment_.enough;
    const std::vector<SweptSample> moving = tracker_.swept();
    assessment_ = assessProcedure(segments, options, moving);
    const auto& a = assessment_;
    QString counts = plan_.two_pass ? tr("Pass A: %1, pass B: %2 orientations (%3 paired).")
                                          .arg(a.pass_a)
                                          .arg(a.pass_b)
                                          .arg(a.orientations)
                                    : tr("%n orientation(s): %1 held still, %2 swept while "
                                         "turning.",
                                         nullptr, a.orientations)
                                          .arg(a.held)
                                          .arg(a.swept);
    counts += QLatin1Char(' ') + tr("Reached by turning about x: %1, y: %2, z: %3.")
                                     .arg(a.per_axis[0])
                                     .arg(a.per_axis[1])
                                     .arg(a.per_axis[2]);
    if (state_.extra > 0)
        counts += QLatin1Char(' ') +
                  tr("Extra orientations, matching no step of the plan: %1.").arg(state_.extra);
    counts_->setText(counts);
    std::vector<Eigen::Vector3d> dirs;
    for (const StaticSegment& s : segments)
        if (s.new_orientation) dirs.push_back(s.direction);
    if (!plan_.two_pass)
        for (const SweptSample& w : moving) dirs.push_back(w.direction);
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
    showInstruction();
    if (was != a.enough) emit enoughChanged(a.enough);
}

// A language change: the fixed texts again, then the plan, the steps, the instruction and the
// counts rendered again from the guide's state (nothing is re-read from the data).
void GuidePanel::retranslateUi() {
    nameModes();
    steps_bar_->setFormat(tr("%v of %m steps"));
    if (auto* load = findChild<QPushButton*>("guideLoadPlan")) {
        load->setText(tr("Load plan..."));
        load->setToolTip(tr("A custom turntable plan from a plan file (see the manual)."));
    }
    if (auto* builtin = findChild<QPushButton*>("guideDefaultPlan"))
        builtin->setText(tr("Default plan"));
    if (auto* cov = findChild<QGroupBox*>()) {
        cov->setTitle(tr("Attitude coverage"));
        cov->setToolTip(tr("The field direction in the array frame (azimuth, elevation)."));
    }
    fillSteps();
    seen_revision_ = ~std::uint64_t(0);    // poll() renders the instruction and the motion
    assessed_segments_ = ~std::size_t(0);  // assess() the counts and the verdict
    poll();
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
