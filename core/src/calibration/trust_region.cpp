// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/trust_region.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <chrono>
#include <cmath>
#include <limits>

#include "calibration/residual_blocks.h"

namespace tensorcal::detail {
namespace {

constexpr double kMaxGramCondition = 1e4;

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

// Cost (and Jacobian when asked) of `blocks` at x; false when not finite.
bool evaluateAt(LsProblem& ls, ResidualBlocks& blocks, const Eigen::VectorXd& x, bool with_jacobian,
                Point* pt) {
    setX(ls, x);
    pt->r.resize(blocks.rows());
    if (with_jacobian) pt->J.setZero(blocks.rows(), ls.paramCount());
    for (int b = 0; b < blocks.count(); ++b)
        if (!blocks.evaluate(b, pt->r.data() + blocks.firstRow(b), with_jacobian ? &pt->J : nullptr,
                             blocks.firstRow(b)))
            return false;
    pt->cost = 0.5 * pt->r.squaredNorm();
    return std::isfinite(pt->cost) && (!with_jacobian || pt->J.allFinite());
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

// The radius update and the acceptance and stopping tests are MINPACK's lmder (the solver
// SciPy's least_squares(method='lm') calls), so both take the same path on the same problem.
LmOutcome runTrustRegionLm(LsProblem& ls, const CalibrationOptions& o, ProgressSink& sink) {
    LmOutcome out;
    out.stage.stage = "levenberg-marquardt";
    const auto t0 = std::chrono::steady_clock::now();
    const int p = ls.paramCount();
    ResidualBlocks blocks(ls.problem, ls.blocks, ls.sizes);
    const long rows = blocks.rows();
    Eigen::VectorXd x = getX(ls);
    Point cur, trial;
    int evaluations = 1;
    if (!evaluateAt(ls, blocks, x, true, &cur)) {
        out.status = Status::error(StatusCode::NotConverged,
                                   makeMessage(MessageCode::CalLmResidualNotFinite));
        return out;
    }
    out.stage.initial_cost = cur.cost;
    // Column scaling from the Jacobian, never decreasing (MINPACK mode 1, SciPy x_scale='jac').
    Eigen::VectorXd scale_inv = cur.J.colwise().norm().transpose();
    for (int j = 0; j < p; ++j)
        if (!(scale_inv(j) > 0)) scale_inv(j) = 1.0;
    constexpr double kFactor = 100.0;  // MINPACK's initial step bound
    double delta = kFactor * x.cwiseProduct(scale_inv).norm();
    if (!(delta > 0)) delta = kFactor;
    double alpha = 0.0;
    std::string why = "iteration limit";
    int it = 0;
    bool converged = false;
    Eigen::MatrixXd aug(rows, p + 1);
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(rows, p + 1);
    Eigen::MatrixXd gram(p + 1, p + 1);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(p, p, Eigen::ComputeFullU | Eigen::ComputeFullV);
    while (it < o.lm.max_iterations && !converged) {
        aug.leftCols(p).noalias() = cur.J * scale_inv.cwiseInverse().asDiagonal();
        aug.col(p) = cur.r;
        const Eigen::VectorXd g = aug.leftCols(p).transpose() * cur.r;
        // MINPACK's gradient test: the largest cosine between r and a column of J.
        const double fnorm = cur.r.norm();
        if (fnorm == 0.0 || g.lpNorm<Eigen::Infinity>() <= o.lm.gradient_tolerance * fnorm) {
            why = "gradient tolerance reached";
            converged = true;
            break;
        }
        // R and Q^T r of [Jh r]: from the Cholesky factor of its Gram matrix while Jh is well
        // conditioned (the step is only a model; cond^2 eps <= 1e-8 leaves it exact enough),
        // else by Householder QR, which the rank-deficient start of this problem needs.
        Eigen::MatrixXd R(p, p);
        Eigen::VectorXd qtr(p);
        bool have_r = false;
        gram.setZero();
        gram.selfadjointView<Eigen::Lower>().rankUpdate(aug.transpose());
        const Eigen::LLT<Eigen::MatrixXd> llt(gram.topLeftCorner(p, p));
        // The ratio of R's extreme diagonal entries bounds cond(R) from below: when it already
        // rules the Gram route out, skip the SVD that would only confirm it.
        const auto diag = llt.matrixLLT().diagonal().cwiseAbs();
        if (llt.info() == Eigen::Success && diag.maxCoeff() < kMaxGramCondition * diag.minCoeff()) {
            R = llt.matrixU();
            qtr = llt.matrixL().solve(gram.row(p).head(p).transpose());
            svd.compute(R);
            const Eigen::VectorXd& sv = svd.singularValues();
            have_r = sv(p - 1) > 0.0 && sv(0) < kMaxGramCondition * sv(p - 1);
        }
        if (!have_r) {
            qr.compute(aug);
            R = qr.matrixQR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
            qtr = qr.matrixQR().col(p).head(p);
            svd.compute(R);
        }
        const Eigen::VectorXd uf = svd.matrixU().transpose() * qtr;
        const double xnorm = x.cwiseProduct(scale_inv).norm();
        for (int tries = 0;; ++tries) {
            const Eigen::VectorXd step_h =
                trustRegionStep(uf, svd.singularValues(), svd.matrixV(), delta, rows, &alpha);
            const double pnorm = step_h.norm();
            if (it == 0) delta = std::min(delta, pnorm);
            const Eigen::VectorXd x_new = x + step_h.cwiseQuotient(scale_inv);
            ++evaluations;
            const bool finite = evaluateAt(ls, blocks, x_new, false, &trial);
            // Reductions relative to the current cost, as MINPACK's actred and prered (actred
            // is -1 only for a step that grew |r| tenfold, so a tie can meet ftol).
            const double actred =
                finite && 0.01 * trial.cost < cur.cost ? 1.0 - trial.cost / cur.cost : -1.0;
            const double gp = g.dot(step_h);
            const double prered = -(gp + 0.5 * (R * step_h).squaredNorm()) / cur.cost;
            const double dirder = gp / (2.0 * cur.cost);
            // prered >= 0 for an exact step; a model that predicts no decrease earns no trust.
            const double ratio = prered > 0.0 ? actred / prered : 0.0;
            if (ratio <= 0.25) {
                double temp = actred >= 0.0 ? 0.5 : 0.5 * dirder / (dirder + 0.5 * actred);
                if (!finite || 0.01 * trial.cost >= cur.cost || temp < 0.1) temp = 0.1;
                delta = temp * std::min(delta, pnorm / 0.1);
                alpha /= temp;
            } else if (alpha == 0.0 || ratio >= 0.75) {
                delta = pnorm / 0.5;
                alpha *= 0.5;
            }
            const bool accepted = ratio >= 1e-4;
            if (accepted) {
                x = x_new;
                if (!evaluateAt(ls, blocks, x, true, &cur)) {
                    out.status = Status::error(StatusCode::NotConverged,
                                               makeMessage(MessageCode::CalLmJacobianNotFinite));
                    return out;
                }
                scale_inv = scale_inv.cwiseMax(cur.J.colwise().norm().transpose());
            }
            const double ftol = o.lm.function_tolerance;
            if (std::abs(actred) <= ftol && prered <= ftol && 0.5 * ratio <= 1.0) {
                why = "function tolerance reached";
                converged = true;
            } else if (delta <= o.lm.parameter_tolerance * xnorm) {
                why = "parameter tolerance reached";
                converged = true;
            } else if (!(delta > 0.0)) {
                why = "step bound vanished";
                converged = true;
            }
            if (accepted || converged || sink.stopped()) break;
            if (tries == 100) {
                why = "no decrease in 100 trial steps";
                break;
            }
        }
        if (why.rfind("no decrease", 0) == 0) break;
        ++it;
        if (!sink.report("levenberg-marquardt", it, o.lm.max_iterations, cur.cost,
                         double(it) / o.lm.max_iterations))
            break;
    }
    setX(ls, x);
    out.stage.iterations = it;
    out.stage.evaluations = evaluations;
    out.stage.final_cost = cur.cost;
    out.stage.converged = converged;
    out.stage.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.stage.message = std::string(converged ? "CONVERGENCE" : "NO_CONVERGENCE") + ": " + why +
                        " (exact trust-region LM, More 1978)";
    if (sink.stopped())
        out.stage.stop = makeMessage(MessageCode::CalCancelled);
    else if (why == "function tolerance reached")
        out.stage.stop = makeMessage(MessageCode::CalStopCostSettled,
                                     {MessageArg::num("tolerance", o.lm.function_tolerance)});
    else if (why == "parameter tolerance reached")
        out.stage.stop = makeMessage(MessageCode::CalStopStepsSmall,
                                     {MessageArg::num("tolerance", o.lm.parameter_tolerance)});
    else if (converged)
        out.stage.stop = makeMessage(MessageCode::CalStopConverged);
    else if (why.rfind("no decrease", 0) == 0)
        out.stage.stop = makeMessage(MessageCode::CalStopNoBetterStep);
    else
        out.stage.stop = makeMessage(MessageCode::CalStopIterationLimit,
                                     {MessageArg::count("max", o.lm.max_iterations)});
    if (sink.stopped())
        out.status = Status::error(StatusCode::Cancelled, makeMessage(MessageCode::CalCancelled));
    else if (!converged)
        out.status = Status::error(StatusCode::NotConverged,
                                   makeMessage(MessageCode::CalLmIterationLimit,
                                               {MessageArg::count("max", o.lm.max_iterations)}));
    return out;
}

}  // namespace tensorcal::detail
