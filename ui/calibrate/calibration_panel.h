// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Calibrate, inspect, export: solver settings, the worker with progress and cancel, the results
// (invariants, histograms, parameters, verdict), pipelines compared, a calibration applied
// live, and every export (calibration JSON, corrected log, plots, report PDF).
#include <QElapsedTimer>
#include <QWidget>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "tensorcal/calibration.h"
#include "tensorcal/data_preparation.h"
#include "tensorcal/site_gradient.h"
#include "tensorcal/status.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QTabWidget;
class QTimer;
class QAction;

namespace tensorcal::ui {

class SessionStore;
class MainWindow;
class CalibSettingsWidget;
class CalibRunner;
class ConvergencePlot;
class ResultsView;
class ParamTable;
class CompareView;
class CalibApplyView;
class PrepareModel;
class PreparePanel;

class CalibrationPanel : public QWidget {
    Q_OBJECT
  public:
    CalibrationPanel(SessionStore* session, QWidget* parent = nullptr);
    ~CalibrationPanel() override;
    void installActions(MainWindow* window);
    void shutdown();  // cancels a running calibration, waits, saves settings

    // The operations behind the buttons and menus (also used by the tests).
    bool startCalibration();  // false (and a message in the window) when it cannot start
    void cancelCalibration();
    bool isRunning() const;
    double lastCancelLatencyMs() const;
    std::shared_ptr<const CalibrationResult> lastResult() const { return last_result_; }

    Status exportCalibration(const QString& path);
    Status exportCorrectedLog(const QString& path);
    Status exportReport(const QString& path);
    Status exportPlot(const QString& path);  // the C_T plot; format from the suffix
    // The menu's export (ExportKind): a result that is not calibrated asks first.
    void exportWithDialog(int kind);

    CalibSettingsWidget* settings() const { return settings_; }
    ResultsView* results() const { return results_; }
    ParamTable* parameters() const { return params_; }
    CompareView* compare() const { return compare_; }
    CalibApplyView* applyView() const { return apply_; }
    PrepareModel* prepareModel() const { return prepare_model_; }
    PreparePanel* preparePanel() const { return prepare_; }
    ConvergencePlot* convergence() const { return convergence_; }
    QTabWidget* resultTabs() const { return tabs_; }
    QPushButton* calibrateButton() const { return calibrate_; }
    QPushButton* cancelButton() const { return cancel_; }
    QLabel* messageLabel() const { return message_; }
    QLabel* stageLabel() const { return stage_; }
    QProgressBar* progressBar() const { return progress_; }

  signals:
    void calibrationFinished();

  private:
    // The samples Calibrate (and Compare) fit, with the attitudes and temperatures the site
    // terms need; the message when they cannot be had, else empty.
    QString siteInput(const Dataset& log, const SiteFitOptions& site, SiteData* data) const;
    void onFinished(std::shared_ptr<const CalibrationResult> result);
    void onCalibrationChanged();
    void poll();
    void setBusy(bool busy);
    void updateDataState();
    void showMessage(const QString& text, bool error);  // fixed words (a file's own error)
    void showMessage(std::function<QString()> text,
                     bool error);  // re-rendered on a language change
    void setStage(std::function<QString()> text);
    void retranslateUi();
    bool confirmExportOfUncalibrated(int kind);
    void loadCalibrationWithDialog();
    std::shared_ptr<const CalibrationResult> exportableResult(QString* why) const;

    SessionStore* session_;
    MainWindow* window_ = nullptr;
    CalibRunner* runner_ = nullptr;
    CalibSettingsWidget* settings_ = nullptr;
    ConvergencePlot* convergence_ = nullptr;
    QPushButton* calibrate_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* stage_ = nullptr;
    QLabel* data_label_ = nullptr;
    QLabel* message_ = nullptr;
    QStackedWidget* stack_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    ResultsView* results_ = nullptr;
    ParamTable* params_ = nullptr;
    CompareView* compare_ = nullptr;
    CalibApplyView* apply_ = nullptr;
    PrepareModel* prepare_model_ = nullptr;
    PreparePanel* prepare_ = nullptr;
    // What the running (then the latest) calibration excluded, and the times of the samples
    // it saw (its outlier indices point into them).
    PreparationSummary run_preparation_;
    std::vector<double> run_times_;
    std::shared_ptr<const CalibrationResult> prepared_result_;
    PreparationSummary result_preparation_;
    QTimer* timer_ = nullptr;
    std::function<QString()> stage_text_, message_text_;
    std::vector<std::pair<QAction*, std::function<QString()>>> action_texts_;
    QAction* calibrate_action_ = nullptr;
    QAction* cancel_action_ = nullptr;
    std::shared_ptr<const CalibrationResult> last_result_;
    QElapsedTimer run_clock_;  // since Calibrate was pressed
    std::uint64_t seen_revision_ = ~std::uint64_t(0);
    // The data the last run saw: the stage label speaks of that run until the data change.
    std::uint64_t run_revision_ = 0;
    std::size_t run_samples_ = 0;
    bool stage_shows_run_ = false;
    bool stage_shows_new_data_ = false;  // "New data since ...": kept up to date as data comes
    bool shut_down_ = false;
};

}  // namespace tensorcal::ui
