// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/live_plot.h"

#include <qwt_interval.h>
#include <qwt_legend.h>
#include <qwt_picker_machine.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_picker.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPen>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "session/ring_buffer.h"
#include "text/retranslate.h"
#include "widgets/exclusion_shading.h"
#include "widgets/live_plot_series.h"

namespace tensorcal::ui {
namespace {

constexpr int kFrameMs = 33;  // <= 30 Hz, never one replot per sample

// Cursor read-out: time and value under the mouse, in the plot's unit.
class ReadoutPicker : public QwtPlotPicker {
  public:
    ReadoutPicker(QWidget* canvas, QString unit)
        : QwtPlotPicker(QwtPlot::xBottom, QwtPlot::yLeft, QwtPicker::RectRubberBand,
                        QwtPicker::AlwaysOn, canvas),
          unit_(std::move(unit)) {
        setStateMachine(new QwtPickerDragRectMachine());
        setRubberBandPen(QPen(QColor(40, 90, 160), 1, Qt::DashLine));
        setTrackerPen(QPen(QColor(20, 20, 20)));
    }

  protected:
    QwtText trackerTextF(const QPointF& p) const override {
        QwtText text(QStringLiteral("t = %1 s   %2 %3")
                         .arg(p.x(), 0, 'f', 2)
                         .arg(p.y(), 0, 'f', std::abs(p.y()) >= 1000 ? 1 : 3)
                         .arg(unit_));
        text.setBackgroundBrush(QColor(255, 255, 255, 220));
        return text;
    }

  private:
    QString unit_;
};

const QColor kAxisColors[3] = {QColor(214, 39, 40), QColor(44, 160, 44), QColor(31, 119, 180)};
const QColor kSensorColors[4] = {QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44),
                                 QColor(148, 103, 189)};
}  // namespace

LivePlot::LivePlot(LiveRing* ring, QWidget* parent) : QWidget(parent), ring_(ring) {
    setObjectName("LivePlot");
    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(0, 0, 0, 0);
    window_box_ = new QComboBox(this);
    window_box_->setObjectName("plotWindow");
    for (double seconds : {10.0, 30.0, 60.0, 300.0, 0.0}) window_box_->addItem(QString(), seconds);
    window_box_->setCurrentIndex(1);
    sensor_box_ = new QComboBox(this);
    sensor_box_->setObjectName("plotSensor");
    for (int i = 1; i <= 4; ++i) sensor_box_->addItem(QString(), i - 1);
    right_box_ = new QComboBox(this);
    right_box_->setObjectName("plotRight");
    for (int k = 0; k < 3; ++k) right_box_->addItem(QString(), k);
    values_box_ = new QComboBox(this);
    values_box_->setObjectName("plotValues");
    values_box_->addItem(QString(), false);
    values_box_->addItem(QString(), true);
    values_box_->setEnabled(false);
    pause_ = new QToolButton(this);
    pause_->setObjectName("plotPause");
    pause_->setCheckable(true);
    auto* scale = scale_ = new QToolButton(this);
    frame_label_ = new QLabel(this);
    frame_label_->setObjectName("plotFrameTime");
    frame_label_->setStyleSheet("color: #666;");
    window_label_ = new QLabel(this);
    bar->addWidget(window_label_);
    bar->addWidget(window_box_);
    bar->addWidget(sensor_box_);
    bar->addWidget(right_box_);
    bar->addWidget(values_box_);
    bar->addWidget(pause_);
    bar->addWidget(scale);
    bar->addStretch(1);
    bar->addWidget(frame_label_);

    auto* split = new QSplitter(Qt::Vertical, this);
    plots_[0] = makePlot(QStringLiteral("B (nT)"), false);
    plots_[1] = makePlot(QStringLiteral("|B| (nT)"), false);
    plots_[2] = makePlot(QStringLiteral("C_T (nT/m)"), true);
    for (QwtPlot* p : plots_) split->addWidget(p);
    for (int a = 0; a < 3; ++a)
        addCurve(0, channel::component(0, a), QStringLiteral("B%1").arg(QChar('x' + a)),
                 kAxisColors[a], QwtPlot::yLeft);
    for (int s = 0; s < 4; ++s)
        addCurve(1, channel::total(s), QStringLiteral("|B%1|").arg(s + 1), kSensorColors[s],
                 QwtPlot::yLeft);
    addCurve(2, channel::kCT, QStringLiteral("C_T"), QColor(20, 20, 20), QwtPlot::yLeft);
    addCurve(2, channel::kI1, QStringLiteral("I1"), QColor(200, 80, 30), QwtPlot::yRight);
    curves_.back().curve->setVisible(false);
    curves_.back().curve->setItemAttribute(QwtPlotItem::Legend, false);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(bar);
    layout->addWidget(split, 1);

    connect(window_box_, &QComboBox::currentIndexChanged, this,
            [this] { setWindowSeconds(window_box_->currentData().toDouble()); });
    connect(sensor_box_, &QComboBox::currentIndexChanged, this,
            [this] { setSensor(sensor_box_->currentData().toInt()); });
    connect(right_box_, &QComboBox::currentIndexChanged, this,
            [this] { setRightInvariant(right_box_->currentData().toInt()); });
    connect(values_box_, &QComboBox::currentIndexChanged, this,
            [this] { setShowCorrected(values_box_->currentData().toBool()); });
    connect(pause_, &QToolButton::toggled, this, [this](bool on) { setPaused(on); });
    connect(scale, &QToolButton::clicked, this, &LivePlot::autoscale);

    setSensor(0);
    onLanguageChange(this, [this] { retranslateUi(); });
    timer_ = new QTimer(this);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, [this] { refreshNow(false); });
    timer_->start(kFrameMs);
    label_clock_.start();
}

