// SPDX-License-Identifier: GPL-3.0-or-later
// Joint linear least squares of the paper model's sensor corrections with the site gradient
// G_lab (5 unknowns: symmetric, traceless) and per-sensor temperature terms. Each residual row
// (pair p, tensor row k) touches one block of m sensor unknowns, whose design u = (B/Fs, 1,
// [dT], [B/Fs dT]) is the same for the three rows of a pair, and the 5 gradient unknowns: the
// normal equations are assembled from those small blocks (~500 flops per sample).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "calibration/calibration_internal.h"
#include "tensorcal/message.h"
#include "tensorcal/site_gradient.h"

namespace tensorcal {
namespace {

constexpr int kGradient = 5;  // G_lab: xx, yy, xy, xz, yz (zz = -xx - yy)
constexpr int kPairs = 2;

struct Unknowns {
    bool offset = false, scale = false, gradient = false;
    int m() const { return 4 + (offset ? 1 : 0) + (scale ? 3 : 0); }  // per (pair, row) block
    int gBase() const { return kPairs * 3 * m(); }
    int count() const { return gBase() + (gradient ? kGradient : 0); }
};

// The basis of symmetric traceless matrices the 5 gradient unknowns weigh.
Eigen::Matrix3d gradientBasis(int j) {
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

// Row k, column p of R^T E_j R for the 5 basis matrices: r_k^T E_j r_p with r = R's columns.
void gradientRow(const Eigen::Matrix3d& R, int k, int p, double h[kGradient]) {
    const Eigen::Vector3d a = R.col(k), c = R.col(p);
    h[0] = a.x() * c.x() - a.z() * c.z();
    h[1] = a.y() * c.y() - a.z() * c.z();
    h[2] = a.x() * c.y() + a.y() * c.x();
    h[3] = a.x() * c.z() + a.z() * c.x();
    h[4] = a.y() * c.z() + a.z() * c.y();
}

struct Problem {
    const SiteData& data;
    Unknowns unknowns;
    double inv_scale = 1.0 / 55000.0;
    double ref_C = 0.0;
    GradientPair pairs[kPairs];

    // Design of pair p at sample i (size m), and the pair's measured difference d (nT).
    void design(std::size_t i, int p, double* u, Eigen::Vector3d* d) const {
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

    // Normal equations N x = v of the whole problem, and y^T y.
    void normal(Eigen::MatrixXd* N, Eigen::VectorXd* v, double* yy) const {
        const int m = unknowns.m(), n = unknowns.count(), gb = unknowns.gBase();
        N->setZero(n, n);
        v->setZero(n);
        *yy = 0.0;
        Eigen::MatrixXd S[kPairs] = {Eigen::MatrixXd::Zero(m, m), Eigen::MatrixXd::Zero(m, m)};
        Eigen::MatrixXd C[kPairs][3];
        Eigen::VectorXd sv[kPairs][3];
        for (int p = 0; p < kPairs; ++p)
            for (int k = 0; k < 3; ++k) {
                C[p][k] = Eigen::MatrixXd::Zero(m, kGradient);
                sv[p][k] = Eigen::VectorXd::Zero(m);
            }
        Eigen::Matrix<double, kGradient, kGradient> H =
            Eigen::Matrix<double, kGradient, kGradient>::Zero();
        Eigen::Matrix<double, kGradient, 1> hv = Eigen::Matrix<double, kGradient, 1>::Zero();
        double u_buf[8];
        for (std::size_t i = 0; i < data.base.measured_nT.size(); ++i) {
            for (int p = 0; p < kPairs; ++p) {
                Eigen::Vector3d d;
                design(i, p, u_buf, &d);
                const Eigen::Map<const Eigen::VectorXd> u(u_buf, m);
                const double inv_L = 1.0 / pairs[p].distance_m;
                S[p].noalias() += u * u.transpose();
                for (int k = 0; k < 3; ++k) {
                    const double y = d(k) * inv_L;
                    *yy += y * y;
                    sv[p][k].noalias() += u * y;  // times inv_L below
                    if (!unknowns.gradient) continue;
                    Eigen::Matrix<double, kGradient, 1> h;
                    gradientRow(data.R_array_to_lab[i], k, pairs[p].axis, h.data());
                    C[p][k].noalias() += u * h.transpose();  // times inv_L below
                    H.noalias() += h * h.transpose();
                    hv += h * y;
                }
            }
        }
        for (int p = 0; p < kPairs; ++p) {
            const double inv_L = 1.0 / pairs[p].distance_m;
            for (int k = 0; k < 3; ++k) {
                const int base = (p * 3 + k) * m;
                N->block(base, base, m, m) = S[p] * (inv_L * inv_L);
                v->segment(base, m) = sv[p][k] * inv_L;
                if (!unknowns.gradient) continue;
                N->block(base, gb, m, kGradient) = C[p][k] * inv_L;
                N->block(gb, base, kGradient, m) = (C[p][k] * inv_L).transpose();
            }
        }
        if (unknowns.gradient) {
            N->block(gb, gb, kGradient, kGradient) = H;
            v->segment(gb, kGradient) = hv;
        }
    }

    // J^T r and 0.5 r^T r at x, from the residuals themselves (full precision).
    double gradient(const Eigen::VectorXd& x, Eigen::VectorXd* g) const {
        const int m = unknowns.m(), gb = unknowns.gBase();
        g->setZero(x.size());
        double ssr = 0.0;
        double u_buf[8];
        for (std::size_t i = 0; i < data.base.measured_nT.size(); ++i)
            for (int p = 0; p < kPairs; ++p) {
                Eigen::Vector3d d;
                design(i, p, u_buf, &d);
                const Eigen::Map<const Eigen::VectorXd> u(u_buf, m);
                const double inv_L = 1.0 / pairs[p].distance_m;
                for (int k = 0; k < 3; ++k) {
                    const int base = (p * 3 + k) * m;
                    double model = u.dot(x.segment(base, m)) * inv_L;
                    Eigen::Matrix<double, kGradient, 1> h;
                    if (unknowns.gradient) {
                        gradientRow(data.R_array_to_lab[i], k, pairs[p].axis, h.data());
                        model += h.dot(x.segment(gb, kGradient));
                    }
                    const double r = d(k) * inv_L - model;
                    ssr += r * r;
                    g->segment(base, m) += u * (r * inv_L);
                    if (unknowns.gradient) g->segment(gb, kGradient) += h * r;
                }
            }
        return 0.5 * ssr;
    }
};

// Pseudo-inverse solve on the equilibrated normal equations; also the matrix square root
// rows (for the covariance analysis shared with the other pipelines).
struct NormalSolver {
    Eigen::VectorXd D;  // column scaling
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
    double floor = 0.0;

    explicit NormalSolver(const Eigen::MatrixXd& N) {
        D = N.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
        eig.compute(D.asDiagonal() * N * D.asDiagonal());
        floor = eig.eigenvalues().maxCoeff() * 1e-15;
    }
    Eigen::VectorXd solve(const Eigen::VectorXd& v) const {
        const Eigen::VectorXd w = eig.eigenvectors().transpose() * (D.asDiagonal() * v);
        Eigen::VectorXd z(w.size());
        for (Eigen::Index i = 0; i < w.size(); ++i)
            z(i) = eig.eigenvalues()(i) > floor ? w(i) / eig.eigenvalues()(i) : 0.0;
        return D.asDiagonal() * (eig.eigenvectors() * z);
    }
    // Rows S with S^T S = N.
    Eigen::MatrixXd root() const {
        const Eigen::VectorXd s = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
        return s.asDiagonal() * eig.eigenvectors().transpose() * D.cwiseInverse().asDiagonal();
    }
};

std::string entryName(const char* what, int sensor, int k, int j) {
    std::string n = what;
    n.insert(1, 1, static_cast<char>('1' + sensor));  // "P_temp" -> "P3_temp"
    n += '[';
    n += static_cast<char>('0' + k);
    if (j >= 0) {
        n += "][";
        n += static_cast<char>('0' + j);
    }
    n += ']';
    return n;
}

}  // namespace

CalibrationResult calibrateSite(const SiteData& data, const CalibrationOptions& options,
                                const SiteFitOptions& site) {
    const auto t0 = std::chrono::steady_clock::now();
    CalibrationResult res;
    res.model = ModelKind::Paper;
    res.objective = Objective::Components;
    res.pipeline_requested = options.pipeline;
    res.pipeline_used = Pipeline::Linear;
    const CalibrationData& base = data.base;
    const int n_samples = static_cast<int>(base.measured_nT.size());
    res.samples = n_samples;
    if (options.model != ModelKind::Paper || base.geometry.layout != Layout::Cross) {
        res.status = Status::error(StatusCode::BadInput,
                                   "the site gradient and temperature terms need the paper model "
                                   "on the cross layout (the full and scalar models: not yet)");
        return res;
    }
    if (site.site_gradient && data.R_array_to_lab.size() != base.measured_nT.size()) {
        res.status =
            Status::error(StatusCode::BadInput, "the site gradient needs one attitude per sample");
        return res;
    }
    const bool want_temp = site.temperature != TemperatureModel::None;
    if (want_temp && data.temp_C.size() != base.measured_nT.size()) {
        res.status = Status::error(StatusCode::BadInput,
                                   "the temperature terms need one temperature per sample");
        return res;
    }

    Problem prob{data, {}, 1.0, 0.0, {base.geometry.pairs[0], base.geometry.pairs[1]}};
    const detail::PaperData paper = detail::makePaperData(base);  // for its field scale
    prob.inv_scale = paper.inv_scale;
    std::vector<bool> estimated(4, false);
    for (const GradientPair& g : prob.pairs) estimated[static_cast<std::size_t>(g.minus)] = true;

    std::optional<TemperatureTerms> terms;
    if (want_temp) {
        TemperatureTerms t;
        t.scale = site.temperature == TemperatureModel::OffsetScale;
        double lo = INFINITY, hi = -INFINITY, sum = 0.0;
        long count = 0;
        for (const auto& temps : data.temp_C)
            for (const GradientPair& g : prob.pairs) {
                const double T = temps[static_cast<std::size_t>(g.minus)];
                lo = std::min(lo, T), hi = std::max(hi, T), sum += T, ++count;
            }
        t.ref_C = count ? sum / double(count) : 0.0;
        t.span_C = count ? hi - lo : 0.0;
        t.identifiable = t.span_C >= site.min_temp_span_C;
        t.estimated = estimated;
        t.Q_temp_nT_per_C.assign(4, Eigen::Vector3d::Zero());
        t.Q_temp_sd_nT_per_C.assign(4, Eigen::Vector3d::Constant(NAN));
        t.P_temp_per_C.assign(4, Eigen::Matrix3d::Zero());
        t.P_temp_sd_per_C.assign(4, Eigen::Matrix3d::Constant(NAN));
        if (!t.identifiable) {
            t.estimated.assign(4, false);  // too little span: the terms are left out of the fit
            for (auto& q : t.Q_temp_nT_per_C) q.setConstant(NAN);
            for (auto& p : t.P_temp_per_C) p.setConstant(NAN);
        }
        prob.ref_C = t.ref_C;
        prob.unknowns.offset = t.identifiable;
        prob.unknowns.scale = t.identifiable && t.scale;
        terms = t;
    }
    prob.unknowns.gradient = site.site_gradient;
    const Unknowns& U = prob.unknowns;
    const int n = U.count(), m = U.m();
    const long rows = 6L * n_samples;
    if (rows < n + 1) {
        res.identifiable = false;
        res.verdict = {makeMessage(MessageCode::CalTooFewSamples,
                                   {MessageArg::count("n", n_samples), MessageArg::count("p", n),
                                    MessageArg::count("min", (n + 1 + 5) / 6)})};
        res.status = detail::notIdentifiable(res.verdict);
        return res;
    }

    // Closed form.
    auto t_stage = std::chrono::steady_clock::now();
    Eigen::MatrixXd N;
    Eigen::VectorXd v;
    double yy = 0.0;
    prob.normal(&N, &v, &yy);
    const NormalSolver solver(N);
    Eigen::VectorXd x = solver.solve(v);
    auto seconds = [](auto from) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
    };
    StageSummary linear;
    linear.stage = "linear";
    linear.iterations = 1;
    linear.evaluations = 1;
    linear.initial_cost = 0.5 * yy;
    linear.final_cost = std::max(0.0, 0.5 * (yy - 2.0 * x.dot(v) + x.dot(N * x)));
    linear.seconds = seconds(t_stage);
    linear.message = "closed form: normal equations of " + std::to_string(n) +
                     " unknowns (sensors 3, 4" + (U.gradient ? ", site gradient" : "") +
                     (U.offset ? ", temperature" : "") + ")";
    res.stages.push_back(linear);
    if (options.cancel && options.cancel->load()) {
        res.status = Status::error(StatusCode::Cancelled, "calibration cancelled");
        return res;
    }

    // Polish: the residual is linear, so LM's step is the Gauss-Newton step; taken once from
    // the exact residuals it removes the normal equations' rounding.
    t_stage = std::chrono::steady_clock::now();
    Eigen::VectorXd g;
    const double cost0 = prob.gradient(x, &g);
    const Eigen::VectorXd step = solver.solve(g);
    Eigen::VectorXd gx;
    x += step;
    const double cost1 = prob.gradient(x, &gx);
    StageSummary polish;
    polish.stage = "levenberg-marquardt";
    polish.iterations = 1;
    polish.evaluations = 2;
    polish.initial_cost = cost0;
    polish.final_cost = cost1;
    polish.seconds = seconds(t_stage);
    polish.message = "linear residual: one Gauss-Newton step from the closed form";
    res.stages.push_back(polish);
    res.final_cost = cost1;

    // Covariance and identifiability, as the other pipelines judge them.
    detail::RFactor rf(n);
    rf.addRows(solver.root());
    const detail::CovarianceReport cov = detail::analyseCovariance(rf, 2.0 * cost1, rows);
    res.noise_sigma = cov.sigma;
    res.condition_number = cov.condition_number;
    res.rank = cov.rank;

    // Unpack: block (pair p, row k) = dP row k (3), Q_k, [Kq_k], [Kp row k (3)].
    res.correction = ArrayCorrection::identity(4);
    res.correction_sd = ArrayCorrection::identity(4);
    for (auto& s : res.correction_sd.sensors) s.P.setZero();
    std::vector<std::string> names(static_cast<std::size_t>(n));
    std::vector<double> values(static_cast<std::size_t>(n)), units(static_cast<std::size_t>(n));
    std::vector<int> sensor_of(static_cast<std::size_t>(n), -1);
    for (int p = 0; p < kPairs; ++p) {
        const int s = prob.pairs[p].minus;
        SensorCorrection& c = res.correction.sensors[static_cast<std::size_t>(s)];
        SensorCorrection& sd = res.correction_sd.sensors[static_cast<std::size_t>(s)];
        for (int k = 0; k < 3; ++k) {
            const int b = (p * 3 + k) * m;
            auto put = [&](int j, std::string name, double unit, double offset) {
                const auto uj = static_cast<std::size_t>(b + j);
                names[uj] = std::move(name);
                values[uj] = offset + x(b + j) * unit;
                units[uj] = unit;
                sensor_of[uj] = s;
            };
            for (int j = 0; j < 3; ++j) {
                c.P(k, j) += x(b + j) * prob.inv_scale;
                sd.P(k, j) = cov.sd[static_cast<std::size_t>(b + j)] * prob.inv_scale;
                put(j, entryName("P", s, k, j), prob.inv_scale, k == j ? 1.0 : 0.0);
            }
            c.Q_nT(k) = x(b + 3);
            sd.Q_nT(k) = cov.sd[static_cast<std::size_t>(b + 3)];
            put(3, entryName("Q", s, k, -1), 1.0, 0.0);
            int j = 4;
            if (U.offset) {
                terms->Q_temp_nT_per_C[static_cast<std::size_t>(s)](k) = x(b + j);
                terms->Q_temp_sd_nT_per_C[static_cast<std::size_t>(s)](k) =
                    cov.sd[static_cast<std::size_t>(b + j)];
                put(j, entryName("Q_temp", s, k, -1), 1.0, 0.0);
                ++j;
            }
            if (U.scale)
                for (int a = 0; a < 3; ++a, ++j) {
                    terms->P_temp_per_C[static_cast<std::size_t>(s)](k, a) =
                        x(b + j) * prob.inv_scale;
                    terms->P_temp_sd_per_C[static_cast<std::size_t>(s)](k, a) =
                        cov.sd[static_cast<std::size_t>(b + j)] * prob.inv_scale;
                    put(j, entryName("P_temp", s, k, a), prob.inv_scale, 0.0);
                }
        }
    }
    if (terms && terms->identifiable && !terms->scale)
        for (auto& p : terms->P_temp_per_C) p.setZero();
    if (U.gradient) {
        const char* gnames[kGradient] = {"G_lab[xx]", "G_lab[yy]", "G_lab[xy]", "G_lab[xz]",
                                         "G_lab[yz]"};
        SiteGradient sg;
        // Covariance of the 5 unknowns, for the sds of all 9 entries (zz = -xx - yy).
        const Eigen::MatrixXd full = detail::covarianceMatrix(rf, cov.sigma, rows);
        const Eigen::MatrixXd Cg = full.block(U.gBase(), U.gBase(), kGradient, kGradient);
        for (int j = 0; j < kGradient; ++j) {
            const auto uj = static_cast<std::size_t>(U.gBase() + j);
            names[uj] = gnames[j];
            values[uj] = x(U.gBase() + j);
            units[uj] = 1.0;
            sg.G_lab_nT_m += x(U.gBase() + j) * gradientBasis(j);
        }
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                Eigen::Matrix<double, kGradient, 1> e;
                for (int j = 0; j < kGradient; ++j) e(j) = gradientBasis(j)(a, b);
                sg.sd_nT_m(a, b) = std::sqrt(std::max(0.0, e.dot(Cg * e)));
            }
        bool g_determined = true;
        for (int j = 0; j < kGradient; ++j)
            g_determined = g_determined && cov.determined[static_cast<std::size_t>(U.gBase() + j)];
        if (!g_determined) sg.sd_nT_m.setConstant(NAN);
        sg.ct_nT_m = sg.G_lab_nT_m.norm();
        res.site_gradient = sg;
    }
    for (int j = 0; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        Parameter par;
        par.name = names[uj];
        par.sensor = sensor_of[uj];
        par.value = values[uj];
        par.sd = cov.sd[uj] * units[uj];
        par.determined = cov.determined[uj];
        res.parameters.push_back(par);
        if (!par.determined) res.identifiable = false;
    }
    res.temperature = terms;

