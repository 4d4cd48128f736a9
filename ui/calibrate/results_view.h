// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The results of one calibration: verdict banner, invariants before/after per sample with
// their histogram, the numbers beside them, warnings and the solver summary.
#include <QWidget>
#include <memory>

#include "calibrate/results_plots.h"
#include "tensorcal/calibration.h"

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QTabWidget;

namespace tensorcal::ui {

class HistogramPlot;

class ResultsView : public QWidget {
    Q_OBJECT
  public:
    explicit ResultsView(QWidget* parent = nullptr);
    void setResult(std::shared_ptr<const CalibrationResult> result);
    // What the result's log has: the advice for a fit above its noise floor names the fix
    // these allow (the site gradient, the temperature term).
    void setLogTerms(bool attitudes, bool temperatures);
    QString bannerText() const;

    InvariantPlot* invariantPlot() const { return invariant_plot_; }
    HistogramPlot* histogramPlot() const { return histogram_; }
    // C_T against temperature (its tab is enabled when the result has temperatures).
    TemperaturePlot* temperaturePlot() const { return temperature_; }
    QTabWidget* lowerTabs() const { return lower_; }
    QLabel* banner() const { return banner_; }
    QPlainTextEdit* summary() const { return summary_; }
    QLabel* statsLabel() const { return stats_; }
    void setInvariant(InvariantKind kind);

  private:
    void refresh();
    void retranslateUi();

    std::shared_ptr<const CalibrationResult> result_;
    bool log_attitudes_ = false, log_temperatures_ = false;
    QLabel* banner_ = nullptr;
    QComboBox* kind_ = nullptr;
    QLabel* kind_label_ = nullptr;
    QLabel* summary_title_ = nullptr;
    InvariantPlot* invariant_plot_ = nullptr;
    HistogramPlot* histogram_ = nullptr;
    TemperaturePlot* temperature_ = nullptr;
    QTabWidget* lower_ = nullptr;
    QLabel* stats_ = nullptr;
    QLabel* warnings_ = nullptr;
    QPlainTextEdit* summary_ = nullptr;
};

}  // namespace tensorcal::ui
