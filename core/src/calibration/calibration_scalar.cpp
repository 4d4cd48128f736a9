// SPDX-License-Identifier: GPL-3.0-or-later
// The scalar model (one sensor, |P B + Q| = F) and the full model (sensor 1 scalar-calibrated,
// sensors 2-4 aligned to it by linear least squares in a uniform field).
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "calibration/calibration_internal.h"
#include "calibration/full_alignment.h"
#include "calibration/noise_floor.h"
#include "calibration/validation.h"

namespace tensorcal::detail {
namespace {

constexpr int kScalarParams = 9;  // upper-triangular P (6, scaled) + Q (3)
constexpr int kUpper[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};

struct ScalarData {
    std::vector<Eigen::Vector3d> b;  // measured readings of the sensor (nT)
    std::vector<double> F;           // target total field per sample (nT)
    Eigen::Matrix3d P0 = Eigen::Matrix3d::Identity();
    Eigen::Vector3d Q0 = Eigen::Vector3d::Zero();
    double scale = 50000.0, inv_scale = 1.0 / 50000.0;
    std::vector<double> w;  // --balance cells: per-sample weight (empty = all 1)
};

// | (P0 + dP / Fs) b + Q0 + dQ | - F for the samples of one chunk.
struct ScalarChunkCost {
    const ScalarData* d;
    int begin, end;
    template <typename T>
    bool operator()(const T* x, T* r) const {
        T P[3][3];
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) P[k][j] = T(d->P0(k, j));
        for (int u = 0; u < 6; ++u) P[kUpper[u][0]][kUpper[u][1]] += x[u] * d->inv_scale;
        for (int i = begin; i < end; ++i) {
            const Eigen::Vector3d& b = d->b[i];
            T s = T(0.0);
            for (int k = 0; k < 3; ++k) {
                const T c = P[k][0] * b[0] + P[k][1] * b[1] + P[k][2] * b[2] + d->Q0[k] + x[6 + k];
                s += c * c;
            }
            using std::sqrt;
            r[i - begin] = sqrt(s) - d->F[i];
        }
        return true;
    }
};

class ScalarProblem : public LsProblem {
  public:
    // With a loss, one block per sample (Ceres applies a loss per block), each block's rows in
    // sample order either way; samples with train[i] == 0 are left out.
    explicit ScalarProblem(const ScalarData& d, ceres::LossFunction* loss = nullptr,
                           const std::vector<char>* train = nullptr)
        : LsProblem(lossOptions()) {
        blocks = {x};
        sizes = {kScalarParams};
        const int n = static_cast<int>(d.b.size());
        const bool weighted = !d.w.empty();
        const int chunk = loss || train || weighted ? 1 : 256;
        for (int b = 0; b < n; b += chunk) {
            if (train && !(*train)[std::size_t(b)]) continue;
            const int e = std::min(n, b + chunk);
            ceres::LossFunction* block_loss = loss;
            if (weighted) {  // w_i rho(r_i^2): the balance weight outside the robust loss
                scaled_.push_back(std::make_unique<ceres::ScaledLoss>(
                    loss, d.w[std::size_t(b)], ceres::DO_NOT_TAKE_OWNERSHIP));
                block_loss = scaled_.back().get();
            }
            problem.AddResidualBlock(
                new ceres::AutoDiffCostFunction<ScalarChunkCost, ceres::DYNAMIC, kScalarParams>(
                    new ScalarChunkCost{&d, b, e}, e - b),
                block_loss, x);
        }
    }
    double x[kScalarParams] = {};

