// SPDX-License-Identifier: GPL-3.0-or-later
// The site fit's normal equations, residuals and solve (site_problem.h).
#include "calibration/site_problem.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace tensorcal::detail {
namespace {

constexpr std::size_t kSiteBlock = 128;  // samples per block: the features stay in cache

// Row k, column p of R^T E_j R for the 5 basis matrices: r_k^T E_j r_p with r = R's columns.
void gradientRow(const Eigen::Matrix3d& R, int k, int p, double h[kSiteGradient]) {
    const Eigen::Vector3d a = R.col(k), c = R.col(p);
    h[0] = a.x() * c.x() - a.z() * c.z();
    h[1] = a.y() * c.y() - a.z() * c.z();
    h[2] = a.x() * c.y() + a.y() * c.x();
    h[3] = a.x() * c.z() + a.z() * c.x();
    h[4] = a.y() * c.z() + a.z() * c.y();
}

// Accumulates the weighted Grams of one pair, each row into its fold's (rows scaled by
// sqrt(w), w >= 0 for the losses and the folds); a full buffer is one rank update.
class GramSink {
  public:
    GramSink(std::vector<SiteGram>* out, const std::vector<int>* fold, int width, int pair)
        : out_(*out), fold_(fold), pair_(pair), buf_(out->size()), fill_(out->size(), 0) {
        for (SiteGram& g : out_) g.G[pair].setZero(width, width);
        for (auto& b : buf_) b.resize(Eigen::Index(kSiteBlock), width);
    }
    GramSink(const GramSink&) = delete;
    GramSink& operator=(const GramSink&) = delete;
    ~GramSink() {
        for (std::size_t f = 0; f < buf_.size(); ++f) flush(f);
    }
    // Rows of F are samples first, first + 1, ...; w: their weights (null: 1).
    void add(std::size_t first, const Eigen::Ref<const Eigen::MatrixXd>& F, const double* w) {
        if (!fold_ && !w) {  // one fold, unit weights: the block itself
            out_[0].G[pair_].selfadjointView<Eigen::Lower>().rankUpdate(F.transpose());
            return;
        }
        for (Eigen::Index r = 0; r < F.rows(); ++r) {
            const double wi = w ? w[r] : 1.0;
            if (!(wi > 0.0)) continue;
            const std::size_t f = fold_ ? std::size_t((*fold_)[first + std::size_t(r)]) : 0;
            buf_[f].row(fill_[f]++) = std::sqrt(wi) * F.row(r);
            if (fill_[f] == Eigen::Index(kSiteBlock)) flush(f);
        }
    }

  private:
    void flush(std::size_t f) {
        if (fill_[f] == 0) return;
        out_[f].G[pair_].selfadjointView<Eigen::Lower>().rankUpdate(
            buf_[f].topRows(fill_[f]).transpose());
        fill_[f] = 0;
    }
    std::vector<SiteGram>& out_;
    const std::vector<int>* fold_;
    int pair_;
    std::vector<Eigen::MatrixXd> buf_;
    std::vector<Eigen::Index> fill_;
};

}  // namespace

Eigen::Matrix3d siteGradientBasis(int j) {
    Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
    switch (j) {
        case 0:
            E(0, 0) = 1, E(2, 2) = -1;
            break;
        case 1:
            E(1, 1) = 1, E(2, 2) = -1;
            break;
        case 2:
            E(0, 1) = E(1, 0) = 1;
            break;
        case 3:
            E(0, 2) = E(2, 0) = 1;
            break;
        default:
            E(1, 2) = E(2, 1) = 1;
            break;
    }
    return E;
}

void SiteProblem::design(std::size_t i, int p, double* u, Eigen::Vector3d* d) const {
    const Readings& r = data.base.measured_nT[i];
    const GradientPair& g = pairs[p];
    const Eigen::Vector3d b = r[g.minus] * inv_scale;
    *d = r[g.plus] - r[g.minus];
    u[0] = b.x(), u[1] = b.y(), u[2] = b.z(), u[3] = 1.0;
    int n = 4;
    const double dT =
        data.temp_C.empty() ? 0.0 : data.temp_C[i][static_cast<std::size_t>(g.minus)] - ref_C;
    if (unknowns.offset) u[n++] = dT;
    if (unknowns.scale) u[n++] = b.x() * dT, u[n++] = b.y() * dT, u[n++] = b.z() * dT;
}

