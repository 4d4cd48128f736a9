// SPDX-License-Identifier: GPL-3.0-or-later
#include "prepare/prepare_model.h"

#include <algorithm>

#include "session/session_store.h"

namespace tensorcal::ui {

PrepareModel::PrepareModel(SessionStore* session, QObject* parent)
    : QObject(parent), session_(session) {
    connect(session_, &SessionStore::datasetReplaced, this, &PrepareModel::reload);
    reload();
}

void PrepareModel::reload() {
    const Dataset header = session_->snapshot();
    DataPreparation p;
    std::string why;
    // A malformed key (edited by hand) is dropped rather than failing the load.
    if (!preparationFromMetadata(header, &p, &why)) p = {};
    prep_ = p;
    outlier_t_.clear();
    moving_threshold_nT_.reset();
    exclude_moving_ =
        std::any_of(prep_.exclusions.begin(), prep_.exclusions.end(),
                    [](const Exclusion& e) { return e.reason == ExclusionReason::Moving; });
    emit changed();
}

void PrepareModel::store() {
    Dataset meta;
    setPreparationMetadata(meta, prep_);
    session_->setMetadata(meta.metadata);
    emit changed();
}

void PrepareModel::setWindow(std::optional<TimeRange> window) {
    prep_.window = window;
    store();
}

void PrepareModel::addExclusion(const TimeRange& range, ExclusionReason reason) {
    prep_.exclusions.push_back({range, reason});
    store();
}

void PrepareModel::removeExclusion(std::size_t index) {
    if (index >= prep_.exclusions.size()) return;
    prep_.exclusions.erase(prep_.exclusions.begin() + static_cast<std::ptrdiff_t>(index));
    store();
}

void PrepareModel::clearExclusions() {
    prep_.exclusions.clear();
    exclude_moving_ = false;
    store();
}

void PrepareModel::setExcludeMoving(bool on) {
    exclude_moving_ = on;
    if (on) {
        refreshMoving(session_->snapshot());
        return;
    }
    std::erase_if(prep_.exclusions,
                  [](const Exclusion& e) { return e.reason == ExclusionReason::Moving; });
    moving_threshold_nT_.reset();
    store();
}

void PrepareModel::refreshMoving(const Dataset& log) {
    std::erase_if(prep_.exclusions,
                  [](const Exclusion& e) { return e.reason == ExclusionReason::Moving; });
    const MovingDetection m = detectMoving(log);
    moving_threshold_nT_ = m.still_nT;
    prep_.exclusions.insert(prep_.exclusions.end(), m.moving.begin(), m.moving.end());
    store();
}

void PrepareModel::setOutliers(const std::vector<double>& times, const std::vector<int>& outliers) {
    outlier_t_.clear();
    for (const Exclusion& e : tensorcal::outlierExclusions(times, outliers))
        outlier_t_.push_back(e.range.t0_s);
    std::sort(outlier_t_.begin(), outlier_t_.end());  // the plot walks them with the samples
    emit changed();
}

int PrepareModel::excludeOutliers() {
    int added = 0;
    for (double t : outlier_t_) {
        const bool known =
            std::any_of(prep_.exclusions.begin(), prep_.exclusions.end(), [t](const Exclusion& e) {
                return e.reason == ExclusionReason::Outlier && e.range.contains(t);
            });
        if (known) continue;
        prep_.exclusions.push_back({{t, t}, ExclusionReason::Outlier});
        ++added;
    }
    store();
    return added;
}

int PrepareModel::includeOutliers() {
    const auto removed = std::erase_if(
        prep_.exclusions, [](const Exclusion& e) { return e.reason == ExclusionReason::Outlier; });
    store();
    return static_cast<int>(removed);
}

int PrepareModel::outlierExclusions() const {
    return static_cast<int>(
        std::count_if(prep_.exclusions.begin(), prep_.exclusions.end(),
                      [](const Exclusion& e) { return e.reason == ExclusionReason::Outlier; }));
}

PreparedLog PrepareModel::prepare(const Dataset& log) {
    if (exclude_moving_) refreshMoving(log);
    PreparedLog p = prepareLog(log, prep_);
    p.summary.moving_threshold_nT = exclude_moving_ ? moving_threshold_nT_ : std::nullopt;
    p.summary.skipped_rows = session_->skippedRows();
    p.summary.skipped_lines = session_->skippedLines();
    return p;
}

}  // namespace tensorcal::ui
