// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/calibration_panel.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>

#include "calibrate/calib_apply_view.h"
#include "calibrate/calib_convergence_plot.h"
#include "calibrate/calib_runner.h"
#include "calibrate/calib_settings.h"
#include "calibrate/compare_view.h"
#include "calibrate/export_files.h"
#include "calibrate/export_kind.h"
#include "calibrate/param_table.h"
#include "calibrate/results_text.h"
#include "calibrate/results_view.h"
#include "calibrate/site_settings.h"
#include "positioning/positioning_panel.h"
#include "positioning/positioning_text.h"
#include "positioning/positioning_view.h"
#include "prepare/prepare_model.h"
#include "prepare/prepare_panel.h"
#include "report/report_writer.h"
#include "session/session_store.h"
#include "shell/language_menu.h"
#include "shell/main_window.h"
#include "tensorcal/site_gradient.h"
#include "text/message_text.h"
#include "text/retranslate.h"
#include "widgets/wheel_guard.h"

namespace tensorcal::ui {
namespace {

QWidget* emptyState(QWidget* parent) {
    auto* w = new QWidget(parent);
    w->setObjectName("emptyState");
    auto* layout = new QVBoxLayout(w);
    layout->addStretch(1);
    auto* label = new QLabel(w);
    onLanguageChange(label, [label] {
        label->setText(QObject::tr(
            "<h2>Nothing to calibrate yet</h2><p>Connect a device, open a log, or start "
            "the demo (File menu or the Acquire tab).</p><p>Then rotate the array "
            "through many attitudes and press <b>Calibrate</b> (Ctrl+K).</p>"));
    });
    label->setAlignment(Qt::AlignCenter);
    label->setWordWrap(true);
    layout->addWidget(label);
    layout->addStretch(2);
    return w;
}
}  // namespace

CalibrationPanel::CalibrationPanel(SessionStore* session, QWidget* parent)
    : QWidget(parent), session_(session) {
    setObjectName("CalibrationPanel");
    runner_ = new CalibRunner(this);
    auto* root = new QHBoxLayout(this);
    auto* split = new QSplitter(Qt::Horizontal, this);
    root->addWidget(split);

    // Left column: data, settings, run controls, live convergence.
    auto* left = new QWidget(split);
    auto* left_layout = new QVBoxLayout(left);
    left_layout->setContentsMargins(0, 0, 4, 0);
    data_label_ = new QLabel(left);
    data_label_->setObjectName("dataLabel");
    data_label_->setWordWrap(true);
    left_layout->addWidget(data_label_);
    auto* scroll = new QScrollArea(left);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    settings_ = new CalibSettingsWidget(scroll);
    scroll->setWidget(settings_);
    scrollWheelPassesUnfocusedFields(settings_);
    // The whole form when the screen allows (no scroll bar hiding "Restore defaults"); the
    // convergence plot takes the rest. On a short screen (700 px) the form scrolls instead of
    // pushing the window past the screen.
    scroll->setMinimumHeight(std::min(settings_->sizeHint().height(), 160));
    left_layout->addWidget(scroll, 0);
    auto* buttons = new QHBoxLayout;
    calibrate_ = new QPushButton(left);
    calibrate_->setObjectName("calibrateButton");
    calibrate_->setDefault(true);
    cancel_ = new QPushButton(left);
    cancel_->setObjectName("cancelButton");
    buttons->addWidget(calibrate_, 2);
    buttons->addWidget(cancel_, 1);
    left_layout->addLayout(buttons);
    progress_ = new QProgressBar(left);
    progress_->setObjectName("progressBar");
    progress_->setRange(0, 1000);
    progress_->setTextVisible(false);
    left_layout->addWidget(progress_);
    stage_ = new QLabel(left);
    stage_->setObjectName("stageLabel");
    stage_->setWordWrap(true);
    left_layout->addWidget(stage_);
    message_ = new QLabel(left);
    message_->setObjectName("messageLabel");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    left_layout->addWidget(message_);
    convergence_ = new ConvergencePlot(left);
    left_layout->addWidget(convergence_, 1);
    split->addWidget(left);

    // Right: the empty state, or the result tabs.
    stack_ = new QStackedWidget(split);
    stack_->addWidget(emptyState(stack_));
    tabs_ = new QTabWidget(stack_);
    tabs_->setObjectName("resultTabs");
    results_ = new ResultsView(tabs_);
    params_ = new ParamTable(tabs_);
    compare_ = new CompareView(tabs_);
    apply_ = new CalibApplyView(session_, tabs_);
    tabs_->addTab(results_, QString());
    tabs_->addTab(params_, QString());
    tabs_->addTab(compare_, QString());
    tabs_->addTab(apply_, QString());
    prepare_model_ = new PrepareModel(session_, this);
    prepare_ = new PreparePanel(session_, prepare_model_, tabs_);
    tabs_->addTab(prepare_, QString());
    stack_->addWidget(tabs_);
    split->addWidget(stack_);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 3);
    left->setMinimumWidth(settings_->sizeHint().width() + 24);
    split->setSizes({400, 1000});