SiteGram& SiteGram::operator+=(const SiteGram& o) {
    for (int p = 0; p < kSitePairs; ++p) G[p] += o.G[p];
    return *this;
}

SiteGram sumGrams(const std::vector<SiteGram>& grams, int except) {
    SiteGram sum;
    bool first = true;
    for (std::size_t f = 0; f < grams.size(); ++f) {
        if (int(f) == except) continue;
        if (first)
            sum = grams[f], first = false;
        else
            sum += grams[f];
    }
    return sum;
}

void SiteProblem::forEachBlock(int p, const BlockFn& fn, std::size_t stride) const {
    // design() and gradientRow() written out on raw columns: this fill is a third of a pass.
    const SiteUnknowns& U = unknowns;
    const std::size_t n = data.base.measured_nT.size();
    const std::size_t count = stride > 1 ? (n + stride - 1) / stride : n;
    const double inv_L = 1.0 / pairs[p].distance_m, b_scale = inv_scale * inv_L;
    const auto minus = static_cast<std::size_t>(pairs[p].minus);
    const auto plus = static_cast<std::size_t>(pairs[p].plus);
    const int axis = pairs[p].axis, y0 = U.yCol(0);
    const bool temp = !data.temp_C.empty();
    Eigen::MatrixXd F(std::min<std::size_t>(kSiteBlock, count), U.width());
    const Eigen::Index ld = F.rows();
    for (std::size_t first = 0; first < count; first += kSiteBlock) {
        const Eigen::Index rows = Eigen::Index(std::min<std::size_t>(kSiteBlock, count - first));
        for (Eigen::Index r = 0; r < rows; ++r) {
            const std::size_t i = (first + std::size_t(r)) * stride;
            const Readings& reading = data.base.measured_nT[i];
            const Eigen::Vector3d& bm = reading[minus];
            double* f = F.data() + r;  // f[j * ld] = F(r, j)
            f[0] = bm.x() * b_scale, f[ld] = bm.y() * b_scale, f[2 * ld] = bm.z() * b_scale;
            f[3 * ld] = inv_L;
            Eigen::Index j = 4;
            const double dT = temp ? data.temp_C[i][minus] - ref_C : 0.0;
            if (U.offset) f[j++ * ld] = dT * inv_L;
            if (U.scale)
                for (int c = 0; c < 3; ++c) f[j++ * ld] = f[c * ld] * dT;
            for (int k = 0; k < 3; ++k) f[(y0 + k) * ld] = (reading[plus](k) - bm(k)) * inv_L;
            if (!U.gradient) continue;
            const Eigen::Matrix3d& R = data.R_array_to_lab[i];
            const Eigen::Vector3d c = R.col(axis);
            for (int k = 0; k < 3; ++k) {
                const Eigen::Vector3d a = R.col(k);
                double* h = f + U.hCol(k) * ld;
                h[0] = a.x() * c.x() - a.z() * c.z();
                h[ld] = a.y() * c.y() - a.z() * c.z();
                h[2 * ld] = a.x() * c.y() + a.y() * c.x();
                h[3 * ld] = a.x() * c.z() + a.z() * c.x();
                h[4 * ld] = a.y() * c.z() + a.z() * c.y();
            }
        }
        fn(first * stride, F.topRows(rows));
    }
}

std::vector<SiteGram> SiteProblem::grams(const SiteWeights& w, const std::vector<int>* fold,
                                         int folds) const {
    std::vector<SiteGram> out(static_cast<std::size_t>(fold ? std::max(folds, 1) : 1));
    std::vector<double> wb(kSiteBlock);
    for (int p = 0; p < kSitePairs; ++p) {
        GramSink sink(&out, fold, unknowns.width(), p);
        forEachBlock(p, [&](std::size_t first, const Eigen::Ref<const Eigen::MatrixXd>& F) {
            if (w.empty()) return sink.add(first, F, nullptr);
            std::copy_n(w.w[p].data() + first, F.rows(), wb.data());
            sink.add(first, F, wb.data());
        });
    }
    return out;
}