  private:
    std::vector<std::unique_ptr<ceres::LossFunction>> scaled_;
    static ceres::Problem::Options lossOptions() {
        ceres::Problem::Options po;
        po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // one loss, shared
        return po;
    }
};

// |P B + Q| - F per sample at the problem's x.
std::vector<double> scalarResiduals(const ScalarData& d, const double* x) {
    std::vector<double> r(d.b.size());
    ScalarChunkCost{&d, 0, int(d.b.size())}(x, r.data());
    return r;
}

// Algebraic ellipsoid fit in units of Fs: u^T M u + 2 n^T u + d = 0 with u = b / Fs, then
// P0 with P0^T P0 = F^2 M / k (k = c^T M c - d, c the centre). Keeps P0 = I, Q0 = -centre
// (a sphere) when the quadric is not an ellipsoid.
bool ellipsoidGuess(ScalarData& d, double F) {
    const int n = static_cast<int>(d.b.size());
    Eigen::MatrixXd D(n, 10);
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d u = d.b[i] * d.inv_scale;
        D.row(i) << u.x() * u.x(), u.y() * u.y(), u.z() * u.z(), 2 * u.x() * u.y(),
            2 * u.x() * u.z(), 2 * u.y() * u.z(), 2 * u.x(), 2 * u.y(), 2 * u.z(), 1.0;
        if (!d.w.empty()) D.row(i) *= std::sqrt(d.w[std::size_t(i)]);
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(D, Eigen::ComputeThinV);
    Eigen::VectorXd v = svd.matrixV().col(9);
    Eigen::Matrix3d M;
    M << v(0), v(3), v(4), v(3), v(1), v(5), v(4), v(5), v(2);
    if (M.trace() < 0) {  // the null vector's sign is arbitrary
        M = -M;
        v = -v;
    }
    const Eigen::Vector3d nv(v(6), v(7), v(8));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
    if (es.eigenvalues().minCoeff() <= 0) return false;
    const Eigen::Vector3d c = -M.inverse() * nv;
    const double k = c.dot(M * c) - v(9);
    if (!(k > 0)) return false;
    const Eigen::Matrix3d Mn = M / k * (F * F * d.inv_scale * d.inv_scale);  // in nT units
    // Upper-triangular U with U^T U = Mn: the Cholesky factor L^T.
    Eigen::LLT<Eigen::Matrix3d> llt(Mn);
    if (llt.info() != Eigen::Success) return false;
    const Eigen::Matrix3d U = llt.matrixU();
    d.P0 = U;
    d.Q0 = -U * (c * d.scale);
    return true;
}

struct ScalarFit {
    Status status;
    SensorCorrection correction, sd;
    std::vector<Parameter> parameters;
    std::vector<double> field_before, field_after;
    FieldUsed field;
    double sigma = 0.0, condition = 0.0, final_cost = 0.0;
    // Covariance of the 9 fitted values (upper P in units of 1 / scale, Q in nT) and the scale.
    Eigen::MatrixXd covariance;
    double scale = 1.0;
    bool identifiable = true;
    std::vector<Message> verdict;
    std::optional<SampleShortfall> too_few_samples;
    StageSummary stage;
    std::optional<StageSummary> robust_stage;
    std::vector<Message> messages;
    std::vector<bool> imprecise;
    double robust_scale = 0.0;
    std::vector<int> outliers;
    std::optional<ValidationSummary> validation;
    int balance_cells = 0;
};

// K-fold by attitude: each fold refit by LM (the same loss) from the full solution.
std::optional<ValidationSummary> validateScalar(const CalibrationData& data, const ScalarData& d,
                                                int sensor, const double* x,
                                                ceres::LossFunction* loss,
                                                const std::vector<double>& in_e2,
                                                const std::vector<int>& outliers,
                                                const CalibrationOptions& o) {
    const FoldPlan plan = attitudeFolds(data, sensor, o.validation_folds);
    if (plan.folds < 2) return std::nullopt;
    CalibrationOptions quiet = o;
    quiet.progress = nullptr;
    const FoldFit fit = [&](const std::vector<char>& train, std::vector<double>& e2) {
        ScalarProblem fold(d, loss, &train);
        std::copy(x, x + kScalarParams, fold.x);
        ProgressSink sink(quiet);
        if (runLm(fold, quiet, sink).status.code == StatusCode::Cancelled) return false;
        const std::vector<double> r = scalarResiduals(d, fold.x);
        for (std::size_t i = 0; i < r.size(); ++i)
            if (!train[i]) e2[i] = r[i] * r[i];
        return true;
    };
    ValidationSummary v = kFold(plan, in_e2, 1, outliers, fit, d.w.empty() ? nullptr : &d.w);
    if (v.folds < 2) return std::nullopt;
    v.method = "k-fold by attitude cell (" + std::to_string(plan.cells) + " cells of sensor " +
               std::to_string(sensor + 1) + "'s field direction), LM per fold";
    v.unit = v.quantity_unit = "nT";
    v.quantity = "|B| - F";
    v.held_out_quantity_rms = v.held_out_rms;
    const double noise = readingNoise(data, sensor);
    v.noise_floor = std::isfinite(noise) ? std::min(noise, v.in_sample_rms)
                                         : std::numeric_limits<double>::quiet_NaN();  // unknown
    return v;
}

ScalarFit scalarFit(const CalibrationData& data, const CalibrationOptions& o, int sensor,
                    std::vector<Message>* warnings, ProgressSink& sink) {
    ScalarFit fit;
    ScalarData d;
    const int n = static_cast<int>(data.measured_nT.size());
    if (o.balance == Balance::Cells) d.w = balanceWeights(data, sensor, &fit.balance_cells);
    const std::vector<double>* bw = d.w.empty() ? nullptr : &d.w;
    for (const Readings& r : data.measured_nT) d.b.push_back(r[sensor]);
    std::vector<double> mags;
    for (const auto& b : d.b) mags.push_back(b.norm());
    std::nth_element(mags.begin(), mags.begin() + n / 2, mags.end());
    const double median = mags[n / 2];
    if (o.field_nT) {
        d.F.assign(n, *o.field_nT);
    } else if (!data.f_ref_nT.empty()) {
        d.F = data.f_ref_nT;
    } else {
        d.F.assign(n, median);  // rescaled to the ellipsoid's radius after the fit
    }
    d.scale = median > 0 ? median : 50000.0;
    d.inv_scale = 1.0 / d.scale;
    double F_mean = 0.0;
    for (double f : d.F) F_mean += f / n;
    if (n < 2 * kScalarParams) {
        fit.status = Status::error(
            StatusCode::NotIdentifiable,
            makeMessage(MessageCode::CalTooFewScalarSamples,
                        {MessageArg::count("n", n), MessageArg::count("p", kScalarParams),
                         MessageArg::count("min", 2 * kScalarParams)}));
        fit.identifiable = false;
        fit.verdict = {*fit.status.detail};
        fit.too_few_samples = SampleShortfall{n, kScalarParams, 2 * kScalarParams};
        return fit;
    }
    if (!ellipsoidGuess(d, F_mean)) {
        d.P0.setIdentity();
        d.P0 *= F_mean / median;
        warnings->push_back(makeMessage(MessageCode::CalEllipsoidFitFailed));
    }
    ScalarProblem first(d);
    const LmOutcome lm = runLm(first, o, sink);
    fit.stage = lm.stage;
    fit.stage.message = "from the algebraic ellipsoid fit; " + fit.stage.message;
    if (lm.status.code == StatusCode::Cancelled || lm.status.code == StatusCode::BadInput) {
        fit.status = lm.status;
        return fit;
    }
    if (!lm.status.ok()) warnings->push_back(messageOf(lm.status));
    // Robust refit from the least-squares solution: Ceres' loss per sample, its scale from the
    // MAD of the least-squares residuals (robust.h).
    std::unique_ptr<ceres::LossFunction> loss;
    double a = 0.0;
    const double floor_nT = readingFloorSigma_nT(readingQuantum_nT(d.b), d.scale);
    ScalarProblem* prob = &first;
    std::unique_ptr<ScalarProblem> robust_prob;
    if (o.loss != RobustLoss::None) {
        // The least-squares fit is pulled by the outliers, so its MAD overstates the noise:
        // refit, re-estimate the scale from the robust residuals, until it settles (<= 5 runs).
        const double* from = first.x;
        for (int run = 0; run < 5; ++run) {
            std::vector<double> r2 = scalarResiduals(d, from);
            for (double& v : r2) v *= v;
            const double next = lossScale(o.loss, flooredScale(madScale(r2, 1, bw), floor_nT), 1);
            if (run > 0 && std::abs(next - a) <= 0.05 * a) break;
            a = next;
            loss = makeLoss(o.loss, a);
            if (!loss) break;
            auto refit = std::make_unique<ScalarProblem>(d, loss.get());
            std::copy(from, from + kScalarParams, refit->x);
            const LmOutcome rl = runLm(*refit, o, sink);
            if (rl.status.code == StatusCode::Cancelled) {
                fit.status = rl.status;
                return fit;
            }
            fit.robust_stage = rl.stage;
            fit.robust_stage->stage = "robust-refit";
            fit.robust_stage->message = std::string(toString(o.loss)) + " loss, scale " +
                                        std::to_string(a) + " nT (MAD, run " +
                                        std::to_string(run + 1) + "); " + rl.stage.message;
            robust_prob = std::move(refit);
            prob = robust_prob.get();
            from = prob->x;
        }
    }
    // No field known: F becomes the geometric-mean radius of the fitted ellipsoid, so det P = 1
    // and the sensor keeps its own mean gain (|P B + Q| = F is unchanged by scaling all three).
    const bool own_field = !o.field_nT && data.f_ref_nT.empty();
    double* x = prob->x;
    if (own_field) {
        Eigen::Matrix3d P = d.P0;
        for (int u = 0; u < 6; ++u) P(kUpper[u][0], kUpper[u][1]) += x[u] * d.inv_scale;
        const double det = P.determinant();
        if (det > 0.0 && std::isfinite(det)) {
            const double k = std::cbrt(det);
            d.P0 /= k;
            d.Q0 /= k;
            for (int j = 0; j < kScalarParams; ++j) x[j] /= k;
            for (double& f : d.F) f /= k;
            a /= k;
            if (loss) loss = makeLoss(o.loss, a);
        }
        fit.messages.push_back(makeMessage(MessageCode::CalFieldFromEllipsoid,
                                           {MessageArg::num("field", d.F[0], "nT", 6)}));
    }
    fit.field = {o.field_nT  ? FieldSource::Given
                 : own_field ? FieldSource::Ellipsoid
                             : FieldSource::Reference,
                 std::accumulate(d.F.begin(), d.F.end(), 0.0) / n};
    for (int i = 0; i < n; ++i) fit.field_before.push_back(d.b[i].norm() - d.F[i]);
    const std::vector<double> r = scalarResiduals(d, x);
    std::vector<double> r2(r.size()), w(r.size(), 1.0);
    for (std::size_t i = 0; i < r.size(); ++i) {
        r2[i] = r[i] * r[i];
        if (loss) w[i] = robustWeight(o.loss, r2[i], a);
    }
    if (loss) {
        fit.robust_scale = flooredScale(madScale(r2, 1, bw), floor_nT);
        fit.outliers = outlierSamples(r2, fit.robust_scale, 1);
    }
    // Covariance from the weighted Jacobian (rows in sample order, see ScalarProblem).
    // With balance b the fit's weight is w b, and the sandwich's middle rows take w b^2
    // (covariance.h).
    RFactor rf(kScalarParams), middle(kScalarParams);
    Evaluation ev;
    {
        ScalarData plain = d;  // the plain Jacobian, weighted here
        plain.w.clear();
        ScalarProblem jac(plain);
        std::copy(x, x + kScalarParams, jac.x);
        ceres::Problem::EvaluateOptions eo;
        eo.num_threads = 1;
        ceres::CRSMatrix J;
        jac.problem.Evaluate(eo, nullptr, nullptr, nullptr, &J);
        ceres::CRSMatrix Jm = J;
        for (int i = 0; i < J.num_rows; ++i) {
            const double b = bw ? (*bw)[std::size_t(i)] : 1.0;
            for (int k = J.rows[i]; k < J.rows[i + 1]; ++k) {
                J.values[k] *= std::sqrt(w[i] * b);
                Jm.values[k] *= std::sqrt(w[i]) * b;
            }
        }
        rf.addCrs(J);
        if (bw) middle.addCrs(Jm);
    }
    ev.ssr = 0.0;
    for (std::size_t i = 0; i < r.size(); ++i) ev.ssr += w[i] * (bw ? (*bw)[i] : 1.0) * r2[i];
    ev.residuals = long(r.size());
    fit.final_cost = 0.5 * ev.ssr;
    CovarianceLimits limits;
    limits.field_scale_nT = d.scale;
    CovarianceReport cov = analyseCovariance(rf, ev.ssr, ev.residuals, limits);
    if (bw) sandwichSd(rf, middle, ev.residuals, limits, &cov);
    fit.imprecise = cov.imprecise;
    fit.sigma = cov.sigma;
    fit.condition = cov.condition_number;
    fit.covariance = bw ? sandwichCovariance(rf, middle, cov.sigma, ev.residuals, limits)
                        : covarianceMatrix(rf, cov.sigma, ev.residuals, limits);
    fit.scale = d.scale;
    fit.correction.P = d.P0;
    fit.correction.Q_nT = d.Q0;
    if (o.validation_folds >= 2)
        fit.validation = validateScalar(data, d, sensor, x, loss.get(), r2, fit.outliers, o);
    fit.sd.P.setZero();
    const std::vector<std::string> all = sensorParamNames(sensor);
    std::vector<std::string> names;
    for (int u = 0; u < 6; ++u) {
        const int k = kUpper[u][0], j = kUpper[u][1];
        fit.correction.P(k, j) += x[u] * d.inv_scale;
        fit.sd.P(k, j) = cov.sd[u] * d.inv_scale;
        names.push_back(all[3 * k + j]);
    }
    for (int k = 0; k < 3; ++k) {
        fit.correction.Q_nT(k) += x[6 + k];
        fit.sd.Q_nT(k) = cov.sd[6 + k];
        names.push_back(all[9 + k]);
    }
    for (int j = 0; j < kScalarParams; ++j) {
        Parameter p;
        p.name = names[j];
        p.sensor = sensor;
        p.value = j < 6 ? fit.correction.P(kUpper[j][0], kUpper[j][1]) : fit.correction.Q_nT(j - 6);
        p.sd = j < 6 ? fit.sd.P(kUpper[j][0], kUpper[j][1]) : fit.sd.Q_nT(j - 6);
        p.determined = cov.determined[j];
        fit.identifiable = fit.identifiable && p.determined;
        fit.parameters.push_back(p);
    }
    for (int i = 0; i < n; ++i)
        fit.field_after.push_back(fit.correction.apply(d.b[i]).norm() - d.F[i]);
    if (fit.identifiable)
        fit.verdict = {makeMessage(MessageCode::CalScalarDetermined,
                                   {MessageArg::count("sensor", sensor + 1),
                                    MessageArg::num("condition", cov.condition_number, "", 6)})};
    else
        fit.verdict = describeUndetermined(names, cov.determined);
    fit.verdict.push_back(makeMessage(MessageCode::CalScalarRotation));
    return fit;
}

// What the scalar fit adds to a result beyond the parameters: the robust stage, its outliers,
// the warnings and the validation.
void addScalarExtras(CalibrationResult& res, ScalarFit& fit, const CalibrationData& data,
                     const CalibrationOptions& o, bool warn_outliers = true) {
    if (fit.robust_stage) res.stages.push_back(*fit.robust_stage);
    if (o.balance == Balance::Cells) {
        res.balance = Balance::Cells;
        res.balance_cells = fit.balance_cells;
    }
    res.field = fit.field;
    res.field_error_before_nT = fit.field_before;
    res.field_error_after_nT = fit.field_after;
    for (Message& m : fit.messages) addWarning(res, std::move(m));
    warnImprecise(res, fit.parameters, fit.imprecise);
    if (fit.robust_stage) {
        res.loss = o.loss;
        res.robust_scale = fit.robust_scale;
        res.outliers = fit.outliers;
        if (warn_outliers) warnOutliers(res, data, fit.robust_scale, "nT");
    }
    if (fit.identifiable && fit.validation) {
        res.validation = fit.validation;
        warnValidation(res);
    }
}

}  // namespace

