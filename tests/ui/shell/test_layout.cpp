// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's layout at 1024x700, 1920x1080 and at 200 % scale (QT_SCALE_FACTOR=2,
// run as a child process of this test): on every tab, with data and a calibration shown,
// no two visible widgets overlap and no label, button or combo box text is cut, and the
// Compare pipelines table fits across without a horizontal scrollbar. Screenshots
// go to $TENSORCAL_LAYOUT_DIR (default /tmp/tensorcal-layout) to be looked at.
#include <qwt_plot.h>
#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDir>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QProcess>
#include <QProgressBar>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStyleOptionComboBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "acquire/acquisition_panel.h"
#include "calibrate/calib_settings.h"
#include "calibrate/calibration_panel.h"
#include "calibrate/compare_view.h"
#include "session/session_store.h"
#include "shell/main_window.h"
#include "tensorcal/log_io.h"
#include "tensorcal/simulation.h"

using namespace tensorcal;
using namespace tensorcal::ui;

namespace {

QString shotDir() {
    return qEnvironmentVariable("TENSORCAL_LAYOUT_DIR", "/tmp/tensorcal-layout");
}

// The widgets an operator reads or clicks; their insides (a combo's line edit, a plot's
// canvas and scales) are theirs to arrange.
bool isLeaf(const QWidget* w) {
    return qobject_cast<const QLabel*>(w) || qobject_cast<const QAbstractButton*>(w) ||
           qobject_cast<const QComboBox*>(w) || qobject_cast<const QLineEdit*>(w) ||
           qobject_cast<const QAbstractSpinBox*>(w) || qobject_cast<const QProgressBar*>(w) ||
           qobject_cast<const QAbstractItemView*>(w) || qobject_cast<const QwtPlot*>(w) ||
           qobject_cast<const QTabBar*>(w) || qobject_cast<const QMenuBar*>(w);
}

bool insideLeaf(const QWidget* w, const QWidget* top) {
    for (const QWidget* p = w->parentWidget(); p && p != top; p = p->parentWidget())
        if (isLeaf(p)) return true;
    return false;
}

// The part of w on screen: its rectangle clipped by every ancestor (scroll areas, splitters).
QRect shownRect(const QWidget* w, const QWidget* top) {
    QRect r(w->mapTo(top, QPoint(0, 0)), w->size());
    for (const QWidget* p = w->parentWidget(); p && p != top; p = p->parentWidget())
        r &= QRect(p->mapTo(top, QPoint(0, 0)), p->size());
    return r;
}

QString describe(const QWidget* w) {
    QString text;
    if (auto* l = qobject_cast<const QLabel*>(w)) text = l->text();
    if (auto* b = qobject_cast<const QAbstractButton*>(w)) text = b->text();
    if (auto* c = qobject_cast<const QComboBox*>(w)) text = c->currentText();
    return QString("%1 '%2' \"%3\"")
        .arg(w->metaObject()->className(), w->objectName(), text.left(40));
}

// Text wider (or, wrapped, taller) than the widget shows it: cut.
bool textCut(const QWidget* w, QString* why) {
    if (auto* l = qobject_cast<const QLabel*>(w)) {
        if (l->text().isEmpty() || !l->pixmap().isNull()) return false;
        if (l->wordWrap()) {
            const int need = l->heightForWidth(l->width());
            if (need > l->height() + 1) {
                *why = QString("needs %1 px height, has %2").arg(need).arg(l->height());
                return true;
            }
            return false;
        }
        if (l->sizeHint().width() > l->width() + 1) {
            *why = QString("needs %1 px, has %2").arg(l->sizeHint().width()).arg(l->width());
            return true;
        }
        return false;
    }
    if (auto* b = qobject_cast<const QAbstractButton*>(w)) {
        if (b->text().isEmpty() || qobject_cast<const QTabBar*>(b->parentWidget())) return false;
        if (b->sizeHint().width() > b->width() + 1) {
            *why = QString("needs %1 px, has %2").arg(b->sizeHint().width()).arg(b->width());
            return true;
        }
        return false;
    }
    if (auto* c = qobject_cast<const QComboBox*>(w)) {
        if (c->currentText().isEmpty()) return false;
        QStyleOptionComboBox opt;
        opt.initFrom(c);
        opt.editable = c->isEditable();
        opt.currentText = c->currentText();
        const QRect field =
            c->style()->subControlRect(QStyle::CC_ComboBox, &opt, QStyle::SC_ComboBoxEditField, c);
        const int need = c->fontMetrics().horizontalAdvance(c->currentText());
        if (need > field.width()) {
            *why = QString("text needs %1 px, field has %2").arg(need).arg(field.width());
            return true;
        }
    }
    return false;
}

QStringList layoutProblems(QWidget* top) {
    QList<QWidget*> shown;
    for (QWidget* w : top->findChildren<QWidget*>()) {
        if (!w->isVisibleTo(top) || w->isWindow() || !isLeaf(w) || insideLeaf(w, top)) continue;
        if (shownRect(w, top).isEmpty()) continue;
        shown << w;
    }
    QStringList problems;
    for (int i = 0; i < shown.size(); ++i) {
        QString why;
        if (textCut(shown[i], &why)) problems << "cut: " + describe(shown[i]) + ": " + why;
        const QRect a = shownRect(shown[i], top);
        for (int j = i + 1; j < shown.size(); ++j) {
            if (shown[i]->isAncestorOf(shown[j]) || shown[j]->isAncestorOf(shown[i])) continue;
            const QRect b = shownRect(shown[j], top);
            const QRect both = a & b;
            if (both.width() > 1 && both.height() > 1)
                problems << QString("overlap: %1 and %2 (%3x%4 px)")
                                .arg(describe(shown[i]), describe(shown[j]))
                                .arg(both.width())
                                .arg(both.height());
        }
    }
    return problems;
}

// The widgets whose minimum size is most of the window's, deepest first: where to look.
QStringList whatHoldsIt(QWidget* top, const QSize& size) {
    QStringList out;
    for (QWidget* w : top->findChildren<QWidget*>()) {
        // Hidden pages of a stack count too: a stack's minimum is its largest page's.
        if (w->isWindow() || insideLeaf(w, top)) continue;
        const QSize m = w->minimumSizeHint().expandedTo(w->minimumSize());
        if (m.width() > size.width() / 3 || m.height() > size.height() / 2)
            out << QString("  %1 min %2x%3").arg(describe(w)).arg(m.width()).arg(m.height());
    }
    return out;
}

// The window at `size` with the paper's log and its calibration: every tab checked and shot.
QStringList checkAt(const QSize& size, const QString& name) {
    MainWindow window;
    window.resize(size);
    // The screen's limit: squeezed below its minimum, a layout overlaps, which is checked.
    window.setMaximumSize(size);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return {"window not exposed"};
    // The paper's log through the Acquire tab, so the live plots show it too.
    SimulationOptions o = paperScenario();
    o.noise_nT = 0.2;
    QTemporaryDir dir;
    const QString log = dir.filePath("paper-scenario.csv");
    if (!writeLog(log.toStdString(), simulate(o).log).ok()) return {"cannot write the log"};
    QSignalSpy loaded(window.acquisition(), &AcquisitionPanel::logLoaded);
    window.acquisition()->openLog(log);
    if (!loaded.wait(10000)) return {"the log did not load"};
    QSignalSpy done(window.calibration(), &CalibrationPanel::calibrationFinished);
    if (!window.calibration()->startCalibration()) return {"calibration did not start"};
    if (!done.wait(60000)) return {"calibration did not finish"};
    QStringList problems;
    const QSize need = window.minimumSizeHint();
    if (need.width() > size.width() || need.height() > size.height()) {
        problems << QString("the window needs %1x%2 px; what holds it:")
                        .arg(need.width())
                        .arg(need.height());
        problems << whatHoldsIt(&window, size);
    }
    QDir().mkpath(shotDir());
    for (int k = 0; k < window.tabs()->count(); ++k) {
        window.tabs()->setCurrentIndex(k);
        QTest::qWait(150);
        window.grab().save(QString("%1/%2-tab%3.png").arg(shotDir(), name).arg(k + 1));
        for (const QString& p : layoutProblems(&window))
            problems << QString("%1 tab %2: %3").arg(name).arg(k + 1).arg(p);
        const QSize page = window.tabs()->currentWidget()->minimumSizeHint();
        if (page.width() > size.width() || page.height() > size.height() - 60)
            problems << QString("%1 tab %2 needs %3x%4 px:")
                            .arg(name)
                            .arg(k + 1)
                            .arg(page.width())
                            .arg(page.height())
                     << whatHoldsIt(window.tabs()->currentWidget(), size);
    }
    return problems;
}

// Calibrate > Compare pipelines after a comparison at `size`: its table shows every column
// without a horizontal scrollbar (and no text of the page is cut). Shot as compare-NAME.png.
QStringList compareAt(const QSize& size, const QString& name) {
    MainWindow window;
    window.resize(size);
    window.setMaximumSize(size);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return {"window not exposed"};
    window.session()->replace(simulate(paperScenario()).log, "simulation");
    // A small Dragonfly search keeps the four cases to seconds; the table's words are the same.
    CalibrationOptions quick = window.calibration()->settings()->options();
    quick.da.population = 10;
    quick.da.iterations = 20;
    window.calibration()->settings()->setOptions(quick);
    QSignalSpy done(window.calibration(), &CalibrationPanel::calibrationFinished);
    if (!window.calibration()->startCalibration() || !done.wait(60000))
        return {"calibration did not finish"};
    CompareView* compare = window.calibration()->compare();
    QSignalSpy compared(compare, &CompareView::allFinished);
    if (!compare->start() || !compared.wait(120000)) return {"the comparison did not finish"};
    window.tabs()->setCurrentIndex(1);
    window.calibration()->resultTabs()->setCurrentWidget(compare);
    QTest::qWait(150);
    QDir().mkpath(shotDir());
    window.grab().save(QString("%1/compare-%2.png").arg(shotDir(), name));
    QStringList problems;
    QTableWidget* table = compare->table();
    if (table->rowCount() != 4) problems << QString("%1 rows, not 4").arg(table->rowCount());
    // The header's length, not the scrollbar's range: that counts columns (scroll per item).
    if (table->horizontalHeader()->length() > table->viewport()->width() ||
        table->horizontalScrollBar()->isVisible()) {
        QString widths;
        for (int c = 0; c < table->columnCount(); ++c)
            widths += QString(" %1=%2")
                          .arg(table->horizontalHeaderItem(c)->text().replace('\n', ' '))
                          .arg(table->columnWidth(c));
        problems << QString("%1: the compare table scrolls sideways (%2 px for its %3 px):%4")
                        .arg(name)
                        .arg(table->horizontalHeader()->length())
                        .arg(table->viewport()->width())
                        .arg(widths);
    }
    // What a short header leaves out, its tooltip says.
    for (int c = 1; c < table->columnCount(); ++c)
        if (table->horizontalHeaderItem(c)->toolTip().isEmpty())
            problems << QString("%1: no tooltip on header '%2'")
                            .arg(name, table->horizontalHeaderItem(c)->text());
    for (const QString& p : layoutProblems(&window)) problems << name + " compare: " + p;
    return problems;
}

}  // namespace

