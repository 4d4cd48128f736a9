// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/results_plots.h"

#include <qwt_legend.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {
// Values below this are shown at the floor: log axes cannot show zero.
constexpr double kFloor = 1e-12;

QwtPlotCurve* makeCurve(QwtPlot* plot, const QString& title, const QColor& colour) {
    auto* curve = new QwtPlotCurve(title);
    curve->setPen(QPen(colour, 1.4));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->attach(plot);
    return curve;
}

class PowerOfTenDraw : public QwtScaleDraw {
  public:
    QwtText label(double value) const override {
        QwtText t(powerOfTenLabel(value), QwtText::RichText);
        return t;
    }
};

void setLogRange(QwtPlot* plot, double lo, double hi) {
    if (!(lo > 0.0) || !(hi > 0.0)) {
        lo = 1e-6;
        hi = 1e3;
    }
    const double a = std::pow(10.0, std::floor(std::log10(lo)));
    double b = std::pow(10.0, std::ceil(std::log10(hi)));
    if (b <= a) b = a * 10.0;
    plot->setAxisScale(QwtPlot::yLeft, a, b);
}
}  // namespace

double invariantValue(const Invariants& inv, InvariantKind kind) {
    switch (kind) {
        case InvariantKind::CT:
            return inv.CT_nT_m;
        case InvariantKind::I1:
            return inv.I1;
        case InvariantKind::I2:
            return inv.I2;
    }
    return 0.0;
}

QString invariantName(InvariantKind kind) {
    switch (kind) {
        case InvariantKind::CT:
            return QStringLiteral("C_T");
        case InvariantKind::I1:
            return QStringLiteral("|I1|");
        case InvariantKind::I2:
            return QStringLiteral("|I2|");
    }
    return {};
}

QString invariantUnit(InvariantKind kind) {
    switch (kind) {
        case InvariantKind::CT:
            return QStringLiteral("nT/m");
        case InvariantKind::I1:
            return QStringLiteral("(nT/m)²");
        case InvariantKind::I2:
            return QStringLiteral("(nT/m)³");
    }
    return {};
}

std::vector<double> invariantColumn(const std::vector<Invariants>& series, InvariantKind kind) {
    std::vector<double> out;
    out.reserve(series.size());
    for (const Invariants& inv : series) out.push_back(std::abs(invariantValue(inv, kind)));
    return out;
}

QColor beforeColour() {
    return QColor(200, 40, 40);
}
QColor afterColour() {
    return QColor(30, 90, 200);
}

QString powerOfTenLabel(double value) {
    if (!(value > 0.0)) return QString::number(value, 'g', 3);
    const double e = std::log10(value);
    const double n = std::round(e);
    if (std::abs(e - n) > 1e-9) return QString::number(value, 'g', 3);
    if (n == 0.0) return QStringLiteral("1");
    if (n == 1.0) return QStringLiteral("10");
    return QStringLiteral("10<sup>%1</sup>").arg(int(n));
}

void setPowerOfTenLabels(QwtPlot* plot, int axis) {
    plot->setAxisScaleDraw(axis, new PowerOfTenDraw);
}

void styleLogPlot(QwtPlot* plot, const QString& title, const QString& x_title,
                  const QString& y_title) {
    plot->setCanvasBackground(Qt::white);
    plot->setAutoFillBackground(true);
    QPalette pal = plot->palette();
    pal.setColor(QPalette::Window, Qt::white);
    plot->setPalette(pal);
    if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas()))
        canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
    QwtText t(title);
    QFont f = t.font();
    f.setPointSizeF(f.pointSizeF() * 1.05);
    f.setBold(true);
    t.setFont(f);
    plot->setTitle(t);
    plot->setAxisTitle(QwtPlot::xBottom, x_title);
    plot->setAxisTitle(QwtPlot::yLeft, y_title);
    plot->setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine);
    setPowerOfTenLabels(plot, QwtPlot::yLeft);
    // Empty, a log axis autoscales to 1e-150..1: show the usual span of C_T until data comes.
    setLogRange(plot, 1.0, 1e4);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QPen(QColor(220, 220, 220), 0.0, Qt::DotLine));
    grid->attach(plot);
    plot->insertLegend(new QwtLegend, QwtPlot::BottomLegend);
}