    // The comparison runs on what Calibrate would: the prepared log with the site terms.
    compare_->setSources(
        [this] {
            CompareInput in;
            in.site = settings_->siteOptions();
            in.error =
                siteInput(prepare_model_->prepare(session_->snapshot()).log, in.site, &in.data);
            return in;
        },
        [this] { return settings_->options(); });

    connect(calibrate_, &QPushButton::clicked, this, [this] { startCalibration(); });
    connect(cancel_, &QPushButton::clicked, this, &CalibrationPanel::cancelCalibration);
    connect(runner_, &CalibRunner::finished, this, &CalibrationPanel::onFinished);
    connect(session_, &SessionStore::calibrationChanged, this,
            &CalibrationPanel::onCalibrationChanged);
    connect(session_, &SessionStore::datasetReplaced, this, &CalibrationPanel::updateDataState);
    timer_ = new QTimer(this);
    timer_->setInterval(40);  // ~25 Hz: progress and convergence redraws, never queued
    connect(timer_, &QTimer::timeout, this, &CalibrationPanel::poll);
    timer_->start();

    QSettings s;
    settings_->load(s);
    setStage([] { return tr("Idle."); });
    setBusy(false);
    onLanguageChange(this, [this] { retranslateUi(); });
    onCalibrationChanged();
}

// The panel's own texts; the stage and the message are re-rendered from what they said.
void CalibrationPanel::retranslateUi() {
    calibrate_->setText(tr("Calibrate"));
    calibrate_->setToolTip(tr("Calibrate the session's samples with these settings (Ctrl+K)."));
    cancel_->setText(tr("Cancel"));
    cancel_->setToolTip(tr("Stop the running calibration (Esc); the previous result is kept."));
    tabs_->setTabText(tabs_->indexOf(results_), tr("Results"));
    tabs_->setTabText(tabs_->indexOf(params_), tr("Parameters"));
    tabs_->setTabText(tabs_->indexOf(compare_), tr("Compare pipelines"));
    tabs_->setTabText(tabs_->indexOf(apply_), tr("Apply to stream"));
    tabs_->setTabText(tabs_->indexOf(prepare_), tr("Prepare data"));
    stage_->setText(stage_text_ ? stage_text_() : QString());
    message_->setText(message_text_ ? message_text_() : QString());
    for (const auto& [action, text] : action_texts_) action->setText(text());
    params_->setResult(session_->calibration().get());  // its rows and note, in the new words
    updateDataState();
}

void CalibrationPanel::setStage(std::function<QString()> text) {
    stage_text_ = std::move(text);
    stage_->setText(stage_text_ ? stage_text_() : QString());
}

CalibrationPanel::~CalibrationPanel() {
    shutdown();
}

void CalibrationPanel::shutdown() {
    if (shut_down_) return;
    shut_down_ = true;
    runner_->cancel();
    compare_->cancel();
    runner_->wait();
    QSettings s;
    settings_->save(s);
}

