// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/calib_apply_view.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include "calibrate/export_files.h"
#include "calibrate/results_plots.h"
#include "calibrate/results_text.h"
#include "session/session_store.h"
#include "tensorcal/tensor.h"
#include "text/retranslate.h"

namespace tensorcal::ui {

CalibApplyView::CalibApplyView(SessionStore* session, QWidget* parent)
    : QWidget(parent), session_(session) {
    setObjectName("CalibApplyView");
    auto* layout = new QVBoxLayout(this);
    status_ = new QLabel(tr("No calibration applied. Load a calibration file (File > Load "
                            "calibration...) or calibrate first."),
                         this);
    status_->setWordWrap(true);
    layout->addWidget(status_);
    auto* row = new QHBoxLayout;
    auto* show_last = new QLabel(tr("Show the last"), this);
    row->addWidget(show_last);
    window_ = new QSpinBox(this);
    window_->setRange(10, 100000);
    window_->setValue(2000);
    window_->setSuffix(tr(" samples"));
    window_->setToolTip(tr("How many of the most recent samples the live plot shows."));
    row->addWidget(window_);
    live_ = new QLabel(this);
    live_->setObjectName("liveLabel");
    live_->setWordWrap(true);  // unwrapped, its numbers set the window's minimum width
    row->addWidget(live_, 1);
    layout->addLayout(row);
    plot_ = new InvariantPlot(this);
    plot_->setTitle(tr("C_T of the stream: raw and corrected"));
    plot_->setCurveTitles(tr("raw"), tr("corrected"));
    layout->addWidget(plot_, 1);
    // A language change: the fixed words; the numbers line is made again by refresh().
    onLanguageChange(this, [this, show_last] {
        show_last->setText(tr("Show the last"));
        window_->setSuffix(tr(" samples"));
        window_->setToolTip(tr("How many of the most recent samples the live plot shows."));
        plot_->setTitle(tr("C_T of the stream: raw and corrected"));
        plot_->setCurveTitles(tr("raw"), tr("corrected"));
        plot_->replot();
    });
    timer_ = new QTimer(this);
    timer_->setInterval(250);  // 4 Hz is plenty for reading numbers; painting stays cheap
    connect(timer_, &QTimer::timeout, this, [this] {
        if (isVisible() && session_->revision() != seen_revision_) refresh();
    });
    connect(window_, &QSpinBox::valueChanged, this, &CalibApplyView::refresh);
    timer_->start();
}

Status CalibApplyView::loadFile(const QString& path) {
    const CalibrationFileResult r = readCalibrationFile(path.toStdString());
    if (!r.status.ok()) {
        status_->setText(QString("<span style='color:#b3261e'><b>%1</b> %2</span>")
                             .arg(tr("Could not load the calibration:"),
                                  QString::fromStdString(r.status.message).toHtmlEscaped()));
        return r.status;
    }
    useCorrection(r.file.correction, r.file.temperature, QFileInfo(path).fileName());
    from_file_ = true;
    if (!r.file.identifiable)
        status_->setText(status_->text() + "<br><span style='color:#b3261e'>" +
                         tr("This file says its calibration is not identifiable.") + "</span>");
    return Status::success();
}

const TemperatureTerms* CalibApplyView::temperature() const {
    return correction_ ? usableTemperature(temperature_) : nullptr;
}

void CalibApplyView::useCorrection(const ArrayCorrection& correction,
                                   const std::optional<TemperatureTerms>& temperature,
                                   const QString& name) {
    correction_ = correction;
    temperature_ = temperature;
    name_ = name;
    from_file_ = false;
    QString text = tr("Applying <b>%1</b> to the session's samples (live while acquiring).")
                       .arg(name.toHtmlEscaped());
    if (const TemperatureTerms* t = this->temperature())
        text += ' ' + tr("Each sample is corrected at its own temperature (terms about T_ref = "
                         "%1 °C).")
                          .arg(QString::number(t->ref_C, 'f', 2));
    status_->setText(text);
    seen_revision_ = ~std::uint64_t(0);
    refresh();
}

void CalibApplyView::refresh() {
    seen_revision_ = session_->revision();
    const std::size_t n = session_->size(), want = std::size_t(window_->value());
    std::vector<Sample> tail;
    session_->copySamples(n > want ? n - want : 0, want, tail);
    const ArrayGeometry geometry = session_->geometry();
    std::vector<Invariants> raw, corrected;
    const TemperatureTerms* terms = temperature();
    for (const Sample& s : tail) {
        bool complete = geometry.hasTensor();
        for (int k = 0; k < geometry.sensorCount(); ++k) complete = complete && s.measured(k);
        if (!complete) continue;
        raw.push_back(invariants(gradientTensor(geometry, s.b_nT)));
        // Each sample at its own temperature, as tensorcal-cli apply corrects it.
        if (correction_)
            corrected.push_back(
                invariants(gradientTensor(geometry, applyCorrection(*correction_, terms, s))));
    }
    if (raw.empty()) {
        plot_->clearSeries();
        live_->setText(tr("No complete samples yet."));
        return;
    }
    if (!correction_) corrected = raw;
    plot_->setSeries(raw, corrected, InvariantKind::CT);
    plot_->setTitle(tr("C_T of the stream: raw and corrected"));
    last_ct_after_ = corrected.back().CT_nT_m;
    const ResidualStats sr = statsOf(invariantColumn(raw, InvariantKind::CT));
    const ResidualStats sc = statsOf(invariantColumn(corrected, InvariantKind::CT));
    live_->setText(correction_
                       ? tr("Latest C_T: raw %1, corrected %2 nT/m.  RMS over the window: "
                            "raw %3, corrected %4 nT/m.")
                             .arg(QString::number(raw.back().CT_nT_m, 'g', 4),
                                  QString::number(last_ct_after_, 'g', 4),
                                  QString::number(sr.rms, 'g', 4), QString::number(sc.rms, 'g', 4))
                       : tr("Latest C_T (raw): %1 nT/m. No calibration applied.")
                             .arg(QString::number(raw.back().CT_nT_m, 'g', 4)));
}

}  // namespace tensorcal::ui
