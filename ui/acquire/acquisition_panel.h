// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The operator's acquisition tab: a source bar (demo, serial device, log file), a banner for
// what needs attention (unplug, recovery, load errors), the live plots and the rotation
// guide. It composes sub-widgets and owns the pipeline: store + live ring + journal.
#include <QWidget>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sources/acq_source.h"
#include "sources/serial_source.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QTimer;

namespace tensorcal::ui {

class SessionStore;
class MainWindow;
class LiveRing;
class LivePlot;
class AcqPipeline;
class GuidePanel;
class LogLoader;
class JournalSession;
class SerialControls;
class AcqBanner;
class SegmentMarks;

class AcquisitionPanel : public QWidget {
    Q_OBJECT
  public:
    AcquisitionPanel(SessionStore* session, QWidget* parent = nullptr);
    ~AcquisitionPanel() override;

    void installActions(MainWindow* window);
    void shutdown();  // stops the source, closes and archives the journal
    void openLog(const QString& path);
    void startDemo();
    // Connects a serial device; continue_session keeps the samples (reconnect after unplug).
    bool startSerial(const SerialSettings& settings, bool continue_session = false);
    void stopSource();
    // Asked before unsaved samples are replaced or the session ended (`what` says by what,
    // "opening the log"); false cancels. Unset: nothing is asked (the panel alone, in tests).
    void setReplaceGuard(std::function<bool(const QString& what)> guard);
    // The session details (operator, site, ...) every new device session is tagged with.
    void setSessionMetadata(std::vector<std::pair<std::string, std::string>> metadata);
    // Ends the session: stops the source, closes the journal. False when the guard cancels.
    bool endSession();

    // For tests and the benchmark.
    AcqPipeline* pipeline() const { return pipeline_.get(); }
    LiveRing* ring() const { return ring_.get(); }
    LivePlot* livePlot() const { return plot_; }
    GuidePanel* guide() const { return guide_; }
    SegmentMarks* segmentMarks() const { return marks_; }
    AcqBanner* banner() const { return banner_; }
    AcqSource* source() const { return source_.get(); }
    JournalSession* journal() const { return journal_.get(); }
    void setJournalDirectory(const QString& directory);
    QString statusText() const;
    QString bannerText() const;
    bool loading() const;
    bool acquiring() const { return source_ != nullptr; }
    void checkForRecovery();  // offers recovery of an unfinished journal (run once at start)

  signals:
    void logLoaded(const QString& path);
    void sourceFinished(const QString& reason);
    // A new device session began after one that carried the session details: it starts
    // without them (they were that session's), and the shell shows none.
    void sessionDetailsCleared();

  protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

  private:
    void markAcquisitionEnd();
    QWidget* buildSourceBar();
    void retranslateUi();
    static QString startText(int kind);
    bool beginSession(const Dataset& header, const QString& source_name);
    void attachSource(std::unique_ptr<AcqSource> source);
    void onSourceFinished(const QString& reason, bool error);
    void updateStatus();
    void chooseLog();
    void recover(const QString& path);
    bool allowReplace(const QString& what) const;
    void stopStream();  // stops the source, leaves the journal open (a reconnect follows)
    void postUnplugged(const QString& reason);

    SessionStore* session_;
    std::unique_ptr<LiveRing> ring_;
    std::unique_ptr<AcqPipeline> pipeline_;
    std::unique_ptr<JournalSession> journal_;
    std::unique_ptr<AcqSource> source_;
    LogLoader* loader_ = nullptr;
    LivePlot* plot_ = nullptr;
    GuidePanel* guide_ = nullptr;
    AcqBanner* banner_ = nullptr;
    QComboBox* source_kind_ = nullptr;
    QStackedWidget* source_pages_ = nullptr;
    QComboBox* demo_speed_ = nullptr;
    QCheckBox* demo_two_pass_ = nullptr;
    SerialControls* serial_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* stop_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPushButton* cancel_load_ = nullptr;
    QLabel* status_ = nullptr;
    SegmentMarks* marks_ = nullptr;
    QTimer* status_timer_ = nullptr;
    SourceStatus last_status_;
    std::function<QString()> source_name_;  // in the current language; empty: no source
    QLabel* demo_note_ = nullptr;
    QLabel* log_note_ = nullptr;
    QLabel* source_label_ = nullptr;
    QAction* open_action_ = nullptr;
    QAction* demo_action_ = nullptr;
    QAction* stop_action_ = nullptr;
    QAction* pause_action_ = nullptr;
    SerialSettings last_serial_;
    bool recovery_checked_ = false;
    bool device_session_ = false;  // the samples come from a serial device (details apply)
    std::function<bool(const QString&)> replace_guard_;
    std::vector<std::pair<std::string, std::string>> session_meta_;
    bool details_used_ = false;  // session_meta_ went into a device session already
    MainWindow* window_ = nullptr;
};

}  // namespace tensorcal::ui