void setPlotTitle(QwtPlot* plot, const QString& text) {
    QwtText title = plot->title();  // keeps the font and the flags
    title.setText(text);
    plot->setTitle(title);
}

void logSeries(const std::vector<double>& values, std::vector<double>* x, std::vector<double>* y,
               double* lo, double* hi) {
    x->resize(values.size());
    y->resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        (*x)[i] = double(i + 1);
        const double v = std::abs(values[i]);
        (*y)[i] = std::isfinite(v) ? std::max(v, kFloor) : kFloor;
        *lo = std::min(*lo, (*y)[i]);
        *hi = std::max(*hi, (*y)[i]);
    }
}

InvariantPlot::InvariantPlot(QWidget* parent) : QwtPlot(parent) {
    setObjectName("InvariantPlot");
    styleLogPlot(this, tr("Invariant per sample"), tr("sample"), QStringLiteral("C_T (nT/m)"));
    before_ = makeCurve(this, tr("before"), beforeColour());
    after_ = makeCurve(this, tr("after"), afterColour());
    setMinimumSize(320, 220);
    onLanguageChange(this, [this] { retranslateUi(); });
}

void InvariantPlot::retranslateUi() {
    if (own_titles_) return;  // its owner names it (the Apply tab) and re-sets the names
    setPlotTitle(this, has_series_
                           ? tr("%1 per sample, before and after correction")
                                 .arg(value_name_.isEmpty() ? invariantName(kind_) : value_name_)
                           : tr("Invariant per sample"));
    setAxisTitle(QwtPlot::xBottom, tr("sample"));
    before_->setTitle(tr("before"));
    after_->setTitle(tr("after"));
    replot();
}

void InvariantPlot::setSeries(const std::vector<Invariants>& before,
                              const std::vector<Invariants>& after, InvariantKind kind) {
    kind_ = kind;
    setValues(invariantColumn(before, kind), invariantColumn(after, kind), invariantName(kind),
              invariantUnit(kind));
    value_name_.clear();  // an invariant: retranslateUi() names it from kind_
}

void InvariantPlot::setValues(const std::vector<double>& before, const std::vector<double>& after,
                              const QString& name, const QString& unit) {
    has_series_ = true;
    value_name_ = name;
    double lo = INFINITY, hi = 0.0;
    std::vector<double> x, y;
    logSeries(before, &x, &y, &lo, &hi);
    before_->setSamples(x.data(), y.data(), int(x.size()));
    logSeries(after, &x, &y, &lo, &hi);
    after_->setSamples(x.data(), y.data(), int(x.size()));
    setAxisTitle(QwtPlot::yLeft, QString("%1 (%2)").arg(name, unit));
    // Wraps in a narrow pane (1024 px) instead of losing both ends.
    QwtText title = this->title();  // keeps styleLogPlot's font
    title.setText(tr("%1 per sample, before and after correction").arg(name));
    title.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);
    setTitle(title);
    setAxisScale(QwtPlot::xBottom, 0.0, double(std::max<std::size_t>(before.size(), 1)) + 1.0);
    setLogRange(this, lo, hi);
    replot();
}

void InvariantPlot::setCurveTitles(const QString& before, const QString& after) {
    own_titles_ = true;
    before_->setTitle(before);
    after_->setTitle(after);
}

void InvariantPlot::clearSeries() {
    before_->setSamples(QVector<QPointF>());
    after_->setSamples(QVector<QPointF>());
    replot();
}

TemperaturePlot::TemperaturePlot(QWidget* parent) : QwtPlot(parent) {
    setObjectName("TemperaturePlot");
    styleLogPlot(this, tr("C_T against temperature, before and after correction"),
                 tr("temperature (°C)"), QStringLiteral("C_T (nT/m)"));
    before_ = makeCurve(this, tr("before"), beforeColour());
    after_ = makeCurve(this, tr("after"), afterColour());
    onLanguageChange(this, [this] { retranslateUi(); });
    for (QwtPlotCurve* c : {before_, after_}) {
        c->setStyle(QwtPlotCurve::NoCurve);
        const QColor colour = c->pen().color();
        c->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour), QSize(3, 3)));
        c->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    }
    setMinimumSize(320, 200);
}

