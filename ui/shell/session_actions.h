// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The operator's session as a document: its details (who, where, what), File > Save session
// log (Ctrl+S, log v1 written atomically), and the save / discard / cancel question asked
// before unsaved samples would be replaced or dropped.
#include <QObject>
#include <QString>

#include "session/session_details.h"
#include "tensorcal/status.h"

class QAction;
class QMenu;
class QPushButton;
class QWidget;

namespace tensorcal::ui {

class SessionStore;
class AcquisitionPanel;

class SessionActions : public QObject {
    Q_OBJECT
  public:
    SessionActions(SessionStore* session, AcquisitionPanel* acquisition, QWidget* window);

    // Adds Session details, Save session log and Save session log as to `file` before `before`.
    void installActions(QMenu* file, QAction* before);
    QPushButton* statusButton() const { return status_button_; }

    const SessionDetails& details() const { return details_; }
    void setDetails(const SessionDetails& details);  // remembers them, tags the live session
    bool editDetails();                              // the dialog; false when cancelled

    // Ctrl+S: to the session's log when it has one, else asks where (as saveAs).
    bool save();
    bool saveAs();
    Status saveTo(const QString& path);  // no dialog; the session's log becomes `path`

    // Before `what` replaces or ends the session: true to go on (nothing unsaved, saved, or
    // discarded), false when the operator cancels or the save failed.
    bool confirmDiscard(const QString& what);

  signals:
    void saved(const QString& path, quint64 samples);

  private:
    QString suggestedPath() const;
    void updateButton();

    SessionStore* session_;
    AcquisitionPanel* acquisition_;
    QWidget* window_;
    SessionDetails details_;
    QString own_log_;  // the path this session was saved to (Ctrl+S writes there again)
    QPushButton* status_button_ = nullptr;
    QAction* details_action_ = nullptr;
    QAction* save_action_ = nullptr;
    QAction* save_as_action_ = nullptr;
};

}  // namespace tensorcal::ui