void LivePlot::retranslateUi() {
    const QString windows[] = {tr("10 s"), tr("30 s"), tr("1 min"), tr("5 min"), tr("All")};
    for (int k = 0; k < window_box_->count(); ++k) window_box_->setItemText(k, windows[k]);
    for (int k = 0; k < sensor_box_->count(); ++k)
        sensor_box_->setItemText(k, tr("Sensor %1").arg(k + 1));
    right_box_->setItemText(0, tr("C_T only"));
    right_box_->setItemText(1, tr("C_T and I1"));
    right_box_->setItemText(2, tr("C_T and I2"));
    values_box_->setItemText(0, tr("Raw"));
    values_box_->setItemText(1, tr("Corrected"));
    values_box_->setToolTip(
        tr("Raw readings, or readings corrected with the latest calibration: all three plots "
           "show the same."));
    pause_->setText(tr("Pause"));
    pause_->setToolTip(
        tr("Freeze the view (acquisition continues). Zooming or panning pauses "
           "too; press again to follow the live data."));
    scale_->setText(tr("Autoscale"));
    scale_->setToolTip(tr("Fit the vertical axes to the visible data again."));
    window_label_->setText(tr("Window:"));
    sensor_box_->setToolTip(tr("Whose components the top plot shows."));
    plots_[2]->setAxisTitle(QwtPlot::xBottom, tr("time (s)"));
    plots_[2]->setAxisTitle(QwtPlot::yRight, curves_.back().channel == channel::kI2
                                                 ? tr("I2 ((nT/m)\u00b3)")
                                                 : tr("I1 ((nT/m)\u00b2)"));
    updateValueTitles();  // and replots
}

LivePlot::~LivePlot() = default;

QString LivePlot::valuesWord() const {
    return corrected_ ? tr("corrected") : tr("raw");
}

void LivePlot::setCorrectionAvailable(bool available) {
    values_box_->setEnabled(available);
    if (!available) setShowCorrected(false);
}

void LivePlot::setShowCorrected(bool corrected) {
    corrected = corrected && values_box_->isEnabled();
    {
        const QSignalBlocker block(values_box_);
        values_box_->setCurrentIndex(corrected ? 1 : 0);
    }
    if (corrected == corrected_) return;
    corrected_ = corrected;
    updateValueTitles();
    emit showCorrectedChanged(corrected_);
}

// Every plot says which values it shows: a corrected C_T of ~1 nT/m under the raw one's
// name reads as a sensor fault.
void LivePlot::updateValueTitles() {
    const QString word = valuesWord();
    plots_[0]->setAxisTitle(QwtPlot::yLeft, tr("B (nT), %1").arg(word));
    plots_[1]->setAxisTitle(QwtPlot::yLeft, tr("|B| (nT), %1").arg(word));
    plots_[2]->setAxisTitle(QwtPlot::yLeft, tr("C_T (nT/m), %1").arg(word));
    for (const Curve& c : curves_)
        if (c.channel == channel::kCT) c.curve->setTitle(tr("C_T %1").arg(word));
    for (QwtPlot* p : plots_) p->replot();
}

