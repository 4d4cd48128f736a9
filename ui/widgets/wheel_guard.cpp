// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/wheel_guard.h"

#include <QAbstractSpinBox>
#include <QChildEvent>
#include <QComboBox>
#include <QEvent>
#include <QWidget>

namespace tensorcal::ui {
namespace {

bool isField(const QObject* o) {
    return qobject_cast<const QComboBox*>(o) || qobject_cast<const QAbstractSpinBox*>(o);
}

// A wheel event ignored here goes on to the parents (the scroll area): QApplication
// propagates a wheel event nobody accepted.
class WheelGuard : public QObject {
  public:
    explicit WheelGuard(QObject* parent) : QObject(parent) {}

    void guard(QWidget* w) {
        if (isField(w)) w->setFocusPolicy(Qt::StrongFocus);  // no focus from the wheel
        w->installEventFilter(this);  // the wheel on a field; a child added later
        for (QWidget* child : w->findChildren<QWidget*>(Qt::FindDirectChildrenOnly)) guard(child);
    }

    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Wheel && isField(watched) &&
            !static_cast<QWidget*>(watched)->hasFocus()) {
            event->ignore();
            return true;
        }
        // ChildPolished: the child is fully constructed by then (at ChildAdded a combo box is
        // not yet a QComboBox).
        if (event->type() == QEvent::ChildPolished) {
            if (auto* w = qobject_cast<QWidget*>(static_cast<QChildEvent*>(event)->child()))
                guard(w);
        }
        return false;
    }
};

}  // namespace

void scrollWheelPassesUnfocusedFields(QWidget* form) {
    (new WheelGuard(form))->guard(form);
}

}  // namespace tensorcal::ui
