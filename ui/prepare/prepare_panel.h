// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Calibrate > Prepare data: the session's raw C_T (|B| for one sensor) against time, where a
// drag excludes a time range or sets the time window; the exclusions shaded on the plot and
// listed with their start, end, reason and samples (removable); moving segments excluded on
// request; the last robust fit's outliers marked, to exclude or re-include; and the "skip
// unreadable rows" load option.
#include <QWidget>
#include <cstdint>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;
class QTimer;
class QwtPlot;
class QwtPlotCurve;
class QwtPlotItem;
class QwtPlotPicker;
class QRectF;

namespace tensorcal::ui {

class SessionStore;
class PrepareModel;

class PreparePanel : public QWidget {
    Q_OBJECT
  public:
    PreparePanel(SessionStore* session, PrepareModel* model, QWidget* parent = nullptr);

    enum class DragMode { Exclude = 0, Window = 1 };
    void setDragMode(DragMode mode);
    void refresh();  // redraws from the session now

    QwtPlot* plot() const { return plot_; }
    QTableWidget* table() const { return table_; }
    QCheckBox* excludeMovingBox() const { return moving_; }
    QCheckBox* skipBadRowsBox() const { return skip_rows_; }
    QPushButton* excludeOutliersButton() const { return exclude_outliers_; }
    QPushButton* includeOutliersButton() const { return include_outliers_; }
    QPushButton* removeButton() const { return remove_; }
    QLabel* summaryLabel() const { return summary_; }
    QLabel* outlierLabel() const { return outlier_label_; }
    int outlierMarkers() const;  // points drawn as outliers

  private:
    void retranslateUi();
    void onDragged(const QRectF& rect);
    void rebuildShading();
    void poll();

    SessionStore* session_;
    PrepareModel* model_;
    QwtPlot* plot_ = nullptr;
    QwtPlotCurve* curve_ = nullptr;
    QwtPlotCurve* outliers_ = nullptr;
    QwtPlotPicker* picker_ = nullptr;
    std::vector<QwtPlotItem*> zones_;  // the shading, rebuilt with the exclusions
    QLabel* drag_label_ = nullptr;
    QComboBox* mode_ = nullptr;
    QPushButton* clear_window_ = nullptr;
    QLabel* window_label_ = nullptr;
    QCheckBox* moving_ = nullptr;
    QCheckBox* skip_rows_ = nullptr;
    QLabel* outlier_label_ = nullptr;
    QPushButton* exclude_outliers_ = nullptr;
    QPushButton* include_outliers_ = nullptr;
    QTableWidget* table_ = nullptr;
    QPushButton* remove_ = nullptr;
    QPushButton* remove_all_ = nullptr;
    QLabel* summary_ = nullptr;
    QTimer* timer_ = nullptr;
    std::uint64_t seen_revision_ = ~std::uint64_t(0);
};

}  // namespace tensorcal::ui
