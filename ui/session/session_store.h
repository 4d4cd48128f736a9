// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The session store: the one place acquired or loaded samples live. Sources append from any
// thread under a short lock; views poll revision() on their own timers and copy what they show.
#include <QObject>
#include <QString>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "tensorcal/calibration.h"
#include "tensorcal/dataset.h"

namespace tensorcal::ui {

class SessionStore : public QObject {
    Q_OBJECT
  public:
    explicit SessionStore(QObject* parent = nullptr);

    // Any thread. Appends samples to the current dataset.
    void append(std::span<const Sample> samples);
    // GUI thread. Replaces the whole dataset (a loaded log or a recovered journal).
    // saved_path: the file that holds exactly these samples (a loaded log), else empty.
    void replace(Dataset dataset, const QString& source, const QString& saved_path = QString());
    void clear(const ArrayGeometry& geometry = crossGeometry());

    std::size_t size() const;
    std::uint64_t revision() const { return revision_.load(std::memory_order_acquire); }
    // Where the data is: the saved log when it holds every sample, else the live source's
    // name (calibration files and reports name and fingerprint this).
    QString source() const;
    QString liveSource() const;
    // What the panels show for source(): the saved log's file name, else the live source's
    // name in the interface language (the label, rendered at each call, so a language switch
    // renames the demo), else source()'s file name. Reset by replace().
    void setSourceLabel(std::function<QString()> label);
    QString sourceLabel() const;

    // The session's log file: set when the samples were saved (or loaded) there.
    void markSaved(const QString& path, std::size_t samples);
    QString savedPath() const;
    std::size_t unsavedSamples() const;  // samples not in the saved log
    // Adds or replaces metadata keys (operator, site, ...) of the current dataset.
    void setMetadata(const std::vector<std::pair<std::string, std::string>>& entries);
    // Rows the log reader skipped when this data set was loaded (--skip-bad-rows), with the
    // first of their lines; reset by replace().
    void setSkippedRows(std::int64_t rows, std::vector<std::int64_t> lines);
    std::int64_t skippedRows() const;
    std::vector<std::int64_t> skippedLines() const;
    // The index of a segment name (`segment` column), added when new; for stamping samples.
    int segmentIndex(const std::string& name);
    std::vector<std::string> segmentNames() const;
    Dataset snapshot() const;  // a copy of everything
    // A copy to save: a live session's header opens f_ref, attitude and temperature columns in
    // case the device sends them; those it never sent are left out of the file.
    Dataset snapshotToSave() const;
    // Copies samples [from, from + count) (clamped) into out; returns how many.
    std::size_t copySamples(std::size_t from, std::size_t count, std::vector<Sample>& out) const;
    ArrayGeometry geometry() const;

    // The latest calibration (shared, immutable once set).
    void setCalibration(std::shared_ptr<const CalibrationResult> result);
    std::shared_ptr<const CalibrationResult> calibration() const;

  signals:
    void datasetReplaced();
    void calibrationChanged();

  private:
    mutable std::mutex mutex_;
    Dataset dataset_;  // everything but the samples
    // A deque, not a vector: appending never moves what is already stored, so a long run
    // has no reallocation stalls (copying 10 minutes at 1 kHz holds the lock for ~40 ms).
    std::deque<Sample> samples_;
    QString source_;
    std::function<QString()> source_label_;
    QString saved_path_;
    std::size_t saved_samples_ = 0;
    std::int64_t skipped_rows_ = 0;
    std::vector<std::int64_t> skipped_lines_;
    std::shared_ptr<const CalibrationResult> calibration_;
    std::atomic<std::uint64_t> revision_{0};
};

}  // namespace tensorcal::ui
