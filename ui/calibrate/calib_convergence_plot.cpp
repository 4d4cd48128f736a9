// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/calib_convergence_plot.h"

#include <qwt_plot_curve.h>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "calibrate/results_plots.h"
#include "calibrate/results_text.h"
#include "text/retranslate.h"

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
    styleLogPlot(this, tr("Convergence"), tr("solver step"), tr("cost"));  // short: the plot is low
    setMinimumSize(260, 180);
    reset();
    onLanguageChange(this, [this] {
        setPlotTitle(this, tr("Convergence"));
        setAxisTitle(QwtPlot::xBottom, tr("solver step"));
        setAxisTitle(QwtPlot::yLeft, tr("cost"));
        for (auto& [stage, s] : series_)  // the legend names each stage in the new language
            if (s.curve) s.curve->setTitle(stageName(stage));
        replot();
    });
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
        s.curve = new QwtPlotCurve(stageName(stage));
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
        curveFor(p.stage);
        series_[p.stage].points.append(QPointF(++step_, p.best_cost));
    }
    if (points.empty()) return;
    for (auto& [stage, s] : series_) s.curve->setSamples(s.points);
    rescale();
}

void ConvergencePlot::showStages(const std::vector<StageSummary>& stages) {
    std::map<std::string, QVector<QPointF>> live;
    for (auto& [stage, s] : series_) live[stage] = s.points;
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    series_.clear();
    step_ = 0;
    auto add = [this](Series& s, double cost) {
        // A cost of exactly 0 cannot be drawn on a log axis.
        if (cost > 0.0 && std::isfinite(cost)) s.points.append(QPointF(step_, cost));
    };
    for (const StageSummary& st : stages) {
        curveFor(st.stage);
        Series& s = series_[st.stage];
        // The stage starts where the previous one ended (same x), so the curves join. A
        // Dragonfly population can start worse than the identity its initial cost is taken
        // at; that start is left out rather than drawn as a climb of the best cost.
        const QVector<QPointF>& pts = live[st.stage];
        if (pts.isEmpty() || st.initial_cost >= pts.front().y()) add(s, st.initial_cost);
        for (const QPointF& p : live[st.stage]) {
            ++step_;
            add(s, p.y());
        }
        if (live[st.stage].isEmpty() || live[st.stage].back().y() != st.final_cost) {
            ++step_;
            add(s, st.final_cost);
        }
        s.curve->setSamples(s.points);
    }
    rescale();
}

QVector<QPointF> ConvergencePlot::stagePoints(const std::string& stage) const {
    const auto it = series_.find(stage);
    return it == series_.end() ? QVector<QPointF>() : it->second.points;
}

void ConvergencePlot::rescale() {
    lo_ = hi_ = 0.0;
    for (const auto& [stage, s] : series_)
        for (const QPointF& p : s.points) {
            lo_ = lo_ == 0.0 ? p.y() : std::min(lo_, p.y());
            hi_ = std::max(hi_, p.y());
        }
    setAxisScale(QwtPlot::xBottom, 0.0, std::max(10, step_));
    if (lo_ > 0.0) {
        const double a = std::pow(10.0, std::floor(std::log10(lo_)));
        const double b = std::pow(10.0, std::ceil(std::log10(hi_)) + (hi_ == lo_ ? 1 : 0));
        setAxisScale(QwtPlot::yLeft, a, std::max(b, a * 10.0));
    }
}

}  // namespace tensorcal::ui
