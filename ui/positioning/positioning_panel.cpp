// SPDX-License-Identifier: GPL-3.0-or-later
#include "positioning/positioning_panel.h"

#include <cmath>

#include <QAction>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

#include "positioning/positioning_text.h"
#include "positioning/positioning_view.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "text/message_text.h"
#include "text/retranslate.h"

namespace tensorcal::ui {

PositioningPanel::PositioningPanel(SessionStore* session, QWidget* parent)
    : QWidget(parent), session_(session) {
    setObjectName("PositioningPanel");
    auto* layout = new QVBoxLayout(this);
    auto* bar = new QHBoxLayout;
    simulate_ = new QPushButton(tr("Simulate Table 2 target"), this);
    simulate_->setToolTip(
        tr("The paper's Table 2 case: 2 A m^2 at (1.25, 1.285, -0.75) m, "
           "moment +z, Table 1 errors on sensors 3 and 4, 0.05 nT noise"));
    locate_ = new QPushButton(tr("Locate in session data"), this);
    locate_->setToolTip(
        tr("Target rows (segment \"target\", or every row) of the session's "
           "log, with the session's calibration applied"));
    method_ = new QComboBox(this);
    method_->addItem(tr("Dipole fit (12 components)"), int(LocateMethod::Fit));
    method_->addItem(tr("Closed form (Euler)"), int(LocateMethod::Euler));
    background_ = new QComboBox(this);
    background_->addItem(tr("Background: subtract the log's when present"), 0);
    background_->addItem(tr("Background: ignore the log, fit a uniform field"), 1);
    bar->addWidget(simulate_);
    bar->addWidget(locate_);
    auto* method_label = new QLabel(this);
    bar->addWidget(method_label);
    bar->addWidget(method_);
    bar->addWidget(background_);
    bar->addStretch(1);
    layout->addLayout(bar);
    message_ = new QLabel(this);
    message_->setWordWrap(true);
    message_text_ = [] {
        return tr(
            "Simulate the Table 2 target, or locate a target in the session's "
            "log (array static).");
    };
    layout->addWidget(message_);

    auto* split = new QSplitter(Qt::Horizontal, this);
    view_ = new PositioningView(split);
    auto* side = new QWidget(split);
    auto* side_layout = new QVBoxLayout(side);
    side_layout->setContentsMargins(0, 0, 0, 0);
    numbers_ = new QTableWidget(0, 2, side);
    numbers_->setObjectName("positioningNumbers");
    // The fixed words again on a language change (the message and the numbers are made
    // from the last result when it is shown again).
    onLanguageChange(this, [this, method_label] {
        simulate_->setText(tr("Simulate Table 2 target"));
        simulate_->setToolTip(
            tr("The paper's Table 2 case: 2 A m^2 at (1.25, 1.285, -0.75) m, "
               "moment +z, Table 1 errors on sensors 3 and 4, 0.05 nT noise"));
        locate_->setText(tr("Locate in session data"));
        locate_->setToolTip(
            tr("Target rows (segment \"target\", or every row) of the session's "
               "log, with the session's calibration applied"));
        method_->setItemText(0, tr("Dipole fit (12 components)"));
        method_->setItemText(1, tr("Closed form (Euler)"));
        background_->setItemText(0, tr("Background: subtract the log's when present"));
        background_->setItemText(1, tr("Background: ignore the log, fit a uniform field"));
        method_label->setText(tr("Method:"));
        numbers_->setHorizontalHeaderLabels({tr("Quantity"), tr("Value")});
        if (summary_) showSummary(*summary_);  // the numbers' labels and the warnings
        message_->setText(message_text_ ? message_text_() : QString());
    });
    numbers_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    numbers_->horizontalHeader()->setStretchLastSection(true);
    numbers_->verticalHeader()->hide();
    numbers_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    side_layout->addWidget(numbers_, 1);
    warnings_ = new QLabel(side);
    warnings_->setWordWrap(true);
    warnings_->setTextFormat(Qt::PlainText);
    side_layout->addWidget(warnings_);
    split->addWidget(view_);
    split->addWidget(side);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setSizes({720, 480});
    side->setMinimumWidth(380);
    layout->addWidget(split, 1);

    watcher_ = new QFutureWatcher<PositioningSummary>(this);
    connect(watcher_, &QFutureWatcher<PositioningSummary>::finished, this,
            &PositioningPanel::onFinished);
    connect(simulate_, &QPushButton::clicked, this, [this] { simulateTable2(); });
    connect(locate_, &QPushButton::clicked, this, [this] { locateSession(); });
    connect(session_, &SessionStore::calibrationChanged, this, [this] {
        if (summary_ && !simulated_)
            showMessage(
                [] { return tr("The calibration changed: locate again to see its effect."); },
                false);
    });
}

PositioningPanel::~PositioningPanel() {
    shutdown();
}

void PositioningPanel::installActions(MainWindow* window) {
    QMenu* tools = window->toolsMenu();
    tools->addSeparator();
    QAction* simulate = tools->addAction(QString(), this, [this, window] {
        window->showPanel(this);
        simulateTable2();
    });
    QAction* locate = tools->addAction(QString(), this, [this, window] {
        window->showPanel(this);
        locateSession();
    });
    // The menu's own words follow a language change like the panel's.
    onLanguageChange(this, [simulate, locate] {
        simulate->setText(tr("Simulate Table 2 &target"));
        locate->setText(tr("&Locate target"));
    });
}

void PositioningPanel::shutdown() {
    if (cancel_) cancel_->store(true);
    if (watcher_ && watcher_->isRunning()) watcher_->waitForFinished();
}

bool PositioningPanel::isRunning() const {
    return watcher_->isRunning();
}

LocateOptions PositioningPanel::optionsFromControls() const {
    LocateOptions o;
    o.method = static_cast<LocateMethod>(method_->currentData().toInt());
    return o;
}

bool PositioningPanel::simulateTable2(int samples, double noise_nT, std::uint64_t seed) {
    const SimulationResult sim = simulatePaperTable2(samples, noise_nT, seed);
    LocateInput in;
    const Status st = makeLocateInput(sim.log, nullptr, &in);
    if (!st.ok()) {
        showMessage([st] { return statusText(st); }, true);
        return false;
    }
    LocateOptions o = optionsFromControls();
    o.correction = sim.truth;  // the simulator's truth plays the calibration
    return start(std::move(in), o, paperTable2Target(), {});
}

bool PositioningPanel::locateSession() {
    const Dataset ds = session_->snapshot();
    if (ds.samples.empty()) {
        showMessage(
            [] { return tr("The session holds no samples: open a target log or simulate."); },
            true);
        return false;
    }
    LocateInput in;
    const Status st = makeLocateInput(ds, nullptr, &in);
    if (!st.ok()) {
        showMessage([st] { return statusText(st); }, true);
        return false;
    }
    LocateOptions o = optionsFromControls();
    if (const auto cal = session_->calibration()) o.correction = cal->correction;
    return start(std::move(in), o, std::nullopt, session_->source());
}

bool PositioningPanel::start(LocateInput input, LocateOptions options,
                             std::optional<DipoleTarget> truth, const QString& source) {
    if (isRunning()) {
        showMessage([] { return tr("A positioning job is running."); }, true);
        return false;
    }
    if (background_->currentData().toInt() == 1) {
        input.background_nT.clear();
        options.fit_background = true;
    }
    input_ = input;
    options_ = options;
    simulated_ = source.isEmpty();
    source_ = source;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    options.cancel = cancel_.get();
    simulate_->setEnabled(false);
    locate_->setEnabled(false);
    showMessage([this] { return tr("Locating (%1)...").arg(sourceName()); }, false);
    auto cancel = cancel_;  // kept alive by the job
    watcher_->setFuture(QtConcurrent::run([input = std::move(input), options, truth, cancel] {
        return summarizePositioning(input, options, truth);
    }));
    return true;
}

namespace {
// A fit whose 1-sigma position uncertainty exceeds the distance it reports located nothing:
// the data hold no anomaly above the noise (a rotation run without a target, say).
bool targetFound(const LocateResult& r, double* distance_m, double* sd_m) {
    *distance_m = r.distance_m;
    *sd_m = r.position_sd_m.maxCoeff();
    if (!std::isfinite(*distance_m) || !std::isfinite(*sd_m)) return false;
    if (!r.moment_Am2.allFinite() || r.moment_Am2.norm() <= 0.0) return false;
    return *sd_m < *distance_m;
}
}  // namespace

void PositioningPanel::onFinished() {
    simulate_->setEnabled(true);
    locate_->setEnabled(true);
    const PositioningSummary s = watcher_->result();
    const LocateResult& best = s.has_correction ? s.corrected : s.uncorrected;
    double distance_m = 0.0, sd_m = 0.0;
    if (!best.status.ok()) {  // refused (the array moves, say): its reason, and no numbers
        summary_.reset();
        view_->clear();
        numbers_->setRowCount(0);
        warnings_->clear();
        showMessage([st = best.status] { return statusText(st); }, true);
        emit locateFinished();
        return;
    }
    if (!targetFound(best, &distance_m, &sd_m)) {
        summary_.reset();
        view_->clear();
        numbers_->setRowCount(0);
        warnings_->clear();
        showMessage(
            [this, distance_m, sd_m] {
                return tr("No target found in %1: the data hold no magnetic anomaly above the "
                          "noise (the fit puts it %2 m away, give or take %3 m). Record with the "
                          "target near the array, or mark target and background segments.")
                    .arg(sourceName())
                    .arg(distance_m, 0, 'f', 3)
                    .arg(sd_m, 0, 'g', 2);
            },
            true);
        emit locateFinished();
        return;
    }
    summary_ = s;
    showSummary(s);
    const Status& st = s.corrected.status;
    if (!st.ok())
        showMessage([st] { return statusText(st); }, true);
    else
        showMessage(
            [this, target = s.corrected.target_samples,
             background = s.corrected.background_samples] {
                return tr("Located (%1): %2 target and %3 background samples.")
                    .arg(sourceName())
                    .arg(target)
                    .arg(background);
            },
            false);
    emit locateFinished();
}

void PositioningPanel::showSummary(const PositioningSummary& s) {
    view_->setSummary(s, input_.geometry);
    const auto rows = summaryRows(s);
    numbers_->setRowCount(static_cast<int>(rows.size()));
    for (int k = 0; k < static_cast<int>(rows.size()); ++k) {
        const SummaryRow& row = rows[static_cast<std::size_t>(k)];
        numbers_->setItem(k, 0, new QTableWidgetItem(positioningRowLabel(row)));
        numbers_->setItem(k, 1, new QTableWidgetItem(positioningRowValue(row, s)));
    }
    QStringList w;
    for (const Message& m : s.uncorrected.warnings) w << tr("before: %1").arg(messageText(m));
    if (s.has_correction)
        for (const Message& m : s.corrected.warnings) w << tr("after: %1").arg(messageText(m));
    warnings_->setText(w.join("\n"));
}

QString PositioningPanel::sourceName() const {
    return simulated_ ? tr("simulation") : source_;
}

// A function, not a text: the message is worded again on a language change.
void PositioningPanel::showMessage(std::function<QString()> text, bool error) {
    message_text_ = std::move(text);
    message_->setText(message_text_());
    message_->setStyleSheet(error ? "color: #b00020;" : "");
}

}  // namespace tensorcal::ui
