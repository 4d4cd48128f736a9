#include "calibration_panel.h"

#include <QLabel>
#include <QVBoxLayout>

namespace tensorcal::ui {

CalibrationPanel::CalibrationPanel(SessionStore* session, QWidget* parent) : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Connect a device, open a log, or start the demo."), this));
}

void CalibrationPanel::installActions(MainWindow*) {}

}  // namespace tensorcal::ui