void CalibrationPanel::installActions(MainWindow* window) {
    window_ = window;
    QMenu* tools = window->toolsMenu();
    calibrate_action_ = tools->addAction(tr("&Calibrate"), this, [this] { startCalibration(); });
    action_texts_.emplace_back(calibrate_action_, [] { return tr("&Calibrate"); });
    calibrate_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    cancel_action_ =
        tools->addAction(tr("Cancel calibration"), this, &CalibrationPanel::cancelCalibration);
    cancel_action_->setShortcut(QKeySequence(Qt::Key_Escape));
    action_texts_.emplace_back(cancel_action_, [] { return tr("Cancel calibration"); });
    QAction* compare = tools->addAction(tr("Compare &pipelines"), this, [this, window] {
        window->showPanel(this);
        tabs_->setCurrentWidget(compare_);
        compare_->start();
    });
    compare->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K));
    action_texts_.emplace_back(compare, [] { return tr("Compare &pipelines"); });

    QMenu* file = window->fileMenu();
    // Before Quit, wherever the other panels put their actions.
    QAction* first = nullptr;
    for (QAction* a : file->actions())
        if (a->shortcut() == QKeySequence(QKeySequence::Quit)) first = a;
    auto add = [&](std::function<QString()> text, QKeySequence key, auto slot) {
        auto* a = new QAction(text(), file);
        action_texts_.emplace_back(a, std::move(text));
        a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        file->insertAction(first, a);
        return a;
    };
    add([] { return tr("Load &calibration file..."); },
        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O),
        [this, window] {
            window->showPanel(this);
            loadCalibrationWithDialog();
        });
    add([] { return tr("&Export calibration (JSON)..."); }, QKeySequence(Qt::CTRL | Qt::Key_E),
        [this] { exportWithDialog(kJson); });
    add([] { return tr("Export corrected &log (CSV, XYZ)..."); },
        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E), [this] { exportWithDialog(kCsv); });
    add([] { return tr("Export &report (PDF)..."); }, QKeySequence(Qt::CTRL | Qt::Key_R),
        [this] { exportWithDialog(kReport); });
    add([] { return tr("Export &plot (PNG, SVG, PDF)..."); },
        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P), [this] { exportWithDialog(kPlot); });
    if (first) file->insertSeparator(first);
    installLanguageMenu(window->viewMenu(), window);
}

bool CalibrationPanel::isRunning() const {
    return runner_->running();
}
double CalibrationPanel::lastCancelLatencyMs() const {
    return runner_->lastCancelLatencyMs();
}

QString CalibrationPanel::siteInput(const Dataset& log, const SiteFitOptions& site,
                                    SiteData* data) const {
    const bool site_fit = site.site_gradient || site.temperature != TemperatureModel::None;
    if (site_fit && !log.samples.empty()) {
        const CalibrationOptions o = settings_->options();
        if (o.model != ModelKind::Paper || !o.uniform_field)
            return tr(
                "The site gradient and the temperature term go with the paper model in "
                "a field whose gradient they model: choose the paper model and a "
                "uniform field, or set the site terms off.");
        const QString name = session_->source().isEmpty()
                                 ? tr("the session")
                                 : QFileInfo(session_->source()).fileName();
        if (Status st = siteData(log, name.toStdString(), site, data); !st.ok())
            return tr("Cannot calibrate with the site terms: %1").arg(statusText(st));
        return {};
    }
    data->base = calibrationData(log);
    // Temperatures for the residual-against-temperature plot, when every sample has one.
    SiteFitOptions temps;
    temps.temperature = TemperatureModel::Offset;
    temps.attitude = AttitudeSource::None;
    SiteData with;
    if ((log.has_temp || log.has_sensor_temp) && siteData(log, "", temps, &with).ok() &&
        with.base.measured_nT.size() == data->base.measured_nT.size())
        data->temp_C = std::move(with.temp_C);
    return {};
}

