// SPDX-License-Identifier: GPL-3.0-or-later
#include "acquire/guide_text.h"

#include <QCoreApplication>
#include <QStringList>
#include <cstdio>

namespace tensorcal::ui {
namespace {
// Numbers printed as core prints them (printf rounds halves to even, QString::number up).
QString printed(const char* format, double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, format, v);
    return QString::fromLatin1(buf);
}
QString number(double v) {
    return printed("%g", v);
}
QString fixed0(double v) {
    return printed("%.0f", v);
}
QString fixed1(double v) {
    return printed("%.1f", v);
}
QString fixed2(double v) {
    return printed("%.2f", v);
}
QString degrees(double v) {
    return number(v) + QChar(0x00b0);
}
QString percent(double fraction) {
    return fixed0(100.0 * fraction) + QStringLiteral(" %");
}
}  // namespace

QString guideStepText(const ProcedurePlan& plan, int index) {
    const StepDescription d = describeStep(plan, index);
    if (d.of == 0) return QCoreApplication::translate("Guide", "The plan has no steps.");
    const QString heading = degrees(d.step.heading_deg), hold = number(d.hold_s);
    const QString action =
        d.new_tilt ? QCoreApplication::translate(
                         "Guide",
                         "tilt the vertical axis to %1 about %2, turn the table to %3, hold %4 s.")
                         .arg(degrees(d.step.tilt_deg),
                              d.step.tilt_axis == 1 ? QStringLiteral("y") : QStringLiteral("x"),
                              heading, hold)
                   : QCoreApplication::translate("Guide", "turn the table to %1, hold %2 s.")
                         .arg(heading, hold);
    const QString number_text = QString::number(d.number), of = QString::number(d.of);
    if (d.pass == 'A')
        return QCoreApplication::translate("Guide", "Pass A (sensors at 1 & 3), step %1 of %2: %3")
            .arg(number_text, of, action);
    if (d.pass == 'B')
        return QCoreApplication::translate("Guide", "Pass B (sensors at 2 & 4), step %1 of %2: %3")
            .arg(number_text, of, action);
    return QCoreApplication::translate("Guide", "Step %1 of %2: %3").arg(number_text, of, action);
}

QString guideInstructionText(const ProcedurePlan& plan, const GuideState& g) {
    if (plan.steps.empty()) return QCoreApplication::translate("Guide", "The plan has no steps.");
    QString text;
    if (g.finished) {
        text =
            QCoreApplication::translate("Guide", "All %1 steps recorded: open the Calibrate tab.")
                .arg(plan.totalSteps());
    } else {
        text = QCoreApplication::translate("Guide", "Next: %1").arg(guideStepText(plan, g.step));
        if (g.change_sensors)
            text =
                QCoreApplication::translate(
                    "Guide",
                    "Pass A done. Move the sensors to positions 2 & 4, then repeat the steps. %1")
                    .arg(text);
    }
    if (g.hold_countdown)
        text = QCoreApplication::translate("Guide", "Hold still: %1 of %2 s. %3")
                   .arg(fixed1(g.held_s), fixed0(plan.hold_s), text);
    return text;
}

QString guideVerdictText(const ProcedureAssessment& a) {
    if (a.enough)
        return QCoreApplication::translate(
                   "Guide",
                   "Enough data: %1 orientations, coverage %2, quick calibration identifiable "
                   "(max C_T %3 -> %4 nT/m).")
            .arg(QString::number(a.orientations), percent(a.coverage.fraction()),
                 fixed0(a.ct_before_max), fixed2(a.ct_after_max));
    QStringList missing;
    if (!a.calibrated)
        missing << QCoreApplication::translate(
                       "Guide", "the quick calibration needs at least %1 orientations")
                       .arg(kQuickCalibrationOrientations);
    else if (!a.identifiable)
        missing << QCoreApplication::translate(
            "Guide", "the quick calibration is not identifiable yet (turn about another axis)");
    if (a.orientations < a.min_orientations)
        missing << QCoreApplication::translate("Guide", "%1 orientations needed, %2 recorded")
                       .arg(a.min_orientations)
                       .arg(a.orientations);
    if (a.coverage.fraction() < a.min_coverage)
        missing << QCoreApplication::translate("Guide", "coverage %1 of the %2 needed")
                       .arg(percent(a.coverage.fraction()), percent(a.min_coverage));
    // The list's separator is the language's ("; " in English).
    return QCoreApplication::translate("Guide", "Not enough data yet: %1.")
        .arg(missing.join(QCoreApplication::translate("Guide", "; ")));
}

}  // namespace tensorcal::ui