CalibrationResult calibrateScalar(const CalibrationData& data, const CalibrationOptions& o) {
    CalibrationResult res;
    res.model = ModelKind::Scalar;
    res.objective = Objective::Scalar;
    res.pipeline_requested = o.pipeline;
    res.pipeline_used = Pipeline::LM;
    res.pipeline_reason = makeMessage(MessageCode::CalReasonScalar);
    if (o.pipeline == Pipeline::Linear || o.pipeline == Pipeline::DALM)
        res.warnings.push_back(makeMessage(MessageCode::CalPipelineNotScalar,
                                           {MessageArg::str("pipeline", toString(o.pipeline))}));
    ProgressSink sink(o);
    ScalarFit fit = scalarFit(data, o, o.sensor, &res.warnings, sink);
    res.correction = ArrayCorrection::identity(data.geometry.sensorCount());
    res.correction_sd = ArrayCorrection::identity(data.geometry.sensorCount());
    for (auto& s : res.correction_sd.sensors) s.P.setZero();
    res.status = fit.status;
    res.identifiable = fit.identifiable;
    res.verdict = fit.verdict;
    res.too_few_samples = fit.too_few_samples;
    if (!fit.status.ok() && fit.parameters.empty()) return res;
    res.correction.sensors[o.sensor] = fit.correction;
    res.correction_sd.sensors[o.sensor] = fit.sd;
    res.parameters = fit.parameters;
    res.stages.push_back(fit.stage);
    addScalarExtras(res, fit, data, o);
    res.field_before = residualStats(fit.field_before);
    res.field_after = residualStats(fit.field_after);
    res.noise_sigma = fit.sigma;
    res.condition_number = fit.condition;
    res.final_cost = fit.final_cost;
    if (!res.identifiable && res.status.ok()) res.status = notIdentifiable(res.verdict);
    return res;
}

