// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The series a live curve draws: the visible, decimated points copied from the LiveRing at
// the last frame (so painting never touches the ring or its lock).
#include <qwt_series_data.h>
#include <QPointF>
#include <QVector>

namespace tensorcal::ui {

class LivePlotSeries : public QwtSeriesData<QPointF> {
  public:
    size_t size() const override { return static_cast<size_t>(points_.size()); }
    QPointF sample(size_t i) const override { return points_[static_cast<qsizetype>(i)]; }
    QRectF boundingRect() const override { return bounds_; }

    QVector<QPointF>& points() { return points_; }
    void updateBounds() {
        if (points_.isEmpty()) {
            bounds_ = QRectF(1.0, 1.0, -2.0, -2.0);  // Qwt's "invalid"
            return;
        }
        double x0 = points_.front().x(), x1 = x0, y0 = points_.front().y(), y1 = y0;
        for (const QPointF& p : points_) {
            x0 = std::min(x0, p.x());
            x1 = std::max(x1, p.x());
            y0 = std::min(y0, p.y());
            y1 = std::max(y1, p.y());
        }
        bounds_ = QRectF(x0, y0, x1 - x0, y1 - y0);
    }

  private:
    QVector<QPointF> points_;
    QRectF bounds_{1.0, 1.0, -2.0, -2.0};
};

}  // namespace tensorcal::ui
