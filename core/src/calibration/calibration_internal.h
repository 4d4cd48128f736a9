// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Pieces shared by the calibration pipelines (not part of the public API).
#include <ceres/ceres.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "calibration/covariance.h"
#include "calibration/linear_compression.h"
#include "calibration/objectives.h"
#include "calibration/robust.h"
#include "tensorcal/calibration.h"

namespace tensorcal::detail {

// Forwards progress to the caller and answers "stop?" (cancel flag or callback said no).
class ProgressSink {
  public:
    explicit ProgressSink(const CalibrationOptions& o) : o_(o) {}
    // Reports a stage-local fraction mapped into [begin, end) of the whole pipeline.
    bool report(const std::string& stage, int it, int its, double cost, double local_fraction);
    void setSpan(double begin, double end) { begin_ = begin, end_ = end; }
    bool stopped() const { return stopped_ || (o_.cancel && o_.cancel->load()); }

  private:
    const CalibrationOptions& o_;
    double begin_ = 0.0, end_ = 1.0;
    bool stopped_ = false;
};

// A least-squares problem whose parameter blocks live inside it (stable addresses).
struct LsProblem {
    LsProblem() = default;
    explicit LsProblem(const ceres::Problem::Options& options) : problem(options) {}
    ceres::Problem problem;
    std::vector<double*> blocks;  // in parameter-vector order
    std::vector<int> sizes;
    // Every residual is linear in the parameters: LM then runs on the QR-compressed problem
    // (linear_compression.h), the same steps at a cost independent of the sample count.
    bool linear = false;
    // Optional fast compression for a linear problem from its structure; false (e.g. J not
    // well conditioned) falls back to the generic compressLinear.
    std::function<bool(LinearCompression*)> compress;
    int paramCount() const;
};

// The paper model's problem: blocks x3 (12), x4 (12) and, when with_c, c (1).
class PaperProblem : public LsProblem {
  public:
    PaperProblem(const PaperData& data, Objective objective, bool with_c, bool analytic,
                 CtResidual ct_residual = CtResidual::Entries);
    // blocks and compress point into this object: it must stay where it was built.
    PaperProblem(PaperProblem&&) = delete;
    PaperProblem& operator=(PaperProblem&&) = delete;
    double x[kPaperParams + 1] = {};

  private:
    void setStructuredCompression(const PaperData& data, bool entries);
};

struct LmOutcome {
    Status status;  // Ok, Cancelled or NotConverged
    StageSummary stage;
};

// Levenberg-Marquardt with tight tolerances, DENSE_QR, progress and cancel per iteration.
LmOutcome runLm(LsProblem& ls, const CalibrationOptions& options, ProgressSink& progress);

// Residuals and Jacobian at the current parameters: SSR, residual count and the R factor.
struct Evaluation {
    double ssr = 0.0;
    long residuals = 0;
    std::vector<double> values;
};
Evaluation evaluate(LsProblem& ls, RFactor* jacobian);

// Closed-form solution of the components objective (uniform field), scaled units.
// Returns false when a design matrix is rank deficient (minimum-norm solution then).
bool solveComponentsLinear(const PaperData& data, double x[kPaperParams]);

// R factor of the components objective's Jacobian (block diagonal, built from 4-column blocks).
// With weights, the rows of each pair scaled by sqrt(w) (the robust fit's covariance).
void componentsRFactor(const PaperData& data, RFactor* rf, const PairWeights* w = nullptr);

PaperData makePaperData(const CalibrationData& data);

// Per-model entry points (data and options already validated).
CalibrationResult calibratePaper(const CalibrationData& data, const CalibrationOptions& options);
CalibrationResult calibrateScalar(const CalibrationData& data, const CalibrationOptions& options);
CalibrationResult calibrateFull(const CalibrationData& data, const CalibrationOptions& options);

// Outcome and its messages (outcome.cpp). addWarning keeps the Message and its English.
void addWarning(CalibrationResult& r, Message m);
// One warning naming the imprecise parameters with their values and sds.
void warnImprecise(CalibrationResult& r, const std::vector<Parameter>& params,
                   const std::vector<bool>& imprecise);
// Sets r.outcome (decideOutcome) and, for made_worse and not_converged, the status and a
// warning that says so.
void finishOutcome(CalibrationResult& r);
// The outliers' warning: the first 20 as log lines (data.line) or sample numbers.
void warnOutliers(CalibrationResult& r, const CalibrationData& data, double sigma,
                  const char* unit);

// Uniform field: the fraction of 0.5 sum C_T^2 that one Gauss-Newton step from x would remove
// (C_T^2 is linear least squares in the 7 tensor entries). Near 0 at a minimum of the C_T cost;
// near 1 where an invariant objective stalled in a spurious minimum (I1 = 0, C_T large).
// With the robust stage's weights, of the weighted sum its minimum is of.
double ctGaussNewtonReduction(const PaperData& d, const double* x,
                              const std::vector<double>* weights = nullptr);

// Parameter names for sensor s (0-based): "P3[0][1]" ... "Q3[2]".
std::vector<std::string> sensorParamNames(int sensor);

// The status of a result that is not identifiable: "not identifiable: " and the verdict.
inline Status notIdentifiable(const std::vector<Message>& verdict) {
    return Status::error(
        StatusCode::NotIdentifiable,
        makeMessage(MessageCode::CalNotIdentifiable, {MessageArg::nested("verdict", verdict)}));
}

}  // namespace tensorcal::detail
