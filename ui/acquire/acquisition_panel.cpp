// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/acquisition_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QVBoxLayout>
#include <limits>

#include "acquire/acq_banner.h"
#include "acquire/acq_pipeline.h"
#include "acquire/guide_panel.h"
#include "acquire/segment_marks.h"
#include "session/journal_session.h"
#include "session/ring_buffer.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "sources/demo_source.h"
#include "sources/log_loader.h"
#include "sources/serial_controls.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/version.h"
#include "text/message_text.h"
#include "text/retranslate.h"
#include "widgets/live_plot.h"

namespace tensorcal::ui {
namespace {
// A count for tr()'s plural form (an int), saturated rather than wrapped.
template <typename T>
int countOf(T n) {
    return n > T(std::numeric_limits<int>::max()) ? std::numeric_limits<int>::max() : int(n);
}

enum SourceKind { kDemo = 0, kSerial = 1, kLog = 2 };
}  // namespace

AcquisitionPanel::AcquisitionPanel(SessionStore* session, QWidget* parent)
    : QWidget(parent), session_(session) {
    setObjectName("AcquisitionPanel");
    setAcceptDrops(true);
    ring_ = std::make_unique<LiveRing>();
    pipeline_ = std::make_unique<AcqPipeline>(session_, ring_.get());
    journal_ = std::make_unique<JournalSession>();
    loader_ = new LogLoader(this);

    banner_ = new AcqBanner(this);
    plot_ = new LivePlot(ring_.get(), this);
    guide_ = new GuidePanel(session_, this);
    progress_ = new QProgressBar(this);
    progress_->setObjectName("loadProgress");
    progress_->setRange(0, 100);
    cancel_load_ = new QPushButton(this);
    auto* load_row = new QHBoxLayout;
    load_row->addWidget(progress_, 1);
    load_row->addWidget(cancel_load_);
    progress_->setVisible(false);
    cancel_load_->setVisible(false);
    status_ = new QLabel(this);
    status_->setObjectName("acqStatus");
    // The status names the journal and its rows: it wraps rather than widen the window.
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(plot_);
    split->addWidget(guide_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    split->setSizes({980, 400});

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(8, 8, 8, 4);
    layout->addWidget(buildSourceBar());
    layout->addWidget(banner_);
    layout->addLayout(load_row);
    layout->addWidget(split, 1);
    marks_ = new SegmentMarks(pipeline_.get(), this);
    auto* status_row = new QHBoxLayout;
    status_row->addWidget(status_, 1);
    status_row->addWidget(marks_);
    layout->addLayout(status_row);

    connect(cancel_load_, &QPushButton::clicked, loader_, &LogLoader::cancel);
    connect(loader_, &LogLoader::progress, progress_, &QProgressBar::setValue);
    connect(loader_, &LogLoader::loaded, this,
            [this](const QString& path, std::shared_ptr<Dataset> log, const QString& note) {
                progress_->setVisible(false);
                cancel_load_->setVisible(false);
                const std::size_t n = log->samples.size();
                ring_->clear(std::max<std::size_t>(n, std::size_t(1) << 18));
                ring_->push(log->samples, log->geometry, ArrayCorrection{});
                pipeline_->setGeometry(log->geometry);
                plot_->setTensorAvailable(log->geometry.hasTensor());
                plot_->setSensorCount(log->geometry.sensorCount());
                guide_->setTwoPass(log->has_pass);
                session_->replace(std::move(*log), path, path);  // the file holds them
                session_->setSkippedRows(loader_->lastSkippedRows(), loader_->lastSkippedLines());
                device_session_ = false;
                source_name_ = [f = QFileInfo(path).fileName()] { return tr("Log %1").arg(f); };
                plot_->setWindowSeconds(0.0);
                if (!note.isEmpty()) banner_->post(AcqBanner::Kind::Warning, note);
                updateStatus();
                emit logLoaded(path);
            });
    connect(loader_, &LogLoader::failed, this, [this](const QString&, const QString& message) {
        progress_->setVisible(false);
        cancel_load_->setVisible(false);
        banner_->post(
            AcqBanner::Kind::Error,
            [message] { return tr("Could not open the log: %1").arg(message); },
            [] { return tr("Open another log..."); }, [this] { chooseLog(); });
        updateStatus();
    });

    // One raw/corrected choice for the three live plots; a new calibration re-derives them.
    connect(plot_, &LivePlot::showCorrectedChanged, this,
            [this](bool corrected) { pipeline_->setCorrected(corrected); });
    connect(session_, &SessionStore::calibrationChanged, this, [this] {
        plot_->setCorrectionAvailable(session_->calibration() != nullptr);
        if (pipeline_->corrected()) pipeline_->rederive();
    });

    status_timer_ = new QTimer(this);
    connect(status_timer_, &QTimer::timeout, this, &AcquisitionPanel::updateStatus);
    status_timer_->start(500);
    onLanguageChange(this, [this] { retranslateUi(); });
    QTimer::singleShot(0, this, &AcquisitionPanel::checkForRecovery);
}

AcquisitionPanel::~AcquisitionPanel() {
    // No status update here: the store may already be gone (the window deletes it first).
    if (loader_) loader_->cancel();
    if (source_) {
        source_->disconnect(this);
        source_->stop();
    }
    pipeline_->setJournal(nullptr);
    journal_->end();
}

QWidget* AcquisitionPanel::buildSourceBar() {
    auto* bar = new QWidget(this);
    source_kind_ = new QComboBox(bar);
    source_kind_->setObjectName("sourceKind");
    for (int k = 0; k < 3; ++k) source_kind_->addItem(QString());
    source_pages_ = new QStackedWidget(bar);

    auto* demo = new QWidget(source_pages_);
    demo_speed_ = new QComboBox(demo);
    demo_speed_->setObjectName("demoSpeed");
    for (double s : {1.0, 2.0, 5.0, 10.0}) demo_speed_->addItem(QString(), s);
    // For scripted screenshots and demos: TENSORCAL_DEMO_SPEED=10 preselects the speed.
    const int preset =
        demo_speed_->findData(qEnvironmentVariableIntValue("TENSORCAL_DEMO_SPEED") * 1.0);
    if (preset >= 0) demo_speed_->setCurrentIndex(preset);
    demo_two_pass_ = new QCheckBox(demo);
    auto* demo_layout = new QHBoxLayout(demo);
    demo_layout->setContentsMargins(0, 0, 0, 0);
    demo_note_ = new QLabel(demo);
    demo_layout->addWidget(demo_note_);
    demo_layout->addWidget(demo_speed_);
    demo_layout->addWidget(demo_two_pass_);
    demo_layout->addStretch(1);
    connect(demo_speed_, &QComboBox::currentIndexChanged, this, [this] {
        if (auto* d = dynamic_cast<DemoSource*>(source_.get()))
            d->setSpeed(demo_speed_->currentData().toDouble());
    });

    serial_ = new SerialControls(source_pages_);
    auto* log = new QWidget(source_pages_);
    auto* log_layout = new QHBoxLayout(log);
    log_layout->setContentsMargins(0, 0, 0, 0);
    log_note_ = new QLabel(log);
    log_layout->addWidget(log_note_);
    log_layout->addStretch(1);
    source_pages_->addWidget(demo);
    source_pages_->addWidget(serial_);
    source_pages_->addWidget(log);

    start_ = new QPushButton(bar);
    start_->setObjectName("sourceStart");
    start_->setDefault(true);
    stop_ = new QPushButton(bar);
    stop_->setObjectName("sourceStop");
    stop_->setEnabled(false);
    auto* layout = new QHBoxLayout(bar);
    layout->setContentsMargins(0, 0, 0, 0);
    source_label_ = new QLabel(bar);
    layout->addWidget(source_label_);
    layout->addWidget(source_kind_);
    layout->addWidget(source_pages_, 1);
    layout->addWidget(start_);
    layout->addWidget(stop_);
    connect(source_kind_, &QComboBox::currentIndexChanged, this, [this](int k) {
        source_pages_->setCurrentIndex(k);
        start_->setText(startText(k));
    });
    connect(start_, &QPushButton::clicked, this, [this] {
        switch (source_kind_->currentIndex()) {
            case kDemo:
                startDemo();
                break;
            case kSerial:
                startSerial(serial_->settings());
                break;
            default:
                chooseLog();
                break;
        }
    });
    connect(stop_, &QPushButton::clicked, this, &AcquisitionPanel::stopSource);
    return bar;
}

QString AcquisitionPanel::startText(int kind) {
    return kind == kDemo ? tr("Start demo") : kind == kSerial ? tr("Connect") : tr("Open log...");
}

// Every text the panel sets itself; the banner, the plots, the guide and the marks re-set
// theirs on the same language change.
void AcquisitionPanel::retranslateUi() {
    cancel_load_->setText(tr("Cancel"));
    source_kind_->setItemText(kDemo, tr("Demo (simulated array)"));
    source_kind_->setItemText(kSerial, tr("Serial device"));
    source_kind_->setItemText(kLog, tr("Log file"));
    for (int k = 0; k < demo_speed_->count(); ++k)
        demo_speed_->setItemText(k,
                                 tr("%1\u00d7 real time").arg(demo_speed_->itemData(k).toDouble()));
    demo_two_pass_->setText(tr("two-pass rig"));
    demo_note_->setText(tr("Paper Table 1 errors, 100 Hz, turntable plan."));
    log_note_->setText(tr("Open a tensorcal log (or drop one on this window)."));
    source_label_->setText(tr("Source:"));
    start_->setText(startText(source_kind_->currentIndex()));
    stop_->setText(tr("Stop"));
    if (open_action_) {
        open_action_->setText(tr("&Open log..."));
        demo_action_->setText(tr("Start &demo"));
        stop_action_->setText(tr("S&top acquisition"));
        pause_action_->setText(tr("&Pause plots"));
    }
    updateStatus();
}

void AcquisitionPanel::installActions(MainWindow* window) {
    window_ = window;
    QMenu* file = window->fileMenu();
    QAction* first = file->actions().isEmpty() ? nullptr : file->actions().front();
    auto* open = open_action_ = new QAction(tr("&Open log..."), this);
    open->setShortcut(QKeySequence::Open);
    connect(open, &QAction::triggered, this, &AcquisitionPanel::chooseLog);
    auto* demo = demo_action_ = new QAction(tr("Start &demo"), this);
    connect(demo, &QAction::triggered, this, [this, window] {
        window->showPanel(this);
        startDemo();
    });
    auto* stop = stop_action_ = new QAction(tr("S&top acquisition"), this);
    connect(stop, &QAction::triggered, this, &AcquisitionPanel::stopSource);
    file->insertActions(first, {open, demo, stop});
    file->insertSeparator(first);
    auto* pause = pause_action_ = new QAction(tr("&Pause plots"), this);
    pause->setShortcut(Qt::Key_F5);
    pause->setCheckable(true);
    connect(pause, &QAction::toggled, plot_, &LivePlot::setPaused);
    window->viewMenu()->addAction(pause);
}

bool AcquisitionPanel::beginSession(const Dataset& header, const QString& source_name) {
    banner_->dismiss();
    session_->replace(header, source_name);
    ring_->clear(std::size_t(1) << 19);  // 8.7 min at 1 kHz: the 5 min window is full
    pipeline_->setGeometry(header.geometry);
    plot_->setTensorAvailable(header.geometry.hasTensor());
    plot_->setSensorCount(header.geometry.sensorCount());
    plot_->setWindowSeconds(30.0);
    QString error;
    if (!journal_->begin(header, &error)) {
        banner_->post(AcqBanner::Kind::Warning, [error] {
            return tr("No session journal (%1): samples are kept in memory only.").arg(error);
        });
    }
    pipeline_->setJournal(journal_->writer());
    source_name_ = [source_name] { return source_name; };
    last_status_ = {};
    if (window_) window_->statusBar()->clearMessage();  // the panel's status line says more
    return true;
}

void AcquisitionPanel::attachSource(std::unique_ptr<AcqSource> source) {
    source_ = std::move(source);
    connect(source_.get(), &AcqSource::statusChanged, this,
            [this](const SourceStatus& s) { last_status_ = s; });
    connect(source_.get(), &AcqSource::finished, this,
            [this](const QString& reason, bool error) { onSourceFinished(reason, error); });
    start_->setEnabled(false);
    stop_->setEnabled(true);
}

void AcquisitionPanel::startDemo() {
    if (!allowReplace(tr("starting the demo"))) return;
    stopSource();
    source_kind_->setCurrentIndex(kDemo);
    DemoOptions o;
    o.speed = demo_speed_->currentData().toDouble();
    o.two_pass = demo_two_pass_->isChecked();
    auto demo = std::make_unique<DemoSource>(o);
    Dataset header;
    header.geometry = demo->geometry();
    header.metadata = {{"instrument", "tensorcal demo (simulated, paper Table 1 errors)"},
                       {"site", "simulation"}};
    header.has_step = true;
    header.has_pass = o.two_pass;
    guide_->setPlan(demo->plan());
    beginSession(header, demo->name());
    // The status line and the Calibrate panel name the demo in the current language (the
    // session's source, which files record, keeps the name it started with).
    source_name_ = [rate = o.rate_Hz] {
        return DemoSource::tr("Demo: simulated array, paper Table 1 errors, %1 Hz").arg(rate);
    };
    session_->setSourceLabel(source_name_);
    device_session_ = false;
    QString error;
    DemoSource* raw = demo.get();
    attachSource(std::move(demo));
    if (!raw->start(pipeline_.get(), &error)) onSourceFinished(error, true);
}

bool AcquisitionPanel::startSerial(const SerialSettings& settings, bool continue_session) {
    if (!continue_session && !allowReplace(tr("connecting"))) return false;
    // A reconnect keeps the journal open: the samples after it go to the same file.
    if (continue_session)
        stopStream();
    else
        stopSource();
    source_kind_->setCurrentIndex(kSerial);
    serial_->setPort(settings.port);
    auto serial = std::make_unique<SerialSource>(settings);
    if (!continue_session || !journal_->writer()) {
        Dataset header;
        header.geometry = session_->geometry();
        header.metadata = {{"instrument", "serial " + settings.port.toStdString()},
                           {"port", settings.port.toStdString()}};
        if (!continue_session && details_used_) {  // the last session's, not this one's
            session_meta_.clear();
            details_used_ = false;
            emit sessionDetailsCleared();
        }
        for (const auto& [key, value] : session_meta_) header.setMeta(key, value);
        details_used_ = !session_meta_.empty();
        // When and with what the log was recorded (the end is set when it stops).
        if (!continue_session) header.setMeta("acquisition_start_utc", utcNowIso8601());
        header.setMeta("software_version", versionString());
        header.has_f_ref = true;        // $TCF lines may come
        header.has_attitude = true;     // and $TCA
        header.has_temp = true;         // and $TCT with one temperature
        header.has_sensor_temp = true;  // or one per sensor
        if (!continue_session) {
            beginSession(header, serial->name());
        } else {  // the journal was ended: a new one holds what comes now
            QString error;
            if (!journal_->begin(header, &error))
                banner_->post(AcqBanner::Kind::Warning, [error] {
                    return tr("No session journal (%1): samples are kept in memory only.")
                        .arg(error);
                });
        }
        device_session_ = true;
    }
    pipeline_->setJournal(journal_->writer());
    source_name_ = [name = serial->name()] { return name; };
    QString error;
    if (!serial->start(pipeline_.get(), &error)) {
        banner_->post(
            AcqBanner::Kind::Error, [error] { return tr("Could not connect: %1").arg(error); },
            [] { return tr("Retry"); },
            [this, settings, continue_session] { startSerial(settings, continue_session); });
        updateStatus();
        return false;
    }
    last_serial_ = settings;
    serial_->remember(settings);
    attachSource(std::move(serial));
    updateStatus();
    return true;
}

void AcquisitionPanel::stopStream() {
    markAcquisitionEnd();
    if (source_) {
        source_->disconnect(this);
        source_->stop();
        source_.reset();
    }
    pipeline_->setJournal(nullptr);
    if (JournalWriter* j = journal_->writer()) j->flush();
    if (start_) start_->setEnabled(true);
    if (stop_) stop_->setEnabled(false);
}

void AcquisitionPanel::stopSource() {
    stopStream();
    journal_->end();
    updateStatus();
}

void AcquisitionPanel::onSourceFinished(const QString& reason, bool error) {
    if (source_) {
        source_->disconnect(this);
        source_->stop();
    }
    const bool serial = dynamic_cast<SerialSource*>(source_.get()) != nullptr;
    markAcquisitionEnd();
    source_.reset();
    start_->setEnabled(true);
    stop_->setEnabled(false);
    if (serial && error) {
        // Unplugged: the journal stays open so a reconnect continues the same session.
        pipeline_->setJournal(nullptr);
        if (JournalWriter* j = journal_->writer()) j->flush();
        postUnplugged(reason);
    } else {
        pipeline_->setJournal(nullptr);
        journal_->end();
        banner_->post(error ? AcqBanner::Kind::Error : AcqBanner::Kind::Info, reason);
    }
    updateStatus();
    emit sourceFinished(reason);
}

void AcquisitionPanel::postUnplugged(const QString& reason) {
    banner_->post(
        AcqBanner::Kind::Warning, [reason] { return reason; }, [] { return tr("Reconnect"); },
        [this] { startSerial(last_serial_, true); }, [] { return tr("End session"); },
        [this, reason] {
            if (!endSession()) postUnplugged(reason);
        });
}

void AcquisitionPanel::openLog(const QString& path) {
    if (!allowReplace(tr("opening %1").arg(QFileInfo(path).fileName()))) return;
    stopSource();
    banner_->dismiss();
    source_kind_->setCurrentIndex(kLog);
    progress_->setValue(0);
    progress_->setFormat(tr("Loading %1: %p %").arg(QFileInfo(path).fileName()));
    progress_->setVisible(true);
    cancel_load_->setVisible(true);
    loader_->load(path);
}

bool AcquisitionPanel::loading() const {
    return loader_->busy();
}

void AcquisitionPanel::chooseLog() {
    // The folder of the last log opened or saved: sessions of a week sit side by side.
    QSettings settings;
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open log"), settings.value("folders/log").toString(),
                                     tr("tensorcal logs (*.csv *.log *.txt);;All files (*)"));
    if (path.isEmpty()) return;
    settings.setValue("folders/log", QFileInfo(path).absolutePath());
    openLog(path);
}

void AcquisitionPanel::dragEnterEvent(QDragEnterEvent* event) {
    const auto urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.front().isLocalFile()) event->acceptProposedAction();
}

