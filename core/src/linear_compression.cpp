#include "linear_compression.h"

#include <algorithm>
#include <numeric>

namespace tensorcal::detail {
namespace {
constexpr int kChunkRows = 2048;
}

LinearCompression compressLinear(ceres::Problem& problem, const std::vector<double*>& blocks,
                                 const std::vector<int>& sizes) {
    LinearCompression c;
    c.sizes = sizes;
    const int p = std::accumulate(sizes.begin(), sizes.end(), 0);
    c.x0.resize(p);
    for (std::size_t b = 0, k = 0; b < blocks.size(); ++b)
        for (int j = 0; j < sizes[b]; ++j) c.x0[static_cast<Eigen::Index>(k++)] = blocks[b][j];

    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks = blocks;
    eo.apply_loss_function = false;
    eo.num_threads = 1;
    double cost = 0.0;
    std::vector<double> r0;
    ceres::CRSMatrix J;
    problem.Evaluate(eo, &cost, &r0, nullptr, &J);
    c.rows = J.num_rows;

    // Rows of the augmented matrix [R z; 0 rho] carried from chunk to chunk, then the chunk.
    const int top = p + 1;
    Eigen::MatrixXd m(top + std::min(kChunkRows, J.num_rows), p + 1);
    Eigen::MatrixXd carried = Eigen::MatrixXd::Zero(top, p + 1);
    for (int begin = 0; begin < J.num_rows; begin += kChunkRows) {
        const int n = std::min(kChunkRows, J.num_rows - begin);
        m.setZero();
        m.topRows(top) = carried;
        for (int i = 0; i < n; ++i) {
            const int row = begin + i;
            for (int k = J.rows[row]; k < J.rows[row + 1]; ++k) m(top + i, J.cols[k]) = J.values[k];
            m(top + i, p) = r0[static_cast<std::size_t>(row)];
        }
        Eigen::Ref<Eigen::MatrixXd> view = m.topRows(top + n);
        const Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(view);  // in place
        carried = m.topRows(top).triangularView<Eigen::Upper>();
    }
    c.R = carried.topLeftCorner(p, p);
    c.qtr0 = carried.col(p).head(p);
    c.ssr_rest = carried(p, p) * carried(p, p);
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
