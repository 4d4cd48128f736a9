#pragma once
// Placeholder panel: replaced by its issue's implementation.
#include <QWidget>

namespace tensorcal::ui {

class SessionStore;
class MainWindow;

class AcquisitionPanel : public QWidget {
    Q_OBJECT
public:
    AcquisitionPanel(SessionStore* session, QWidget* parent = nullptr);
    void installActions(MainWindow* window);
    void shutdown() {}
    void openLog(const QString& path);
    void startDemo();
private:
    SessionStore* session_;
};

}  // namespace tensorcal::ui
