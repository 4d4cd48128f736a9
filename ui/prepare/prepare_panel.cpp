// SPDX-License-Identifier: GPL-3.0-or-later
#include "prepare/prepare_panel.h"

#include <qwt_picker_machine.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_symbol.h>
#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPen>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "prepare/prepare_model.h"
#include "session/session_store.h"
#include "sources/log_loader.h"
#include "tensorcal/tensor.h"
#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {

QColor reasonColour(ExclusionReason r) {
    switch (r) {
        case ExclusionReason::Operator:
            return QColor(179, 38, 30, 60);
        case ExclusionReason::Moving:
            return QColor(120, 120, 120, 60);
        case ExclusionReason::Outlier:
            return QColor(230, 140, 0, 90);
    }
    return QColor(179, 38, 30, 60);
}

QString reasonText(ExclusionReason r) {
    switch (r) {
        case ExclusionReason::Operator:
            return PreparePanel::tr("operator");
        case ExclusionReason::Moving:
            return PreparePanel::tr("moving");
        case ExclusionReason::Outlier:
            return PreparePanel::tr("outlier");
    }
    return {};
}

// The plot's one curve: raw C_T where every sensor is measured (a fault of any sensor shows
// in it), else |B| of the first sensor measured; NaN when none.
double valueOf(const Dataset& log, const Sample& s) {
    if (log.geometry.hasTensor() && log.allMeasured(s))
        return invariants(gradientTensor(log.geometry, s.b_nT)).CT_nT_m;
    for (int i = 0; i < kMaxSensors; ++i)
        if (s.measured(i)) return s.b_nT[static_cast<std::size_t>(i)].norm();
    return std::nan("");
}

QString seconds(double t) {
    return QString::number(t, 'f', 3);
}

}  // namespace

PreparePanel::PreparePanel(SessionStore* session, PrepareModel* model, QWidget* parent)
    : QWidget(parent), session_(session), model_(model) {
    setObjectName("PreparePanel");
    auto* layout = new QVBoxLayout(this);

    auto* top = new QHBoxLayout;
    drag_label_ = new QLabel(this);
    top->addWidget(drag_label_);
    mode_ = new QComboBox(this);
    mode_->setObjectName("dragMode");
    mode_->addItem(QString());
    mode_->addItem(QString());
    top->addWidget(mode_);
    window_label_ = new QLabel(this);
    window_label_->setObjectName("windowLabel");
    top->addWidget(window_label_, 1);
    clear_window_ = new QPushButton(this);
    clear_window_->setObjectName("clearWindow");
    top->addWidget(clear_window_);
    layout->addLayout(top);

    plot_ = new QwtPlot(this);
    plot_->setObjectName("preparePlot");
    plot_->setMinimumHeight(160);
    auto* grid = new QwtPlotGrid;
    grid->setPen(QColor(0, 0, 0, 30));
    grid->attach(plot_);
    curve_ = new QwtPlotCurve;
    curve_->setPen(QColor(31, 119, 180), 1.0);
    curve_->setPaintAttribute(QwtPlotCurve::FilterPoints, true);
    curve_->attach(plot_);
    outliers_ = new QwtPlotCurve;
    outliers_->setStyle(QwtPlotCurve::NoCurve);
    outliers_->setSymbol(
        new QwtSymbol(QwtSymbol::XCross, QBrush(), QPen(QColor(214, 39, 40), 1.5), QSize(7, 7)));
    outliers_->setZ(30);
    outliers_->attach(plot_);
    picker_ = new QwtPlotPicker(QwtPlot::xBottom, QwtPlot::yLeft, QwtPicker::RectRubberBand,
                                QwtPicker::AlwaysOff, plot_->canvas());
    picker_->setStateMachine(new QwtPickerDragRectMachine);
    picker_->setRubberBandPen(QColor(179, 38, 30));
    layout->addWidget(plot_, 2);

    auto* options = new QVBoxLayout;  // one above the other: narrow screens keep both whole
    moving_ = new QCheckBox(this);
    moving_->setObjectName("excludeMoving");
    options->addWidget(moving_);
    skip_rows_ = new QCheckBox(this);
    skip_rows_->setObjectName("skipBadRows");
    skip_rows_->setChecked(QSettings().value(LogLoader::kSkipBadRowsKey, false).toBool());
    options->addWidget(skip_rows_);
    layout->addLayout(options);

    auto* out_row = new QHBoxLayout;
    outlier_label_ = new QLabel(this);
    outlier_label_->setObjectName("outlierLabel");
    outlier_label_->setWordWrap(true);
    out_row->addWidget(outlier_label_, 1);
    exclude_outliers_ = new QPushButton(this);
    exclude_outliers_->setObjectName("excludeOutliers");
    include_outliers_ = new QPushButton(this);
    include_outliers_->setObjectName("includeOutliers");
    out_row->addWidget(exclude_outliers_);
    out_row->addWidget(include_outliers_);
    layout->addLayout(out_row);

    table_ = new QTableWidget(0, 4, this);
    table_->setObjectName("exclusionTable");
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->verticalHeader()->setVisible(false);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    layout->addWidget(table_, 1);
    auto* list_row = new QHBoxLayout;
    summary_ = new QLabel(this);
    summary_->setObjectName("prepareSummary");
    summary_->setWordWrap(true);
    list_row->addWidget(summary_, 1);
    remove_ = new QPushButton(this);
    remove_->setObjectName("removeExclusion");
    remove_all_ = new QPushButton(this);
    remove_all_->setObjectName("removeAllExclusions");
    list_row->addWidget(remove_);
    list_row->addWidget(remove_all_);
    layout->addLayout(list_row);

    connect(picker_, qOverload<const QRectF&>(&QwtPlotPicker::selected), this,
            &PreparePanel::onDragged);
    connect(clear_window_, &QPushButton::clicked, this,
            [this] { model_->setWindow(std::nullopt); });
    connect(moving_, &QCheckBox::toggled, this, [this](bool on) {
        if (on != model_->excludeMoving()) model_->setExcludeMoving(on);
    });
    connect(skip_rows_, &QCheckBox::toggled, this,
            [](bool on) { QSettings().setValue(LogLoader::kSkipBadRowsKey, on); });
    connect(exclude_outliers_, &QPushButton::clicked, this, [this] { model_->excludeOutliers(); });
    connect(include_outliers_, &QPushButton::clicked, this, [this] { model_->includeOutliers(); });
    connect(remove_, &QPushButton::clicked, this, [this] {
        std::vector<int> rows;
        for (const QModelIndex& i : table_->selectionModel()->selectedRows())
            rows.push_back(i.row());
        std::sort(rows.rbegin(), rows.rend());  // from the end: indices stay valid
        for (int r : rows) model_->removeExclusion(static_cast<std::size_t>(r));
    });
    connect(remove_all_, &QPushButton::clicked, this, [this] { model_->clearExclusions(); });
    connect(model_, &PrepareModel::changed, this, &PreparePanel::refresh);
    timer_ = new QTimer(this);
    timer_->setInterval(500);  // follows a live session while visible
    connect(timer_, &QTimer::timeout, this, &PreparePanel::poll);
    timer_->start();
    onLanguageChange(this, [this] { retranslateUi(); });
}

