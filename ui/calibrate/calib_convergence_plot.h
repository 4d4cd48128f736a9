// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Live convergence: best cost against solver step on a log axis, one curve per stage, so the
// Dragonfly plateau and the LM descent are told apart at a glance. When the run ends, every
// stage's initial and final cost are drawn too, so a closed form's one-step drop shows.
#include <qwt_plot.h>
#include <map>
#include <string>

#include "calibrate/calib_runner.h"

class QwtPlotCurve;

namespace tensorcal::ui {

class ConvergencePlot : public QwtPlot {
    Q_OBJECT
  public:
    explicit ConvergencePlot(QWidget* parent = nullptr);
    void reset();
    // Appends points; call replot() (or let the caller's timer do it) afterwards.
    void addPoints(const std::vector<ProgressPoint>& points);
    int pointCount() const { return step_; }
    // Redraws each stage as initial cost, the live points, final cost (the result's stages).
    void showStages(const std::vector<StageSummary>& stages);
    // The points drawn for a stage (tests).
    QVector<QPointF> stagePoints(const std::string& stage) const;

  private:
    QwtPlotCurve* curveFor(const std::string& stage);
    void rescale();

    struct Series {
        QwtPlotCurve* curve = nullptr;
        QVector<QPointF> points;
    };
    std::map<std::string, Series> series_;
    int step_ = 0;
    double lo_ = 0.0, hi_ = 0.0;
};

}  // namespace tensorcal::ui
