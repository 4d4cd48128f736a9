// SPDX-License-Identifier: GPL-3.0-or-later
// The IRLS weight is rho'(s) of the loss the solver uses: robustWeight against Ceres' own
// HuberLoss and CauchyLoss (Evaluate(s, rho) gives rho[1] = rho'(s)) below, at and above the
// threshold a^2, and lossScale's constants against the 95 % efficiency at the normal that
// they stand for, worked out here by quadrature.
#include <ceres/loss_function.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "calibration/robust.h"

using namespace tensorcal;
using tensorcal::detail::lossScale;
using tensorcal::detail::robustWeight;

namespace {

double ceresWeight(const ceres::LossFunction& loss, double s) {
    double rho[3] = {0, 0, 0};
    loss.Evaluate(s, rho);
    return rho[1];
}

// Squared residuals around the threshold a^2 of a loss of scale a: far below, just below,
// at, just above, and far above; and the band between a and a^2 (or a^2 and a for a < 1),
// where a threshold at a instead of a^2 would give another weight.
std::vector<double> probes(double a) {
    const double t = a * a;
    return {0.0,     1e-6 * t, 0.25 * t, 0.999 * t,     t,       1.001 * t,
            2.0 * t, 10.0 * t, 1e4 * t,  0.5 * (a + t), 1e12 * t};
}

// Asymptotic efficiency at the standard normal of the M-estimator of location with psi:
// E[psi']^2 / E[psi^2] (Huber 1981, 4.2). Simpson's rule on [-12, 12], 24 000 intervals.
double efficiency(const std::function<double(double)>& psi,
                  const std::function<double(double)>& dpsi) {
    const int n = 24000;
    const double lo = -12.0, h = 24.0 / n;
    double e_dpsi = 0.0, e_psi2 = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double x = lo + i * h;
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        const double phi = std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI);
        e_dpsi += w * dpsi(x) * phi;
        e_psi2 += w * psi(x) * psi(x) * phi;
    }
    e_dpsi *= h / 3.0;
    e_psi2 *= h / 3.0;
    return e_dpsi * e_dpsi / e_psi2;
}

double huberEfficiency(double k) {
    return efficiency([k](double x) { return std::clamp(x, -k, k); },
                      [k](double x) { return std::abs(x) <= k ? 1.0 : 0.0; });
}

// psi of Cauchy's rho = c^2 log(1 + x^2 / c^2) / 2: x / (1 + x^2 / c^2).
double cauchyEfficiency(double c) {
    return efficiency([c](double x) { return x / (1.0 + x * x / (c * c)); },
                      [c](double x) {
                          const double u = x * x / (c * c);
                          return (1.0 - u) / ((1.0 + u) * (1.0 + u));
                      });
}

}  // namespace

TEST(RobustWeight, HuberIsCeresHuberDerivative) {
    for (double a : {0.3, 1.0, 1.345, 7.5, 2500.0}) {
        const ceres::HuberLoss huber(a);
        for (double s : probes(a)) {
            const double want = ceresWeight(huber, s);
            EXPECT_NEAR(robustWeight(RobustLoss::Huber, s, a), want, 1e-12 * want)
                << "a " << a << " s " << s;
        }
    }
}

TEST(RobustWeight, CauchyIsCeresCauchyDerivative) {
    for (double a : {0.3, 1.0, 2.385, 7.5, 2500.0}) {
        const ceres::CauchyLoss cauchy(a);
        for (double s : probes(a)) {
            const double want = ceresWeight(cauchy, s);
            EXPECT_NEAR(robustWeight(RobustLoss::Cauchy, s, a), want, 1e-12 * want)
                << "a " << a << " s " << s;
        }
    }
}

// The closed forms, so that a change in Ceres' convention would show here too: Huber 1 up to
// s = a^2 and a / sqrt(s) above (at 4 a^2: 1/2; at 100 a^2: 1/10); Cauchy 1/2 at s = a^2.
TEST(RobustWeight, ClosedFormsAtChosenPoints) {
    const double a = 3.0;
    EXPECT_EQ(robustWeight(RobustLoss::Huber, 8.99, a), 1.0);
    EXPECT_EQ(robustWeight(RobustLoss::Huber, 9.0, a), 1.0);
    EXPECT_DOUBLE_EQ(robustWeight(RobustLoss::Huber, 36.0, a), 0.5);
    EXPECT_DOUBLE_EQ(robustWeight(RobustLoss::Huber, 900.0, a), 0.1);
    EXPECT_DOUBLE_EQ(robustWeight(RobustLoss::Cauchy, 9.0, a), 0.5);
    EXPECT_DOUBLE_EQ(robustWeight(RobustLoss::Cauchy, 27.0, a), 0.25);
    // No loss, or no scale (a zero MAD): every sample counts fully.
    EXPECT_EQ(robustWeight(RobustLoss::None, 1e9, a), 1.0);
    EXPECT_EQ(robustWeight(RobustLoss::Huber, 1e9, 0.0), 1.0);
    EXPECT_EQ(robustWeight(RobustLoss::Cauchy, 1e9, 0.0), 1.0);
}

// 1.345 and 2.385 are the 95 %-efficiency constants (robust.h): at the constant lossScale
// uses for p = 1 and sigma = 1, the efficiency is 0.950 to 1e-3 (Huber's moves by about
// 0.01 per 0.1 of k near 1.345, so another two-decimal constant is off by more).
TEST(RobustWeight, LossScaleConstantsGiveNinetyFivePercentEfficiency) {
    const double k = lossScale(RobustLoss::Huber, 1.0, 1);
    const double c = lossScale(RobustLoss::Cauchy, 1.0, 1);
    EXPECT_NEAR(huberEfficiency(k), 0.95, 1e-3) << "k " << k;
    EXPECT_NEAR(cauchyEfficiency(c), 0.95, 1e-3) << "c " << c;
    // The check discriminates: 1.5 and 1.2 are 96 % and 93 %.
    EXPECT_GT(std::abs(huberEfficiency(1.5) - 0.95), 5e-3);
    EXPECT_GT(std::abs(huberEfficiency(1.2) - 0.95), 5e-3);
    // Linear in sigma, sqrt(p) for p components (e^2 of p components is sigma^2 chi^2_p).
    EXPECT_DOUBLE_EQ(lossScale(RobustLoss::Huber, 2.5, 3), 2.5 * std::sqrt(3.0) * k);
    EXPECT_DOUBLE_EQ(lossScale(RobustLoss::Cauchy, 0.4, 3), 0.4 * std::sqrt(3.0) * c);
}
