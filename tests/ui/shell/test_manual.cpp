// SPDX-License-Identifier: GPL-3.0-or-later
// Help > Manual in the running window: docs/gui.md from the program's own resources, rendered
// as Markdown (no literal escapes or comments), the menus' shortcuts appended, its images
// loaded, and a click on a link to another docs/ page opening that page in the same browser.
#include <QAbstractTextDocumentLayout>
#include <QDialog>
#include <QFile>
#include <QMenuBar>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextBrowser>
#include <QtTest>

#include "shell/main_window.h"
#include "shell/manual_dialog.h"

using tensorcal::ui::MainWindow;

namespace {
QTextBrowser* openManual(MainWindow& window) {
    auto* manual = window.findChild<QAction*>("manualAction");
    if (!manual) return nullptr;
    manual->trigger();
    auto* dialog = window.findChild<QDialog*>("ManualDialog");
    if (!dialog || !dialog->isVisible()) return nullptr;
    return dialog->findChild<QTextBrowser*>("manualText");
}

// Every link and image of the shown document, with where it starts.
struct Ref {
    QString href;
    int position;
    bool image;
};
QList<Ref> refs(const QTextDocument* doc) {
    QList<Ref> out;
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
        for (auto it = b.begin(); !it.atEnd(); ++it) {
            const QTextFragment f = it.fragment();
            const QTextCharFormat fmt = f.charFormat();
            if (fmt.isImageFormat())
                out.push_back({fmt.toImageFormat().name(), f.position(), true});
            else if (fmt.isAnchor() && !fmt.anchorHref().isEmpty())
                out.push_back({fmt.anchorHref(), f.position(), false});
        }
    return out;
}

// Clicks the first link to href, as a reader would; false if the page has none.
bool clickLink(QTextBrowser* browser, const QString& href) {
    for (const Ref& r : refs(browser->document()))
        if (!r.image && r.href == href) {
            QTextCursor c(browser->document());
            c.setPosition(r.position + 1);
            browser->setTextCursor(c);
            browser->ensureCursorVisible();
            QTest::mouseClick(browser->viewport(), Qt::LeftButton, {},
                              browser->cursorRect(c).center());
            return true;
        }
    return false;
}
}  // namespace

class TestManual : public QObject {
    Q_OBJECT
  private slots:
    void showsTheGuiPageWithShortcuts() {
        MainWindow window;
        QTextBrowser* browser = openManual(window);
        QVERIFY(browser);
        QCOMPARE(browser->source(), tensorcal::ui::manualUrl());
        const QString shown = browser->toPlainText();
        // The page's own headings, as headings (Markdown rendered, not shown as source).
        QVERIFY2(shown.contains("The application: tensorcal"), qPrintable(shown.left(300)));
        QVERIFY(shown.contains("Prepare data"));
        QVERIFY(!shown.contains("# Acquire"));
        QVERIFY(!shown.contains("\\|"));
        QVERIFY(!shown.contains("<!--"));
        QVERIFY(!shown.contains("]("));
        // The shortcuts come from the menus.
        QVERIFY(shown.contains("Save session log"));
        QVERIFY(shown.contains("Ctrl+1, Ctrl+2, Ctrl+3"));
        QVERIFY(tensorcal::ui::shortcutTable(window.menuBar())
                    .contains("| Ctrl+S | Save session log |"));
    }

    void everyLinkAndImageResolvesInTheResources() {
        MainWindow window;
        QTextBrowser* browser = openManual(window);
        QVERIFY(browser);
        const QList<Ref> all = refs(browser->document());
        int pages = 0, images = 0;
        for (const Ref& r : all) {
            const QUrl url = browser->source().resolved(QUrl(r.href));
            if (url.scheme() != "qrc") continue;  // a web link
            const QString path = ":" + url.path();
            QVERIFY2(QFile::exists(path), qPrintable(r.href + " -> " + path));
            if (r.image) {
                ++images;
                const QVariant img =
                    browser->document()->resource(QTextDocument::ImageResource, QUrl(r.href));
                QVERIFY2(img.isValid(), qPrintable("image not loaded: " + r.href));
            } else if (url.path().endsWith(".md") && url.path() != browser->source().path()) {
                ++pages;
            }
        }
        QVERIFY2(images >= 5, qPrintable(QString::number(images)));
        QVERIFY2(pages >= 5, qPrintable(QString::number(pages)));
    }

    void clickingALinkOpensThatPageInTheSameBrowser() {
        MainWindow window;
        QTextBrowser* browser = openManual(window);
        QVERIFY(browser);
        QVERIFY(QTest::qWaitForWindowExposed(browser->window()));
        QVERIFY2(clickLink(browser, "cli.md"), "docs/gui.md links to cli.md");
        QTRY_COMPARE(browser->source(), QUrl("qrc:/docs/cli.md"));
        const QString shown = browser->toPlainText();
        QVERIFY2(shown.contains("The command line: tensorcal-cli"), qPrintable(shown.left(200)));
        QVERIFY(shown.contains("tensorcal-sim"));
        QVERIFY(!shown.contains("Save session log"));  // the shortcuts belong to gui.md only
        // Back to the first page, as a reader would.
        browser->backward();
        QTRY_COMPARE(browser->source(), tensorcal::ui::manualUrl());
        QVERIFY(browser->toPlainText().contains("Save session log"));
    }

    // The contents line's #links scroll to their heading (Qt gives Markdown headings no
    // anchors of their own), and a link to another page's heading opens it there.
    void anchorLinksScrollToTheirHeading() {
        QCOMPARE(tensorcal::ui::headingAnchor("Calibration file (JSON, version 1)"),
                 QString("calibration-file-json-version-1"));
        QCOMPARE(tensorcal::ui::headingAnchor("tensorcal-sim: the simulated instrument"),
                 QString("tensorcal-sim-the-simulated-instrument"));
        MainWindow window;
        QTextBrowser* browser = openManual(window);
        QVERIFY(browser);
        QVERIFY(QTest::qWaitForWindowExposed(browser->window()));
        QScrollBar* bar = browser->verticalScrollBar();
        bar->setValue(0);
        QVERIFY2(clickLink(browser, "#keyboard-shortcuts"),
                 "gui.md's contents link to its last section");
        QTRY_VERIFY(bar->value() > 0);
        const QPoint top(10, 10);
        QTRY_VERIFY2(
            browser->cursorForPosition(top).block().text().contains("Keyboard shortcuts") ||
                bar->value() == bar->maximum(),
            qPrintable(browser->cursorForPosition(top).block().text()));
        bar->setValue(0);
        QVERIFY(clickLink(browser, "method.md#outcomes"));
        QTRY_COMPARE(browser->source().path(), QString("/docs/method.md"));
        QTRY_VERIFY(bar->value() > 0);
        QTRY_VERIFY2(browser->cursorForPosition(top).block().text() == "Outcomes",
                     qPrintable(browser->cursorForPosition(top).block().text()));
    }
};

QTEST_MAIN(TestManual)
#include "test_manual.moc"
