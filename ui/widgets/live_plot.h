// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Live Qwt plots of the acquisition: components of one sensor, total field per sensor, and
// C_T (with I1 or I2 on the right axis) against time. A QTimer replots at <= 30 Hz when the
// ring has changed; curves copy only the visible range, decimated to the canvas width.
// Drag a rectangle to zoom, middle-drag to pan, wheel to zoom time; any of these pauses.
#include <QElapsedTimer>
#include <QWidget>
#include <array>
#include <memory>
#include <vector>

#include "tensorcal/data_preparation.h"

class QComboBox;
class QLabel;
class QTimer;
class QToolButton;
class QwtPlot;
class QwtPlotCurve;

namespace tensorcal::ui {

class LiveRing;
class LivePlotSeries;
class ExclusionShading;

class LivePlot : public QWidget {
    Q_OBJECT
  public:
    explicit LivePlot(LiveRing* ring, QWidget* parent = nullptr);
    ~LivePlot() override;

    void setWindowSeconds(double seconds);  // 0 = everything in the ring
    void setPaused(bool paused);
    bool paused() const { return !following_; }
    void setSensor(int sensor);         // whose components the first plot shows
    void setRightInvariant(int which);  // 0 none, 1 I1, 2 I2
    void autoscale();
    void setTensorAvailable(bool available);  // false: single sensor, no C_T plot
    void setSensorCount(int sensors);         // the |B| curves and sensor choices shown
    int sensorCount() const { return sensors_; }
    // Prepare data's window and exclusions, shaded on the three plots.
    void setPreparation(const DataPreparation& prep);
    const ExclusionShading* shading(int plot) const;  // null before setPreparation()
    // Raw or corrected values, one choice for all three plots, said on each plot's axis.
    // Corrected can be chosen once a calibration exists; without one the plots show raw.
    void setCorrectionAvailable(bool available);
    void setShowCorrected(bool corrected);
    bool showsCorrected() const { return corrected_; }
    QString valuesWord() const;  // "raw" or "corrected", as the axes say it

    // Redraws now if the ring changed (or `force`); what the timer calls.
    void refreshNow(bool force = false);
    quint64 frames() const { return frames_; }
    double lastFrameMs() const { return last_frame_ms_; }
    double maxFrameMs() const { return max_frame_ms_; }
    QwtPlot* plot(int index) const { return plots_[static_cast<std::size_t>(index)]; }
    int curvePoints(int plot, int curve) const;  // points copied at the last frame

  signals:
    void showCorrectedChanged(bool corrected);

  private:
    void retranslateUi();
    void updateValueTitles();
    struct Curve {
        QwtPlotCurve* curve = nullptr;
        LivePlotSeries* series = nullptr;
        int channel = 0;
        int plot = 0;
    };
    QwtPlot* makePlot(const QString& y_title, bool x_title);
    void addCurve(int plot, int channel, const QString& title, const QColor& color, int y_axis);
    void userChangedScale(int plot);

    LiveRing* ring_;
    std::array<QwtPlot*, 3> plots_{};
    std::array<std::unique_ptr<ExclusionShading>, 3> shading_;
    std::vector<Curve> curves_;
    QTimer* timer_ = nullptr;
    QComboBox* window_box_ = nullptr;
    QComboBox* sensor_box_ = nullptr;
    QComboBox* right_box_ = nullptr;
    QComboBox* values_box_ = nullptr;
    bool corrected_ = false;
    int sensors_ = 4;
    QToolButton* pause_ = nullptr;
    QToolButton* scale_ = nullptr;
    QLabel* window_label_ = nullptr;
    QLabel* frame_label_ = nullptr;
    double window_s_ = 30.0;
    bool following_ = true;
    bool setting_scale_ = false;
    bool dirty_ = true;
    std::uint64_t last_revision_ = ~std::uint64_t(0);
    quint64 frames_ = 0;
    double last_frame_ms_ = 0.0, max_frame_ms_ = 0.0;
    QElapsedTimer label_clock_;
};

}  // namespace tensorcal::ui
