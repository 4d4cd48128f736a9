// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Pipelines side by side on the same data: the paper's DA-LM (per-sample C_T, and I1), DA-LM on
// our C_T entries residual, and the default, run one after another on a worker; a table of
// what each reached (C_T, time, largest sds) and their C_T curves overlaid.
//
// With the site terms of Calibrate (site gradient, temperature, attitudes) every case that can
// carry them runs with them; the invariant-objective cases cannot (a constant gradient has a
// constant C_T), so they run without, and one more case is the default without them. The
// table's "Site terms" column says what each row ran with.
#include <QWidget>
#include <functional>
#include <memory>
#include <vector>

#include "tensorcal/calibration.h"
#include "tensorcal/site_gradient.h"

class QLabel;
class QPushButton;
class QSplitter;
class QTableWidget;

namespace tensorcal::ui {

class CalibRunner;
class OverlayPlot;

// Names and notes are functions: the table is worded again on a language change.
struct CompareCase {
    std::function<QString()> name;  // what the case does, in the operator's words
    CalibrationOptions options;
    SiteFitOptions site;                 // the site terms this case runs with (none: calibrate())
    std::function<QString()> site_note;  // why a case runs without Calibrate's site terms
};

// The four cases, with the Dragonfly and LM settings taken from `base`; with site terms in
// `site`, the default carries them and a fifth case is the default without them.
std::vector<CompareCase> defaultCompareCases(const CalibrationOptions& base,
                                             const SiteFitOptions& site = {});

// What a comparison runs on: the samples with the attitudes and temperatures the site terms
// need, those terms, or why they cannot be had (shown instead of running).
struct CompareInput {
    SiteData data;
    SiteFitOptions site;
    QString error;
};

class CompareView : public QWidget {
    Q_OBJECT
  public:
    explicit CompareView(QWidget* parent = nullptr);

    // Where the data and base options come from when Run is pressed.
    void setSources(std::function<CalibrationData()> data,
                    std::function<CalibrationOptions()> options);
    void setSources(std::function<CompareInput()> input,
                    std::function<CalibrationOptions()> options);
    bool start();  // false when there are no data or a run is in progress
    void cancel();
    bool running() const;
    const std::vector<std::shared_ptr<const CalibrationResult>>& results() const {
        return results_;
    }
    QTableWidget* table() const { return table_; }
    OverlayPlot* plot() const { return plot_; }

  signals:
    void allFinished();

  private:
    void retranslateUi();
    void redraw();  // the table and the curves again, from the results so far
    void runNext();
    void onFinished(std::shared_ptr<const CalibrationResult> result);
    void addRow(const CompareCase& c, const CalibrationResult& r);
    // Each column but the case as wide as its longest line, or, when that leaves the case
    // too little, as its longest word (wrapped).
    void fitColumns();
    void resizeEvent(QResizeEvent* event) override;
    void fitSplit();  // the table as tall as its rows, up to half the page
    void showEvent(QShowEvent* event) override;

    std::function<CompareInput()> input_source_;
    std::function<CalibrationOptions()> options_source_;
    SiteData data_;
    SiteFitOptions site_;
    std::vector<CompareCase> cases_;
    std::vector<std::shared_ptr<const CalibrationResult>> results_;
    std::vector<std::size_t> result_cases_;  // the case of each result
    std::function<QString()> status_text_;
    std::size_t next_ = 0;
    bool cancelled_ = false;
    CalibRunner* runner_ = nullptr;
    QPushButton* run_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QLabel* status_ = nullptr;
    QTableWidget* table_ = nullptr;
    QSplitter* split_ = nullptr;
    OverlayPlot* plot_ = nullptr;
};

}  // namespace tensorcal::ui
