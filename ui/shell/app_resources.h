// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The compiled-in resources (icons; translations register themselves). They live in the static
// library tensorcal_resources, whose registration the linker drops unless something calls it.
#include <QIcon>

namespace tensorcal::ui {

// Registers the resources once; safe to call from every entry point.
void initAppResources();

// The application icon (":/icons/tensorcal.svg"), registering the resources first.
QIcon appIcon();

}  // namespace tensorcal::ui
