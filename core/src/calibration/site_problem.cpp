// SPDX-License-Identifier: GPL-3.0-or-later
// The site fit's normal equations, residuals and solve (site_problem.h).
#include "calibration/site_problem.h"

#include <algorithm>
#include <cmath>

namespace tensorcal::detail {
namespace {

// Row k, column p of R^T E_j R for the 5 basis matrices: r_k^T E_j r_p with r = R's columns.
void gradientRow(const Eigen::Matrix3d& R, int k, int p, double h[kSiteGradient]) {
    const Eigen::Vector3d a = R.col(k), c = R.col(p);
    h[0] = a.x() * c.x() - a.z() * c.z();
    h[1] = a.y() * c.y() - a.z() * c.z();
    h[2] = a.x() * c.y() + a.y() * c.x();
    h[3] = a.x() * c.z() + a.z() * c.x();
    h[4] = a.y() * c.z() + a.z() * c.y();
}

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

void SiteProblem::normal(const SiteWeights& w, Eigen::MatrixXd* N, Eigen::VectorXd* v,
                         double* yy) const {
    const int m = unknowns.m(), n = unknowns.count(), gb = unknowns.gBase();
    N->setZero(n, n);
    v->setZero(n);
    *yy = 0.0;
    // Fixed-size blocks of the largest design (m <= 8; the unused tail of u stays 0): the
    // outer products vectorise, which dynamic-size ones do not.
    using Vec8 = Eigen::Matrix<double, 8, 1>;
    using Mat8 = Eigen::Matrix<double, 8, 8>;
    using Mat85 = Eigen::Matrix<double, 8, kSiteGradient>;
    Mat8 S[kSitePairs] = {Mat8::Zero(), Mat8::Zero()};
    Mat85 C[kSitePairs][3];
    Vec8 sv[kSitePairs][3];
    for (int p = 0; p < kSitePairs; ++p)
        for (int k = 0; k < 3; ++k) {
            C[p][k].setZero();
            sv[p][k].setZero();
        }
    Eigen::Matrix<double, kSiteGradient, kSiteGradient> H =
        Eigen::Matrix<double, kSiteGradient, kSiteGradient>::Zero();
    Eigen::Matrix<double, kSiteGradient, 1> hv = Eigen::Matrix<double, kSiteGradient, 1>::Zero();
    Vec8 u = Vec8::Zero();
    for (std::size_t i = 0; i < data.base.measured_nT.size(); ++i) {
        for (int p = 0; p < kSitePairs; ++p) {
            const double wi = w.at(p, i);
            if (wi == 0.0) continue;
            Eigen::Vector3d d;
            design(i, p, u.data(), &d);
            const double inv_L = 1.0 / pairs[p].distance_m;
            const Vec8 wu = wi * u;
            S[p].noalias() += wu * u.transpose();
            for (int k = 0; k < 3; ++k) {
                const double y = d(k) * inv_L;
                *yy += wi * y * y;
                sv[p][k] += wu * y;  // times inv_L below
                if (!unknowns.gradient) continue;
                Eigen::Matrix<double, kSiteGradient, 1> h;
                gradientRow(data.R_array_to_lab[i], k, pairs[p].axis, h.data());
                C[p][k].noalias() += wu * h.transpose();  // times inv_L below
                H.noalias() += (wi * h) * h.transpose();
                hv += h * (wi * y);
            }
        }
    }
    for (int p = 0; p < kSitePairs; ++p) {
        const double inv_L = 1.0 / pairs[p].distance_m;
        for (int k = 0; k < 3; ++k) {
            const int base = (p * 3 + k) * m;
            N->block(base, base, m, m) = S[p].topLeftCorner(m, m) * (inv_L * inv_L);
            v->segment(base, m) = sv[p][k].head(m) * inv_L;
            if (!unknowns.gradient) continue;
            N->block(base, gb, m, kSiteGradient) = C[p][k].topRows(m) * inv_L;
            N->block(gb, base, kSiteGradient, m) = (C[p][k].topRows(m) * inv_L).transpose();
        }
    }
    if (unknowns.gradient) {
        N->block(gb, gb, kSiteGradient, kSiteGradient) = H;
        v->segment(gb, kSiteGradient) = hv;
    }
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

double SiteProblem::gradient(const SiteWeights& w, const Eigen::VectorXd& x,
                             Eigen::VectorXd* g) const {
    const int m = unknowns.m(), gb = unknowns.gBase();
    g->setZero(x.size());
    double ssr = 0.0;
    double u_buf[8];
    for (std::size_t i = 0; i < data.base.measured_nT.size(); ++i)
        for (int p = 0; p < kSitePairs; ++p) {
            const double wi = w.at(p, i);
            if (wi == 0.0) continue;
            Eigen::Vector3d d;
            design(i, p, u_buf, &d);
            const Eigen::Map<const Eigen::VectorXd> u(u_buf, m);
            const double inv_L = 1.0 / pairs[p].distance_m;
            for (int k = 0; k < 3; ++k) {
                const int base = (p * 3 + k) * m;
                double model = u.dot(x.segment(base, m)) * inv_L;
                Eigen::Matrix<double, kSiteGradient, 1> h;
                if (unknowns.gradient) {
                    gradientRow(data.R_array_to_lab[i], k, pairs[p].axis, h.data());
                    model += h.dot(x.segment(gb, kSiteGradient));
                }
                const double r = d(k) * inv_L - model;
                ssr += wi * r * r;
                g->segment(base, m) += u * (wi * r * inv_L);
                if (unknowns.gradient) g->segment(gb, kSiteGradient) += h * (wi * r);
            }
        }
    return 0.5 * ssr;
}

void SiteProblem::residual2(const Eigen::VectorXd& x, std::vector<double> e2[kSitePairs]) const {
    const std::size_t n = data.base.measured_nT.size();
    for (int p = 0; p < kSitePairs; ++p) {
        e2[p].resize(n);
        for (std::size_t i = 0; i < n; ++i) e2[p][i] = residual(x, i, p).squaredNorm();
    }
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
                          double* cost1, Eigen::MatrixXd* normal_out) {
    Eigen::MatrixXd N;
    Eigen::VectorXd v;
    double yy = 0.0;
    prob.normal(w, &N, &v, &yy);
    const SiteNormalSolver solver(N);
    Eigen::VectorXd x = solver.solve(v);
    Eigen::VectorXd g;
    const double c0 = prob.gradient(w, x, &g);
    x += solver.solve(g);
    if (cost0) *cost0 = c0;
    if (cost1) *cost1 = prob.gradient(w, x, &g);
    if (normal_out) *normal_out = std::move(N);
    return x;
}

}  // namespace tensorcal::detail