void SiteProblem::assemble(const SiteGram& g, Eigen::MatrixXd* N, Eigen::VectorXd* v,
                           double* yy) const {
    const SiteUnknowns& U = unknowns;
    const int m = U.m(), n = U.count(), gb = U.gBase();
    N->setZero(n, n);
    v->setZero(n);
    *yy = 0.0;
    for (int p = 0; p < kSitePairs; ++p) {
        const Eigen::MatrixXd G = g.G[p].selfadjointView<Eigen::Lower>();
        for (int k = 0; k < 3; ++k) {
            const int base = (p * 3 + k) * m;
            N->block(base, base, m, m) = G.topLeftCorner(m, m);
            v->segment(base, m) = G.block(0, U.yCol(k), m, 1);
            *yy += G(U.yCol(k), U.yCol(k));
            if (!U.gradient) continue;
            N->block(base, gb, m, kSiteGradient) = G.block(0, U.hCol(k), m, kSiteGradient);
            N->block(gb, base, kSiteGradient, m) =
                G.block(U.hCol(k), 0, kSiteGradient, m);  // symmetric: the same block
            N->block(gb, gb, kSiteGradient, kSiteGradient) +=
                G.block(U.hCol(k), U.hCol(k), kSiteGradient, kSiteGradient);
            v->segment(gb, kSiteGradient) += G.block(U.hCol(k), U.yCol(k), kSiteGradient, 1);
        }
    }
}

void SiteProblem::normal(const SiteWeights& w, Eigen::MatrixXd* N, Eigen::VectorXd* v,
                         double* yy) const {
    assemble(grams(w).front(), N, v, yy);
}

Eigen::MatrixXd SiteProblem::coefficients(const Eigen::VectorXd& x, int p) const {
    const SiteUnknowns& U = unknowns;
    const int m = U.m();
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(U.width(), 3);
    for (int k = 0; k < 3; ++k) {
        X.col(k).head(m) = -x.segment((p * 3 + k) * m, m);
        if (U.gradient) X.col(k).segment(U.hCol(k), kSiteGradient) = -x.segment(U.gBase(), 5);
        X(U.yCol(k), k) = 1.0;
    }
    return X;
}

Eigen::Vector3d SiteProblem::residual(const Eigen::VectorXd& x, std::size_t i, int p) const {
    const int m = unknowns.m(), gb = unknowns.gBase();
    double u_buf[8];
    Eigen::Vector3d d;
    design(i, p, u_buf, &d);
    const Eigen::Map<const Eigen::VectorXd> u(u_buf, m);
    const double inv_L = 1.0 / pairs[p].distance_m;
    Eigen::Vector3d r;
    for (int k = 0; k < 3; ++k) {
        double model = u.dot(x.segment((p * 3 + k) * m, m)) * inv_L;
        if (unknowns.gradient) {
            Eigen::Matrix<double, kSiteGradient, 1> h;
            gradientRow(data.R_array_to_lab[i], k, pairs[p].axis, h.data());
            model += h.dot(x.segment(gb, kSiteGradient));
        }
        r(k) = d(k) * inv_L - model;
    }
    return r;
}