// The fixed words, then everything made from the data again (refresh()).
void PreparePanel::retranslateUi() {
    drag_label_->setText(tr("Drag on the plot to"));
    mode_->setItemText(0, tr("exclude a time range"));
    mode_->setItemText(1, tr("set the time window"));
    clear_window_->setText(tr("Use all times"));
    clear_window_->setToolTip(tr("Remove the time window: every time is used again."));
    plot_->setAxisTitle(QwtPlot::xBottom, tr("time (s)"));
    outliers_->setTitle(tr("outliers"));
    moving_->setText(tr("Exclude moving segments"));
    moving_->setToolTip(
        tr("Leave out the samples taken while the array was turning (found with "
           "a stillness threshold from the noise), refreshed before each "
           "calibration."));
    skip_rows_->setText(tr("Skip unreadable rows when opening a log"));
    skip_rows_->setToolTip(
        tr("A malformed row is skipped and counted (its file and line are "
           "named) instead of refusing the log."));
    exclude_outliers_->setText(tr("Exclude outliers"));
    exclude_outliers_->setToolTip(
        tr("Exclude the samples the last robust fit flagged, then "
           "calibrate again."));
    include_outliers_->setText(tr("Re-include outliers"));
    table_->setHorizontalHeaderLabels({tr("From (s)"), tr("To (s)"), tr("Why"), tr("Samples")});
    remove_->setText(tr("Remove selected"));
    remove_all_->setText(tr("Remove all"));
    refresh();  // the axis, the window, the counts and the reasons
}

void PreparePanel::setDragMode(DragMode mode) {
    mode_->setCurrentIndex(static_cast<int>(mode));
}

void PreparePanel::onDragged(const QRectF& rect) {
    const TimeRange r{std::min(rect.left(), rect.right()), std::max(rect.left(), rect.right())};
    if (!(r.t1_s > r.t0_s)) return;  // a click, not a drag
    if (mode_->currentIndex() == static_cast<int>(DragMode::Window))
        model_->setWindow(r);
    else
        model_->addExclusion(r, ExclusionReason::Operator);
}

void PreparePanel::poll() {
    if (isVisible() && session_->revision() != seen_revision_) refresh();
}

