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
void componentsRFactor(const PaperData& data, RFactor* rf);

PaperData makePaperData(const CalibrationData& data);

// Per-model entry points (data and options already validated).
CalibrationResult calibratePaper(const CalibrationData& data, const CalibrationOptions& options);
CalibrationResult calibrateScalar(const CalibrationData& data, const CalibrationOptions& options);
CalibrationResult calibrateFull(const CalibrationData& data, const CalibrationOptions& options);

// Parameter names for sensor s (0-based): "P3[0][1]" ... "Q3[2]".
std::vector<std::string> sensorParamNames(int sensor);

// The status of a result that is not identifiable: "not identifiable: " and the verdict.
inline Status notIdentifiable(const std::vector<Message>& verdict) {
    return Status::error(
        StatusCode::NotIdentifiable,
        makeMessage(MessageCode::CalNotIdentifiable, {MessageArg::nested("verdict", verdict)}));
}

}  // namespace tensorcal::detail
