// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/language_menu.h"

#include <QActionGroup>
#include <QMenu>

#include "text/retranslate.h"

namespace tensorcal::ui {

void installLanguageMenu(QMenu* view_menu, QWidget* parent) {
    QMenu* menu = view_menu->addMenu(QString());
    menu->setObjectName("languageMenu");
    // Each language in its own words: an operator who cannot read the current one finds hers.
    auto* group = new QActionGroup(menu);
    const std::pair<QString, QString> languages[] = {{"en", QStringLiteral("English")},
                                                     {"zh_CN", QStringLiteral("中文")}};
    for (const auto& [code, name] : languages) {
        QAction* a = menu->addAction(name);
        a->setObjectName("language_" + code);
        a->setCheckable(true);
        a->setData(code);
        group->addAction(a);
        QObject::connect(a, &QAction::triggered, parent, [code = code] { setLanguage(code); });
    }
    onLanguageChange(menu, [menu, group] {
        menu->setTitle(QMenu::tr("&Language"));
        for (QAction* a : group->actions())
            a->setChecked(a->data().toString() == currentLanguage());
    });
}

}  // namespace tensorcal::ui
