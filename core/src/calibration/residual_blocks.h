// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The residual blocks of a Ceres problem, evaluated by calling their cost functions directly
// into dense rows: Problem::Evaluate builds an evaluator and a sparse Jacobian on every call,
// which the dense solvers here (trust_region, linear_compression) would only copy again.
#include <ceres/ceres.h>

#include <Eigen/Core>
#include <vector>

namespace tensorcal::detail {

class ResidualBlocks {
  public:
    // `blocks` (sizes `sizes`) in parameter-vector order; every residual block must use only
    // these. Values are read from the blocks' memory at each evaluate().
    ResidualBlocks(ceres::Problem& problem, const std::vector<double*>& blocks,
                   const std::vector<int>& sizes);

    int count() const { return static_cast<int>(blocks_.size()); }
    int rows(int b) const { return blocks_[std::size_t(b)].cost->num_residuals(); }
    long firstRow(int b) const { return blocks_[std::size_t(b)].row; }
    long rows() const { return rows_; }

    // Residuals of block b into `residuals`; with J, its Jacobian into J's rows [row, row +
    // rows(b)), columns in parameter-vector order (other columns untouched). False when the
    // cost function fails.
    bool evaluate(int b, double* residuals, Eigen::MatrixXd* J, long row);

  private:
    struct Block {
        const ceres::CostFunction* cost = nullptr;
        std::vector<double*> params;
        std::vector<int> cols;                 // first column of each parameter block
        std::vector<std::vector<double>> jac;  // row-major scratch, one per parameter block
        std::vector<double*> jac_ptrs;
        long row = 0;
    };
    std::vector<Block> blocks_;
    long rows_ = 0;
};

}  // namespace tensorcal::detail
