#include "trust_region.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <chrono>
#include <cmath>
#include <limits>

namespace tensorcal::detail {
namespace {

struct Point {
    double cost = 0.0;
    Eigen::VectorXd r;
    Eigen::MatrixXd J;  // dense: these problems have <= 25 parameters
};

Eigen::VectorXd getX(const LsProblem& ls) {
    Eigen::VectorXd x(ls.paramCount());
    int k = 0;
    for (std::size_t b = 0; b < ls.blocks.size(); ++b)
        for (int j = 0; j < ls.sizes[b]; ++j) x(k++) = ls.blocks[b][j];
    return x;
}

void setX(LsProblem& ls, const Eigen::VectorXd& x) {
    int k = 0;
    for (std::size_t b = 0; b < ls.blocks.size(); ++b)
        for (int j = 0; j < ls.sizes[b]; ++j) ls.blocks[b][j] = x(k++);
}

// Cost (and Jacobian when asked) at x; false when not finite.
bool evaluateAt(LsProblem& ls, const Eigen::VectorXd& x, bool with_jacobian, Point* pt) {
    setX(ls, x);
    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks = ls.blocks;
    eo.apply_loss_function = false;
    std::vector<double> r;
    ceres::CRSMatrix J;
    if (!ls.problem.Evaluate(eo, &pt->cost, &r, nullptr, with_jacobian ? &J : nullptr))
        return false;
    pt->r = Eigen::Map<const Eigen::VectorXd>(r.data(), Eigen::Index(r.size()));
    if (with_jacobian) {
        pt->J.setZero(J.num_rows, J.num_cols);
        for (int i = 0; i < J.num_rows; ++i)
            for (int k = J.rows[i]; k < J.rows[i + 1]; ++k) pt->J(i, J.cols[k]) = J.values[k];
        if (!pt->J.allFinite()) return false;
    }
    return std::isfinite(pt->cost);
}

// The step p (scaled variables) minimising |R p + qtr| with |p| <= Delta, from the SVD of R:
// p(alpha) = -V (s uf / (s^2 + alpha)), alpha >= 0 found by safeguarded Newton on |p| = Delta.
Eigen::VectorXd trustRegionStep(const Eigen::VectorXd& uf, const Eigen::VectorXd& s,
                                const Eigen::MatrixXd& V, double delta, long rows, double* alpha) {
    const int n = static_cast<int>(s.size());
    const Eigen::VectorXd suf = s.cwiseProduct(uf);
    const double eps = std::numeric_limits<double>::epsilon();
    const bool full_rank = s(n - 1) > eps * double(rows) * s(0);
    auto phi = [&](double a, double* dphi) {
        const Eigen::ArrayXd denom = s.array().square() + a;
        const double norm = (suf.array() / denom).matrix().norm();
        *dphi = -(suf.array().square() / denom.cube()).sum() / norm;
        return norm - delta;
    };
    double lower = 0.0, upper = suf.norm() / delta;
    if (full_rank) {
        const Eigen::VectorXd gn = -V * uf.cwiseQuotient(s);
        if (gn.norm() <= delta) {
            *alpha = 0.0;
            return gn;
        }
        double d0;
        const double f0 = phi(0.0, &d0);
        lower = -f0 / d0;
    }
    double a = (*alpha > 0.0) ? *alpha : std::max(1e-3 * upper, std::sqrt(lower * upper));
    for (int it = 0; it < 10; ++it) {
        if (a < lower || a > upper) a = std::max(1e-3 * upper, std::sqrt(lower * upper));
        double d;
        const double f = phi(a, &d);
        if (f < 0) upper = a;
        const double ratio = f / d;
        lower = std::max(lower, a - ratio);
        a -= (f + delta) * ratio / delta;
        if (std::abs(f) < 0.01 * delta) break;
    }
    *alpha = a;
    Eigen::VectorXd p = -V * (suf.array() / (s.array().square() + a)).matrix();
    const double pn = p.norm();
    if (pn > 0) p *= delta / pn;  // on the boundary exactly
    return p;
}

}  // namespace

LmOutcome runTrustRegionLm(LsProblem& ls, const CalibrationOptions& o, ProgressSink& sink) {
    LmOutcome out;
    out.stage.stage = "levenberg-marquardt";
    const auto t0 = std::chrono::steady_clock::now();
    const int p = ls.paramCount();
    Eigen::VectorXd x = getX(ls);
    Point cur;
    int evaluations = 1;
    if (!evaluateAt(ls, x, true, &cur)) {
        out.status = Status::error(StatusCode::NotConverged, "residual not finite at the start");
        return out;
    }
    out.stage.initial_cost = cur.cost;
    // Column scaling from the Jacobian, never decreasing (SciPy's x_scale = 'jac').
    Eigen::VectorXd scale_inv = cur.J.colwise().norm().transpose();
    for (int j = 0; j < p; ++j)
        if (!(scale_inv(j) > 0)) scale_inv(j) = 1.0;
    double delta = x.cwiseProduct(scale_inv).norm();
    if (!(delta > 0)) delta = 1.0;
    double alpha = 0.0;
    std::string why = "iteration limit";
    int it = 0;
    bool converged = false;
    while (it < o.lm.max_iterations && !converged) {
        const Eigen::MatrixXd Jh = cur.J * scale_inv.cwiseInverse().asDiagonal();
        const Eigen::VectorXd g = Jh.transpose() * cur.r;
        if (g.lpNorm<Eigen::Infinity>() < o.lm.gradient_tolerance) {
            why = "gradient tolerance reached";
            converged = true;
            break;
        }
        // QR of [Jh r]: R and Q^T r without forming Q (one pass over the tall matrix).
        Eigen::MatrixXd aug(Jh.rows(), p + 1);
        aug.leftCols(p) = Jh;
        aug.col(p) = cur.r;
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(std::move(aug));
        const Eigen::MatrixXd Raug = qr.matrixQR().topRows(p + 1).triangularView<Eigen::Upper>();
        const Eigen::MatrixXd R = Raug.topLeftCorner(p, p);
        const Eigen::VectorXd qtr = Raug.col(p).head(p);
        const Eigen::JacobiSVD<Eigen::MatrixXd> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Eigen::VectorXd uf = svd.matrixU().transpose() * qtr;
        double reduction = -1.0;
        for (int tries = 0; reduction <= 0.0 && tries < 100; ++tries) {
            const Eigen::VectorXd step_h =
                trustRegionStep(uf, svd.singularValues(), svd.matrixV(), delta,
                                static_cast<long>(cur.r.size()), &alpha);
            const double step_norm = step_h.norm();
            const double predicted = -(g.dot(step_h) + 0.5 * (R * step_h).squaredNorm());
            const Eigen::VectorXd step = step_h.cwiseQuotient(scale_inv);
            const Eigen::VectorXd x_new = x + step;
            Point trial;
            ++evaluations;
            const bool finite = evaluateAt(ls, x_new, false, &trial);
            reduction = finite ? cur.cost - trial.cost : -1.0;
            const double ratio = predicted > 0                      ? reduction / predicted
                                 : predicted == 0 && reduction == 0 ? 1.0
                                                                    : 0.0;
            if (!finite || ratio < 0.25)
                delta = 0.25 * step_norm;
            else if (ratio > 0.75 && step_norm > 0.95 * delta)
                delta *= 2.0;
            const bool f_conv =
                reduction >= 0 && reduction < o.lm.function_tolerance * cur.cost && ratio > 0.25;
            const bool x_conv =
                step.norm() < o.lm.parameter_tolerance * (o.lm.parameter_tolerance + x.norm());
            if (reduction > 0) {
                x = x_new;
                if (!evaluateAt(ls, x, true, &cur)) {
                    out.status =
                        Status::error(StatusCode::NotConverged, "Jacobian not finite during LM");
                    return out;
                }
                scale_inv = scale_inv.cwiseMax(cur.J.colwise().norm().transpose());
            }
            if (f_conv || x_conv) {
                why = f_conv ? "function tolerance reached" : "parameter tolerance reached";
                converged = true;
                break;
            }
        }
        ++it;
        if (!sink.report("levenberg-marquardt", it, o.lm.max_iterations, cur.cost,
                         double(it) / o.lm.max_iterations))
            break;
    }
    setX(ls, x);
    out.stage.iterations = it;
    out.stage.evaluations = evaluations;
    out.stage.final_cost = cur.cost;
    out.stage.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.stage.message = std::string(converged ? "CONVERGENCE" : "NO_CONVERGENCE") + ": " + why +
                        " (exact trust-region LM, More 1978)";
    if (sink.stopped())
        out.status = Status::error(StatusCode::Cancelled, "calibration cancelled");
    else if (!converged)
        out.status =
            Status::error(StatusCode::NotConverged, "LM stopped at the iteration limit (" +
                                                        std::to_string(o.lm.max_iterations) + ")");
    return out;
}

}  // namespace tensorcal::detail
