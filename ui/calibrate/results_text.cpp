// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/results_text.h"

#include <QCoreApplication>
#include <cmath>

#include "calibrate/verdict_text.h"
#include "tensorcal/advice.h"
#include "text/message_text.h"
#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {
QString num(double v) {
    return QString::number(v, 'g', 4);
}
}  // namespace

Outcome outcomeOf(const CalibrationResult& r) {
    switch (r.outcome) {
        case CalibrationOutcome::Calibrated:
            break;
        case CalibrationOutcome::NotIdentifiable:
            return Outcome::NotIdentifiable;
        case CalibrationOutcome::NotConverged:
            return Outcome::NotConverged;
        case CalibrationOutcome::MadeWorse:
            return Outcome::MadeWorse;
        case CalibrationOutcome::Cancelled:
            return Outcome::Cancelled;
        case CalibrationOutcome::Failed:
            return Outcome::Failed;
    }
    // A result core did not finish (e.g. cancelled before any stage) still says what it is.
    switch (r.status.code) {
        case StatusCode::Cancelled:
            return Outcome::Cancelled;
        case StatusCode::BadInput:
        case StatusCode::IoError:
            return Outcome::Failed;
        case StatusCode::NotIdentifiable:
            return Outcome::NotIdentifiable;
        case StatusCode::NotConverged:
            return Outcome::NotConverged;
        case StatusCode::Ok:
            break;
    }
    return r.identifiable ? Outcome::Success : Outcome::NotIdentifiable;
}

QString outcomeTitle(Outcome o) {
    switch (o) {
        case Outcome::Success:
            return QCoreApplication::translate("Results", "Calibrated");
        case Outcome::NotIdentifiable:
            return QCoreApplication::translate("Results",
                                               "Not identifiable: do not use this calibration");
        case Outcome::NotConverged:
            return QCoreApplication::translate("Results",
                                               "Not converged: do not use this calibration");
        case Outcome::MadeWorse:
            return QCoreApplication::translate("Results",
                                               "Made worse: do not use this calibration");
        case Outcome::Cancelled:
            return QCoreApplication::translate("Results", "Cancelled");
        case Outcome::Failed:
            return QCoreApplication::translate("Results", "Calibration failed");
    }
    return {};
}

QString outcomeShortTitle(Outcome o) {
    switch (o) {
        case Outcome::NotIdentifiable:
            return QCoreApplication::translate("Results", "Not identifiable");
        case Outcome::NotConverged:
            return QCoreApplication::translate("Results", "Not converged");
        case Outcome::MadeWorse:
            return QCoreApplication::translate("Results", "Made worse");
        default:
            return outcomeTitle(o);  // already short
    }
}

QString outcomeColour(Outcome o) {
    switch (o) {
        case Outcome::Success:
            return QStringLiteral("#1e7b34");
        case Outcome::Cancelled:
            return QStringLiteral("#6b6b6b");
        default:
            return QStringLiteral("#b3261e");
    }
}

QString resultTitle(const CalibrationResult& r) {
    return aboveNoiseFloor(r)
               ? QCoreApplication::translate("Results", "Calibrated, above the noise floor")
               : outcomeTitle(outcomeOf(r));
}

QString resultColour(const CalibrationResult& r) {
    return aboveNoiseFloor(r) ? QStringLiteral("#9a5b00") : outcomeColour(outcomeOf(r));
}

QString floorAdviceText(const CalibrationResult& r, bool attitudes, bool temperatures) {
    const std::optional<Message> advice = floorAdvice(r, attitudes, temperatures);
    return advice ? messageText(*advice) : QString();
}

QString verdictText(const CalibrationResult& r) {
    QString text = calibrationVerdictText(r);
    // A not-identifiable status only repeats the verdict ("not identifiable: " + verdict).
    const bool repeats = r.status.code == StatusCode::NotIdentifiable && !text.isEmpty();
    if (!r.status.ok() && !repeats && !r.status.message.empty() &&
        r.status.message != englishVerdict(r)) {
        if (!text.isEmpty()) text += ' ';
        text += statusMessageText(r);
    }
    if (text.isEmpty()) text = outcomeTitle(outcomeOf(r));
    // The lab manager's pass/fail: held-out residual against the floor the noise allows.
    if (r.validation && r.validation->folds >= 2) {
        // The verdict's clauses end without a full stop; the validation is a sentence of its own.
        const QString stop = QCoreApplication::translate("Results", ".", "full stop");
        if (!text.isEmpty() && !text.endsWith(stop)) text += stop;
        text += ' ' + QCoreApplication::translate("Results", "Validation (%1 folds): %2.")
                          .arg(r.validation->folds)
                          .arg(messageText(noiseFloorMessage(*r.validation)));
    }
    return text;
}

