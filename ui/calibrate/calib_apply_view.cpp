// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/calib_apply_view.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include "calibrate/results_plots.h"
#include "calibrate/results_text.h"
#include "session/session_store.h"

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
    row->addWidget(new QLabel(tr("Show the last"), this));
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
    useCorrection(r.file.correction, QFileInfo(path).fileName());
    from_file_ = true;
    if (!r.file.identifiable)
        status_->setText(status_->text() + "<br><span style='color:#b3261e'>" +
                         tr("This file says its calibration is not identifiable.") + "</span>");
    return Status::success();
}

void CalibApplyView::useCorrection(const ArrayCorrection& correction, const QString& name) {
    correction_ = correction;
    name_ = name;
    from_file_ = false;
    status_->setText(tr("Applying <b>%1</b> to the session's samples (live while acquiring).")
                         .arg(name.toHtmlEscaped()));
    seen_revision_ = ~std::uint64_t(0);
    refresh();
}

void CalibApplyView::refresh() {
    seen_revision_ = session_->revision();
    const std::size_t n = session_->size(), want = std::size_t(window_->value());
    std::vector<Sample> tail;
    session_->copySamples(n > want ? n - want : 0, want, tail);
    const ArrayGeometry geometry = session_->geometry();
    std::vector<Readings> readings;
    for (const Sample& s : tail) {
        bool complete = true;
        for (int k = 0; k < geometry.sensorCount(); ++k) complete = complete && s.measured(k);
        if (complete) readings.push_back(s.b_nT);
    }
    if (readings.empty() || !geometry.hasTensor()) {
        plot_->clearSeries();
        live_->setText(tr("No complete samples yet."));
        return;
    }
    const ArrayCorrection identity = ArrayCorrection::identity(geometry.sensorCount());
    const auto raw = invariantSeries(geometry, identity, readings);
    const auto corrected = correction_ ? invariantSeries(geometry, *correction_, readings) : raw;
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
