// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/covariance.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "tensorcal/calibration.h"

namespace tensorcal::detail {
namespace {
constexpr int kChunkRows = 2048;

// The singular value below which the data's spread along a direction is within the noise.
double nullThreshold(const CovarianceLimits& l, double sigma, long rows) {
    if (!(l.field_scale_nT > 0.0) || !std::isfinite(sigma) || rows <= 0) return 0.0;
    return l.null_noise_factor * sigma * std::sqrt(double(rows)) / l.field_scale_nT;
}

bool isNull(double s, double smax, double noise_null, const CovarianceLimits& l) {
    return smax == 0.0 || !(s > smax * l.relative_null) || !(s > noise_null);
}
}  // namespace

RFactor::RFactor(int params)
    : p_(params), R_(Eigen::MatrixXd::Zero(params, params)), pending_(kChunkRows, params) {}

void RFactor::flush() {
    if (pending_rows_ == 0) return;
    Eigen::MatrixXd stack(p_ + pending_rows_, p_);
    stack.topRows(p_) = R_;
    stack.bottomRows(pending_rows_) = pending_.topRows(pending_rows_);
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(stack);
    R_ = qr.matrixQR().topRows(p_).triangularView<Eigen::Upper>();
    pending_rows_ = 0;
}

void RFactor::addRows(const Eigen::MatrixXd& rows) {
    for (Eigen::Index i = 0; i < rows.rows(); ++i) {
        pending_.row(pending_rows_++) = rows.row(i);
        if (pending_rows_ == kChunkRows) flush();
    }
    flush();
}

void RFactor::addCrs(const ceres::CRSMatrix& J) {
    for (int i = 0; i < J.num_rows; ++i) {
        pending_.row(pending_rows_).setZero();
        for (int k = J.rows[i]; k < J.rows[i + 1]; ++k)
            pending_(pending_rows_, J.cols[k]) = J.values[k];
        if (++pending_rows_ == kChunkRows) flush();
    }
    flush();
}

CovarianceReport analyseCovariance(const RFactor& rf, double ssr, long n,
                                   const CovarianceLimits& limits) {
    CovarianceReport rep;
    const int p = rf.params();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    rep.sd.assign(p, nan);
    rep.determined.assign(p, false);
    if (p == 0) return rep;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(rf.R(), Eigen::ComputeFullV);
    const Eigen::VectorXd s = svd.singularValues();
    const Eigen::MatrixXd& V = svd.matrixV();
    rep.sigma = n > p ? std::sqrt(std::max(0.0, ssr) / double(n - p)) : nan;
    const double smax = s(0);
    rep.condition_number = s(p - 1) > 0 ? smax / s(p - 1) : std::numeric_limits<double>::infinity();
    rep.imprecise.assign(p, false);
    const double noise_null = nullThreshold(limits, rep.sigma, n);
    Eigen::VectorXd null_share = Eigen::VectorXd::Zero(p), var = Eigen::VectorXd::Zero(p);
    for (int k = 0; k < p; ++k) {
        const Eigen::VectorXd v2 = V.col(k).array().square();
        if (isNull(s(k), smax, noise_null, limits)) {
            // The parameters a null direction moves: those within 5 % of its largest entry
            // (in scaled units an offset moves ~Bz / Fs as much as the column of P it trades
            // with, and it is still undetermined).
            const double top = V.col(k).cwiseAbs().maxCoeff();
            for (int j = 0; j < p; ++j)
                if (std::abs(V(j, k)) >= 0.05 * top) null_share(j) = 1.0;
            continue;
        }
        var += v2 / (s(k) * s(k));
        ++rep.rank;
    }
    for (int j = 0; j < p; ++j) {
        // A null direction that the noise only nearly annihilates is itself noisy and leaks
        // ~1 % into other parameters: those below 5 % of its largest entry stay determined.
        rep.determined[j] = null_share(j) == 0.0;
        if (!rep.determined[j]) continue;
        rep.sd[j] = rep.sigma * std::sqrt(var(j));
        rep.imprecise[j] = !(rep.sd[j] <= limits.imprecise_sd);
    }
    return rep;
}

Eigen::MatrixXd covarianceMatrix(const RFactor& rf, double sigma, long rows,
                                 const CovarianceLimits& limits) {
    const int p = rf.params();
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(p, p);
    if (p == 0 || !std::isfinite(sigma)) return C;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(rf.R(), Eigen::ComputeFullV);
    const Eigen::VectorXd s = svd.singularValues();
    const Eigen::MatrixXd& V = svd.matrixV();
    const double noise_null = nullThreshold(limits, sigma, rows);
    for (int k = 0; k < p; ++k)
        if (!isNull(s(k), s(0), noise_null, limits))
            C += (sigma * sigma / (s(k) * s(k))) * V.col(k) * V.col(k).transpose();
    return C;
}

namespace {
// (J^T W J)^+ over the directions that are not null at noise sigma.
Eigen::MatrixXd innerInverse(const RFactor& rf, double sigma, long rows,
                             const CovarianceLimits& limits) {
    const int p = rf.params();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(rf.R(), Eigen::ComputeFullV);
    const Eigen::VectorXd s = svd.singularValues();
    const Eigen::MatrixXd& V = svd.matrixV();
    const double noise_null = nullThreshold(limits, sigma, rows);
    Eigen::MatrixXd inner = Eigen::MatrixXd::Zero(p, p);
    for (int k = 0; k < p; ++k)
        if (!isNull(s(k), s(0), noise_null, limits))
            inner += V.col(k) * V.col(k).transpose() / (s(k) * s(k));
    return inner;
}
}  // namespace

Eigen::MatrixXd sandwichCovariance(const RFactor& rf, const RFactor& middle, double sigma,
                                   long rows, const CovarianceLimits& limits) {
    const int p = rf.params();
    if (p == 0 || !std::isfinite(sigma)) return Eigen::MatrixXd::Zero(p, p);
    const Eigen::MatrixXd B = middle.R() * innerInverse(rf, sigma, rows, limits);
    return sigma * sigma * (B.transpose() * B);  // B^T B = (J^T W J)^+ J^T M J (J^T W J)^+
}

void sandwichSd(const RFactor& rf, const RFactor& middle, long rows, const CovarianceLimits& limits,
                CovarianceReport* rep) {
    if (rf.params() == 0 || !std::isfinite(rep->sigma)) return;
    const Eigen::MatrixXd B = middle.R() * innerInverse(rf, rep->sigma, rows, limits);
    for (int j = 0; j < rf.params(); ++j) {
        const std::size_t u = std::size_t(j);
        if (!rep->determined[u]) continue;
        rep->sd[u] = rep->sigma * B.col(j).norm();
        rep->imprecise[u] = !(rep->sd[u] <= limits.imprecise_sd);
    }
}

std::vector<Message> describeUndetermined(const std::vector<std::string>& names,
                                          const std::vector<bool>& determined) {
    std::vector<Message> out;
    for (const UndeterminedGroup& g : undeterminedGroups(names, determined)) {
        if (g.column >= 0) {
            out.push_back(makeMessage(MessageCode::CalColumnInseparable,
                                      {MessageArg::str("axis", std::string(1, "xyz"[g.column])),
                                       MessageArg::str("sensor", g.sensor)}));
            continue;
        }
        std::string list;
        for (std::size_t k = 0; k < g.names.size(); ++k) list += (k ? ", " : "") + g.names[k];
        if (g.sensor.empty())
            out.push_back(
                makeMessage(MessageCode::CalNotDetermined, {MessageArg::str("names", list)}));
        else
            out.push_back(
                makeMessage(MessageCode::CalSensorNotDetermined,
                            {MessageArg::str("sensor", g.sensor), MessageArg::str("names", list)}));
    }
    return out;
}

}  // namespace tensorcal::detail

