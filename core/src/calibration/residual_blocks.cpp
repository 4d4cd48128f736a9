// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibration/residual_blocks.h"

namespace tensorcal::detail {

ResidualBlocks::ResidualBlocks(ceres::Problem& problem, const std::vector<double*>& blocks,
                               const std::vector<int>& sizes) {
    std::vector<int> offsets;
    int col = 0;
    for (int s : sizes) offsets.push_back((col += s) - s);
    std::vector<ceres::ResidualBlockId> ids;
    problem.GetResidualBlocks(&ids);
    for (ceres::ResidualBlockId id : ids) {
        Block b;
        b.cost = problem.GetCostFunctionForResidualBlock(id);
        b.row = rows_;
        problem.GetParameterBlocksForResidualBlock(id, &b.params);
        for (double* p : b.params) {
            int c = -1;  // not a parameter of ours: held constant
            for (std::size_t k = 0; k < blocks.size(); ++k)
                if (blocks[k] == p) c = offsets[k];
            b.cols.push_back(c);
        }
        const int n = b.cost->num_residuals();
        for (int32_t size : b.cost->parameter_block_sizes())
            b.jac.emplace_back(std::size_t(n) * std::size_t(size));
        for (auto& v : b.jac) b.jac_ptrs.push_back(v.data());
        rows_ += n;
        blocks_.push_back(std::move(b));
    }
}

bool ResidualBlocks::evaluate(int index, double* residuals, Eigen::MatrixXd* J, long row) {
    Block& b = blocks_[std::size_t(index)];
    if (!b.cost->Evaluate(b.params.data(), residuals, J ? b.jac_ptrs.data() : nullptr))
        return false;
    if (!J) return true;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const int n = b.cost->num_residuals();
    const std::vector<int32_t>& sizes = b.cost->parameter_block_sizes();
    for (std::size_t q = 0; q < sizes.size(); ++q)
        if (b.cols[q] >= 0)
            J->block(row, b.cols[q], n, sizes[q]) =
                Eigen::Map<const RowMajor>(b.jac[q].data(), n, sizes[q]);
    return true;
}

}  // namespace tensorcal::detail
