// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_writer.h"

#include <qwt_plot_renderer.h>
#include <QBuffer>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "calibrate/field_text.h"
#include "calibrate/param_rows.h"
#include "calibrate/results_plots.h"
#include "calibrate/results_text.h"
#include "calibrate/site_rows.h"
#include "calibrate/verdict_text.h"
#include "report/report_field.h"
#include "report/report_pdf.h"
#include "tensorcal/data_preparation.h"
#include "tensorcal/log_io.h"
#include "tensorcal/site_gradient.h"
#include "tensorcal/version.h"
#include "text/message_text.h"
#include "widgets/histogram_plot.h"

namespace tensorcal::ui {
namespace {
// The session details, each from the log, else from the calibration file's "session".
std::vector<std::pair<QString, QString>> sessionRows(const ReportInput& in) {
    const SessionInfo log = sessionInfoOf(in.log);
    auto value = [&](int k) {
        const std::string& v = sessionField(log, k).empty()
                                   ? sessionField(in.calibration_session, k)
                                   : sessionField(log, k);
        return v.empty() ? QCoreApplication::translate("Report", "not recorded")
                         : QString::fromStdString(v);
    };
    auto tr = [](const char* t) { return QCoreApplication::translate("Report", t); };
    // kSessionKeys order: operator, site, instrument, array_serials, notes, start, end, version.
    return {{tr("Operator"), value(0)},
            {tr("Site"), value(1)},
            {tr("Instrument"), value(2)},
            {tr("Array serials"), value(3)},
            {tr("Notes"), value(4)},
            {tr("Acquired (UTC)"), value(5) == value(6) ? value(5)  // both not recorded
                                                        : tr("%1 to %2").arg(value(5), value(6))},
            {tr("Logged by"),
             value(7) == tr("not recorded") ? value(7) : QString("TensorCal %1").arg(value(7))}};
}

// The log's other metadata (a sensor's serial, the scenario), under its own key: what the
// operator logged is never dropped. Format, geometry and preparation keys have their own rows.
std::vector<std::pair<QString, QString>> otherMetadataRows(const Dataset& log) {
    std::vector<std::pair<QString, QString>> rows;
    for (const auto& [key, value] : log.metadata) {
        const bool own = key == "tensorcal-log" || key == "layout" || key == "baseline_m" ||
                         key == kWindowMetaKey || key == kExclusionsMetaKey ||
                         std::any_of(std::begin(kSessionKeys), std::end(kSessionKeys),
                                     [&](const char* k) { return key == k; });
        if (!own && !value.empty())
            rows.emplace_back(QString::fromStdString(key), QString::fromStdString(value));
    }
    return rows;
}

// Complete samples of the log: every sensor of its geometry measured.
std::size_t completeSamples(const Dataset& log) {
    const int n = std::min(log.geometry.sensorCount(), kMaxSensors);
    std::size_t complete = 0;
    for (const Sample& s : log.samples) {
        bool all = true;
        for (int i = 0; i < n && all; ++i) all = s.measured(i);
        complete += all;
    }
    return complete;
}

void renderPlot(QwtPlot* plot, QPainter& p, const QRectF& r) {
    renderReportPlot(plot, p, r);
}

void invariantFigures(ReportLayout& L, const CalibrationResult& r, InvariantKind kind) {
    const std::vector<double> b = invariantColumn(r.before, kind),
                              a = invariantColumn(r.after, kind);
    const ResidualStats sb = statsOf(b), sa = statsOf(a);
    const QString unit = invariantUnit(kind);
    L.table(
        {QCoreApplication::translate("Report", "%1 (%2)").arg(invariantName(kind), unit),
         QCoreApplication::translate("Report", "samples"),
         QCoreApplication::translate("Report", "max"), QCoreApplication::translate("Report", "RMS"),
         QCoreApplication::translate("Report", "median"),
         QCoreApplication::translate("Report", "95th percentile")},
        {{QCoreApplication::translate("Report", "before correction"), QString::number(b.size()),
          QString::number(sb.max, 'g', 5), QString::number(sb.rms, 'g', 5),
          QString::number(sb.p50, 'g', 5), QString::number(sb.p95, 'g', 5)},
         {QCoreApplication::translate("Report", "after correction"), QString::number(a.size()),
          QString::number(sa.max, 'g', 5), QString::number(sa.rms, 'g', 5),
          QString::number(sa.p50, 'g', 5), QString::number(sa.p95, 'g', 5)}},
        {0.25, 0.11, 0.16, 0.16, 0.16, 0.16});
    InvariantPlot plot;
    plot.setSeries(r.before, r.after, kind);
    L.figure(0.46, [&](QPainter& p, const QRectF& rect) { renderPlot(&plot, p, rect); });
}

std::vector<QStringList> tableRows(const std::vector<ParamRow>& rows) {
    std::vector<QStringList> out;
    int last = -2;  // -1 is the site rows
    for (const ParamRow& r : rows) {
        out.push_back({r.sensor != last ? sensorName(r.sensor) : QString(), r.term, r.cells[0],
                       r.cells[1], r.cells[2]});
        last = r.sensor;
    }
    return out;
}
}  // namespace

Status writeReportPdf(const QString& path, const ReportInput& in) {
    const CalibrationResult& r = in.result;
    if (r.before.empty() && !hasFieldSeries(r))
        return Status::error(StatusCode::BadInput, "the report needs samples: the log is empty");
    // Drawn into memory, then written like every other output (log_io.h: an exclusive unique
    // temporary, fsync, rename): a fixed temporary name let concurrent reports mix and a
    // planted symlink redirect the write.
    QBuffer pdf;
    pdf.open(QIODevice::WriteOnly);
    const QString created = in.created_utc.isEmpty()
                                ? QDateTime::currentDateTimeUtc().toString(Qt::ISODate)
                                : in.created_utc;
    {
        QPdfWriter writer(&pdf);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(18, 14, 18, 12), QPageLayout::Millimeter);
        writer.setResolution(300);
        writer.setTitle(QCoreApplication::translate("Report", "TensorCal calibration report"));
        writer.setCreator(QString("TensorCal %1").arg(versionString()));
        QPainter painter;
        if (!painter.begin(&writer))
            return Status::error(StatusCode::IoError, "could not write " + path.toStdString());
        ReportLayout L(&writer, &painter,
                       QCoreApplication::translate(
                           "Report", "TensorCal %1 calibration report, %2, log SHA-256 %3")
                           .arg(versionString(), created,
                                QString::fromStdString(in.log_sha256).left(16) + "…"));

        // Page 1: provenance, outcome, procedure, C_T.
        L.title(QCoreApplication::translate("Report", "Calibration report"),
                reportSubtitle(in.log));
        // One sensor (or the scalar model): no tensor, so no invariant sections.
        const bool tensor = reportHasTensor(r, in.log);
        std::vector<std::pair<QString, QString>> header = {
            {QCoreApplication::translate("Report", "Report date (UTC)"), created}};
        for (auto& row : sessionRows(in)) header.push_back(std::move(row));
        for (auto& row : otherMetadataRows(in.log)) header.push_back(std::move(row));
        header.insert(header.end(), {{QCoreApplication::translate("Report", "Report written by"),
                                      QString("TensorCal %1").arg(versionString())},
                                     {QCoreApplication::translate("Report", "Log"), in.log_name},
                                     {QCoreApplication::translate("Report", "Log SHA-256"),
                                      QString::fromStdString(in.log_sha256)}});
        if (!in.calibration_name.isEmpty())
            header.push_back(
                {QCoreApplication::translate("Report", "Calibration file"), in.calibration_name});
        if (!in.calibration_software.isEmpty() || !in.calibration_created_utc.isEmpty())
            header.push_back(
                {QCoreApplication::translate("Report", "Calibrated by"),
                 QCoreApplication::translate("Report", "TensorCal %1 on %2")
                     .arg(in.calibration_software.isEmpty()
                              ? QCoreApplication::translate("Report", "(version not recorded)")
                              : in.calibration_software,
                          in.calibration_created_utc.isEmpty()
                              ? QCoreApplication::translate("Report", "(date not recorded)")
                              : in.calibration_created_utc)});
        if (!in.calibration_log_sha256.empty() && in.calibration_log_sha256 != in.log_sha256)
            header.push_back({QCoreApplication::translate("Report", "Calibrated from log"),
                              QString::fromStdString(in.calibration_log_sha256)});
        // What ran, in one line a reviewer can check against the procedure.
        header.push_back({QCoreApplication::translate("Report", "Fit"), fitDescription(r)});
        L.keyValues(header);
        const Outcome outcome = outcomeOf(r);
        QString verdict = verdictText(r);
        if (const QString advice =
                floorAdviceText(r, in.log.has_attitude, in.log.has_temp || in.log.has_sensor_temp);
            !advice.isEmpty())
            verdict += ' ' + advice;
        L.banner(resultTitle(r), verdict, QColor(resultColour(r)));

        L.heading(QCoreApplication::translate("Report", "Procedure"));
        if (!tensor) {
            L.paragraph(scalarProcedureText(r, in.log.samples.size()));
            fieldSection(L, r);
        } else {
            L.paragraph(
                QCoreApplication::translate(
                    "Report",
                    "The log holds %1 samples, %2 of them complete (every sensor measured); %3 "
                    "were used after the exclusions. The "
                    "%4 model was fitted with the %5 objective by the %6 pipeline%7. In a uniform "
                    "field every rotation invariant of the gradient tensor is zero at every "
                    "attitude, so the invariants after correction measure what is left of the "
                    "differential sensor errors.")
                    .arg(in.log.samples.size())
                    .arg(completeSamples(in.log))
                    .arg(r.samples > 0 ? r.samples : int(r.before.size()))
                    .arg(modelName(r.model), objectiveWithResidual(r),
                         pipelineName(r.pipeline_used),
                         !r.pipeline_reason ? QString() : " (" + pipelineReasonText(r) + ")"));

            if (r.site_gradient)
                L.paragraph(QCoreApplication::translate(
                    "Report",
                    "The site's own gradient was estimated with the sensors (see Site gradient and "
                    "temperature terms): C_T after "
                    "correction is of the measured tensor minus the modelled site gradient."));

            L.heading(QCoreApplication::translate("Report",
                                                  "Tensor norm C_T before and after correction"));
            invariantFigures(L, r, InvariantKind::CT);

            // Page 2: distribution and the other invariants.
            L.newPage();
            L.heading(QCoreApplication::translate("Report", "Distribution of C_T"));
            {
                HistogramPlot hist;
                hist.setValues(invariantColumn(r.before, InvariantKind::CT),
                               invariantColumn(r.after, InvariantKind::CT), "C_T (nT/m)");
                L.figure(0.38,
                         [&](QPainter& p, const QRectF& rect) { renderPlot(&hist, p, rect); });
            }
            fieldSection(L, r);  // the full model's reference sensor
            L.heading(QCoreApplication::translate("Report", "Invariant I1"));
            invariantFigures(L, r, InvariantKind::I1);
        }

        // Page 3: parameters.
        L.newPage();
        L.heading(QCoreApplication::translate("Report",
                                              "Estimated parameters (value ± standard deviation)"));
        if (outcome != Outcome::Success)
            L.paragraph(QCoreApplication::translate(
                            "Report",
                            "%1: the values below are what the solver reached, not a usable "
                            "calibration.")
                            .arg(outcomeTitle(outcome)),
                        true, QColor(outcomeColour(outcome)));
        L.paragraph(QCoreApplication::translate(
            "Report",
            "Correction B = P B_m + Q per sensor; sensors not listed are references "
            "(identity)."));
        const std::vector<double> widths = {0.10, 0.18, 0.24, 0.24, 0.24};
        L.table({QCoreApplication::translate("Report", "Sensor"),
                 QCoreApplication::translate("Report", "Term"),
                 QCoreApplication::translate("Report", "column 1 / x"),
                 QCoreApplication::translate("Report", "column 2 / y"),
                 QCoreApplication::translate("Report", "column 3 / z")},
                tableRows(correctionRows(r)), widths);
        L.heading(QCoreApplication::translate("Report", "Physical errors"));
        L.paragraph(QCoreApplication::translate(
            "Report",
            "From P = (T L A)^-1, Q = -P B0: scale factors from L, non-orthogonality "
            "from A, misalignment from the rotation T (degrees), offsets B0 = -(T L A) Q "
            "(nT)."));
        L.paragraph(QCoreApplication::translate(
            "Report",
            "Their standard deviations are propagated to first order from those of P and Q, "
            "taking the entries as independent (correlations are not kept), so they are "
            "indicative."));
        L.table({QCoreApplication::translate("Report", "Sensor"),
                 QCoreApplication::translate("Report", "Quantity"), "1", "2", "3"},
                tableRows(physicalRows(r)), {0.10, 0.33, 0.19, 0.19, 0.19});

        if (hasSiteTerms(r)) {
            L.heading(QCoreApplication::translate("Report", "Site gradient and temperature terms"));
            const std::vector<double> site_widths = {0.10, 0.24, 0.22, 0.22, 0.22};
            const QStringList site_headers = {
                QCoreApplication::translate("Report", "Sensor"),
                QCoreApplication::translate("Report", "Term"),
                QCoreApplication::translate("Report", "column 1 / x"),
                QCoreApplication::translate("Report", "column 2 / y"),
                QCoreApplication::translate("Report", "column 3 / z")};
            if (r.site_gradient) {
                for (const QString& line : siteGradientLines(r)) L.paragraph(line);
                L.paragraph(QCoreApplication::translate(
                    "Report",
                    "The site's own gradient G_lab, constant in the lab frame (symmetric and "
                    "traceless), estimated with the sensors from the logged attitudes; in the "
                    "array frame of each sample it reads R^T G_lab R."));
                L.table(site_headers, tableRows(siteGradientRows(r)), site_widths);
            }
            if (r.temperature) {
                for (const QString& line : temperatureLines(r)) L.paragraph(line);
                L.paragraph(
                    QCoreApplication::translate(
                        "Report",
                        "Temperature coefficients per sensor: Q(T) = Q + dQ/dT (T - T_ref)%1. The "
                        "correction above holds at T_ref; every corrected output applies it at "
                        "each "
                        "sample's own temperature.")
                        .arg(r.temperature->scale ? QCoreApplication::translate(
                                                        "Report", ", P(T) = P + dP/dT (T - T_ref)")
                                                  : QString()));
                L.table(site_headers, tableRows(temperatureRows(r)), site_widths);
            }
        }
        if (tensor && !r.sample_temp_C.empty() && r.sample_temp_C.size() == r.after.size()) {
            L.heading(QCoreApplication::translate("Report", "C_T against temperature"));
            L.paragraph(QCoreApplication::translate(
                "Report",
                "Each sample's C_T against its temperature: a drift the correction did not "
                "remove shows as a slope of the corrected points."));
            TemperaturePlot plot;
            plot.setSeries(r.sample_temp_C, r.before, r.after);
            L.figure(0.45, [&](QPainter& p, const QRectF& rect) { renderPlot(&plot, p, rect); });
        }

        // Then identifiability, warnings and the solver, flowing on.
        L.heading(QCoreApplication::translate("Report", "Identifiability"));
        L.paragraph(r.identifiable
                        ? QCoreApplication::translate(
                              "Report", "The data determine every estimated parameter.")
                        : QCoreApplication::translate(
                              "Report", "The data do NOT determine every estimated parameter."),
                    true, QColor(outcomeColour(outcome)));
        L.paragraph(verdictText(r));
        L.heading(QCoreApplication::translate("Report", "Warnings"));
        const QStringList warnings = warningLines(r);
        if (warnings.isEmpty()) L.paragraph(QCoreApplication::translate("Report", "None."));
        for (const QString& w : warnings) L.paragraph(QString::fromUtf8("• ") + w);
        if (!in.preparation.empty()) {
            L.heading(QCoreApplication::translate("Report", "Data preparation"));
            for (const QString& line : messageLines(in.preparation)) L.paragraph(line);
        }
        L.heading(QCoreApplication::translate("Report", "Solver summary"));
        for (const QString& line : solverSummaryLines(r)) L.paragraph(line);
        if (in.positioning || !in.positioning_lines.isEmpty()) {
            L.heading(QCoreApplication::translate("Report", "Positioning check"));
            for (const QString& line : in.positioning_lines) L.paragraph(line);
            if (in.positioning) L.figure(0.47, in.positioning);
        }
        L.finish();
        painter.end();
    }
    if (pdf.data().isEmpty())
        return Status::error(StatusCode::IoError, "could not write " + path.toStdString());
    const QByteArray name = QFile::encodeName(path);
    return writeFileAtomically(
        std::string(name.constData(), static_cast<std::size_t>(name.size())),
        std::string_view(pdf.data().constData(), static_cast<std::size_t>(pdf.data().size())));
}