QwtPlot* LivePlot::makePlot(const QString& y_title, bool x_title) {
    auto* plot = new QwtPlot(this);
    plot->setCanvasBackground(Qt::white);
    plot->setMinimumHeight(120);
    if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas())) {
        canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
        canvas->setPaintAttribute(QwtPlotCanvas::BackingStore, false);
    }
    plot->setAxisTitle(QwtPlot::yLeft, y_title);
    if (x_title) plot->setAxisTitle(QwtPlot::xBottom, QStringLiteral("time (s)"));
    plot->setAxisAutoScale(QwtPlot::yLeft, true);
    plot->setAxisAutoScale(QwtPlot::yRight, true);
    plot->setAxisMaxMinor(QwtPlot::xBottom, 5);
    // The same label width on every plot, so the three time axes line up.
    plot->axisScaleDraw(QwtPlot::yLeft)
        ->setMinimumExtent(plot->fontMetrics().horizontalAdvance("-60,000.0") + 8);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(225, 225, 225), 0.0, Qt::SolidLine);
    grid->attach(plot);
    auto* legend = new QwtPlotLegendItem;
    legend->setAlignmentInCanvas(Qt::AlignTop | Qt::AlignRight);
    legend->setMaxColumns(4);
    legend->setBackgroundBrush(QColor(255, 255, 255, 200));
    legend->setBorderPen(QPen(QColor(200, 200, 200)));
    legend->setBorderRadius(3);
    legend->attach(plot);

    const int index =
        static_cast<int>(std::find(plots_.begin(), plots_.end(), nullptr) - plots_.begin());
    auto* picker = new ReadoutPicker(plot->canvas(), y_title.section('(', 1).chopped(1));
    connect(picker, qOverload<const QRectF&>(&QwtPlotPicker::selected), this,
            [this, plot](const QRectF& r) {
                if (r.width() <= 0.0 || r.height() <= 0.0) return;
                setPaused(true);
                plot->setAxisScale(QwtPlot::xBottom, r.left(), r.right());
                plot->setAxisScale(QwtPlot::yLeft, r.top(), r.bottom());
                dirty_ = true;
                refreshNow(true);
            });
    auto* panner = new QwtPlotPanner(plot->canvas());
    panner->setMouseButton(Qt::MiddleButton);
    auto* magnifier = new QwtPlotMagnifier(plot->canvas());
    magnifier->setAxisEnabled(QwtPlot::yLeft, false);
    magnifier->setAxisEnabled(QwtPlot::yRight, false);
    magnifier->setMouseButton(Qt::NoButton);  // wheel only
    connect(plot->axisWidget(QwtPlot::xBottom), &QwtScaleWidget::scaleDivChanged, this,
            [this, index] { userChangedScale(index); });
    return plot;
}

void LivePlot::addCurve(int plot, int ch, const QString& title, const QColor& color, int y_axis) {
    Curve c;
    c.curve = new QwtPlotCurve(title);
    c.series = new LivePlotSeries;
    c.curve->setData(c.series);   // the curve owns the series
    c.curve->setPen(color, 1.0);  // integer width: the raster engine's fast path
    c.curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
    c.curve->setPaintAttribute(QwtPlotCurve::FilterPoints, true);
    c.curve->setYAxis(y_axis);
    c.curve->attach(plots_[static_cast<std::size_t>(plot)]);
    c.channel = ch;
    c.plot = plot;
    curves_.push_back(c);
}

void LivePlot::setWindowSeconds(double seconds) {
    window_s_ = seconds;
    setPaused(false);
    dirty_ = true;
    refreshNow(true);
}

void LivePlot::setPaused(bool paused) {
    following_ = !paused;
    if (pause_->isChecked() != paused) {
        const QSignalBlocker block(pause_);
        pause_->setChecked(paused);
    }
    if (!paused) autoscale();
}

void LivePlot::setSensor(int sensor) {
    sensor = std::clamp(sensor, 0, 3);
    for (int a = 0; a < 3; ++a) {
        curves_[static_cast<std::size_t>(a)].channel = channel::component(sensor, a);
        curves_[static_cast<std::size_t>(a)].curve->setTitle(
            QStringLiteral("B%1%2").arg(sensor + 1).arg(QChar('x' + a)));
    }
    if (sensor_box_->currentData().toInt() != sensor) sensor_box_->setCurrentIndex(sensor);
    dirty_ = true;
    refreshNow(true);
}

void LivePlot::setRightInvariant(int which) {
    Curve& c = curves_.back();
    c.curve->setVisible(which != 0);
    c.curve->setItemAttribute(QwtPlotItem::Legend, which != 0);
    c.channel = which == 2 ? channel::kI2 : channel::kI1;
    c.curve->setTitle(which == 2 ? QStringLiteral("I2") : QStringLiteral("I1"));
    plots_[2]->enableAxis(QwtPlot::yRight, which != 0);
    plots_[2]->setAxisTitle(QwtPlot::yRight,
                            which == 2 ? tr("I2 ((nT/m)\u00b3)") : tr("I1 ((nT/m)\u00b2)"));
    dirty_ = true;
    refreshNow(true);
}

