// SPDX-License-Identifier: GPL-3.0-or-later
#include "text/warning_text.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <QStringList>
#include <vector>

namespace tensorcal::ui {
namespace {

// What a placeholder of a format matches: printf's %g / %f numbers, an integer, a parameter
// of the DA box (boundName in calibration_paper.cpp), a pipeline id, or free text (a Ceres
// message).
const char* capturePattern(char kind) {
    switch (kind) {
        case 'n':
            return R"(([-+]?(?:[0-9]+\.?[0-9]*(?:e[-+]?[0-9]+)?|inf|nan)))";
        case 'i':
            return "([0-9]+)";
        case 'b':
            return R"((c|[PQ][0-9](?:\[[0-9]\])+))";
        case 'p':
            return "(default|linear|lm|da-lm)";
        default:
            return "(.+)";
    }
}

struct Format {
    const char* source;  // the English with %1, %2 where core puts its values
    const char* kinds;   // one capturePattern kind per placeholder, in order
};

// Core's warning formats, word for word (calibration_paper.cpp, calibration_scalar.cpp,
// calibration_lm.cpp, trust_region.cpp, positioning_locate.cpp).
const Format kFormats[] = {
    // Calibration.
    {QT_TRANSLATE_NOOP("Warnings",
                       "objective i1: I1 of the measured, non-symmetric tensor is 0 on a large "
                       "set where the tensor is not 0; LM often stalls in these spurious minima "
                       "(ct converges)"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings",
                       "dragonfly result at the bound of %1 (box [%2, %3] in scaled units): "
                       "consider wider DA bounds"),
     "bnn"},
    {QT_TRANSLATE_NOOP("Warnings",
                       "standard deviations from the components residual (the invariant "
                       "residual is not differentiable where the tensor is 0)"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings",
                       "no total field given (--field) and no f_ref column: F = median |B| = %1 "
                       "nT, so the absolute scale of the sensor is not determined"),
     "n"},
    {QT_TRANSLATE_NOOP("Warnings",
                       "ellipsoid fit failed (readings do not span an ellipsoid): LM starts from "
                       "a sphere"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings",
                       "pipeline '%1' does not apply to the scalar model: LM from the ellipsoid "
                       "fit"),
     "p"},
    // The LM's status when it did not converge.
    {QT_TRANSLATE_NOOP("Warnings", "LM stopped at the iteration limit (%1)"), "i"},
    {QT_TRANSLATE_NOOP("Warnings", "Jacobian not finite during LM"), ""},
    {QT_TRANSLATE_NOOP("Warnings", "LM failed: %1"), "t"},
    // Positioning.
    {QT_TRANSLATE_NOOP("Warnings",
                       "gradient signal over one baseline (%1 nT) is under 20 times the noise "
                       "(%2 nT): the target is too far for the baseline"),
     "nn"},
    {QT_TRANSLATE_NOOP("Warnings",
                       "no calibration and no background log: uncorrected sensor errors enter "
                       "the gradient directly"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings",
                       "tensor ill-conditioned (condition %1): the moment is nearly "
                       "perpendicular to the line of sight (dead zone)"),
     "n"},
    {QT_TRANSLATE_NOOP("Warnings",
                       "target within %1 baselines: closed-form finite-difference error ~%2 m"),
     "nn"},
    {QT_TRANSLATE_NOOP("Warnings",
                       "STAR (4 C_T / |grad C_T|) needs the tensor at several points and this "
                       "log has one array position: range bracketed from NSS and |B| (within a "
                       "factor of 2), no position"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings", "closed-form truncation error expected ~%1 m (2.3 (L/r)^2 r)"),
     "n"},
    {QT_TRANSLATE_NOOP("Warnings", "one sample: noise estimated from the fit residual"), ""},
    {QT_TRANSLATE_NOOP("Warnings",
                       "the data do not determine the position (singular fit Jacobian)"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings", "position poorly determined: sd %1 m at %2 m"), "nn"},
    {QT_TRANSLATE_NOOP("Warnings",
                       "z sign ambiguous: the mirror position (z = %1 m) fits within 3 sigma of "
                       "the noise (the array is planar; a background log resolves it)"),
     "n"},
    {QT_TRANSLATE_NOOP("Warnings",
                       "fit residual %1 nT is %2 times the noise: the data do not fit one dipole "
                       "(sensor errors, a second source, or motion)"),
     "nn"},
    // Positioning status messages (why the logs give no input, why locate gave no result).
    {QT_TRANSLATE_NOOP("Warnings",
                       "a two-pass log cannot be split by segment for positioning: log target "
                       "and background as separate files"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings",
                       "the log has a segment column with \"background\" but no segment named "
                       "\"target\""),
     ""},
    {QT_TRANSLATE_NOOP("Warnings", "the background log's layout differs from the target log's"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings", "the background log has no sample with every sensor measured"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings",
                       "no target sample with every sensor measured (segment \"target\")"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings", "positioning needs a four-sensor tensor array (layout=cross)"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings", "no target samples"), ""},
    {QT_TRANSLATE_NOOP("Warnings", "the correction has fewer than 4 sensors"), ""},
    {QT_TRANSLATE_NOOP("Warnings", "target readings are not finite"), ""},
    {QT_TRANSLATE_NOOP("Warnings",
                       "range from invariants needs the anomaly: give a background log (or a "
                       "\"background\" segment)"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings",
                       "the closed form needs the anomaly B: give a background log (or a "
                       "\"background\" segment), or use the fit"),
     ""},
    {QT_TRANSLATE_NOOP("Warnings", "the tensor is singular: no closed-form position"), ""},
    {QT_TRANSLATE_NOOP("Warnings", "cancelled"), ""},
    {QT_TRANSLATE_NOOP("Warnings", "the dipole fit found no solution"), ""},
};

// The anchored expression of a format: its text literal, each %k a capture of its kind.
QRegularExpression expressionOf(const Format& f) {
    QString pattern = QRegularExpression::escape(QString::fromUtf8(f.source));
    for (int k = 0; f.kinds[k] != '\0'; ++k)
        pattern.replace(QStringLiteral("\\%") + QString::number(k + 1),
                        QString::fromLatin1(capturePattern(f.kinds[k])));
    return QRegularExpression(QRegularExpression::anchoredPattern(pattern));
}

struct Compiled {
    const Format* format;
    QRegularExpression expression;
};

const std::vector<Compiled>& compiled() {
    static const std::vector<Compiled> all = [] {
        std::vector<Compiled> out;
        for (const Format& f : kFormats) out.push_back({&f, expressionOf(f)});
        return out;
    }();
    return all;
}

// All placeholders at once, so a captured value that holds a '%' is not substituted again.
QString filled(const QString& text, const QStringList& v) {
    switch (v.size()) {
        case 0:
            return text;
        case 1:
            return text.arg(v[0]);
        case 2:
            return text.arg(v[0], v[1]);
        default:
            return text.arg(v[0], v[1], v[2]);
    }
}

}  // namespace

QString warningText(const std::string& core_text) {
    const QString core = QString::fromStdString(core_text);
    for (const Compiled& c : compiled()) {
        const QRegularExpressionMatch m = c.expression.match(core);
        if (!m.hasMatch()) continue;
        QStringList values = m.capturedTexts();
        values.removeFirst();
        // Shown translated only when the English put back together is core's text.
        if (filled(QString::fromUtf8(c.format->source), values) != core) return core;
        return filled(QCoreApplication::translate("Warnings", c.format->source), values);
    }
    return core;
}

}  // namespace tensorcal::ui
