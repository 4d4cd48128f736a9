// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Positioning: locate a dipole target in the session's data (or the paper's simulated Table 2
// case) before and after the session's calibration, in a worker thread, and show where it is.
#include <QFutureWatcher>
#include <QWidget>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "tensorcal/positioning.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace tensorcal::ui {

class SessionStore;
class MainWindow;
class PositioningView;

class PositioningPanel : public QWidget {
    Q_OBJECT
  public:
    PositioningPanel(SessionStore* session, QWidget* parent = nullptr);
    ~PositioningPanel() override;
    void installActions(MainWindow* window);
    void shutdown();  // cancels a running job and waits for it

    // The operations behind the buttons (also used by the tests). False, with a message in the
    // panel, when the job cannot start.
    bool simulateTable2(int samples = 20, double noise_nT = 0.05, std::uint64_t seed = 1);
    bool locateSession();
    bool isRunning() const;

    const std::optional<PositioningSummary>& lastSummary() const { return summary_; }
    const LocateInput& lastInput() const { return input_; }
    const LocateOptions& lastOptions() const { return options_; }
    PositioningView* view() const { return view_; }
    QTableWidget* numbers() const { return numbers_; }
    QLabel* messageLabel() const { return message_; }
    QComboBox* methodBox() const { return method_; }
    QComboBox* backgroundBox() const { return background_; }  // 0 subtract log, 1 fit uniform

  signals:
    void locateFinished();

  private:
    bool start(LocateInput input, LocateOptions options, std::optional<DipoleTarget> truth,
               const QString& source);
    void onFinished();
    void showSummary(const PositioningSummary& s);
    void showMessage(std::function<QString()> text, bool error);
    QString sourceName() const;  // the session's source, or "simulation"
    LocateOptions optionsFromControls() const;

    SessionStore* session_;
    PositioningView* view_ = nullptr;
    QTableWidget* numbers_ = nullptr;
    QLabel* message_ = nullptr;
    QLabel* warnings_ = nullptr;
    QComboBox* method_ = nullptr;
    QComboBox* background_ = nullptr;
    QPushButton* simulate_ = nullptr;
    QPushButton* locate_ = nullptr;
    QFutureWatcher<PositioningSummary>* watcher_ = nullptr;
    std::shared_ptr<std::atomic<bool>> cancel_;
    LocateInput input_;
    LocateOptions options_;
    std::optional<PositioningSummary> summary_;
    QString source_;  // empty for the simulation
    bool simulated_ = false;
    std::function<QString()> message_text_;
};

}  // namespace tensorcal::ui
