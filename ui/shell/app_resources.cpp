// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/app_resources.h"

#include <QtGlobal>

// Q_INIT_RESOURCE declares qInitResources_tensorcal(): it must run outside any namespace.
static void registerTensorcalQrc() {
    Q_INIT_RESOURCE(tensorcal);
}

namespace tensorcal::ui {

void initAppResources() {
    static const bool once = [] {
        registerTensorcalQrc();
        return true;
    }();
    (void)once;
}

QIcon appIcon() {
    initAppResources();
    return QIcon(QStringLiteral(":/icons/tensorcal.svg"));
}

}  // namespace tensorcal::ui
