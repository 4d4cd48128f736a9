// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/coverage_map.h"

#include <QPainter>
#include <cmath>

namespace tensorcal::ui {

CoverageMapView::CoverageMapView(QWidget* parent) : QWidget(parent) {
    setObjectName("CoverageMap");
    map_ = coverageMap({});
}

void CoverageMapView::setCoverage(const CoverageMap& map, std::vector<Eigen::Vector3d> directions) {
    map_ = map;
    directions_ = std::move(directions);
    update();
}

void CoverageMapView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().window());
    const QFontMetrics fm(font());
    const int left = fm.horizontalAdvance("+90\u00b0") + 6, bottom = fm.height() + 4;
    const int right = fm.horizontalAdvance("180\u00b0") / 2 + 4;
    const QRectF area(left, 4, width() - left - right, height() - bottom - 8);
    if (area.width() < 20 || area.height() < 20) return;
    const double cw = area.width() / map_.columns, ch = area.height() / map_.rows;
    // Cells: grey = no direction yet, green = covered (darker with more orientations).
    for (int r = 0; r < map_.rows; ++r)
        for (int c = 0; c < map_.columns; ++c) {
            const int n = map_.counts.empty()
                              ? 0
                              : map_.counts[static_cast<std::size_t>(r * map_.columns + c)];
            const QRectF cell(area.left() + c * cw, area.bottom() - (r + 1) * ch, cw, ch);
            const QColor fill = n == 0 ? QColor(236, 236, 236)
                                       : QColor::fromHsv(120, std::min(60 + 40 * n, 200), 200);
            p.fillRect(cell.adjusted(0.5, 0.5, -0.5, -0.5), fill);
        }
    p.setPen(QPen(QColor(150, 150, 150), 1));
    p.drawRect(area);
    // Field directions as dots.
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(20, 60, 140));
    for (const Eigen::Vector3d& d : directions_) {
        const double az = std::atan2(d.y(), d.x());
        const double z = std::clamp(d.z() / std::max(d.norm(), 1e-300), -1.0, 1.0);
        const QPointF at(area.left() + (az + M_PI) / (2 * M_PI) * area.width(),
                         area.bottom() - (z + 1.0) / 2.0 * area.height());
        p.drawEllipse(at, 2.5, 2.5);
    }
    p.setPen(palette().text().color());
    const auto label_y = [&](double elev_deg, const QString& text) {
        const double y =
            area.bottom() - (std::sin(elev_deg * M_PI / 180.0) + 1.0) / 2.0 * area.height();
        p.drawText(QRectF(0, y - fm.height() / 2.0, left - 4, fm.height()), Qt::AlignRight, text);
    };
    label_y(90, "+90\u00b0");
    label_y(0, tr("0\u00b0"));
    label_y(-90, "\u221290\u00b0");
    const auto label_x = [&](double az_deg, const QString& text) {
        const double x = area.left() + (az_deg + 180.0) / 360.0 * area.width();
        p.drawText(QRectF(x - 40, area.bottom() + 2, 80, fm.height()), Qt::AlignHCenter, text);
    };
    label_x(-180, "\u2212180\u00b0");
    label_x(-90, "\u221290\u00b0");
    label_x(0, tr("0\u00b0 (+x)"));
    label_x(90, "+90\u00b0");
    label_x(180, "180\u00b0");
}

}  // namespace tensorcal::ui
