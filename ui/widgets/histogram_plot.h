// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Histogram of before/after values with log-spaced bins on a log x axis: before (~1e3) and
// after (~1e-6) sit decades apart, and linear bins would put each in one bar.
#include <qwt_plot.h>
#include <QString>
#include <vector>

class QwtPlotHistogram;

namespace tensorcal::ui {

struct LogHistogram {
    std::vector<double> edges;  // bins + 1 ascending edges (> 0)
    std::vector<int> before, after;
};

// Bins covering both series' positive values (zeros and non-finite go to the first bin).
LogHistogram logHistogram(const std::vector<double>& before, const std::vector<double>& after,
                          int bins);

class HistogramPlot : public QwtPlot {
    Q_OBJECT
  public:
    explicit HistogramPlot(QWidget* parent = nullptr);
    void setValues(const std::vector<double>& before, const std::vector<double>& after,
                   const QString& quantity);

  private:
    QwtPlotHistogram* before_ = nullptr;
    QwtPlotHistogram* after_ = nullptr;
    QString quantity_ = QStringLiteral("C_T (nT/m)");
};

}  // namespace tensorcal::ui
