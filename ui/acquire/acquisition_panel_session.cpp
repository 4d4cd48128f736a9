// SPDX-License-Identifier: GPL-3.0-or-later
// The Acquire panel's session: the replace guard, the journal's folder, and the session
// details and acquisition times a device session's log carries.
#include "acquire/acquisition_panel.h"
#include "session/journal_session.h"
#include "session/session_store.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/version.h"

namespace tensorcal::ui {

void AcquisitionPanel::setReplaceGuard(std::function<bool(const QString&)> guard) {
    replace_guard_ = std::move(guard);
}

bool AcquisitionPanel::allowReplace(const QString& what) const {
    return !replace_guard_ || replace_guard_(what);
}

void AcquisitionPanel::setSessionMetadata(std::vector<std::pair<std::string, std::string>> meta) {
    session_meta_ = std::move(meta);
    // A device session in progress takes them at once; a loaded log keeps its own.
    if (device_session_) session_->setMetadata(session_meta_);
    details_used_ = device_session_ && !session_meta_.empty();
    // The journal's header is written: the details go beside it, for a recovery.
    if (device_session_ && journal_->writer()) journal_->writeDetails(session_meta_);
}

bool AcquisitionPanel::endSession() {
    if (!allowReplace(tr("ending the session"))) return false;
    stopSource();
    return true;
}

void AcquisitionPanel::setJournalDirectory(const QString& directory) {
    journal_ = std::make_unique<JournalSession>(directory);
}

// A device session's log says when its acquisition ended: the latest stop.
void AcquisitionPanel::markAcquisitionEnd() {
    if (source_ && device_session_)
        session_->setMetadata({{"acquisition_end_utc", utcNowIso8601()}});
}

}  // namespace tensorcal::ui
