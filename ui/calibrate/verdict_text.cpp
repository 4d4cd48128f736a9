// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/verdict_text.h"

#include <QCoreApplication>
#include <QStringList>
#include <cstdio>

namespace tensorcal::ui {
namespace {

// The English source of a QT_TRANSLATE_NOOP string, or its translation.
class Words {
  public:
    explicit Words(bool translated) : translated_(translated) {}
    bool translated() const { return translated_; }
    QString operator()(const char* source) const {
        return translated_ ? QCoreApplication::translate("Results", source)
                           : QString::fromUtf8(source);
    }

  private:
    bool translated_;
};

// The translation when the English composition is core's text, else core's text.
template <class Compose>
QString translatedIfCore(const std::string& core_text, Compose compose) {
    const QString core = QString::fromStdString(core_text);
    if (core.isEmpty() || compose(Words(false)) != core) return core;
    return compose(Words(true));
}

QString number(double v) {  // as an std::ostream prints a double: "%g"
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return QString::fromLatin1(buf);
}

// Core's ids of objectives and pipelines, which its reasons quote: English keeps the id, a
// translation names the thing.
[[maybe_unused]] const char* const kIds[] = {
    QT_TRANSLATE_NOOP("Ids", "components"), QT_TRANSLATE_NOOP("Ids", "ct"),
    QT_TRANSLATE_NOOP("Ids", "i1"), QT_TRANSLATE_NOOP("Ids", "lm"),
    QT_TRANSLATE_NOOP("Ids", "da-lm")};
QString idText(const Words& w, const char* id) {
    return w.translated() ? QCoreApplication::translate("Ids", id) : QString::fromLatin1(id);
}

QString undeterminedText(const Words& w, const std::vector<const Parameter*>& params) {
    std::vector<std::string> names;
    std::vector<bool> determined;
    for (const Parameter* p : params) {
        names.push_back(p->name);
        determined.push_back(p->determined);
    }
    QStringList parts;
    for (const UndeterminedGroup& g : undeterminedGroups(names, determined)) {
        const QString sensor = QString::fromStdString(g.sensor);
        if (g.column >= 0) {
            const QString axis(QChar::fromLatin1("xyz"[g.column]));
            parts << w(QT_TRANSLATE_NOOP("Results",
                                         "the %1 column of P%2 cannot be separated from Q%2 (the "
                                         "field's %1 component hardly varies: rotations about %1 "
                                         "only?)"))
                         .arg(axis, sensor);
            continue;
        }
        QStringList list;
        for (const std::string& n : g.names) list << QString::fromStdString(n);
        const QString joined = list.join(w(QT_TRANSLATE_NOOP("Results", ", ")));
        parts << (sensor.isEmpty()
                      ? w(QT_TRANSLATE_NOOP("Results", "%1 not determined")).arg(joined)
                      : w(QT_TRANSLATE_NOOP("Results", "sensor %1: %2 not determined"))
                            .arg(sensor, joined));
    }
    return parts.join(w(QT_TRANSLATE_NOOP("Results", "; ")));
}

// "; " joins the verdict's clauses, in the language's punctuation.
QString clauses(const Words& w, const QString& a, const QString& b) {
    return w(QT_TRANSLATE_NOOP("Results", "%1; %2")).arg(a, b);
}

std::vector<const Parameter*> ofSensor(const CalibrationResult& r, int sensor) {
    std::vector<const Parameter*> out;
    for (const Parameter& p : r.parameters)
        if (p.sensor == sensor) out.push_back(&p);
    return out;
}

// The scalar fit's clause for one sensor (the scalar model, and the full model's sensor 1).
QString scalarClause(const Words& w, const CalibrationResult& r, int sensor) {
    const std::vector<const Parameter*> params = ofSensor(r, sensor);
    bool all = true;
    for (const Parameter* p : params) all = all && p->determined;
    const QString fit =
        all ? w(QT_TRANSLATE_NOOP("Results",
                                  "sensor %1: offset, scale and non-orthogonality determined "
                                  "(condition number %2)"))
                  .arg(QString::number(sensor + 1), number(r.condition_number))
            : undeterminedText(w, params);
    return clauses(w, fit,
                   w(QT_TRANSLATE_NOOP("Results",
                                       "its rotation is not observable from |B| (P reported upper "
                                       "triangular, in the sensor's own x axis and x-y plane)")));
}

QString composeVerdict(const Words& w, const CalibrationResult& r) {
    if (r.too_few_samples) {
        const SampleShortfall& s = *r.too_few_samples;
        const char* source =
            r.model == ModelKind::Paper
                ? QT_TRANSLATE_NOOP("Results",
                                    "%1 complete samples for %2 parameters: at least %3 needed")
                : QT_TRANSLATE_NOOP("Results", "%1 samples for %2 parameters: at least %3 needed");
        return w(source).arg(s.samples).arg(s.parameters).arg(s.needed);
    }
    if (r.parameters.empty()) return {};
    switch (r.model) {
        case ModelKind::Paper: {
            const int p = static_cast<int>(r.parameters.size());
            if (r.identifiable)
                return w(QT_TRANSLATE_NOOP("Results",
                                           "all %1 parameters determined (rank %2 of "
                                           "%1, condition number %3)"))
                    .arg(QString::number(p), QString::number(r.rank), number(r.condition_number));
            std::vector<const Parameter*> all;
            for (const Parameter& q : r.parameters) all.push_back(&q);
            return w(QT_TRANSLATE_NOOP("Results", "%1 (rank %2 of %3)"))
                .arg(undeterminedText(w, all), QString::number(r.rank), QString::number(p));
        }
        case ModelKind::Scalar:
            return scalarClause(w, r, r.parameters.front().sensor);
        case ModelKind::Full: {
            QString text = scalarClause(w, r, 0);
            for (int s = 1; s < 4; ++s) {
                const std::vector<const Parameter*> params = ofSensor(r, s);
                const QString missing = undeterminedText(w, params);
                if (!missing.isEmpty()) text = clauses(w, text, missing);
            }
            return clauses(w, text,
                           w(QT_TRANSLATE_NOOP("Results",
                                               "sensors 2-4 aligned to sensor 1 (the "
                                               "array frame is sensor 1's frame)")));
        }
    }
    return {};
}

QString composeReason(const Words& w, const CalibrationResult& r) {
    switch (r.model) {
        case ModelKind::Scalar:
            return w(QT_TRANSLATE_NOOP(
                "Results", "scalar model: LM on |P B + Q| - F from an algebraic ellipsoid fit"));
        case ModelKind::Full:
            return w(QT_TRANSLATE_NOOP(
                "Results",
                "full model: sensor 1 by LM on |P B + Q| - F (ellipsoid-fit start), then sensors "
                "2-4 aligned to corrected sensor 1 by closed-form linear least squares (uniform "
                "field)"));
        case ModelKind::Paper:
            break;
    }
    const QString objective = idText(w, toString(r.objective));
    switch (r.pipeline_requested) {
        case Pipeline::Default:
            if (r.pipeline_used == Pipeline::Linear)  // the default for a uniform field
                return w(QT_TRANSLATE_NOOP(
                             "Results",
                             "uniform field: closed-form linear least squares on the tensor "
                             "components (the global optimum of sum C_T^2), then an LM polish on "
                             "the %1 residual"))
                    .arg(objective);
            if (r.pipeline_used == Pipeline::DALM)  // and for a non-uniform one
                return w(QT_TRANSLATE_NOOP(
                             "Results",
                             "non-uniform field: the tensor is not 0, only its invariants are "
                             "constant, so DA global search then LM on the %1 residual with the "
                             "constant c estimated (C_T is the invariant that converges; I1 of "
                             "the measured tensor has spurious minima)"))
                    .arg(objective);
            return {};
        case Pipeline::Linear:
            return w(QT_TRANSLATE_NOOP("Results", "requested: closed-form linear least squares"));
        case Pipeline::LM:
        case Pipeline::DALM:
            return w(QT_TRANSLATE_NOOP("Results", "requested: %1"))
                .arg(idText(w, toString(r.pipeline_requested)));
    }
    return {};
}

}  // namespace

QString calibrationVerdictText(const CalibrationResult& r) {
    return translatedIfCore(r.verdict, [&r](const Words& w) { return composeVerdict(w, r); });
}

QString statusMessageText(const CalibrationResult& r) {
    return translatedIfCore(r.status.message, [&r](const Words& w) -> QString {
        if (r.status.code != StatusCode::NotIdentifiable) return {};
        const QString verdict =
            w.translated() ? calibrationVerdictText(r) : QString::fromStdString(r.verdict);
        return w(QT_TRANSLATE_NOOP("Results", "not identifiable: %1")).arg(verdict);
    });
}

QString pipelineReasonText(const CalibrationResult& r) {
    return translatedIfCore(r.pipeline_reason,
                            [&r](const Words& w) { return composeReason(w, r); });
}

}  // namespace tensorcal::ui
