// SPDX-License-Identifier: GPL-3.0-or-later
// Links only if Ceres and every dependency named by TensorCalStaticCeres.cmake resolve.
#include <ceres/ceres.h>

struct Cost {
    template <typename T>
    bool operator()(const T* x, T* r) const {
        r[0] = x[0] - T(1.0);
        return true;
    }
};

int main() {
    double x = 0.0;
    ceres::Problem problem;
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Cost, 1, 1>(new Cost), nullptr, &x);
    ceres::Solver::Options options;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    return x > 0.5 ? 0 : 1;
}
