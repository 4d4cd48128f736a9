// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_field.h"

#include <qwt_plot_renderer.h>
#include <QCoreApplication>

#include "calibrate/field_text.h"
#include "calibrate/results_plots.h"
#include "calibrate/results_text.h"
#include "calibrate/verdict_text.h"
#include "report/report_pdf.h"
#include "widgets/histogram_plot.h"

namespace tensorcal::ui {

void renderReportPlot(QwtPlot* plot, QPainter& p, const QRectF& r) {
    QFont f = plot->font();
    f.setStyleStrategy(QFont::PreferNoShaping);
    plot->setFont(f);
    plot->resize(900, int(900 * r.height() / r.width()));
    plot->replot();
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    renderer.render(plot, &p, r);
}

QString reportSubtitle(const Dataset& log) {
    if (log.geometry.layout == Layout::Single || log.geometry.sensorCount() == 1)
        return QCoreApplication::translate("Report", "Three-axis magnetometer, one sensor");
    return QCoreApplication::translate(
               "Report", "Cross-shaped magnetic gradient tensor array, %1 sensors, baseline %2 m")
        .arg(log.geometry.sensorCount())
        .arg(log.geometry.baseline_m);
}

bool reportHasTensor(const CalibrationResult& r, const Dataset& log) {
    return log.geometry.hasTensor() && r.model != ModelKind::Scalar && !r.before.empty();
}

QString scalarProcedureText(const CalibrationResult& r, std::size_t log_samples) {
    return QCoreApplication::translate(
               "Report",
               "The log holds %1 samples, %2 of them used. The %3 model was fitted by the %4 "
               "pipeline%5: the length of the corrected reading, |P B + Q|, is fitted to the "
               "total field F, so | |B| - F | after correction measures what is left of the "
               "sensor's scale, non-orthogonality and offset errors. Its rotation is not "
               "observable from |B|.")
        .arg(log_samples)
        .arg(r.samples > 0 ? r.samples : int(r.field_error_after_nT.size()))
        .arg(modelName(r.model), pipelineName(r.pipeline_used),
             !r.pipeline_reason ? QString() : " (" + pipelineReasonText(r) + ")");
}

void fieldSection(ReportLayout& L, const CalibrationResult& r) {
    if (!hasFieldSeries(r) && !(r.field_before.max > 0.0 || r.field_after.max > 0.0)) return;
    const QString quantity = QString("%1 (%2)").arg(fieldErrorName(), fieldErrorUnit());
    L.heading(QCoreApplication::translate("Report", "Total field error | |B| - F |"));
    if (r.field) L.paragraph(fieldUsedText(r));
    auto row = [](const QString& name, const ResidualStats& st) {
        return QStringList{name, QString::number(st.max, 'g', 5), QString::number(st.rms, 'g', 5),
                           QString::number(st.p50, 'g', 5), QString::number(st.p95, 'g', 5)};
    };
    L.table(
        {QCoreApplication::translate("Report", "| |B| - F | (nT)"),
         QCoreApplication::translate("Report", "max"), QCoreApplication::translate("Report", "RMS"),
         QCoreApplication::translate("Report", "median"),
         QCoreApplication::translate("Report", "95th percentile")},
        {row(QCoreApplication::translate("Report", "before correction"), r.field_before),
         row(QCoreApplication::translate("Report", "after correction"), r.field_after)},
        {0.28, 0.18, 0.18, 0.18, 0.18});
    if (!hasFieldSeries(r)) return;
    const std::vector<double> before = fieldErrorColumn(r, false),
                              after = fieldErrorColumn(r, true);
    {
        InvariantPlot plot;
        plot.setValues(before, after, fieldErrorName(), fieldErrorUnit());
        L.figure(0.46, [&](QPainter& p, const QRectF& rect) { renderReportPlot(&plot, p, rect); });
    }
    L.heading(QCoreApplication::translate("Report", "Distribution of | |B| - F |"));
    HistogramPlot hist;
    hist.setValues(before, after, quantity);
    L.figure(0.38, [&](QPainter& p, const QRectF& rect) { renderReportPlot(&hist, p, rect); });
}

void fieldFromFile(CalibrationResult& r, const CalibrationFile& file, const CalibrationData& data) {
    r.field = file.field;
    if (!file.field || data.measured_nT.empty()) return;
    // The scalar-fitted sensor: the full model's sensor 1, else the one the file corrects.
    int sensor = 0;
    if (file.model == ModelKind::Scalar)
        for (int s = 0; s < int(file.correction.sensors.size()); ++s) {
            const SensorCorrection& c = file.correction.sensors[std::size_t(s)];
            if (!c.P.isApprox(Eigen::Matrix3d::Identity(), 0.0) || !c.Q_nT.isZero(0.0)) {
                sensor = s;
                break;
            }
        }
    if (sensor >= data.geometry.sensorCount()) return;
    const SensorCorrection& c = file.correction.sensors[std::size_t(sensor)];
    const bool per_sample = file.field->source == FieldSource::Reference &&
                            data.f_ref_nT.size() == data.measured_nT.size();
    r.field_error_before_nT.clear();
    r.field_error_after_nT.clear();
    for (std::size_t i = 0; i < data.measured_nT.size(); ++i) {
        const Eigen::Vector3d& b = data.measured_nT[i][std::size_t(sensor)];
        const double F = per_sample ? data.f_ref_nT[i] : file.field->F_nT;
        r.field_error_before_nT.push_back(b.norm() - F);
        r.field_error_after_nT.push_back(c.apply(b).norm() - F);
    }
    r.field_before = residualStats(r.field_error_before_nT);
    r.field_after = residualStats(r.field_error_after_nT);
}

}  // namespace tensorcal::ui
