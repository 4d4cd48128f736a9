// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/exclusion_shading.h"

#include <qwt_plot.h>
#include <qwt_plot_zoneitem.h>
#include <QPen>

namespace tensorcal::ui {

QColor exclusionColour(ExclusionReason reason) {
    switch (reason) {
        case ExclusionReason::Operator:
            return QColor(179, 38, 30, 60);
        case ExclusionReason::Moving:
            return QColor(120, 120, 120, 60);
        case ExclusionReason::Outlier:
            return QColor(230, 140, 0, 90);
    }
    return QColor(179, 38, 30, 60);
}

void ExclusionShading::set(const DataPreparation& prep, double min_width_s) {
    for (QwtPlotZoneItem* z : zones_) {
        z->detach();
        delete z;
    }
    zones_.clear();
    auto zone = [&](double t0, double t1, const QColor& colour) {
        if (t1 - t0 < min_width_s) {
            const double mid = 0.5 * (t0 + t1);
            t0 = mid - 0.5 * min_width_s;
            t1 = mid + 0.5 * min_width_s;
        }
        auto* z = new QwtPlotZoneItem;
        z->setOrientation(Qt::Vertical);
        z->setInterval(t0, t1);
        z->setBrush(colour);
        z->setPen(QPen(Qt::NoPen));
        z->setZ(-1.0);  // under the curves and the grid's lines
        z->attach(plot_);
        zones_.push_back(z);
    };
    // Outside the window, to far beyond any session's time (the plot clips).
    constexpr double kFar_s = 1e9;
    const QColor outside(0, 0, 0, 40);
    if (prep.window) {
        zone(-kFar_s, prep.window->t0_s, outside);
        zone(prep.window->t1_s, kFar_s, outside);
    }
    for (const Exclusion& e : prep.exclusions)
        zone(e.range.t0_s, e.range.t1_s, exclusionColour(e.reason));
}

}  // namespace tensorcal::ui