QStringList warningLines(const CalibrationResult& r) {
    QStringList out;
    for (const Message& w : r.warnings) out << messageText(w);
    return out;
}

QString statsLine(const ResidualStats& s, const QString& unit) {
    return QCoreApplication::translate("Results", "max %1, RMS %2, median %3, p95 %4 %5")
        .arg(num(s.max), num(s.rms), num(s.p50), num(s.p95), unit);
}

ResidualStats statsOf(const std::vector<double>& values) {
    std::vector<double> a;
    a.reserve(values.size());
    for (double v : values) a.push_back(std::abs(v));
    return residualStats(a);
}

QString modelName(ModelKind k) {
    switch (k) {
        case ModelKind::Paper:
            return QCoreApplication::translate("Results", "paper (sensors 3, 4 relative to 1, 2)");
        case ModelKind::Full:
            return QCoreApplication::translate("Results", "full (one orthogonal frame)");
        case ModelKind::Scalar:
            return QCoreApplication::translate("Results", "scalar (one sensor)");
    }
    return {};
}

QString pipelineName(Pipeline p) {
    switch (p) {
        case Pipeline::Default:
            return QCoreApplication::translate("Results", "recommended");
        case Pipeline::Linear:
            return QCoreApplication::translate("Results", "linear");
        case Pipeline::LM:
            return QCoreApplication::translate("Results", "Levenberg-Marquardt");
        case Pipeline::DALM:
            return QCoreApplication::translate("Results", "DA-LM");
    }
    return {};
}

QString objectiveName(Objective o) {
    switch (o) {
        case Objective::Components:
            return QCoreApplication::translate("Results", "tensor components");
        case Objective::CT:
            return QCoreApplication::translate("Results", "C_T - c");
        case Objective::I1:
            return QCoreApplication::translate("Results", "I1 - c");
        case Objective::Scalar:
            return QCoreApplication::translate("Results", "total field |B| - F");
    }
    return {};
}

QString objectiveName(const CalibrationResult& r) {
    if (r.invariant_constant) return objectiveName(r.objective);
    switch (r.objective) {  // c = 0: the invariant itself is the residual
        case Objective::CT:
            return QCoreApplication::translate("Results", "C_T");
        case Objective::I1:
            return QCoreApplication::translate("Results", "I1");
        default:
            return objectiveName(r.objective);
    }
}

QString stageName(const std::string& stage) {
    if (stage == "linear") return QCoreApplication::translate("Results", "linear");
    if (stage == "dragonfly") return QCoreApplication::translate("Results", "Dragonfly");
    if (stage == "levenberg-marquardt")
        return QCoreApplication::translate("Results", "Levenberg-Marquardt");
    if (stage == "covariance") return QCoreApplication::translate("Results", "covariance");
    if (stage == "robust-refit") return QCoreApplication::translate("Results", "robust refit");
    return QString::fromStdString(stage);
}

QString lossName(RobustLoss l) {
    switch (l) {
        case RobustLoss::None:
            return QCoreApplication::translate("Results", "none");
        case RobustLoss::Huber:
            return QCoreApplication::translate("Results", "Huber");
        case RobustLoss::Cauchy:
            return QCoreApplication::translate("Results", "Cauchy");
    }
    return {};
}

QString ctResidualName(CtResidual r) {
    switch (r) {
        case CtResidual::Entries:
            return QCoreApplication::translate("Results", "tensor entries");
        case CtResidual::PerSample:
            return QCoreApplication::translate("Results", "per-sample C_T, as in the paper");
    }
    return {};
}

QString objectiveWithResidual(const CalibrationResult& r) {
    if (r.objective != Objective::CT || !r.ct_residual) return objectiveName(r);
    return QCoreApplication::translate("Results", "%1 (residual: %2)")
        .arg(objectiveName(r), ctResidualName(*r.ct_residual));
}

QString fitDescription(const CalibrationResult& r) {
    return QCoreApplication::translate("Results", "Model: %1; objective: %2; pipeline: %3")
        .arg(modelName(r.model), objectiveWithResidual(r), pipelineName(r.pipeline_used));
}

namespace {
QString iterationsText(int n) {
    return QCoreApplication::translate("Results", "%n iteration(s)", nullptr, n);
}

QString evaluationsText(int n) {
    return QCoreApplication::translate("Results", "%n evaluation(s)", nullptr, n);
}
}  // namespace

