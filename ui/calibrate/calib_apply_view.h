// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Apply a calibration (a file, or the latest result) to the live stream or the loaded log and
// watch C_T raw and corrected. Polls the session store on a timer and copies only the tail.
#include <QWidget>
#include <optional>

#include "tensorcal/calibration_file.h"

class QLabel;
class QTimer;
class QSpinBox;

namespace tensorcal::ui {

class SessionStore;
class InvariantPlot;

class CalibApplyView : public QWidget {
    Q_OBJECT
  public:
    CalibApplyView(SessionStore* session, QWidget* parent = nullptr);

    // Reads a calibration file; errors are shown in the view and returned.
    Status loadFile(const QString& path);
    // With temperature terms (identifiable ones), each sample is corrected at its temperature.
    void useCorrection(const ArrayCorrection& correction,
                       const std::optional<TemperatureTerms>& temperature, const QString& name);
    bool hasCorrection() const { return correction_.has_value(); }
    bool fromFile() const { return from_file_; }  // false: the latest calibration
    const ArrayCorrection* correction() const { return correction_ ? &*correction_ : nullptr; }
    // The temperature terms applied with correction(), or null.
    const TemperatureTerms* temperature() const;
    QString correctionName() const { return name_; }
    void refresh();  // recompute now (the timer calls it when the session changed)
    InvariantPlot* plot() const { return plot_; }
    double lastCorrectedCt() const { return last_ct_after_; }

  private:
    SessionStore* session_;
    std::optional<ArrayCorrection> correction_;
    std::optional<TemperatureTerms> temperature_;
    QString name_;
    bool from_file_ = false;
    std::uint64_t seen_revision_ = ~std::uint64_t(0);
    double last_ct_after_ = 0.0;
    QLabel* status_ = nullptr;
    QLabel* live_ = nullptr;
    QSpinBox* window_ = nullptr;
    InvariantPlot* plot_ = nullptr;
    QTimer* timer_ = nullptr;
};

}  // namespace tensorcal::ui
