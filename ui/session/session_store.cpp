// SPDX-License-Identifier: GPL-3.0-or-later
#include "session/session_store.h"

#include <QFileInfo>

#include <cmath>

namespace tensorcal::ui {

SessionStore::SessionStore(QObject* parent) : QObject(parent) {}

void SessionStore::append(std::span<const Sample> samples) {
    if (samples.empty()) return;
    {
        std::lock_guard lock(mutex_);
        samples_.insert(samples_.end(), samples.begin(), samples.end());
    }
    revision_.fetch_add(1, std::memory_order_release);
}

void SessionStore::replace(Dataset dataset, const QString& source, const QString& saved_path) {
    {
        std::lock_guard lock(mutex_);
        saved_path_ = saved_path;
        saved_samples_ = saved_path.isEmpty() ? 0 : dataset.samples.size();
        samples_.assign(std::make_move_iterator(dataset.samples.begin()),
                        std::make_move_iterator(dataset.samples.end()));
        dataset.samples = {};
        dataset_ = std::move(dataset);
        source_ = source;
        source_label_ = nullptr;
        calibration_.reset();
        skipped_rows_ = 0;
        skipped_lines_.clear();
    }
    revision_.fetch_add(1, std::memory_order_release);
    emit datasetReplaced();
    emit calibrationChanged();
}

void SessionStore::clear(const ArrayGeometry& geometry) {
    Dataset empty;
    empty.geometry = geometry;
    replace(std::move(empty), QString());
}

std::size_t SessionStore::size() const {
    std::lock_guard lock(mutex_);
    return samples_.size();
}

QString SessionStore::source() const {
    std::lock_guard lock(mutex_);
    if (!saved_path_.isEmpty() && saved_samples_ == samples_.size()) return saved_path_;
    return source_;
}

void SessionStore::setSourceLabel(std::function<QString()> label) {
    std::lock_guard lock(mutex_);
    source_label_ = std::move(label);
}

QString SessionStore::sourceLabel() const {
    std::function<QString()> label;
    QString path;
    {
        std::lock_guard lock(mutex_);
        const bool saved = !saved_path_.isEmpty() && saved_samples_ == samples_.size();
        if (!saved) label = source_label_;
        path = saved ? saved_path_ : source_;
    }
    return label ? label() : QFileInfo(path).fileName();  // the label outside the lock
}

QString SessionStore::liveSource() const {
    std::lock_guard lock(mutex_);
    return source_;
}

void SessionStore::markSaved(const QString& path, std::size_t samples) {
    std::lock_guard lock(mutex_);
    saved_path_ = path;
    saved_samples_ = samples;
}

QString SessionStore::savedPath() const {
    std::lock_guard lock(mutex_);
    return saved_path_;
}

std::size_t SessionStore::unsavedSamples() const {
    std::lock_guard lock(mutex_);
    return samples_.size() > saved_samples_ ? samples_.size() - saved_samples_ : 0;
}

void SessionStore::setMetadata(const std::vector<std::pair<std::string, std::string>>& entries) {
    // No revision bump: metadata changes no view of the samples.
    std::lock_guard lock(mutex_);
    for (const auto& [key, value] : entries) dataset_.setMeta(key, value);
}

void SessionStore::setSkippedRows(std::int64_t rows, std::vector<std::int64_t> lines) {
    std::lock_guard lock(mutex_);
    skipped_rows_ = rows;
    skipped_lines_ = std::move(lines);
}

std::int64_t SessionStore::skippedRows() const {
    std::lock_guard lock(mutex_);
    return skipped_rows_;
}

std::vector<std::int64_t> SessionStore::skippedLines() const {
    std::lock_guard lock(mutex_);
    return skipped_lines_;
}

std::vector<std::string> SessionStore::segmentNames() const {
    std::lock_guard lock(mutex_);
    return dataset_.segment_names;
}

int SessionStore::segmentIndex(const std::string& name) {
    std::lock_guard lock(mutex_);
    return dataset_.segmentIndex(name);
}

Dataset SessionStore::snapshot() const {
    std::lock_guard lock(mutex_);
    Dataset copy = dataset_;
    copy.samples.assign(samples_.begin(), samples_.end());
    copy.padExtraColumns();  // appended samples have empty cells in a loaded log's extras
    return copy;
}

Dataset SessionStore::snapshotToSave() const {
    Dataset copy = snapshot();
    bool f_ref = false, attitude = false, temp = false, sensor_temp = false;
    for (const Sample& s : copy.samples) {
        f_ref = f_ref || !std::isnan(s.f_ref_nT);
        attitude = attitude || s.hasAttitude();
        temp = temp || !std::isnan(s.temp_C);
        for (double t : s.sensor_temp_C) sensor_temp = sensor_temp || !std::isnan(t);
    }
    copy.has_f_ref = copy.has_f_ref && f_ref;
    copy.has_attitude = copy.has_attitude && attitude;
    copy.has_temp = copy.has_temp && temp;
    copy.has_sensor_temp = copy.has_sensor_temp && sensor_temp;
    return copy;
}

std::size_t SessionStore::copySamples(std::size_t from, std::size_t count,
                                      std::vector<Sample>& out) const {
    std::lock_guard lock(mutex_);
    const auto& s = samples_;
    if (from >= s.size()) return 0;
    const std::size_t n = std::min(count, s.size() - from);
    out.insert(out.end(), s.begin() + static_cast<std::ptrdiff_t>(from),
               s.begin() + static_cast<std::ptrdiff_t>(from + n));
    return n;
}

ArrayGeometry SessionStore::geometry() const {
    std::lock_guard lock(mutex_);
    return dataset_.geometry;
}

void SessionStore::setCalibration(std::shared_ptr<const CalibrationResult> result) {
    {
        std::lock_guard lock(mutex_);
        calibration_ = std::move(result);
    }
    emit calibrationChanged();
}

std::shared_ptr<const CalibrationResult> SessionStore::calibration() const {
    std::lock_guard lock(mutex_);
    return calibration_;
}

}  // namespace tensorcal::ui
