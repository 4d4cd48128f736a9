// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The attitude coverage: field directions in the array frame on an equal-area map
// (azimuth across, sin(elevation) up, so every cell is the same solid angle).
#include <Eigen/Core>
#include <QWidget>
#include <vector>

#include "tensorcal/procedure.h"

namespace tensorcal::ui {

class CoverageMapView : public QWidget {
    Q_OBJECT
  public:
    explicit CoverageMapView(QWidget* parent = nullptr);
    void setCoverage(const CoverageMap& map, std::vector<Eigen::Vector3d> directions);
    QSize sizeHint() const override { return {320, 190}; }
    QSize minimumSizeHint() const override { return {220, 130}; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    CoverageMap map_;
    std::vector<Eigen::Vector3d> directions_;
};

}  // namespace tensorcal::ui
