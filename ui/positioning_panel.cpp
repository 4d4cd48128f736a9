#include "positioning_panel.h"

#include <QLabel>
#include <QVBoxLayout>

namespace tensorcal::ui {

PositioningPanel::PositioningPanel(SessionStore* session, QWidget* parent) : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Connect a device, open a log, or start the demo."), this));
}

void PositioningPanel::installActions(MainWindow*) {}

}  // namespace tensorcal::ui