void TemperaturePlot::retranslateUi() {
    setPlotTitle(this, tr("C_T against temperature, before and after correction"));
    setAxisTitle(QwtPlot::xBottom, tr("temperature (°C)"));
    before_->setTitle(tr("before"));
    after_->setTitle(tr("after"));
    replot();
}

void TemperaturePlot::setSeries(const std::vector<double>& temp_C,
                                const std::vector<Invariants>& before,
                                const std::vector<Invariants>& after) {
    double lo = INFINITY, hi = 0.0, t_lo = INFINITY, t_hi = -INFINITY;
    auto points = [&](const std::vector<Invariants>& series) {
        QVector<QPointF> out;
        const std::size_t n = std::min(temp_C.size(), series.size());
        for (std::size_t i = 0; i < n; ++i) {
            if (!std::isfinite(temp_C[i])) continue;
            const double v = std::abs(series[i].CT_nT_m);
            const double y = std::isfinite(v) ? std::max(v, kFloor) : kFloor;
            out.append(QPointF(temp_C[i], y));
            lo = std::min(lo, y), hi = std::max(hi, y);
            t_lo = std::min(t_lo, temp_C[i]), t_hi = std::max(t_hi, temp_C[i]);
        }
        return out;
    };
    before_->setSamples(points(before));
    after_->setSamples(points(after));
    if (t_hi >= t_lo) {
        const double pad = std::max(0.05 * (t_hi - t_lo), 0.1);
        setAxisScale(QwtPlot::xBottom, t_lo - pad, t_hi + pad);
    }
    setLogRange(this, lo, hi);
    replot();
}

void TemperaturePlot::clearSeries() {
    before_->setSamples(QVector<QPointF>());
    after_->setSamples(QVector<QPointF>());
    replot();
}

int TemperaturePlot::points() const {
    return int(after_->dataSize());
}

OverlayPlot::OverlayPlot(QWidget* parent) : QwtPlot(parent) {
    setObjectName("OverlayPlot");
    styleLogPlot(this, tr("C_T after each pipeline"), tr("sample"), QStringLiteral("C_T (nT/m)"));
    setMinimumSize(320, 220);
    // The curves are named by pipeline: CompareView renames them when it redraws.
    onLanguageChange(this, [this] {
        setPlotTitle(this, tr("C_T after each pipeline"));
        setAxisTitle(QwtPlot::xBottom, tr("sample"));
        replot();
    });
}

void OverlayPlot::clearCurves() {
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    replot();
}

void OverlayPlot::addCurve(const QString& name, const std::vector<double>& values,
                           const QColor& colour, Qt::PenStyle style) {
    double lo = INFINITY, hi = 0.0;
    std::vector<double> x, y;
    logSeries(values, &x, &y, &lo, &hi);
    QwtPlotCurve* curve = makeCurve(this, name, colour);
    curve->setPen(QPen(colour, style == Qt::SolidLine ? 1.4 : 1.8, style));
    curve->setSamples(x.data(), y.data(), int(x.size()));
    double n = 1.0;
    // Union of every curve's range.
    for (const QwtPlotItem* item : itemList(QwtPlotItem::Rtti_PlotCurve)) {
        const QRectF r = static_cast<const QwtPlotCurve*>(item)->boundingRect();
        if (r.isValid()) {
            lo = std::min(lo, r.top());
            hi = std::max(hi, r.bottom());
            n = std::max(n, r.right());
        }
    }
    // The samples fill the width (Qwt's autoscale runs on to the next round number).
    setAxisScale(QwtPlot::xBottom, 0.0, n + 1.0);
    setLogRange(this, lo, hi);
    replot();
}

}  // namespace tensorcal::ui