void AcquisitionPanel::dropEvent(QDropEvent* event) {
    const auto urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile()) return;
    event->acceptProposedAction();
    openLog(urls.front().toLocalFile());
}

void AcquisitionPanel::checkForRecovery() {
    if (recovery_checked_) return;
    recovery_checked_ = true;
    const QStringList left = journal_->unfinished();
    if (left.isEmpty()) return;
    const QFileInfo f(left.front());
    banner_->post(
        AcqBanner::Kind::Warning,
        [f] {
            return tr("The session of %1 was not closed (the program ended unexpectedly). Its "
                      "journal %2 (%3 kB) can be recovered.")
                .arg(f.lastModified().toString("yyyy-MM-dd HH:mm"), f.fileName())
                .arg((f.size() + 1023) / 1024);
        },
        [] { return tr("Recover"); }, [this, path = left.front()] { recover(path); },
        [] { return tr("Discard"); },
        [path = left.front()] { JournalSession::retire(path, ".discarded.csv"); });
    // Dismissed: kept beside the others (it opens as a log), but not offered at every start.
    banner_->setOnDismiss(
        [path = left.front()] { JournalSession::retire(path, ".dismissed.csv"); });
}

void AcquisitionPanel::recover(const QString& path) {
    if (!allowReplace(tr("recovering the journal"))) return;
    stopSource();
    JournalRecovery r = JournalSession::recover(path);
    if (!r.status.ok()) {
        banner_->post(AcqBanner::Kind::Error, QString::fromStdString(r.message));
        return;
    }
    const std::size_t n = r.log.samples.size();
    ring_->clear(std::max<std::size_t>(n, std::size_t(1) << 18));
    ring_->push(r.log.samples, r.log.geometry, ArrayCorrection{});
    pipeline_->setGeometry(r.log.geometry);
    guide_->setTwoPass(r.log.has_pass);
    session_->replace(std::move(r.log), path);  // not saved yet: the journal is retired
    device_session_ = false;
    source_name_ = [f = QFileInfo(path).fileName()] { return tr("Recovered %1").arg(f); };
    plot_->setWindowSeconds(0.0);
    JournalSession::retire(path, ".recovered.csv");
    banner_->post(r.truncated_row_dropped || r.skipped_rows ? AcqBanner::Kind::Warning
                                                            : AcqBanner::Kind::Info,
                  [messages = r.messages] { return messageLines(messages).join(' '); });
    updateStatus();
}

