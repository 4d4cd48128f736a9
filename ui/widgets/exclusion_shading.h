// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What Prepare data leaves out, shaded on any plot against the session's time: one zone per
// excluded range in its reason's colour, and grey outside the time window. The live B, |B|
// and C_T plots use it as the Prepare plot does, so the operator sees the same cut everywhere.
#include <QColor>
#include <vector>

#include "tensorcal/data_preparation.h"

class QwtPlot;
class QwtPlotZoneItem;

namespace tensorcal::ui {

QColor exclusionColour(ExclusionReason reason);

class ExclusionShading {
  public:
    explicit ExclusionShading(QwtPlot* plot) : plot_(plot) {}
    // Replaces the zones; a range shorter than min_width_s (an outlier's single sample) is
    // widened to it so it stays visible. The plot owns the zones; replot is the caller's.
    void set(const DataPreparation& prep, double min_width_s);
    const std::vector<QwtPlotZoneItem*>& zones() const { return zones_; }

  private:
    QwtPlot* plot_;
    std::vector<QwtPlotZoneItem*> zones_;
};

}  // namespace tensorcal::ui