class TestLayout : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("TensorCalTest");
        QCoreApplication::setApplicationName("test_layout");
    }

    void smallScreen() {
        const QStringList p = checkAt(QSize(1024, 700), "1024x700");
        QVERIFY2(p.isEmpty(), qPrintable(p.join('\n')));
    }

    // The demo streaming at 1024x700: the status line then names the journal and its rows,
    // and the demo's own source bar is shown; neither may widen the window past the screen.
    void smallScreenWhileStreaming() {
        MainWindow window;
        const QSize size(1024, 700);
        window.resize(size);
        window.setMaximumSize(size);
        QTemporaryDir dir;
        window.acquisition()->setJournalDirectory(dir.path());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.acquisition()->startDemo();
        QTest::qWait(2500);
        QVERIFY2(!window.acquisition()->statusText().isEmpty(), "the demo shows no status");
        const QSize need = window.minimumSizeHint();
        QStringList problems;
        if (need.width() > size.width() || need.height() > size.height())
            problems << QString("streaming, the window needs %1x%2 px; what holds it:")
                            .arg(need.width())
                            .arg(need.height())
                     << whatHoldsIt(&window, size);
        problems << layoutProblems(&window);
        window.acquisition()->stopSource();
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
    }

    // Compare pipelines at 1024x700 and 1920x1080: the table fits across, nothing is cut.
    void compareTableFits() {
        QStringList p = compareAt(QSize(1024, 700), "1024x700");
        p << compareAt(QSize(1920, 1080), "1920x1080");
        QVERIFY2(p.isEmpty(), qPrintable(p.join('\n')));
    }

    // TENSORCAL_LAYOUT_SIZE=WxH: one more size, e.g. to see what a smaller screen breaks.
    void extraSize() {
        const QStringList wh = qEnvironmentVariable("TENSORCAL_LAYOUT_SIZE").split('x');
        if (wh.size() != 2) QSKIP("TENSORCAL_LAYOUT_SIZE not set");
        const QSize size(wh[0].toInt(), wh[1].toInt());
        const QStringList p = checkAt(size, QString("%1x%2").arg(size.width()).arg(size.height()));
        QVERIFY2(p.isEmpty(), qPrintable(p.join('\n')));
    }

    void fullHd() {
        const QStringList p = checkAt(QSize(1920, 1080), "1920x1080");
        QVERIFY2(p.isEmpty(), qPrintable(p.join('\n')));
    }

    // 200 %: this test again in a child process with QT_SCALE_FACTOR=2 (it must be set
    // before the application starts), a 2560x1600 screen seen as 1280x800.
    void doubleScale() {
        if (qEnvironmentVariableIsSet("TENSORCAL_LAYOUT_CHILD")) {
            QCOMPARE(qApp->devicePixelRatio(), 2.0);
            const QStringList p = checkAt(QSize(1280, 800), "200pc-1280x800");
            QVERIFY2(p.isEmpty(), qPrintable(p.join('\n')));
            return;
        }
        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_SCALE_FACTOR", "2");
        env.insert("TENSORCAL_LAYOUT_CHILD", "1");
        child.setProcessEnvironment(env);
        child.setProcessChannelMode(QProcess::MergedChannels);
        child.start(QCoreApplication::applicationFilePath(), {"doubleScale"});
        QVERIFY(child.waitForFinished(300000));
        const QString out = QString::fromUtf8(child.readAll());
        QVERIFY2(child.exitCode() == 0, qPrintable(out));
    }
};

QTEST_MAIN(TestLayout)
#include "test_layout.moc"