int PreparePanel::outlierMarkers() const {
    return static_cast<int>(outliers_->dataSize());
}

void PreparePanel::refresh() {
    seen_revision_ = session_->revision();
    const Dataset log = session_->snapshot();
    QVector<QPointF> points;
    points.reserve(static_cast<int>(log.samples.size()));
    for (const Sample& s : log.samples)
        if (const double v = valueOf(log, s); std::isfinite(v)) points.append(QPointF(s.t_s, v));
    curve_->setSamples(points);
    // Outliers at their samples' |B|: the times are those of samples of this data set.
    QVector<QPointF> marks;
    const std::vector<double>& times = model_->outlierTimes();
    std::size_t k = 0;
    for (double t : times) {
        while (k < log.samples.size() && log.samples[k].t_s < t) ++k;
        if (k < log.samples.size() && log.samples[k].t_s == t)
            marks.append(QPointF(t, valueOf(log, log.samples[k])));
    }
    outliers_->setSamples(marks);
    const bool tensor = log.geometry.hasTensor();
    plot_->setAxisTitle(QwtPlot::yLeft, tensor ? tr("C_T raw (nT/m)") : tr("|B| raw (nT)"));
    curve_->setTitle(tensor ? tr("C_T") : tr("|B|"));

    const PreparedLog p = prepareLog(log, model_->preparation());
    const auto& window = model_->preparation().window;
    window_label_->setText(
        window ? tr("Time window %1 s to %2 s").arg(seconds(window->t0_s), seconds(window->t1_s))
               : tr("All times"));
    clear_window_->setEnabled(window.has_value());
    moving_->blockSignals(true);
    moving_->setChecked(model_->excludeMoving());
    moving_->blockSignals(false);
    const int flagged = static_cast<int>(times.size()), excluded = model_->outlierExclusions();
    outlier_label_->setText(
        flagged == 0 && excluded == 0
            ? tr("No outliers flagged (a robust fit marks them here).")
            : tr("%n outlier(s) flagged by the last fit (red crosses); outliers excluded: %1.",
                 nullptr, flagged)
                  .arg(excluded));
    exclude_outliers_->setEnabled(flagged > 0);
    include_outliers_->setEnabled(excluded > 0);
    summary_->setText(tr("The calibration uses %1 of %n sample(s).", nullptr,
                         static_cast<int>(p.summary.samples_total))
                          .arg(p.summary.samples_kept));
    table_->setRowCount(static_cast<int>(p.summary.exclusions.size()));
    for (int i = 0; i < table_->rowCount(); ++i) {
        const ExcludedRange& e = p.summary.exclusions[static_cast<std::size_t>(i)];
        table_->setItem(i, 0, new QTableWidgetItem(seconds(e.range.t0_s)));
        table_->setItem(i, 1, new QTableWidgetItem(seconds(e.range.t1_s)));
        table_->setItem(i, 2, new QTableWidgetItem(reasonText(e.reason)));
        table_->setItem(i, 3, new QTableWidgetItem(QString::number(e.samples)));
    }
    remove_->setEnabled(table_->rowCount() > 0);
    remove_all_->setEnabled(table_->rowCount() > 0);
    rebuildShading();
    plot_->replot();
}

void PreparePanel::rebuildShading() {
    for (QwtPlotItem* z : zones_) {
        z->detach();
        delete z;
    }
    zones_.clear();
    auto zone = [this](double t0, double t1, const QColor& colour) {
        auto* z = new QwtPlotZoneItem;
        z->setOrientation(Qt::Vertical);
        // A point exclusion (an outlier) gets a visible width: 0.2 % of the time axis.
        const double span = curve_->dataSize() > 0 ? curve_->boundingRect().width() : 1.0;
        const double min_w = 0.002 * (span > 0 ? span : 1.0);
        if (t1 - t0 < min_w) {
            t0 -= min_w / 2;
            t1 += min_w / 2;
        }
        z->setInterval(t0, t1);
        z->setBrush(colour);
        z->setPen(QPen(Qt::NoPen));
        z->attach(plot_);
        zones_.push_back(z);
    };
    const DataPreparation& prep = model_->preparation();
    if (prep.window && curve_->dataSize() > 0) {  // outside the window: grey
        const QRectF all = curve_->boundingRect();
        const QColor out(0, 0, 0, 40);
        if (all.left() < prep.window->t0_s) zone(all.left(), prep.window->t0_s, out);
        if (all.right() > prep.window->t1_s) zone(prep.window->t1_s, all.right(), out);
    }
    for (const Exclusion& e : prep.exclusions)
        zone(e.range.t0_s, e.range.t1_s, reasonColour(e.reason));
}

}  // namespace tensorcal::ui
