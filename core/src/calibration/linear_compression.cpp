// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/linear_compression.h"

#include <algorithm>
#include <functional>
#include <numeric>

#include "calibration/residual_blocks.h"

namespace tensorcal::detail {
namespace {

constexpr int kChunkRows = 2048;
// The Gram matrix squares the condition number: accept its Cholesky factor only while
// cond(J)^2 * eps stays near 1e-10, else redo the work by QR (exact to cond(J) * eps).
constexpr double kMaxGramCondition = 1e3;

using Chunk = Eigen::Ref<const Eigen::MatrixXd>;  // rows of [J r0]

// Calls `use` with consecutive chunks of rows of [J r0], evaluated block by block (no copy
// of the whole Jacobian is ever made). Returns the number of rows.
long forEachChunk(ceres::Problem& problem, const std::vector<double*>& blocks,
                  const std::vector<int>& sizes, int p, const std::function<void(Chunk)>& use) {
    ResidualBlocks rb(problem, blocks, sizes);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(kChunkRows, p + 1);
    long fill = 0;
    for (int b = 0; b < rb.count(); ++b) {
        const int n = rb.rows(b);
        if (fill + n > m.rows()) {
            if (fill > 0) use(m.topRows(fill));
            fill = 0;
            if (n > m.rows()) m.resize(n, p + 1);
        }
        m.middleRows(fill, n).setZero();
        rb.evaluate(b, m.col(p).data() + fill, &m, fill);
        fill += n;
    }
    if (fill > 0) use(m.topRows(fill));
    return rb.rows();
}

}  // namespace

bool compressFromGram(const Eigen::MatrixXd& gram, LinearCompression* c) {
    const Eigen::Index p = gram.rows() - 1;
    c->ssr_initial = gram(p, p);
    if (p == 0 || c->rows == 0) {
        c->R = Eigen::MatrixXd::Zero(p, p);
        c->qtr0 = Eigen::VectorXd::Zero(p);
        c->ssr_rest = c->ssr_initial;
        return true;
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(gram.topLeftCorner(p, p));
    if (llt.info() != Eigen::Success) return false;
    const Eigen::MatrixXd R = llt.matrixU();
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(R).singularValues();
    if (!(sv(p - 1) > 0.0 && sv(0) / sv(p - 1) < kMaxGramCondition)) return false;
    c->R = R;
    c->qtr0 = R.transpose().triangularView<Eigen::Lower>().solve(gram.col(p).head(p));
    c->ssr_rest = std::max(0.0, c->ssr_initial - c->qtr0.squaredNorm());
    c->method = "Gram";
    return true;
}

LinearCompression compressLinear(ceres::Problem& problem, const std::vector<double*>& blocks,
                                 const std::vector<int>& sizes) {
    LinearCompression c;
    c.sizes = sizes;
    const int p = std::accumulate(sizes.begin(), sizes.end(), 0);
    c.x0.resize(p);
    for (std::size_t b = 0, k = 0; b < blocks.size(); ++b)
        for (int j = 0; j < sizes[b]; ++j) c.x0[static_cast<Eigen::Index>(k++)] = blocks[b][j];

    // Fast path: the Gram matrix of [J r0] (a blocked rank update), then Cholesky.
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(p + 1, p + 1);
    c.rows = forEachChunk(problem, blocks, sizes, p, [&](Chunk m) {
        gram.selfadjointView<Eigen::Lower>().rankUpdate(m.transpose());
    });
    const Eigen::MatrixXd g = gram.selfadjointView<Eigen::Lower>();
    if (compressFromGram(g, &c)) return c;

    // Ill-conditioned or rank deficient: a streaming Householder QR of [J r0], carrying the
    // (p + 1) rows of the augmented triangle [R z; 0 rho] from chunk to chunk.
    const int top = p + 1;
    Eigen::MatrixXd carried = Eigen::MatrixXd::Zero(top, p + 1);
    Eigen::MatrixXd stack;
    forEachChunk(problem, blocks, sizes, p, [&](Chunk m) {
        stack.resize(top + m.rows(), p + 1);
        stack.topRows(top) = carried;
        stack.bottomRows(m.rows()) = m;
        const Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(stack);  // in place
        carried = stack.topRows(top).triangularView<Eigen::Upper>();
    });
    c.R = carried.topLeftCorner(p, p);
    c.qtr0 = carried.col(p).head(p);
    c.ssr_rest = carried(p, p) * carried(p, p);
    c.method = "QR";
    return c;
}

CompressedLinearCost::CompressedLinearCost(LinearCompression c) : c_(std::move(c)) {
    for (int s : c_.sizes) mutable_parameter_block_sizes()->push_back(s);
    set_num_residuals(static_cast<int>(c_.R.rows()));
}

bool CompressedLinearCost::Evaluate(double const* const* parameters, double* residuals,
                                    double** jacobians) const {
    const Eigen::Index p = c_.R.rows();
    Eigen::VectorXd dx(p);
    for (std::size_t b = 0, k = 0; b < c_.sizes.size(); ++b)
        for (int j = 0; j < c_.sizes[b]; ++j, ++k)
            dx[Eigen::Index(k)] = parameters[b][j] - c_.x0[Eigen::Index(k)];
    Eigen::Map<Eigen::VectorXd>(residuals, p) = c_.R * dx + c_.qtr0;
    if (jacobians == nullptr) return true;
    for (std::size_t b = 0, offset = 0; b < c_.sizes.size();
         offset += std::size_t(c_.sizes[b]), ++b) {
        if (jacobians[b] == nullptr) continue;
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            jacobians[b], p, c_.sizes[b]) = c_.R.middleCols(Eigen::Index(offset), c_.sizes[b]);
    }
    return true;
}

}  // namespace tensorcal::detail