void LivePlot::setPreparation(const DataPreparation& prep) {
    // An outlier is one sample: at least 1/500 of the visible time, as on the Prepare plot.
    const QwtInterval x = plots_[2]->axisInterval(QwtPlot::xBottom);
    const double min_width_s = 0.002 * std::max(x.width(), 1e-3);
    for (std::size_t k = 0; k < plots_.size(); ++k) {
        if (!shading_[k]) shading_[k] = std::make_unique<ExclusionShading>(plots_[k]);
        shading_[k]->set(prep, min_width_s);
        plots_[k]->replot();
    }
}

const ExclusionShading* LivePlot::shading(int plot) const {
    return shading_[static_cast<std::size_t>(plot)].get();
}

// No tensor: no C_T plot, and no choice of what it shows beside C_T.
void LivePlot::setTensorAvailable(bool available) {
    plots_[2]->setVisible(available);
    right_box_->setVisible(available);
}

// The sensors the data have: the |B| plot draws and lists only those, and the component
// plot offers only those (a one-sensor log has no |B2|..|B4|).
void LivePlot::setSensorCount(int sensors) {
    sensors_ = std::clamp(sensors, 1, 4);
    for (Curve& c : curves_) {
        if (c.plot != 1) continue;
        const bool present = c.channel - channel::total(0) < sensors_;
        c.curve->setVisible(present);
        c.curve->setItemAttribute(QwtPlotItem::Legend, present);
    }
    if (auto* model = qobject_cast<QStandardItemModel*>(sensor_box_->model()))
        for (int k = 0; k < model->rowCount(); ++k)
            if (QStandardItem* item = model->item(k)) item->setEnabled(k < sensors_);
    if (sensor_box_->currentData().toInt() >= sensors_) setSensor(0);
    dirty_ = true;
    refreshNow(true);
}

void LivePlot::autoscale() {
    for (QwtPlot* p : plots_) {
        p->setAxisAutoScale(QwtPlot::yLeft, true);
        p->setAxisAutoScale(QwtPlot::yRight, true);
    }
    dirty_ = true;
}

void LivePlot::userChangedScale(int index) {
    if (setting_scale_) return;
    // Pan or wheel zoom by the user: pause, and keep the three time axes together.
    following_ = false;
    if (!pause_->isChecked()) {
        const QSignalBlocker block(pause_);
        pause_->setChecked(true);
    }
    const QwtInterval x = plots_[static_cast<std::size_t>(index)]->axisInterval(QwtPlot::xBottom);
    setting_scale_ = true;
    for (QwtPlot* p : plots_)
        if (p != plots_[static_cast<std::size_t>(index)])
            p->setAxisScale(QwtPlot::xBottom, x.minValue(), x.maxValue());
    setting_scale_ = false;
    dirty_ = true;
}

int LivePlot::curvePoints(int plot, int curve) const {
    int k = 0;
    for (const Curve& c : curves_)
        if (c.plot == plot && k++ == curve) return static_cast<int>(c.series->size());
    return -1;
}

void LivePlot::refreshNow(bool force) {
    const std::uint64_t revision = ring_->revision();
    const bool changed = revision != last_revision_;
    if (!force && !dirty_ && !(changed && following_)) return;
    QElapsedTimer frame;
    frame.start();
    last_revision_ = revision;
    dirty_ = false;
    double first = 0.0, last = 0.0;
    const bool any = ring_->timeRange(&first, &last);
    double x0 = 0.0, x1 = window_s_ > 0.0 ? window_s_ : 10.0;
    if (following_) {
        if (any && window_s_ <= 0.0) {
            x0 = first;
            x1 = std::max(last, first + 1.0);
        } else if (any) {
            x1 = std::max(last, first + window_s_);
            x0 = x1 - window_s_;
        }
    } else {
        const QwtInterval x = plots_[2]->axisInterval(QwtPlot::xBottom);
        x0 = x.minValue();
        x1 = x.maxValue();
    }
    const int pixels = std::max(100, plots_[0]->canvas()->width());
    for (Curve& c : curves_) {
        if (!c.curve->isVisible()) {
            c.series->points().clear();
        } else {
            ring_->visible(c.channel, x0, x1, pixels, c.series->points());
        }
        c.series->updateBounds();
        c.curve->itemChanged();
    }
    setting_scale_ = true;
    for (QwtPlot* p : plots_) {
        if (following_) p->setAxisScale(QwtPlot::xBottom, x0, x1);
        p->replot();
    }
    setting_scale_ = false;
    last_frame_ms_ = static_cast<double>(frame.nsecsElapsed()) / 1e6;
    max_frame_ms_ = std::max(max_frame_ms_, last_frame_ms_);
    ++frames_;
    if (label_clock_.elapsed() > 1000) {
        label_clock_.restart();
        frame_label_->setText(tr("%1 ms/frame").arg(last_frame_ms_, 0, 'f', 1));
    }
}

}  // namespace tensorcal::ui