void SiteProblem::pass(const Eigen::VectorXd& x, const WeighFn& weigh, std::vector<double>* e2,
                       std::vector<SiteGram>* grams, const std::vector<int>* fold,
                       Eigen::VectorXd* g, double* cost, std::size_t stride) const {
    const SiteUnknowns& U = unknowns;
    const int m = U.m(), gb = U.gBase(), width = U.width();
    const std::size_t n = data.base.measured_nT.size();
    const std::size_t count = stride > 1 ? (n + stride - 1) / stride : n;
    if (g) g->setZero(x.size());
    if (cost) *cost = 0.0;
    Eigen::MatrixXd R;
    Eigen::VectorXd e(static_cast<Eigen::Index>(kSiteBlock)), w(e.size());
    for (int p = 0; p < kSitePairs; ++p) {
        if (e2) e2[p].resize(count);
        std::optional<GramSink> sink;
        if (grams && weigh) sink.emplace(grams, fold, width, p);
        const Eigen::MatrixXd X = coefficients(x, p);
        Eigen::MatrixXd Fr = Eigen::MatrixXd::Zero(width, 3);  // F^T W r of the pair
        forEachBlock(
            p,
            [&](std::size_t first, const Eigen::Ref<const Eigen::MatrixXd>& F) {
                const Eigen::Index rows = F.rows();
                R.noalias() = F * X;
                e.head(rows) = R.rowwise().squaredNorm();
                if (e2) std::copy_n(e.data(), rows, e2[p].data() + first / stride);
                if (!weigh) return;
                weigh(p, first, e.data(), w.data(), rows);
                if (cost) *cost += 0.5 * w.head(rows).dot(e.head(rows));
                if (g) {
                    R.array().colwise() *= w.head(rows).array();
                    Fr.noalias() += F.transpose() * R;
                }
                if (sink) sink->add(first, F, w.data());
            },
            stride);
        if (!g) continue;
        for (int k = 0; k < 3; ++k) {
            g->segment((p * 3 + k) * m, m) += Fr.col(k).head(m);
            if (U.gradient) g->segment(gb, kSiteGradient) += Fr.col(k).segment(U.hCol(k), 5);
        }
    }
}

double SiteProblem::gradient(const SiteWeights& w, const Eigen::VectorXd& x,
                             Eigen::VectorXd* g) const {
    double cost = 0.0;
    pass(
        x,
        [&](int p, std::size_t first, const double*, double* wr, Eigen::Index rows) {
            for (Eigen::Index r = 0; r < rows; ++r) wr[r] = w.at(p, first + std::size_t(r));
        },
        nullptr, nullptr, nullptr, g, &cost);
    return cost;
}

void SiteProblem::residual2(const Eigen::VectorXd& x, std::vector<double> e2[kSitePairs],
                            std::size_t stride) const {
    pass(x, nullptr, e2, nullptr, nullptr, nullptr, nullptr, stride);
}

SiteNormalSolver::SiteNormalSolver(const Eigen::MatrixXd& N) {
    D = N.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    eig.compute(D.asDiagonal() * N * D.asDiagonal());
    floor = eig.eigenvalues().maxCoeff() * 1e-15;
}

Eigen::VectorXd SiteNormalSolver::solve(const Eigen::VectorXd& v) const {
    const Eigen::VectorXd w = eig.eigenvectors().transpose() * (D.asDiagonal() * v);
    Eigen::VectorXd z(w.size());
    for (Eigen::Index i = 0; i < w.size(); ++i)
        z(i) = eig.eigenvalues()(i) > floor ? w(i) / eig.eigenvalues()(i) : 0.0;
    return D.asDiagonal() * (eig.eigenvectors() * z);
}

Eigen::MatrixXd SiteNormalSolver::root() const {
    const Eigen::VectorXd s = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    return s.asDiagonal() * eig.eigenvectors().transpose() * D.cwiseInverse().asDiagonal();
}

Eigen::VectorXd solveSite(const SiteProblem& prob, const SiteWeights& w, double* cost0,
                          double* cost1, Eigen::MatrixXd* normal_out, double* yy_out, bool polish,
                          const FoldPlan* plan, std::vector<SiteGram>* fold_grams) {
    Eigen::MatrixXd N;
    Eigen::VectorXd v;
    double yy = 0.0;
    if (plan && fold_grams && plan->folds >= 2) {
        *fold_grams = prob.grams(w, &plan->fold, plan->folds);
        prob.assemble(sumGrams(*fold_grams), &N, &v, &yy);
    } else {
        prob.normal(w, &N, &v, &yy);
    }
    const SiteNormalSolver solver(N);
    Eigen::VectorXd x = solver.solve(v);
    if (polish) {
        Eigen::VectorXd g;
        const double c0 = prob.gradient(w, x, &g);
        const Eigen::VectorXd step = solver.solve(g);
        x += step;
        if (cost0) *cost0 = c0;
        // The cost is quadratic in x: its value after the step needs no other pass.
        if (cost1) *cost1 = std::max(0.0, c0 - g.dot(step) + 0.5 * step.dot(N * step));
    }
    if (yy_out) *yy_out = yy;
    if (normal_out) *normal_out = std::move(N);
    return x;
}

}  // namespace tensorcal::detail
