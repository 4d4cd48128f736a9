// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/main_window.h"

#include <algorithm>

#include <QApplication>
#include <QCloseEvent>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>

#include "acquire/acquisition_panel.h"
#include "calibrate/calibration_panel.h"
#include "positioning/positioning_panel.h"
#include "session/session_store.h"
#include "shell/app_resources.h"
#include "shell/manual_dialog.h"
#include "shell/session_actions.h"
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
    session_actions_ = new SessionActions(session_, acquisition_, this);
    acquisition_->setReplaceGuard(
        [this](const QString& what) { return session_actions_->confirmDiscard(what); });
    acquisition_->installActions(this);
    session_actions_->installActions(file_menu_, quit_);
    statusBar()->addPermanentWidget(session_actions_->statusButton());
    // The tabs are numbered: Ctrl+1..3 go to them.
    for (int k = 0; k < tabs_->count(); ++k) {
        auto* go = new QAction(this);
        go->setShortcut(QKeySequence(Qt::CTRL | Qt::Key(Qt::Key_1 + k)));
        connect(go, &QAction::triggered, this, [this, k] { tabs_->setCurrentIndex(k); });
        addAction(go);
    }
    calibration_->installActions(this);
    positioning_->installActions(this);
    statusBar()->showMessage(tr("Connect a device, open a log, or start the demo."));

    QSettings settings;
    if (!restoreGeometry(settings.value("window/geometry").toByteArray())) {
        // The first window fits the screen it opens on (a 1024x700 laptop, or no window manager
        // to shrink it), and is no larger than 1280x820 on a big one.
        const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1280, 820);
        resize(std::min(1280, avail.width()), std::min(820, avail.height()));
    }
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
    QAction* manual = help->addAction(tr("&Manual"), this, [this] { showManual(this, menuBar()); });
    manual->setObjectName("manualAction");
    manual->setShortcut(QKeySequence::HelpContents);
    help->addAction(tr("&About TensorCal"), this, &MainWindow::showAbout);
    quit_ = file_menu_->addAction(tr("&Quit"), this, &QWidget::close);
    quit_->setShortcut(QKeySequence::Quit);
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
    if (!session_actions_->confirmDiscard(tr("quitting"))) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    shutdownPanels();
    event->accept();
}

}  // namespace tensorcal::ui
