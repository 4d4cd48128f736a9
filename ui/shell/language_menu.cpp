// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/language_menu.h"

#include <QActionGroup>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

namespace tensorcal::ui {

void installLanguageMenu(QMenu* view_menu, QWidget* parent) {
    QMenu* menu = view_menu->addMenu(QMenu::tr("&Language"));
    menu->setObjectName("languageMenu");
    auto* group = new QActionGroup(menu);
    const QString current = QSettings().value("ui/language", QLocale::system().name()).toString();
    const std::pair<QString, QString> languages[] = {{"en", QStringLiteral("English")},
                                                     {"zh_CN", QStringLiteral("简体中文")}};
    for (const auto& [code, name] : languages) {
        QAction* a = menu->addAction(name);
        a->setCheckable(true);
        a->setData(code);
        a->setChecked(current.startsWith(code.left(2)));
        group->addAction(a);
        QObject::connect(a, &QAction::triggered, parent, [parent, code = code] {
            QSettings().setValue("ui/language", code);
            QMessageBox::information(parent, QMenu::tr("Language"),
                                     QMenu::tr("The language changes when TensorCal is "
                                               "restarted."));
        });
    }
}

}  // namespace tensorcal::ui
