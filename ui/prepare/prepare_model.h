// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The session's data preparation as a view model: the time window, the excluded ranges
// (operator, moving, outlier), the "exclude moving segments" option and the outliers of the
// last robust fit. It lives in the session's metadata (`window`, `exclusions`: saved with the
// session log, read back from a loaded one) and makes the data the calibration sees.
#include <QObject>
#include <optional>
#include <vector>

#include "tensorcal/data_preparation.h"

namespace tensorcal::ui {

class SessionStore;

class PrepareModel : public QObject {
    Q_OBJECT
  public:
    explicit PrepareModel(SessionStore* session, QObject* parent = nullptr);

    const DataPreparation& preparation() const { return prep_; }
    void setWindow(std::optional<TimeRange> window);
    void addExclusion(const TimeRange& range, ExclusionReason reason = ExclusionReason::Operator);
    void removeExclusion(std::size_t index);
    void clearExclusions();

    bool excludeMoving() const { return exclude_moving_; }
    // On: the moving segments of the session's samples become "moving" exclusions, refreshed
    // before each calibration; off: they are removed.
    void setExcludeMoving(bool on);
    void refreshMoving(const Dataset& log);
    std::optional<double> movingThreshold_nT() const { return moving_threshold_nT_; }

    // The last fit's outliers, as the times of their samples (from the data that fit saw).
    void setOutliers(const std::vector<double>& calibration_times,
                     const std::vector<int>& outliers);
    const std::vector<double>& outlierTimes() const { return outlier_t_; }
    int excludeOutliers();  // outliers become "outlier" exclusions; returns how many were added
    int includeOutliers();  // every "outlier" exclusion removed; returns how many
    int outlierExclusions() const;

    // The data to calibrate: the session's samples with the window and exclusions applied
    // (moving ones refreshed first when the option is on), and the rows the load skipped.
    PreparedLog prepare(const Dataset& log);

  signals:
    void changed();

  private:
    void store();   // into the session's metadata
    void reload();  // from the session's metadata (a new data set)

    SessionStore* session_;
    DataPreparation prep_;
    bool exclude_moving_ = false;
    std::optional<double> moving_threshold_nT_;
    std::vector<double> outlier_t_;
};

}  // namespace tensorcal::ui
