#pragma once
// Placeholder panel: replaced by its issue's implementation.
#include <QWidget>

namespace tensorcal::ui {

class SessionStore;
class MainWindow;

class PositioningPanel : public QWidget {
    Q_OBJECT
public:
    PositioningPanel(SessionStore* session, QWidget* parent = nullptr);
    void installActions(MainWindow* window);
    void shutdown() {}

private:
    SessionStore* session_;
};

}  // namespace tensorcal::ui
