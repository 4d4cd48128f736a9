// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/session_actions.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>

#include "acquire/acquisition_panel.h"
#include "session/session_store.h"
#include "shell/session_dialog.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "text/retranslate.h"

namespace tensorcal::ui {

SessionActions::SessionActions(SessionStore* session, AcquisitionPanel* acquisition,
                               QWidget* window)
    : QObject(window), session_(session), acquisition_(acquisition), window_(window) {
    // A new session starts empty: the last session's details (its notes above all) are its
    // own. The dialog offers the remembered instruments, whose choice fills who and where.
    acquisition_->setSessionMetadata(details_.metadata());
    connect(acquisition_, &AcquisitionPanel::sessionDetailsCleared, this, [this] {
        details_ = SessionDetails{};
        updateButton();
    });
    status_button_ = new QPushButton(window);
    status_button_->setObjectName("sessionDetailsButton");
    status_button_->setFlat(true);
    connect(status_button_, &QPushButton::clicked, this, &SessionActions::editDetails);
    // A new session (a new connection, a loaded log) is a new document: Ctrl+S asks again.
    connect(session_, &SessionStore::datasetReplaced, this, [this] {
        if (session_->savedPath() != own_log_) own_log_.clear();
    });
    // The button's words, and the menu's once installed, in the current language.
    onLanguageChange(status_button_, [this] {
        status_button_->setToolTip(tr("Who, where and with what: written into the session log"));
        updateButton();
        if (details_action_) {
            details_action_->setText(tr("Session &details..."));
            save_action_->setText(tr("&Save session log"));
            save_as_action_->setText(tr("Save session log &as..."));
        }
    });
}

void SessionActions::installActions(QMenu* file, QAction* before) {
    auto* details = details_action_ = new QAction(tr("Session &details..."), this);
    connect(details, &QAction::triggered, this, &SessionActions::editDetails);
    auto* save = save_action_ = new QAction(tr("&Save session log"), this);
    save->setObjectName("saveSessionAction");
    save->setShortcut(QKeySequence::Save);
    connect(save, &QAction::triggered, this, &SessionActions::save);
    auto* save_as = save_as_action_ = new QAction(tr("Save session log &as..."), this);
    save_as->setShortcut(QKeySequence::SaveAs);
    connect(save_as, &QAction::triggered, this, &SessionActions::saveAs);
    file->insertActions(before, {details, save, save_as});
    file->insertSeparator(before);
}

void SessionActions::setDetails(const SessionDetails& details) {
    details_ = details;
    rememberDetails(details_);
    acquisition_->setSessionMetadata(details_.metadata());
    updateButton();
}

bool SessionActions::editDetails() {
    SessionDialog dialog(details_, window_);
    if (dialog.exec() != QDialog::Accepted) return false;
    setDetails(dialog.details());
    return true;
}

void SessionActions::updateButton() {
    const QString summary = details_.summary();
    status_button_->setText(summary.isEmpty() ? tr("Session details: not entered")
                                              : tr("Session: %1").arg(summary));
}

QString SessionActions::suggestedPath() const {
    const QString dir = QSettings().value("folders/log", QDir::homePath()).toString();
    QString stem = details_.instrument.isEmpty() ? QStringLiteral("session") : details_.instrument;
    QString safe;  // a file name from any instrument name: runs of other characters become '-'
    for (const QChar c : stem) {
        const bool keep =
            (c.isLetterOrNumber() && c.unicode() < 128) || c == '_' || c == '.' || c == '-';
        if (keep)
            safe += c;
        else if (!safe.endsWith('-'))
            safe += '-';
    }
    stem = safe;
    return QDir(dir).filePath(
        QString("%1-%2.csv").arg(stem, QDateTime::currentDateTime().toString("yyyyMMdd-HHmm")));
}

bool SessionActions::save() {
    if (!own_log_.isEmpty()) return saveTo(own_log_).ok();
    return saveAs();
}

bool SessionActions::saveAs() {
    if (session_->size() == 0) {
        QMessageBox::information(window_, tr("Save session log"),
                                 tr("The session has no samples yet."));
        return false;
    }
    const QString path = QFileDialog::getSaveFileName(
        window_, tr("Save session log"), suggestedPath(), tr("tensorcal logs (*.csv)"));
    if (path.isEmpty()) return false;
    const Status st = saveTo(path);
    if (!st.ok())
        QMessageBox::warning(window_, tr("Save session log"),
                             tr("Could not save the session log %1: %2")
                                 .arg(path, QString::fromStdString(st.message)));
    return st.ok();
}

Status SessionActions::saveTo(const QString& path) {
    Dataset log = session_->snapshotToSave();
    // Saved while acquiring: the log ends now (the stop sets the end once more).
    if (acquisition_->acquiring() && log.meta("acquisition_start_utc"))
        log.setMeta("acquisition_end_utc", utcNowIso8601());
    if (log.samples.empty())
        return Status::error(StatusCode::BadInput, "the session has no samples yet");
    const Status st = writeLog(path.toStdString(), log);
    if (!st.ok()) return st;
    session_->markSaved(path, log.samples.size());
    own_log_ = path;
    QSettings().setValue("folders/log", QFileInfo(path).absolutePath());
    if (auto* bar = window_->findChild<QStatusBar*>())
        bar->showMessage(
            tr("Saved %Ln sample(s) to %1.", nullptr, int(log.samples.size())).arg(path), 10000);
    emit saved(path, log.samples.size());
    return st;
}

bool SessionActions::confirmDiscard(const QString& what) {
    const std::size_t unsaved = session_->unsavedSamples();
    if (unsaved == 0) return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved samples"),
                    tr("The session has %Ln sample(s) not saved in a log.", nullptr, int(unsaved)),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, window_);
    box.setObjectName("unsavedSamplesBox");
    box.setInformativeText(tr("Save them before %1?").arg(what));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
        case QMessageBox::Save:
            return save();
        case QMessageBox::Discard:
            return true;
        default:
            return false;
    }
}

}  // namespace tensorcal::ui