    // C_T before (raw) and after: the corrected tensor minus the modelled site gradient.
    const TemperatureTerms* tt = terms && terms->identifiable ? &*terms : nullptr;
    res.before.reserve(base.measured_nT.size());
    res.after.reserve(base.measured_nT.size());
    std::vector<double> ct_b, ct_a;
    ct_b.reserve(base.measured_nT.size());
    ct_a.reserve(base.measured_nT.size());
    for (std::size_t i = 0; i < base.measured_nT.size(); ++i) {
        res.before.push_back(invariants(gradientTensor(base.geometry, base.measured_nT[i])));
        Sample s;
        s.b_nT = base.measured_nT[i];
        if (!data.temp_C.empty()) s.sensor_temp_C = data.temp_C[i];
        Eigen::Matrix3d T = gradientTensor(base.geometry, applyCorrection(res.correction, tt, s));
        if (res.site_gradient) {
            const Eigen::Matrix3d& R = data.R_array_to_lab[i];
            T -= R.transpose() * res.site_gradient->G_lab_nT_m * R;
        }
        res.after.push_back(invariants(T));
        ct_b.push_back(res.before.back().CT_nT_m);
        ct_a.push_back(res.after.back().CT_nT_m);
    }
    res.ct_before = residualStats(ct_b);
    res.ct_after = residualStats(ct_a);