namespace tensorcal {

std::vector<UndeterminedGroup> undeterminedGroups(const std::vector<std::string>& names,
                                                  const std::vector<bool>& determined) {
    // Group by sensor prefix ("P3", "Q3" -> sensor "3"): recognise "column a of P with Q".
    std::map<std::string, std::vector<std::string>> by_sensor;
    std::vector<UndeterminedGroup> loose;
    for (std::size_t j = 0; j < names.size() && j < determined.size(); ++j) {
        if (determined[j]) continue;
        const std::string& n = names[j];
        if (n.size() >= 2 && (n[0] == 'P' || n[0] == 'Q') &&
            std::isdigit(static_cast<unsigned char>(n[1])))
            by_sensor[n.substr(1, 1)].push_back(n);
        else
            loose.push_back({"", -1, {n}});
    }
    std::vector<UndeterminedGroup> out;
    for (auto& [sensor, list] : by_sensor) {
        int column_count[3] = {0, 0, 0}, q = 0, other = 0;
        for (const std::string& n : list) {
            if (n[0] == 'Q')
                ++q;
            else if (n.size() >= 8 && n[2] == '[' && n[5] == '[')
                ++column_count[n[6] - '0'];
            else
                ++other;
        }
        UndeterminedGroup g{sensor, -1, std::move(list)};
        for (int a = 0; a < 3; ++a)
            if (column_count[a] == 3 && column_count[(a + 1) % 3] == 0 &&
                column_count[(a + 2) % 3] == 0 && q == 3 && other == 0)
                g.column = a;
        out.push_back(std::move(g));
    }
    for (UndeterminedGroup& g : loose) out.push_back(std::move(g));
    return out;
}

}  // namespace tensorcal
