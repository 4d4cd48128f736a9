// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A least-squares problem whose residuals are linear in the parameters, r(x) = r0 + J (x - x0),
// has, up to a constant, the same cost, gradient and Gauss-Newton matrix as the p residuals
// R (x - x0) + Q^T r0 with J = Q R. LM therefore takes the same steps on p rows instead of m:
// on the components objective (6 rows per sample) that is the difference between a solve that
// grows with the data and one that does not.
#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <vector>

namespace tensorcal::detail {

struct LinearCompression {
    Eigen::MatrixXd R;     // p x p, upper triangular
    Eigen::VectorXd qtr0;  // Q^T r0
    Eigen::VectorXd x0;    // where the problem was linearised
    // The part of the sum of squares no parameter change can remove. Exact from the QR; from
    // the Gram matrix a difference of large numbers, so report costs from the full problem.
    double ssr_rest = 0.0;
    double ssr_initial = 0.0;  // |r0|^2
    std::vector<int> sizes;    // parameter block sizes, in order
    long rows = 0;             // residuals compressed
    const char* method = "";   // "Gram" (Cholesky of J^T J, well conditioned) or "QR"
};

// Linearises `problem` at the current values of `blocks` and compresses it: by the Cholesky
// factor of the Gram matrix of [J r0] when J is well conditioned (cond < 1e3, so cond^2 eps
// stays near 1e-10), else by a streaming Householder QR. Only valid when every residual is
// linear in the parameters.
LinearCompression compressLinear(ceres::Problem& problem, const std::vector<double*>& blocks,
                                 const std::vector<int>& sizes);

// Fills R, qtr0 and the sums of squares of `c` from the full Gram matrix [J r0]^T [J r0]
// ((p + 1) x (p + 1); c->rows already set). False, leaving them unset, when J is not well
// conditioned enough for the Gram route (see compressLinear).
bool compressFromGram(const Eigen::MatrixXd& gram, LinearCompression* c);

// The compressed residuals R (x - x0) + Q^T r0 over the original parameter blocks.
class CompressedLinearCost : public ceres::CostFunction {
  public:
    explicit CompressedLinearCost(LinearCompression c);
    bool Evaluate(double const* const* parameters, double* residuals,
                  double** jacobians) const override;

  private:
    LinearCompression c_;
};

}  // namespace tensorcal::detail