    std::ostringstream why;
    why << "components objective, closed form + polish, jointly with";
    if (U.gradient) why << " the site gradient (attitudes: " << toString(data.attitude_used) << ")";
    if (U.gradient && want_temp) why << " and";
    if (want_temp) why << " temperature terms (" << toString(site.temperature) << ")";
    res.pipeline_reason = genericMessage(why.str(), Severity::Info);
    if (res.identifiable) {
        res.verdict = {makeMessage(MessageCode::CalAllDetermined,
                                   {MessageArg::count("p", n), MessageArg::count("rank", cov.rank),
                                    MessageArg::num("condition", cov.condition_number, "", 6)})};
    } else {
        res.verdict = detail::describeUndetermined(names, cov.determined);
        res.verdict.push_back(
            makeMessage(MessageCode::CalRank,
                        {MessageArg::count("rank", cov.rank), MessageArg::count("p", n)}));
    }
    if (terms && !terms->identifiable) {
        res.identifiable = false;
        res.verdict.push_back(
            makeMessage(MessageCode::SiteTempSpanTooSmall,
                        {MessageArg::num("span_C", terms->span_C, "degC"),
                         MessageArg::num("min_C", site.min_temp_span_C, "degC")}));
    }
    if (!res.identifiable) res.status = detail::notIdentifiable(res.verdict);
    detail::finishOutcome(res);  // the same outcome rules as every other pipeline
    res.wall_seconds = seconds(t0);
    return res;
}

}  // namespace tensorcal
