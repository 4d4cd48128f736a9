#include "acquisition_panel.h"

#include <QLabel>
#include <QVBoxLayout>

namespace tensorcal::ui {

AcquisitionPanel::AcquisitionPanel(SessionStore* session, QWidget* parent) : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Connect a device, open a log, or start the demo."), this));
}

void AcquisitionPanel::installActions(MainWindow*) {}
void AcquisitionPanel::openLog(const QString&) {}
void AcquisitionPanel::startDemo() {}
}  // namespace tensorcal::ui
