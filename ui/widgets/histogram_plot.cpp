// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/histogram_plot.h"

#include <qwt_legend.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_histogram.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_engine.h>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "calibrate/results_plots.h"
#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {
constexpr double kFloor = 1e-12;

double floored(double v) {
    v = std::abs(v);
    return std::isfinite(v) ? std::max(v, kFloor) : kFloor;
}

QwtPlotHistogram* makeHistogram(QwtPlot* plot, const QString& title, QColor colour) {
    auto* h = new QwtPlotHistogram(title);
    h->setPen(QPen(colour.darker(120), 1.0));
    colour.setAlpha(150);
    h->setBrush(colour);
    h->setStyle(QwtPlotHistogram::Columns);
    h->attach(plot);
    return h;
}

QVector<QwtIntervalSample> samples(const LogHistogram& h, const std::vector<int>& counts) {
    QVector<QwtIntervalSample> out;
    for (std::size_t i = 0; i < counts.size(); ++i)
        if (counts[i] > 0) out.append(QwtIntervalSample(counts[i], h.edges[i], h.edges[i + 1]));
    return out;
}
}  // namespace

LogHistogram logHistogram(const std::vector<double>& before, const std::vector<double>& after,
                          int bins) {
    LogHistogram h;
    bins = std::max(bins, 1);
    double lo = INFINITY, hi = 0.0;
    for (const auto* series : {&before, &after})
        for (double v : *series) {
            lo = std::min(lo, floored(v));
            hi = std::max(hi, floored(v));
        }
    if (!(hi > 0.0)) lo = hi = 1.0;
    const double a = std::floor(std::log10(lo)), b = std::max(std::ceil(std::log10(hi)), a + 1.0);
    for (int i = 0; i <= bins; ++i) h.edges.push_back(std::pow(10.0, a + (b - a) * i / bins));
    auto count = [&](const std::vector<double>& series) {
        std::vector<int> c(std::size_t(bins), 0);
        for (double v : series) {
            const double t = (std::log10(floored(v)) - a) / (b - a) * bins;
            c[std::size_t(std::clamp(int(std::floor(t)), 0, bins - 1))]++;
        }
        return c;
    };
    h.before = count(before);
    h.after = count(after);
    return h;
}

HistogramPlot::HistogramPlot(QWidget* parent) : QwtPlot(parent) {
    setObjectName("HistogramPlot");
    styleLogPlot(this, tr("Distribution"), QStringLiteral("C_T (nT/m)"), tr("samples"));
    // Counts are linear, the values logarithmic.
    setAxisScaleEngine(QwtPlot::yLeft, new QwtLinearScaleEngine);
    setAxisScaleDraw(QwtPlot::yLeft, new QwtScaleDraw);
    setAxisAutoScale(QwtPlot::yLeft);  // counts: linear, from the data
    setAxisScaleEngine(QwtPlot::xBottom, new QwtLogScaleEngine);
    setPowerOfTenLabels(this, QwtPlot::xBottom);
    before_ = makeHistogram(this, tr("before"), beforeColour());
    after_ = makeHistogram(this, tr("after"), afterColour());
    setMinimumSize(260, 200);
    onLanguageChange(this, [this] {
        before_->setTitle(tr("before"));
        after_->setTitle(tr("after"));
        setAxisTitle(QwtPlot::yLeft, tr("samples"));
        setPlotTitle(this, tr("Distribution of %1").arg(quantity_));
        replot();
    });
}

void HistogramPlot::setValues(const std::vector<double>& before, const std::vector<double>& after,
                              const QString& quantity) {
    const LogHistogram h = logHistogram(before, after, 48);
    before_->setSamples(samples(h, h.before));
    after_->setSamples(samples(h, h.after));
    setAxisTitle(QwtPlot::xBottom, quantity);
    quantity_ = quantity;
    setPlotTitle(this, tr("Distribution of %1").arg(quantity));
    setAxisScale(QwtPlot::xBottom, h.edges.front(), h.edges.back());
    setAxisAutoScale(QwtPlot::yLeft);
    replot();
}

}  // namespace tensorcal::ui
