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
#include "prepare/prepare_model.h"
#include "session/session_store.h"
#include "shell/app_resources.h"
#include "shell/manual_dialog.h"
#include "shell/session_actions.h"
#include "tensorcal/version.h"
#include "text/retranslate.h"
#include "widgets/live_plot.h"

namespace tensorcal::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName("MainWindow");
    setWindowIcon(appIcon());
    session_ = new SessionStore(this);
    tabs_ = new QTabWidget(this);
    tabs_->setDocumentMode(true);
    acquisition_ = new AcquisitionPanel(session_, this);
    calibration_ = new CalibrationPanel(session_, this);
    positioning_ = new PositioningPanel(session_, this);
    tabs_->addTab(acquisition_, QString());
    tabs_->addTab(calibration_, QString());
    tabs_->addTab(positioning_, QString());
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
    // What Prepare data leaves out is shaded on the live plots too.
    auto shade = [this] {
        acquisition_->livePlot()->setPreparation(calibration_->prepareModel()->preparation());
    };
    connect(calibration_->prepareModel(), &PrepareModel::changed, this, shade);
    shade();
    positioning_->installActions(this);
    onLanguageChange(this, [this] { retranslateUi(); });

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
    file_menu_ = menuBar()->addMenu(QString());
    file_menu_->setObjectName("fileMenu");
    tools_menu_ = menuBar()->addMenu(QString());
    tools_menu_->setObjectName("toolsMenu");
    view_menu_ = menuBar()->addMenu(QString());
    view_menu_->setObjectName("viewMenu");
    help_menu_ = menuBar()->addMenu(QString());
    help_menu_->setObjectName("helpMenu");
    manual_ = help_menu_->addAction(QString(), this, [this] { showManual(this, menuBar()); });
    manual_->setObjectName("manualAction");
    manual_->setShortcut(QKeySequence::HelpContents);
    about_ = help_menu_->addAction(QString(), this, &MainWindow::showAbout);
    quit_ = file_menu_->addAction(QString(), this, &QWidget::close);
    quit_->setShortcut(QKeySequence::Quit);
}

// The window's own texts; each panel re-sets its own on the same QEvent::LanguageChange.
void MainWindow::retranslateUi() {
    setWindowTitle(tr("TensorCal"));
    // The first hint, while it is still shown (a panel's later message replaces it).
    if (statusBar()->currentMessage() == hint_) {
        hint_ = tr("Connect a device, open a log, or start the demo.");
        statusBar()->showMessage(hint_);
    }
    tabs_->setTabText(tabs_->indexOf(acquisition_), tr("1  Acquire"));
    tabs_->setTabText(tabs_->indexOf(calibration_), tr("2  Calibrate"));
    tabs_->setTabText(tabs_->indexOf(positioning_), tr("3  Positioning"));
    file_menu_->setTitle(tr("&File"));
    tools_menu_->setTitle(tr("&Tools"));
    view_menu_->setTitle(tr("&View"));
    help_menu_->setTitle(tr("&Help"));
    manual_->setText(tr("&Manual"));
    about_->setText(tr("&About TensorCal"));
    quit_->setText(tr("&Quit"));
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
