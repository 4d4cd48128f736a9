// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/session_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace tensorcal::ui {

SessionDialog::SessionDialog(const SessionDetails& details, QWidget* parent) : QDialog(parent) {
    setObjectName("SessionDialog");
    setWindowTitle(tr("Session details"));
    operator_ = new QLineEdit(this);
    operator_->setObjectName("sessionOperator");
    site_ = new QLineEdit(this);
    site_->setObjectName("sessionSite");
    site_->setPlaceholderText(tr("e.g. magnetically quiet hut, field station"));
    instrument_ = new QComboBox(this);
    instrument_->setObjectName("sessionInstrument");
    instrument_->setEditable(true);
    instrument_->addItems(rememberedInstruments());
    serials_ = new QLineEdit(this);
    serials_->setObjectName("sessionSerials");
    serials_->setPlaceholderText(tr("e.g. S1 1042, S2 1043, S3 1044, S4 1045"));
    notes_ = new QPlainTextEdit(this);
    notes_->setObjectName("sessionNotes");
    notes_->setTabChangesFocus(true);
    notes_->setMinimumHeight(notes_->fontMetrics().height() * 4);

    auto* form = new QFormLayout;
    form->addRow(tr("&Operator:"), operator_);
    form->addRow(tr("&Site:"), site_);
    form->addRow(tr("&Instrument:"), instrument_);
    form->addRow(tr("&Array serials:"), serials_);
    form->addRow(tr("&Notes:"), notes_);
    auto* hint = new QLabel(
        tr("Written into the session log, the calibration file and the report. Remembered "
           "for each instrument."),
        this);
    hint->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(hint);
    layout->addWidget(buttons);
    fill(details);
    // Only a choice from the list fills the other fields: typing a new name keeps them.
    connect(instrument_, &QComboBox::activated, this,
            [this](int index) { instrumentChosen(instrument_->itemText(index)); });
}

void SessionDialog::fill(const SessionDetails& d) {
    operator_->setText(d.operator_name);
    site_->setText(d.site);
    instrument_->setCurrentText(d.instrument);
    serials_->setText(d.array_serials);
    notes_->setPlainText(d.notes);
}

void SessionDialog::instrumentChosen(const QString& instrument) {
    const SessionDetails remembered = rememberedDetails(instrument);
    SessionDetails d = details();
    d.instrument = instrument;
    if (!remembered.operator_name.isEmpty()) d.operator_name = remembered.operator_name;
    if (!remembered.site.isEmpty()) d.site = remembered.site;
    d.array_serials = remembered.array_serials;
    fill(d);  // the notes stay this session's
}

SessionDetails SessionDialog::details() const {
    SessionDetails d;
    d.operator_name = operator_->text().trimmed();
    d.site = site_->text().trimmed();
    d.instrument = instrument_->currentText().trimmed();
    d.array_serials = serials_->text().trimmed();
    d.notes = notes_->toPlainText().trimmed();
    return d;
}

}  // namespace tensorcal::ui
