// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A settings form that scrolls: the wheel over a combo box or spin box must scroll the form,
// not change a setting the pointer happened to pass over. Once the field has focus (clicked or
// tabbed to), the wheel edits it as usual.
class QWidget;

namespace tensorcal::ui {

// Every combo box and spin box below `form`, now and added later, passes the wheel on to the
// scrolling area until it has the focus.
void scrollWheelPassesUnfocusedFields(QWidget* form);

}  // namespace tensorcal::ui
