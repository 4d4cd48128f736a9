#include "calib_convergence_plot.h"

#include <qwt_plot_curve.h>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "results_plots.h"

namespace tensorcal::ui {
namespace {
QColor stageColour(int index) {
    static const QColor colours[] = {QColor(120, 60, 170), QColor(20, 140, 90),
                                     QColor(220, 120, 20), QColor(30, 90, 200)};
    return colours[index % 4];
}
}  // namespace

ConvergencePlot::ConvergencePlot(QWidget* parent) : QwtPlot(parent) {
    setObjectName("ConvergencePlot");
    styleLogPlot(this, tr("Convergence"), tr("solver step"), tr("best cost"));
    setMinimumSize(260, 180);
    reset();
}

void ConvergencePlot::reset() {
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    series_.clear();
    step_ = 0;
    lo_ = hi_ = 0.0;
    setAxisScale(QwtPlot::xBottom, 0.0, 10.0);
    setAxisScale(QwtPlot::yLeft, 1e-6, 1e3);
    replot();
}

QwtPlotCurve* ConvergencePlot::curveFor(const std::string& stage) {
    Series& s = series_[stage];
    if (!s.curve) {
        s.curve = new QwtPlotCurve(QString::fromStdString(stage));
        s.curve->setPen(QPen(stageColour(int(series_.size()) - 1), 1.6));
        s.curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        s.curve->attach(this);
    }
    return s.curve;
}

void ConvergencePlot::addPoints(const std::vector<ProgressPoint>& points) {
    for (const ProgressPoint& p : points) {
        // Stages without a cost (covariance reports 0) have nothing to show on a log axis.
        if (!(p.best_cost > 0.0) || !std::isfinite(p.best_cost)) continue;
        const double cost = p.best_cost;
        curveFor(p.stage);
        Series& s = series_[p.stage];
        s.points.append(QPointF(++step_, cost));
        lo_ = lo_ == 0.0 ? cost : std::min(lo_, cost);
        hi_ = std::max(hi_, cost);
    }
    if (points.empty()) return;
    for (auto& [stage, s] : series_) s.curve->setSamples(s.points);
    setAxisScale(QwtPlot::xBottom, 0.0, std::max(10, step_));
    if (lo_ > 0.0) {
        const double a = std::pow(10.0, std::floor(std::log10(lo_)));
        const double b = std::pow(10.0, std::ceil(std::log10(hi_)) + (hi_ == lo_ ? 1 : 0));
        setAxisScale(QwtPlot::yLeft, a, std::max(b, a * 10.0));
    }
}

}  // namespace tensorcal::ui