QString AcquisitionPanel::statusText() const {
    return status_->text();
}
QString AcquisitionPanel::bannerText() const {
    return banner_->isHidden() ? QString() : banner_->text();
}

void AcquisitionPanel::updateStatus() {
    QStringList parts;
    parts << (source_name_ ? source_name_() : tr("No source"));
    if (source_ && source_->running())
        parts << tr("%1 samples/s").arg(last_status_.rate_Hz, 0, 'f', 0);
    else if (source_name_)
        parts << tr("stopped");
    parts << tr("%Ln sample(s)", nullptr, countOf(session_->size()));
    if (dynamic_cast<SerialSource*>(source_.get()) || last_status_.checksum_errors ||
        last_status_.seq_gaps)
        parts << (last_status_.checksum_errors == 1
                      ? tr("1 checksum error")
                      : tr("%1 checksum errors").arg(last_status_.checksum_errors))
              << (last_status_.seq_gaps == 1
                      ? tr("1 sequence gap (%1 missing)").arg(last_status_.seq_missing)
                      : tr("%1 sequence gaps (%2 missing)")
                            .arg(last_status_.seq_gaps)
                            .arg(last_status_.seq_missing));
    // CSV mode has no checksum or sequence: a broken row shows here or nowhere.
    if (last_status_.malformed > 0)
        parts << tr("%n unreadable line(s)", nullptr, countOf(last_status_.malformed));
    // Where the journal is, so the operator can find it (the folder is in the tooltip).
    if (JournalWriter* j = journal_->writer()) {
        parts << tr("journal %1: %Ln row(s) on disk", nullptr, countOf(j->written()))
                     .arg(QFileInfo(journal_->currentPath()).fileName());
        status_->setToolTip(tr("Session journal: %1").arg(journal_->currentPath()));
    } else {
        status_->setToolTip(QString());
    }
    if (const std::size_t unsaved = session_->unsavedSamples())
        parts << tr("%Ln sample(s) not saved", nullptr, countOf(unsaved));
    status_->setText(parts.join(QStringLiteral("  \u00b7  ")));
}

void AcquisitionPanel::shutdown() {
    if (loader_) loader_->cancel();
    stopSource();
}

}  // namespace tensorcal::ui
