// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The main window composes panels, each owning one concern; it holds no logic of its own.
#include <QMainWindow>

class QTabWidget;
class QMenu;

namespace tensorcal::ui {

class SessionStore;
class AcquisitionPanel;
class CalibrationPanel;
class PositioningPanel;
class SessionActions;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    SessionStore* session() const { return session_; }
    AcquisitionPanel* acquisition() const { return acquisition_; }
    CalibrationPanel* calibration() const { return calibration_; }
    PositioningPanel* positioning() const { return positioning_; }
    QTabWidget* tabs() const { return tabs_; }
    SessionActions* sessionActions() const { return session_actions_; }

    QMenu* fileMenu() const { return file_menu_; }
    QMenu* toolsMenu() const { return tools_menu_; }
    QMenu* viewMenu() const { return view_menu_; }

    void openLog(const QString& path);
    void startDemo();
    void showPanel(QWidget* panel);

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void buildMenus();
    void retranslateUi();
    void showAbout();
    void shutdownPanels();

    SessionStore* session_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    AcquisitionPanel* acquisition_ = nullptr;
    CalibrationPanel* calibration_ = nullptr;
    PositioningPanel* positioning_ = nullptr;
    SessionActions* session_actions_ = nullptr;
    QAction* quit_ = nullptr;
    QAction* manual_ = nullptr;
    QAction* about_ = nullptr;
    QMenu* help_menu_ = nullptr;
    QString hint_;  // the status bar's first hint, in the language it was shown in
    QMenu* file_menu_ = nullptr;
    QMenu* tools_menu_ = nullptr;
    QMenu* view_menu_ = nullptr;
};

}  // namespace tensorcal::ui