CalibrationResult resultFromFile(const CalibrationFile& file, const Dataset& log) {
    CalibrationResult r;
    r.model = file.model;
    r.objective = file.objective;
    r.pipeline_requested = r.pipeline_used = file.pipeline;
    r.pipeline_reason = file.pipeline_reason;
    r.correction = file.correction;
    r.correction_sd = file.correction_sd;
    r.invariant_constant = file.invariant_constant;
    r.identifiable = file.identifiable;
    r.verdict = file.verdict;
    r.warnings = file.warnings;
    r.stages = file.stages;
    r.ct_residual = file.ct_residual;
    r.final_cost = file.final_cost;
    r.noise_sigma = file.noise_sigma;
    r.condition_number = file.condition_number;
    r.seed = file.seed;
    r.outcome = file.outcome;
    r.loss = file.loss;
    r.balance = file.balance;
    r.robust_scale = file.robust_scale;
    r.validation = file.validation;
    if (!file.identifiable)
        r.status = Status::error(StatusCode::NotIdentifiable, joinEnglish(file.verdict));
    if (file.outcome == CalibrationOutcome::NotConverged ||
        file.outcome == CalibrationOutcome::MadeWorse)
        r.status = Status::error(StatusCode::NotConverged, toString(file.outcome));
    // Parameters: every sensor whose correction is not the identity (or has uncertainties).
    for (int s = 0; s < int(file.correction.sensors.size()); ++s) {
        const SensorCorrection& c = file.correction.sensors[std::size_t(s)];
        const bool identity = c.P.isApprox(Eigen::Matrix3d::Identity(), 0.0) && c.Q_nT.isZero(0.0);
        if (identity) continue;
        for (int k = 0; k < 3; ++k)
            r.parameters.push_back({QString("Q%1[%2]").arg(s + 1).arg(k).toStdString(), s,
                                    c.Q_nT(k), std::nan(""), true});
    }
    r.site_gradient = file.site_gradient;
    r.temperature = file.temperature;
    // The log's samples with what the file's terms need: each sample's temperatures, and its
    // attitude (from where the fit took them) to remove the modelled site gradient.
    SiteFitOptions want;
    want.site_gradient = file.site_gradient.has_value();
    want.temperature =
        log.has_temp || log.has_sensor_temp ? TemperatureModel::Offset : TemperatureModel::None;
    const MessageArg* source =
        file.pipeline_reason ? file.pipeline_reason->arg("attitude") : nullptr;
    if (source) parseAttitudeSource(source->text, &want.attitude);
    SiteData data;
    bool have = siteData(log, "", want, &data).ok();
    if (!have && want.site_gradient) {  // no attitudes: C_T after keeps the site's gradient
        want.site_gradient = false;
        r.warnings.push_back(makeMessage(MessageCode::SiteGradientNotRemoved));
        have = siteData(log, "", want, &data).ok();
    }
    if (!have) {  // a row without a temperature: every sample at T_ref
        data = SiteData{};
        data.base = calibrationData(log);
    }
    const TemperatureTerms* terms =
        file.temperature && file.temperature->identifiable ? &*file.temperature : nullptr;
    const std::size_t n = data.base.measured_nT.size();
    for (std::size_t i = 0; i < n; ++i) {
        Sample s;
        s.b_nT = data.base.measured_nT[i];
        if (!data.temp_C.empty()) s.sensor_temp_C = data.temp_C[i];
        if (!data.base.geometry.hasTensor()) continue;  // one sensor: no invariants
        r.before.push_back(invariants(gradientTensor(data.base.geometry, s.b_nT)));
        Eigen::Matrix3d T =
            gradientTensor(data.base.geometry, applyCorrection(file.correction, terms, s));
        if (file.site_gradient && data.R_array_to_lab.size() == n)
            T -= data.R_array_to_lab[i].transpose() * file.site_gradient->G_lab_nT_m *
                 data.R_array_to_lab[i];
        r.after.push_back(invariants(T));
        if (!data.temp_C.empty())
            r.sample_temp_C.push_back(
                meanTemperature(data.temp_C[i], data.base.geometry.sensorCount()));
    }
    r.samples = int(n);
    std::vector<double> ct_b, ct_a;
    for (const Invariants& v : r.before) ct_b.push_back(v.CT_nT_m);
    for (const Invariants& v : r.after) ct_a.push_back(v.CT_nT_m);
    r.ct_before = residualStats(ct_b);
    r.ct_after = residualStats(ct_a);
    r.field_before = file.field_before;
    r.field_after = file.field_after;
    fieldFromFile(r, file, data.base);
    r.ct_residual = file.ct_residual;
    return r;
}

void setFileProvenance(ReportInput& in, const CalibrationFile& file, const QString& name) {
    in.calibration_name = name;
    in.calibration_software = QString::fromStdString(file.software_version);
    in.calibration_created_utc = QString::fromStdString(file.created_utc);
    in.calibration_log_sha256 = file.log_sha256;
    in.calibration_session = file.session;
    if (file.preparation) in.preparation = preparationMessages(*file.preparation);
}

}  // namespace tensorcal::ui
