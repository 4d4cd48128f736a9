// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/export_files.h"

#include <qwt_plot.h>
#include <qwt_plot_renderer.h>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <cstdio>

#include "tensorcal/calibration_file.h"
#include "tensorcal/log_io.h"
#include "tensorcal/tensor.h"
#include "tensorcal/xyz_export.h"

namespace tensorcal::ui {

std::string logFingerprint(const Dataset& log, const QString& source) {
    if (!source.isEmpty() && QFileInfo(source).isFile()) {
        const std::string sha = sha256File(source.toStdString());
        if (!sha.empty()) return sha;
    }
    std::string text = logHeaderText(log);
    for (std::size_t i = 0; i < log.samples.size(); ++i) text += logRowText(log, log.samples[i], i);
    return sha256(text);
}

Status exportCalibrationJson(const QString& path, const CalibrationResult& result,
                             const Dataset& log, const QString& source,
                             const PreparationSummary* preparation) {
    if (result.status.code == StatusCode::Cancelled || result.status.code == StatusCode::BadInput)
        return Status::error(StatusCode::BadInput,
                             "there is no calibration to export: " + result.status.message);
    CalibrationProvenance info;
    if (QFileInfo(source).isFile()) info.log_path = source.toStdString();
    info.log_sha256 = logFingerprint(log, source);
    info.geometry = log.geometry;
    if (preparation) info.preparation = *preparation;
    info.session = sessionInfoOf(log);  // who, where, with what, when: the log's details
    return writeCalibrationFile(path.toStdString(), result, info);
}

const TemperatureTerms* usableTemperature(const std::optional<TemperatureTerms>& terms) {
    return terms && terms->identifiable ? &*terms : nullptr;
}

Dataset correctedDataset(const Dataset& log, const ArrayCorrection& correction,
                         const TemperatureTerms* terms) {
    Dataset out = log;
    for (Sample& s : out.samples) {
        const Readings corrected = applyCorrection(correction, terms, s);
        // Unmeasured readings stay empty cells.
        for (int k = 0; k < log.geometry.sensorCount() && k < kMaxSensors; ++k)
            if (s.measured(k)) s.b_nT[std::size_t(k)] = corrected[std::size_t(k)];
    }
    out.setMeta("corrected", "true");
    if (terms)  // where the temperature terms were taken about
        out.setMeta("temp_ref_C", std::to_string(terms->ref_C));
    return out;
}

Status exportCorrectedCsv(const QString& path, const Dataset& log,
                          const ArrayCorrection& correction, const TemperatureTerms* terms) {
    if (log.samples.empty()) return Status::error(StatusCode::BadInput, "the log has no samples");
    return writeLog(path.toStdString(), correctedDataset(log, correction, terms));
}

Status exportCorrectedXyz(const QString& path, const Dataset& log,
                          const ArrayCorrection& correction, const QString& source,
                          const TemperatureTerms* terms) {
    if (log.samples.empty()) return Status::error(StatusCode::BadInput, "the log has no samples");
    std::vector<std::string> provenance = {
        "source_log=" + (source.isEmpty() ? std::string("live session") : source.toStdString()),
        "source_log_sha256=" + logFingerprint(log, source),
        "correction=B = P B_measured + Q per sensor (nT); tensor completed by curl and "
        "divergence"};
    if (terms)
        provenance.push_back("temperature=P(T), Q(T) at each row's temperature, about temp_ref_C " +
                             std::to_string(terms->ref_C) + " degC");
    return writeGeosoftXyz(path.toStdString(), correctedDataset(log, correction, terms), provenance)
        .status;
}

Status exportPlot(QwtPlot* plot, const QString& path, QSizeF size_mm) {
    const QFileInfo info(path);
    const QString format = info.suffix().toLower();
    if (format != "png" && format != "svg" && format != "pdf")
        return Status::error(StatusCode::BadInput, "unknown plot format '" + format.toStdString() +
                                                       "' (use .png, .svg or .pdf)");
    // Render beside the target, then rename over it: never half a file.
    const QString temp = info.dir().filePath("." + info.completeBaseName() + ".part." + format);
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    renderer.renderDocument(plot, temp, format, size_mm, 150);
    if (!QFileInfo(temp).isFile() || QFileInfo(temp).size() == 0)
        return Status::error(StatusCode::IoError, "could not write " + path.toStdString());
    if (std::rename(temp.toLocal8Bit().constData(), path.toLocal8Bit().constData()) != 0) {
        QFile::remove(temp);
        return Status::error(StatusCode::IoError, "could not write " + path.toStdString());
    }
    return Status::success();
}

}  // namespace tensorcal::ui