CalibrationResult calibrateFull(const CalibrationData& data, const CalibrationOptions& o) {
    CalibrationResult res;
    res.model = ModelKind::Full;
    res.objective = Objective::Scalar;
    res.pipeline_requested = o.pipeline;
    res.pipeline_used = Pipeline::Linear;
    res.pipeline_reason = makeMessage(MessageCode::CalReasonFull);
    ProgressSink sink(o);
    sink.setSpan(0.0, 0.8);
    ScalarFit fit = scalarFit(data, o, 0, &res.warnings, sink);
    res.correction = ArrayCorrection::identity(4);
    res.correction_sd = ArrayCorrection::identity(4);
    res.status = fit.status;
    res.identifiable = fit.identifiable;
    if (!fit.status.ok() && fit.parameters.empty()) {
        res.verdict = fit.verdict;
        res.too_few_samples = fit.too_few_samples;
        return res;
    }
    res.stages.push_back(fit.stage);
    addScalarExtras(res, fit, data, o, false);  // outliers: after the alignment adds its own
    res.correction.sensors[0] = fit.correction;
    res.correction_sd.sensors[0] = fit.sd;
    res.parameters = fit.parameters;
    res.field_before = residualStats(fit.field_before);
    res.field_after = residualStats(fit.field_after);
    res.noise_sigma = fit.sigma;
    res.condition_number = fit.condition;
    res.final_cost = fit.final_cost;
    const auto t0 = std::chrono::steady_clock::now();
    const int n = static_cast<int>(data.measured_nT.size());
    std::vector<Eigen::Vector3d> ref(n);
    for (int i = 0; i < n; ++i) ref[i] = fit.correction.apply(data.measured_nT[i][0]);
    const double scale = fit.field_after.empty() ? 50000.0 : std::max(1.0, ref[0].norm());
    std::vector<Message> verdict = fit.verdict;
    StageSummary st;
    st.stage = "linear";
    std::vector<char> outlier(std::size_t(n), 0);
    for (int i : res.outliers) outlier[std::size_t(i)] = 1;
    std::ostringstream robust_note;
    bool all_converged = true;
    const std::vector<double> balance =
        o.balance == Balance::Cells ? balanceWeights(data, 0, nullptr) : std::vector<double>{};
    for (int s = 1; s < 4; ++s) {
        std::vector<Eigen::Vector3d> b(data.measured_nT.size());
        for (int i = 0; i < n; ++i) b[std::size_t(i)] = data.measured_nT[i][s];
        // A closed form, reweighted with the loss so spikes on sensors 2-4 do not move it.
        const AlignmentFit al = alignSensor(ref, b, scale, o.loss, balance);
        all_converged = all_converged && al.converged;
        for (int i : al.outliers) outlier[std::size_t(i)] = 1;
        if (o.loss != RobustLoss::None)
            robust_note << (s > 1 ? ", " : "") << "sensor " << s + 1 << " " << al.sigma_nT
                        << " nT (" << al.iterations << " solves" << (al.converged ? "" : ", limit")
                        << ", " << al.outliers.size() << " outliers)";
        const Eigen::MatrixXd A = weightedDesign(b, scale, al.weights);
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
        RFactor rf(4), middle(4);
        rf.addRows(A);
        if (!balance.empty()) {  // the sandwich's middle rows: weight w b (covariance.h)
            std::vector<double> wm = al.weights;
            for (std::size_t i = 0; i < wm.size(); ++i) wm[i] *= balance[i];
            middle.addRows(weightedDesign(b, scale, wm));
        }
        const std::vector<std::string> names = sensorParamNames(s);
        std::vector<std::string> sensor_names;
        std::vector<bool> sensor_determined;
        SensorCorrection& c = res.correction.sensors[s];
        SensorCorrection& sd = res.correction_sd.sensors[s];
        for (int k = 0; k < 3; ++k) {
            Eigen::VectorXd rhs(n);
            for (int i = 0; i < n; ++i)
                rhs(i) = std::sqrt(al.weights[std::size_t(i)]) * (ref[i](k) - b[std::size_t(i)](k));
            const Eigen::Vector4d x = al.X.col(k);
            const double ssr = (A * x - rhs).squaredNorm();
            st.final_cost += 0.5 * ssr;
            st.initial_cost += 0.5 * rhs.squaredNorm();
            CovarianceLimits limits;
            limits.field_scale_nT = scale;
            CovarianceReport cov = analyseCovariance(rf, ssr, n, limits);
            if (!balance.empty()) sandwichSd(rf, middle, n, limits, &cov);
            // Sensor 1's own uncertainty, to first order: x depends on its 9 parameters
            // through the target ref(k) = sum_b P1(k, b) b1(b) + Q1(k), so
            // cov(x) += (A^+ G) C1 (A^+ G)^T with G = d ref(k) / d theta1 (rows weighted as A).
            Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n, kScalarParams);
            for (int u = 0; u < 6; ++u)
                if (kUpper[u][0] == k)
                    for (int i = 0; i < n; ++i)
                        G(i, u) = data.measured_nT[i][0](kUpper[u][1]) / fit.scale;
            G.col(6 + k).setOnes();
            for (int i = 0; i < n; ++i) G.row(i) *= std::sqrt(al.weights[std::size_t(i)]);
            const Eigen::MatrixXd X = cod.solve(G);  // 4 x 9
            const Eigen::VectorXd ref_var = (X * fit.covariance * X.transpose()).diagonal();
            auto total_sd = [&](int j) {
                return std::sqrt(cov.sd[j] * cov.sd[j] + std::max(0.0, ref_var(j)));
            };
            for (int j = 0; j < 3; ++j) {
                c.P(k, j) = (k == j ? 1.0 : 0.0) + x(j) / scale;
                sd.P(k, j) = total_sd(j) / scale;
            }
            c.Q_nT(k) = x(3);
            sd.Q_nT(k) = total_sd(3);
            for (int j = 0; j < 4; ++j) {
                Parameter p;
                p.name = names[j < 3 ? 3 * k + j : 9 + k];
                p.sensor = s;
                p.value = j < 3 ? c.P(k, j) : c.Q_nT(k);
                p.sd = j < 3 ? sd.P(k, j) : sd.Q_nT(k);
                p.determined = cov.determined[j];
                res.identifiable = res.identifiable && p.determined;
                res.parameters.push_back(p);
                sensor_names.push_back(p.name);
                sensor_determined.push_back(p.determined);
            }
        }
        if (std::find(sensor_determined.begin(), sensor_determined.end(), false) !=
            sensor_determined.end())
            for (Message& m : describeUndetermined(sensor_names, sensor_determined))
                verdict.push_back(std::move(m));
    }
    st.iterations = 1;
    st.converged = all_converged;
    st.message =
        "sensors 2-4 aligned to corrected sensor 1 (closed form, QR); their sds include sensor "
        "1's calibration uncertainty (first-order propagation)";
    if (o.loss != RobustLoss::None)
        st.message += std::string("; reweighted with the ") + toString(o.loss) +
                      " loss, MAD scale per component: " + robust_note.str();
    res.outliers.clear();
    for (int i = 0; i < n; ++i)
        if (outlier[std::size_t(i)]) res.outliers.push_back(i);
    if (o.loss != RobustLoss::None) {
        res.loss = o.loss;
        warnOutliers(res, data, res.robust_scale, "nT");
    }
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    res.stages.push_back(st);
    verdict.push_back(makeMessage(MessageCode::CalFullAligned));
    res.verdict = std::move(verdict);
    if (!res.identifiable && res.status.ok()) res.status = notIdentifiable(res.verdict);
    return res;
}

}  // namespace tensorcal::detail