bool CalibrationPanel::startCalibration() {
    if (runner_->running()) return false;
    // The window and exclusions of Prepare data apply; the outliers map back by time.
    PreparedLog prepared = prepare_model_->prepare(session_->snapshot());
    if (prepared.summary.samples_kept == 0 && prepared.summary.samples_total > 0) {
        const Message m = makeMessage(MessageCode::PrepNothingKept,
                                      {MessageArg::count("n", prepared.summary.samples_total)});
        showMessage([m] { return messageText(m); }, true);
        return false;
    }
    const Dataset& log = prepared.log;
    // One sensor (an imported board or IMU): only the scalar model applies; the others need
    // the cross's four. Said, not silently swapped.
    bool scalar_note = false;
    if (log.geometry.layout == Layout::Single) {
        CalibrationOptions o = settings_->options();
        if (o.model != ModelKind::Scalar) {
            o.model = ModelKind::Scalar;
            if (o.objective && *o.objective != Objective::Scalar) o.objective.reset();
            settings_->setOptions(o);
            scalar_note = true;
        }
    }
    const SiteFitOptions site = settings_->siteOptions();
    SiteData data;
    if (const QString error = siteInput(log, site, &data); !error.isEmpty()) {
        showMessage(error, true);
        return false;
    }
    if (data.base.measured_nT.empty()) {
        const std::size_t n = log.samples.size();
        showMessage(
            [n] {
                return n == 0 ? tr("No samples: connect a device, open a log, or start the demo.")
                              : tr("None of the %Ln sample(s) has every sensor measured: "
                                   "nothing to calibrate.",
                                   nullptr, int(std::min<std::size_t>(n, INT_MAX)));
            },
            true);
        return false;
    }
    const CalibrationOptions options = settings_->options();
    std::string why;
    if (!options.isValid(&why)) {
        showMessage([w = QString::fromStdString(why)] { return tr("Invalid settings: %1").arg(w); },
                    true);
        return false;
    }
    convergence_->reset();
    progress_->setValue(0);
    const std::size_t n = data.base.measured_nT.size();
    setStage([n] { return tr("Starting on %Ln sample(s) ...", nullptr, int(n)); });
    run_revision_ = session_->revision();
    run_samples_ = session_->size();
    run_times_ = calibrationSampleTimes(log);
    run_preparation_ = prepared.summary;
    stage_shows_run_ = true;
    stage_shows_new_data_ = false;
    if (scalar_note)
        showMessage(
            [] {
                return tr(
                    "One sensor in this log: the error model is set to scalar (|B| = F), "
                    "the one that applies to a single sensor.");
            },
            false);
    else
        showMessage(std::function<QString()>(), false);
    run_clock_.start();
    runner_->start(std::move(data), options, site);
    setBusy(true);
    QSettings s;
    settings_->save(s);
    return true;
}

void CalibrationPanel::cancelCalibration() {
    if (!runner_->running()) return;
    runner_->cancel();
    setStage([] { return tr("Cancelling ..."); });
}

void CalibrationPanel::setBusy(bool busy) {
    calibrate_->setEnabled(!busy);
    cancel_->setEnabled(busy);
    settings_->setEnabled(!busy);
    if (calibrate_action_) calibrate_action_->setEnabled(!busy);
    if (cancel_action_) cancel_action_->setEnabled(busy);
    progress_->setTextVisible(busy);
}

void CalibrationPanel::poll() {
    if (session_->revision() != seen_revision_) updateDataState();
    if (!runner_->running()) return;
    const std::vector<ProgressPoint> points = runner_->takeProgress();
    if (points.empty()) return;
    convergence_->addPoints(points);
    convergence_->replot();
    const ProgressPoint& p = points.back();
    progress_->setValue(int(std::clamp(p.fraction, 0.0, 1.0) * 1000));
    progress_->setFormat(QString("%1 %p%").arg(stageName(p.stage)));
    setStage([p] {
        QString text = tr("%1: iteration %2").arg(stageName(p.stage)).arg(p.iteration);
        if (p.iterations > 0) text += tr(" of %1").arg(p.iterations);
        return text + tr(", best cost %1").arg(QString::number(p.best_cost, 'g', 4));
    });
}

