// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/manual_dialog.h"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QTextBrowser>
#include <QVBoxLayout>

// The resources live in a static library: named here, the linker keeps them.
static void initResources() {
    Q_INIT_RESOURCE(tensorcal);
}

namespace tensorcal::ui {

QString usageSection(const QString& readme) {
    const QString open = QStringLiteral("<!-- usage -->"),
                  close = QStringLiteral("<!-- /usage -->");
    const qsizetype from = readme.indexOf(open), to = readme.indexOf(close);
    if (from < 0 || to < from) return {};
    return readme.mid(from + open.size(), to - from - open.size()).trimmed();
}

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
}  // namespace

QString shortcutTable(const QMenuBar* menus) {
    QStringList rows;
    for (const QAction* a : menus->actions())
        if (a->menu()) collect(a->menu(), rows);
    rows << QObject::tr("| Ctrl+1, Ctrl+2, Ctrl+3 | Acquire, Calibrate, Positioning tab |");
    return QObject::tr("| Keys | Does |") + "\n|---|---|\n" + rows.join('\n');
}

void showManual(QWidget* parent, const QMenuBar* menus) {
    initResources();
    QFile file(QStringLiteral(":/README.md"));
    const QString readme = file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : "";
    QString text = usageSection(readme);
    if (text.isEmpty()) text = QObject::tr("The manual is not part of this build.");
    text += "\n\n## " + QObject::tr("Keyboard shortcuts") + "\n\n" + shortcutTable(menus) + "\n";

    auto* dialog = new QDialog(parent);
    dialog->setObjectName("ManualDialog");
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(QObject::tr("TensorCal manual"));
    auto* browser = new QTextBrowser(dialog);
    browser->setObjectName("manualText");
    browser->setOpenExternalLinks(true);
    browser->setMarkdown(text);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(browser);
    layout->addWidget(buttons);
    dialog->resize(760, 620);
    dialog->show();
}

}  // namespace tensorcal::ui
