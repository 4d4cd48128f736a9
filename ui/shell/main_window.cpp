// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>

#include "acquire/acquisition_panel.h"
#include "calibrate/calibration_panel.h"
#include "positioning/positioning_panel.h"
#include "session/session_store.h"
#include "shell/app_resources.h"
#include "tensorcal/version.h"

namespace tensorcal::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName("MainWindow");
    setWindowTitle(tr("TensorCal"));
    setWindowIcon(appIcon());
    session_ = new SessionStore(this);
    tabs_ = new QTabWidget(this);
    tabs_->setDocumentMode(true);
    acquisition_ = new AcquisitionPanel(session_, this);
    calibration_ = new CalibrationPanel(session_, this);
    positioning_ = new PositioningPanel(session_, this);
    tabs_->addTab(acquisition_, tr("1  Acquire"));
    tabs_->addTab(calibration_, tr("2  Calibrate"));
    tabs_->addTab(positioning_, tr("3  Positioning"));
    setCentralWidget(tabs_);
    buildMenus();
    acquisition_->installActions(this);
    calibration_->installActions(this);
    positioning_->installActions(this);
    statusBar()->showMessage(tr("Connect a device, open a log, or start the demo."));

    QSettings settings;
    if (!restoreGeometry(settings.value("window/geometry").toByteArray())) resize(1280, 820);
    restoreState(settings.value("window/state").toByteArray());
}

// Panels stop their workers before the session store they write to is destroyed, also when
// the window is deleted without being closed.
MainWindow::~MainWindow() {
    shutdownPanels();
}

void MainWindow::shutdownPanels() {
    acquisition_->shutdown();
    calibration_->shutdown();
    positioning_->shutdown();
}

void MainWindow::buildMenus() {
    file_menu_ = menuBar()->addMenu(tr("&File"));
    tools_menu_ = menuBar()->addMenu(tr("&Tools"));
    view_menu_ = menuBar()->addMenu(tr("&View"));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About TensorCal"), this, &MainWindow::showAbout);
    QAction* quit = file_menu_->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
}

void MainWindow::openLog(const QString& path) {
    showPanel(acquisition_);
    acquisition_->openLog(path);
}

void MainWindow::startDemo() {
    showPanel(acquisition_);
    acquisition_->startDemo();
}

void MainWindow::showPanel(QWidget* panel) {
    tabs_->setCurrentWidget(panel);
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About TensorCal"),
                       tr("<b>TensorCal %1</b><p>Calibration of cross-shaped magnetic gradient "
                          "tensor arrays: DA-LM (Li &amp; Zhang) and better.</p>")
                           .arg(QString::fromUtf8(versionString())));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    shutdownPanels();
    event->accept();
}

}  // namespace tensorcal::ui
