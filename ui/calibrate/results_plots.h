// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Plots of the results: invariants per sample (before and after) on a log scale, and the
// pipelines' after-curves overlaid. Plain QwtPlots, so QwtPlotRenderer exports them as they are.
#include <qwt_plot.h>
#include <QColor>
#include <QString>
#include <vector>

#include "tensorcal/tensor.h"

class QwtPlotCurve;

namespace tensorcal::ui {

enum class InvariantKind { CT, I1, I2 };

double invariantValue(const Invariants& inv, InvariantKind kind);
QString invariantName(InvariantKind kind);  // "C_T", "|I1|", "|I2|"
QString invariantUnit(InvariantKind kind);  // "nT/m", "(nT/m)²", "(nT/m)³"
std::vector<double> invariantColumn(const std::vector<Invariants>& series, InvariantKind kind);

// A white, gridded plot with a legend and a log y axis: the house style of every plot.
void styleLogPlot(QwtPlot* plot, const QString& title, const QString& x_title,
                  const QString& y_title);
// Re-sets a plot's title in styleLogPlot's font (a language change).
void setPlotTitle(QwtPlot* plot, const QString& text);
// Labels a log axis 10^n at powers of ten (Qwt's default mixes "1e+11" and "100,000").
void setPowerOfTenLabels(QwtPlot* plot, int axis);
// "10^n" as rich text for a power of ten, else the value with 3 significant digits.
QString powerOfTenLabel(double value);

// Colours used throughout (before red, after blue), chosen to survive greyscale printing.
QColor beforeColour();
QColor afterColour();

class InvariantPlot : public QwtPlot {
    Q_OBJECT
  public:
    explicit InvariantPlot(QWidget* parent = nullptr);

    // |value| per sample; zeros are drawn at the floor of the axis, so a perfect fit shows.
    void setSeries(const std::vector<Invariants>& before, const std::vector<Invariants>& after,
                   InvariantKind kind);
    // Any per-sample quantity (|value| drawn), e.g. | |B| - F | in nT for a scalar fit.
    void setValues(const std::vector<double>& before, const std::vector<double>& after,
                   const QString& name, const QString& unit);
    void clearSeries();
    void setCurveTitles(const QString& before, const QString& after);

  private:
    void retranslateUi();

    QwtPlotCurve* before_ = nullptr;
    QwtPlotCurve* after_ = nullptr;
    InvariantKind kind_ = InvariantKind::CT;
    bool has_series_ = false;
    QString value_name_;       // setValues()'s quantity (e.g. | |B| - F |); empty for an invariant
    bool own_titles_ = false;  // setCurveTitles() was called: its caller re-sets the titles
};

// C_T per sample against the sample's temperature, before and after correction, as dots: a
// drift the correction left shows as a slope or a bow of the after-dots.
class TemperaturePlot : public QwtPlot {
    Q_OBJECT
  public:
    explicit TemperaturePlot(QWidget* parent = nullptr);
    // temp_C and the series have one entry per sample (shorter: the common length).
    void setSeries(const std::vector<double>& temp_C, const std::vector<Invariants>& before,
                   const std::vector<Invariants>& after);
    void clearSeries();
    int points() const;  // of the after series

  private:
    void retranslateUi();

    QwtPlotCurve* before_ = nullptr;
    QwtPlotCurve* after_ = nullptr;
};

// Several pipelines' after-curves on one axis (plus the raw data), for the comparison tab.
class OverlayPlot : public QwtPlot {
    Q_OBJECT
  public:
    explicit OverlayPlot(QWidget* parent = nullptr);
    void clearCurves();
    // A dashed or dotted style keeps curves that coincide (same minimum) visible.
    void addCurve(const QString& name, const std::vector<double>& values, const QColor& colour,
                  Qt::PenStyle style = Qt::SolidLine);
};

// Points for a log axis: |v| clamped to a floor, x = sample index.
void logSeries(const std::vector<double>& values, std::vector<double>* x, std::vector<double>* y,
               double* lo, double* hi);

}  // namespace tensorcal::ui
