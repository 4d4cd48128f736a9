// SPDX-License-Identifier: GPL-3.0-or-later
// One outcome per calibration, and the warnings that explain it.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "calibration/calibration_internal.h"

namespace tensorcal {

const char* toString(CalibrationOutcome o) {
    switch (o) {
        case CalibrationOutcome::Calibrated:
            return "calibrated";
        case CalibrationOutcome::NotIdentifiable:
            return "not_identifiable";
        case CalibrationOutcome::NotConverged:
            return "not_converged";
        case CalibrationOutcome::MadeWorse:
            return "made_worse";
        case CalibrationOutcome::Cancelled:
            return "cancelled";
        case CalibrationOutcome::Failed:
            return "failed";
    }
    return "failed";
}

bool parseOutcome(const std::string& text, CalibrationOutcome* out) {
    for (CalibrationOutcome o :
         {CalibrationOutcome::Calibrated, CalibrationOutcome::NotIdentifiable,
          CalibrationOutcome::NotConverged, CalibrationOutcome::MadeWorse,
          CalibrationOutcome::Cancelled, CalibrationOutcome::Failed})
        if (text == toString(o)) {
            *out = o;
            return true;
        }
    return false;
}

const char* toString(RobustLoss l) {
    switch (l) {
        case RobustLoss::None:
            return "none";
        case RobustLoss::Huber:
            return "huber";
        case RobustLoss::Cauchy:
            return "cauchy";
    }
    return "none";
}

bool parseRobustLoss(const std::string& text, RobustLoss* out) {
    for (RobustLoss l : {RobustLoss::None, RobustLoss::Huber, RobustLoss::Cauchy})
        if (text == toString(l)) {
            *out = l;
            return true;
        }
    return false;
}

namespace {
// Worse in RMS and in median: one large-but-honest outlier left by a robust fit, or rounding
// on data that needed no correction, does not make a good fit "made worse". The absolute
// margin (nT or nT/m) is far below any digitiser's step and far above double rounding
// (noise-free data: 5e-12 -> 7e-12 nT is rounding, not a worse fit).
bool worse(const ResidualStats& before, const ResidualStats& after) {
    const double rel = 1e-9, abs = 1e-9;
    return after.rms > before.rms * (1.0 + rel) + abs && after.p50 > before.p50 * (1.0 + rel) + abs;
}
}  // namespace

CalibrationOutcome decideOutcome(const CalibrationResult& r) {
    switch (r.status.code) {
        case StatusCode::Cancelled:
            return CalibrationOutcome::Cancelled;
        case StatusCode::BadInput:
        case StatusCode::IoError:
            return CalibrationOutcome::Failed;
        case StatusCode::NotIdentifiable:
            return CalibrationOutcome::NotIdentifiable;
        default:
            break;
    }
    if (!r.identifiable) return CalibrationOutcome::NotIdentifiable;
    const bool tensor = !r.before.empty();
    if ((tensor && worse(r.ct_before, r.ct_after)) ||
        (r.model != ModelKind::Paper && worse(r.field_before, r.field_after)))
        return CalibrationOutcome::MadeWorse;
    for (const StageSummary& s : r.stages)
        if (!s.converged) return CalibrationOutcome::NotConverged;
    if (r.status.code == StatusCode::NotConverged) return CalibrationOutcome::NotConverged;
    return CalibrationOutcome::Calibrated;
}

}  // namespace tensorcal

namespace tensorcal::detail {

void addWarning(CalibrationResult& r, Message m) {
    r.warnings.push_back(std::move(m));
}

void warnImprecise(CalibrationResult& r, const std::vector<Parameter>& params,
                   const std::vector<bool>& imprecise) {
    std::ostringstream list;
    int n = 0;
    for (std::size_t j = 0; j < params.size() && j < imprecise.size(); ++j) {
        if (!imprecise[j]) continue;
        const Parameter& p = params[j];
        const bool offset = !p.name.empty() && p.name[0] == 'Q';
        list << (n++ ? ", " : "") << p.name << " = " << p.value << " +- " << p.sd
             << (offset ? " nT" : "");
    }
    if (n == 0) return;
    addWarning(r, makeMessage(MessageCode::CalImprecise,
                              {MessageArg::count("n", n), MessageArg::str("list", list.str())}));
}

void finishOutcome(CalibrationResult& r) {
    r.outcome = decideOutcome(r);
    if (r.outcome == CalibrationOutcome::MadeWorse) {
        const bool tensor = !r.before.empty() && worse(r.ct_before, r.ct_after);
        const ResidualStats& b = tensor ? r.ct_before : r.field_before;
        const ResidualStats& a = tensor ? r.ct_after : r.field_after;
        const char* unit = tensor ? "nT/m" : "nT";
        const Message m =
            makeMessage(MessageCode::CalMadeWorse,
                        {MessageArg::str("quantity", tensor ? "C_T" : "| |B| - F |"),
                         MessageArg::num("after", a.rms, unit),
                         MessageArg::num("before", b.rms, unit), MessageArg::str("unit", unit)});
        if (r.status.ok()) r.status = Status::error(StatusCode::NotConverged, m);
        addWarning(r, m);
    } else if (r.outcome == CalibrationOutcome::NotConverged) {
        for (const StageSummary& s : r.stages) {
            if (s.converged) continue;
            const Message m = makeMessage(
                MessageCode::CalNotConverged,
                {MessageArg::str("stage", s.stage),
                 // The coded reason where the stage has one: the library's text is details.
                 s.stop ? MessageArg::nested("reason", {*s.stop})
                        : MessageArg::str("reason", s.message)});
            if (r.status.ok()) r.status = Status::error(StatusCode::NotConverged, m);
            addWarning(r, m);
            break;
        }
    }
}

}  // namespace tensorcal::detail

namespace tensorcal::detail {

void warnOutliers(CalibrationResult& r, const CalibrationData& data, double sigma,
                  const char* unit) {
    if (r.outliers.empty()) return;
    const bool lines = data.line.size() == data.measured_nT.size();
    std::ostringstream list;
    const std::size_t shown = std::min<std::size_t>(20, r.outliers.size());
    for (std::size_t k = 0; k < shown; ++k) {
        const int i = r.outliers[k];
        list << (k ? ", " : "") << (lines ? data.line[std::size_t(i)] : std::int64_t(i) + 1);
    }
    if (shown < r.outliers.size()) list << ", ...";
    const std::string where = std::string(lines ? "log lines" : "samples") +
                              (shown < r.outliers.size() ? " (first 20)" : "");
    addWarning(
        r, makeMessage(MessageCode::CalOutliers,
                       {MessageArg::count("n", std::int64_t(r.outliers.size())),
                        MessageArg::num("sigma", sigma, unit), MessageArg::str("unit", unit),
                        MessageArg::str("loss", toString(r.loss)), MessageArg::str("where", where),
                        MessageArg::str("list", list.str())}));
}

}  // namespace tensorcal::detail

namespace tensorcal::detail {

double ctGaussNewtonReduction(const PaperData& d, const double* x,
                              const std::vector<double>* weights) {
    long rows = 0;
    const Eigen::MatrixXd G = paperLinearGram(d, true, x, &rows, weights);
    const int p = kPaperParams;
    const double rr = G(p, p);
    if (!(rr > 0.0)) return 0.0;
    const Eigen::VectorXd b = G.col(p).head(p);
    const Eigen::VectorXd step = G.topLeftCorner(p, p).completeOrthogonalDecomposition().solve(b);
    return std::clamp(b.dot(step) / rr, 0.0, 1.0);
}

}  // namespace tensorcal::detail
