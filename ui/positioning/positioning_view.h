// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Plan (x-y) and elevation (x-z) of a positioning result, drawn to scale with QPainter: the
// array, the estimates before and after correction with their 95 % ellipses, and the true
// position when known. renderTo() paints the same picture into any QPainter (PDF report).
#include <QColor>
#include <QWidget>
#include <optional>
#include <utility>
#include <vector>

#include "tensorcal/positioning.h"

namespace tensorcal::ui {

class PositioningView : public QWidget {
    Q_OBJECT
  public:
    explicit PositioningView(QWidget* parent = nullptr);

    void setSummary(const PositioningSummary& summary, const ArrayGeometry& geometry);
    void clear();
    bool hasSummary() const { return summary_.has_value(); }
    const std::optional<PositioningSummary>& summary() const { return summary_; }

    // Paints both views side by side into `rect` (device units of `painter`).
    void renderTo(QPainter& painter, const QRectF& rect) const;

    // The legend of each projection, as painted (empty without a result).
    std::vector<std::pair<QString, QColor>> legend() const;

    QSize sizeHint() const override { return {900, 420}; }
    QSize minimumSizeHint() const override { return {420, 220}; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    void renderProjection(QPainter& p, const QRectF& rect, int axis_h, int axis_v) const;

    std::optional<PositioningSummary> summary_;
    ArrayGeometry geometry_ = crossGeometry();
};

}  // namespace tensorcal::ui
