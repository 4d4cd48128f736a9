// SPDX-License-Identifier: GPL-3.0-or-later
// The wheel over an unfocused setting leaves it alone (the scroll area gets the event); once
// the field has the focus the wheel edits it, as everywhere else.
#include <QComboBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QtTest>

#include "widgets/wheel_guard.h"

using namespace tensorcal::ui;

namespace {

// One notch down over `w`; returns whether the widget accepted it.
bool wheelDown(QWidget* w) {
    const QPointF at(w->width() / 2.0, w->height() / 2.0);
    QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                  Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
    return e.isAccepted();
}

}  // namespace

class TestWheelGuard : public QObject {
    Q_OBJECT
  private slots:
    void unfocusedFieldsIgnoreTheWheel() {
        QWidget form;
        auto* layout = new QVBoxLayout(&form);
        auto* elsewhere = new QPushButton("elsewhere", &form);  // holds the focus
        layout->addWidget(elsewhere);
        auto* combo = new QComboBox(&form);
        combo->addItems({"none", "offset", "offset and scale"});
        auto* spin = new QSpinBox(&form);
        spin->setRange(0, 10);
        spin->setValue(5);
        layout->addWidget(combo);
        layout->addWidget(spin);
        scrollWheelPassesUnfocusedFields(&form);
        // Added after the guard, as a panel that grows its form would.
        auto* later = new QComboBox(&form);
        later->addItems({"a", "b", "c"});
        layout->addWidget(later);
        form.show();
        QVERIFY(QTest::qWaitForWindowExposed(&form));
        elsewhere->setFocus();
        QTRY_VERIFY(elsewhere->hasFocus());

        for (QWidget* w : {static_cast<QWidget*>(combo), static_cast<QWidget*>(spin),
                           static_cast<QWidget*>(later)}) {
            QCOMPARE(w->focusPolicy(), Qt::StrongFocus);
            QVERIFY(!w->hasFocus());
            QVERIFY(!wheelDown(w));  // ignored: QApplication hands it to the parents
        }
        QCOMPARE(combo->currentIndex(), 0);
        QCOMPARE(spin->value(), 5);
        QCOMPARE(later->currentIndex(), 0);

        // Focused (clicked or tabbed to): the wheel edits the field.
        combo->setFocus();
        QTRY_VERIFY(combo->hasFocus());
        wheelDown(combo);
        QCOMPARE(combo->currentIndex(), 1);
        spin->setFocus();
        QTRY_VERIFY(spin->hasFocus());
        wheelDown(spin);
        QCOMPARE(spin->value(), 4);
    }
};

QTEST_MAIN(TestWheelGuard)
#include "test_wheel_guard.moc"