// A stage of a fast fit takes well under 10 ms: "0.00 s" would say it took no time at all.
QString durationText(double seconds) {
    if (!(seconds > 0.0)) return {};  // not measured
    if (seconds >= 1.0)
        return QCoreApplication::translate("Results", "%1 s").arg(QString::number(seconds, 'f', 2));
    const double ms = seconds * 1e3;
    if (ms < 0.1) return QCoreApplication::translate("Results", "under 0.1 ms");
    return QCoreApplication::translate("Results", "%1 ms")
        .arg(QString::number(ms, 'f', ms < 10.0 ? 1 : 0));
}

QStringList solverSummaryLines(const CalibrationResult& r) {
    QStringList out;
    QString pipeline = pipelineName(r.pipeline_used);
    if (r.pipeline_requested != r.pipeline_used)
        pipeline += QCoreApplication::translate("Results", " (requested: %1)")
                        .arg(pipelineName(r.pipeline_requested));
    out << QCoreApplication::translate("Results", "Pipeline: %1").arg(pipeline);
    if (r.pipeline_reason)
        out << QCoreApplication::translate("Results", "Why: %1").arg(pipelineReasonText(r));
    out << QCoreApplication::translate("Results", "Model: %1; objective: %2")
               .arg(modelName(r.model), objectiveWithResidual(r));
    // The robust loss and the validation the settings asked for (the outliers: a warning).
    const QString unit = QString::fromUtf8(r.model == ModelKind::Paper ? "nT/m" : "nT");
    if (r.loss != RobustLoss::None)
        out << QCoreApplication::translate("Results",
                                           "Robust loss: %1, scaled by the MAD noise %2 %3")
                   .arg(lossName(r.loss), num(r.robust_scale), unit);
    else
        out << QCoreApplication::translate("Results", "Robust loss: none (least squares)");
    out << (r.balance == Balance::Cells
                ? QCoreApplication::translate("Results", "Balance attitudes: equal attitude cells")
                : QCoreApplication::translate("Results", "Balance attitudes: none"));
    if (r.validation && r.validation->folds >= 2)
        out << QCoreApplication::translate(
                   "Results",
                   "Validation: %1 folds by attitude; in-sample RMS %2 %3, held out %4 %3")
                   .arg(r.validation->folds)
                   .arg(num(r.validation->in_sample_rms),
                        QString::fromStdString(r.validation->unit),
                        num(r.validation->held_out_rms));
    else
        out << QCoreApplication::translate("Results", "Validation: not run");
    if (r.wall_seconds > 0.0)
        out << QCoreApplication::translate("Results", "Samples: %1; seed: %2; wall time: %3")
                   .arg(r.samples)
                   .arg(qulonglong(r.seed))
                   .arg(durationText(r.wall_seconds));
    else
        out << QCoreApplication::translate("Results", "Samples: %1; seed: %2")
                   .arg(r.samples)
                   .arg(qulonglong(r.seed));
    for (const StageSummary& s : r.stages) {
        QString line =
            s.seconds > 0.0
                ? QCoreApplication::translate("Results", "Stage %1: %2, %3, cost %4 -> %5, %6")
                      .arg(stageName(s.stage), iterationsText(s.iterations),
                           evaluationsText(s.evaluations), num(s.initial_cost), num(s.final_cost),
                           durationText(s.seconds))
                : QCoreApplication::translate("Results", "Stage %1: %2, %3, cost %4 -> %5")
                      .arg(stageName(s.stage), iterationsText(s.iterations),
                           evaluationsText(s.evaluations), num(s.initial_cost), num(s.final_cost));
        // Why it stopped, in words; the solver library's own text is in solverDetailLines().
        if (s.stop)
            line += "; " + messageText(*s.stop);
        else
            line += s.converged
                        ? QCoreApplication::translate("Results", "; finished")
                        : QCoreApplication::translate("Results", "; stopped before converging");
        out << line;
    }
    out << QCoreApplication::translate(
               "Results", "Final cost %1; Jacobian condition number %2; noise sigma %3 %4")
               .arg(num(r.final_cost), num(r.condition_number), num(r.noise_sigma),
                    QString::fromUtf8(noiseSigmaUnit(r)));
    if (r.invariant_constant)
        out << QCoreApplication::translate("Results", "Estimated invariant constant c = %1")
                   .arg(num(*r.invariant_constant));
    return out;
}

// The stages' own texts (the solver library's termination text, core's notes), as the CLI
// and the calibration file keep them: details for a tooltip, in English.
QStringList solverDetailLines(const CalibrationResult& r) {
    QStringList out;
    for (const StageSummary& s : r.stages)
        if (!s.message.empty())
            out << QStringLiteral("%1: %2").arg(QString::fromStdString(s.stage),
                                                QString::fromStdString(s.message));
    return out;
}

}  // namespace tensorcal::ui
