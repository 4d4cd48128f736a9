// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/manual_dialog.h"

#include <algorithm>

#include <QAction>
#include <QDesktopServices>
#include <QDialog>
#include <QDialogButtonBox>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QTextBlock>
#include <QTextBrowser>
#include <QVBoxLayout>

// The resources live in a static library: named here, the linker keeps them.
static void initResources() {
    Q_INIT_RESOURCE(tensorcal);
}

namespace tensorcal::ui {

namespace {
void collect(const QMenu* menu, QStringList& rows) {
    for (const QAction* a : menu->actions()) {
        if (a->menu()) collect(a->menu(), rows);
        if (a->shortcut().isEmpty() || a->isSeparator()) continue;
        QString name = a->text();
        name.remove('&');
        rows << QString("| %1 | %2 |")
                    .arg(a->shortcut().toString(QKeySequence::NativeText), name.remove("..."));
    }
}

// Loads the manual's pages from the resources like any QTextBrowser, appends the menus'
// shortcuts to the first page, fits the screenshots to the width, and follows the pages'
// links: other pages open here, #anchors scroll to their heading, web links go to the system
// browser.
class ManualBrowser : public QTextBrowser {
  public:
    ManualBrowser(QString shortcuts, QWidget* parent)
        : QTextBrowser(parent), shortcuts_(std::move(shortcuts)) {
        setOpenLinks(false);
        connect(this, &QTextBrowser::anchorClicked, this, &ManualBrowser::follow);
    }

    QVariant loadResource(int type, const QUrl& name) override {
        QVariant v = QTextBrowser::loadResource(type, name);
        if (!v.isValid()) return v;
        if (type == QTextDocument::MarkdownResource && name.path() == manualUrl().path())
            return QString::fromUtf8(v.toByteArray()) + "\n\n" + shortcuts_ + "\n";
        if (type == QTextDocument::ImageResource && v.typeId() == QMetaType::QByteArray) {
            const QImage image = QImage::fromData(v.toByteArray());
            const int width = std::max(320, viewport()->width() - 40);
            if (!image.isNull() && image.width() > width)
                return image.scaledToWidth(width, Qt::SmoothTransformation);
        }
        return v;
    }

  private:
    void follow(const QUrl& link) {
        const QUrl target = source().resolved(link);
        if (target.scheme() != QLatin1String("qrc")) {
            QDesktopServices::openUrl(target);
            return;
        }
        setSource(target);
        if (target.hasFragment()) scrollToHeading(target.fragment());
    }

    // Qt's Markdown gives headings no anchors: name the heading whose GitHub-style anchor it
    // is, then let QTextBrowser scroll to it (it also extends the scroll range if the layout
    // has not caught up yet).
    void scrollToHeading(const QString& anchor) {
        for (QTextBlock b = document()->begin(); b.isValid(); b = b.next()) {
            if (b.blockFormat().headingLevel() == 0 || headingAnchor(b.text()) != anchor) continue;
            QTextCursor c(b);
            c.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
            QTextCharFormat name;
            name.setAnchor(true);
            name.setAnchorNames({anchor});
            c.mergeCharFormat(name);
            scrollToAnchor(anchor);
            return;
        }
    }

    QString shortcuts_;
};
}  // namespace

QString headingAnchor(const QString& heading) {
    QString out;
    for (const QChar c : heading.toLower())
        if (c.isLetterOrNumber() || c == '_' || c == '-')
            out += c;
        else if (c == ' ')
            out += '-';
    return out;
}

QUrl manualUrl() {
    return QUrl(QStringLiteral("qrc:/docs/gui.md"));
}

QString shortcutTable(const QMenuBar* menus) {
    QStringList rows;
    for (const QAction* a : menus->actions())
        if (a->menu()) collect(a->menu(), rows);
    rows << QObject::tr("| Ctrl+1, Ctrl+2, Ctrl+3 | Acquire, Calibrate, Positioning tab |");
    return QObject::tr("| Keys | Does |") + "\n|---|---|\n" + rows.join('\n');
}

void showManual(QWidget* parent, const QMenuBar* menus) {
    initResources();
    auto* dialog = new QDialog(parent);
    dialog->setObjectName("ManualDialog");
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(QObject::tr("TensorCal manual"));
    auto* browser = new ManualBrowser(shortcutTable(menus), dialog);
    browser->setObjectName("manualText");
    browser->setSource(manualUrl(), QTextDocument::MarkdownResource);
    if (browser->toPlainText().isEmpty())
        browser->setPlainText(QObject::tr("The manual is not part of this build."));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(browser);
    layout->addWidget(buttons);
    dialog->resize(760, 620);
    dialog->show();
}

}  // namespace tensorcal::ui