void CalibrationPanel::onFinished(std::shared_ptr<const CalibrationResult> result) {
    // The last points (all of them for a fast run) arrive after the worker returned.
    convergence_->addPoints(runner_->takeProgress());
    // Each stage's initial and final cost: a closed form reports a single step otherwise.
    convergence_->showStages(result->stages);
    convergence_->replot();
    last_result_ = result;
    setBusy(false);
    progress_->setValue(result->status.code == StatusCode::Cancelled ? 0 : 1000);
    switch (result->status.code) {
        case StatusCode::Cancelled:
            // Say what is true: how long it ran, and whether there is an earlier result.
            setStage([kept = session_->calibration() != nullptr,
                      ran_s = run_clock_.elapsed() / 1000.0,
                      latency_ms = runner_->lastCancelLatencyMs()] {
                return (kept ? tr("Cancelled after %1 s (stopped %2 ms after Cancel); the "
                                  "previous calibration is kept.")
                             : tr("Cancelled after %1 s (stopped %2 ms after Cancel); there is "
                                  "no calibration yet."))
                    .arg(QString::number(ran_s, 'f', 1), QString::number(latency_ms, 'f', 0));
            });
            break;
        case StatusCode::BadInput:
        case StatusCode::IoError:
            setStage([] { return tr("Failed."); });
            showMessage(
                [st = result->status] { return tr("Calibration failed: %1").arg(statusText(st)); },
                true);
            break;
        default:
            // Most fits take milliseconds: "0.00 s" read as if nothing had run.
            setStage([result] {
                return tr("Finished in %1: %2")
                    .arg(durationText(result->wall_seconds), outcomeTitle(outcomeOf(*result)));
            });
            prepared_result_ = result;
            result_preparation_ = run_preparation_;
            prepare_model_->setOutliers(run_times_, result->outliers);
            session_->setCalibration(result);
            tabs_->setCurrentWidget(results_);
            break;
    }
    emit calibrationFinished();
}

void CalibrationPanel::onCalibrationChanged() {
    auto result = session_->calibration();
    if (result) {  // the advice above the noise floor names what this log allows
        const Dataset log = session_->snapshot();
        results_->setLogTerms(log.has_attitude, log.has_temp || log.has_sensor_temp);
    }
    results_->setResult(result);
    params_->setResult(result.get());
    if (result && result->status.code != StatusCode::BadInput &&
        result->status.code != StatusCode::Cancelled && !apply_->fromFile())
        apply_->useCorrection(result->correction, result->temperature,
                              tr("the latest calibration"));
    updateDataState();
}

void CalibrationPanel::updateDataState() {
    seen_revision_ = session_->revision();
    const std::size_t n = session_->size();
    // "Finished ... Calibrated" must not outlive the data it is about.
    if ((stage_shows_run_ || stage_shows_new_data_) && !runner_->running() &&
        seen_revision_ != run_revision_) {
        stage_shows_run_ = false;
        stage_shows_new_data_ = false;
        progress_->setValue(0);
        if (!session_->calibration()) {
            setStage([] { return tr("Idle."); });
            convergence_->reset();
        } else {
            const std::size_t added = n > run_samples_ ? n - run_samples_ : 0;
            stage_shows_new_data_ = true;  // counts on as samples keep arriving
            setStage([added] {
                return tr(
                    "New data since the last calibration (%Ln more sample(s)): press "
                    "Calibrate to include them.",
                    nullptr, int(std::min<std::size_t>(added, INT_MAX)));
            });
        }
    }
    const QString source = session_->sourceLabel();  // in the current language
    data_label_->setText(n == 0 ? tr("<b>No data.</b>")
                                : tr("<b>%Ln sample(s)</b> from %1", nullptr, int(n))
                                      .arg(source.isEmpty() ? tr("the live session") : source));
    // Results stay visible while a new acquisition starts; the empty state only without both.
    stack_->setCurrentIndex(n == 0 && !session_->calibration() ? 0 : 1);
}

void CalibrationPanel::showMessage(const QString& text, bool error) {
    showMessage(
        text.isEmpty() ? std::function<QString()>() : [text] { return text; }, error);
}

void CalibrationPanel::showMessage(std::function<QString()> text, bool error) {
    message_text_ = std::move(text);
    message_->setText(message_text_ ? message_text_() : QString());
    message_->setStyleSheet(error ? "QLabel { color: #b3261e; font-weight: bold; }" : "");
}

}  // namespace tensorcal::ui
