// SPDX-License-Identifier: GPL-3.0-or-later
// Dragonfly Algorithm: the reference constants, determinism, thread independence, convergence.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "tensorcal/dragonfly.h"

namespace tensorcal {
namespace {

DragonflyProblem sphere(int dim, double offset) {
    DragonflyProblem p;
    p.lower.assign(dim, -10.0);
    p.upper.assign(dim, 10.0);
    p.fitness = [dim, offset](const double* x) {
        double s = 0.0;
        for (int k = 0; k < dim; ++k) s += (x[k] - offset) * (x[k] - offset);
        return s;
    };
    return p;
}

TEST(Dragonfly, LevySigmaMatchesMirjalili) {
    // [Gamma(2.5) sin(0.75 pi) / (Gamma(1.25) 1.5 2^0.25)]^(1/1.5), worked out by hand: 0.69657.
    EXPECT_NEAR(levySigma(1.5), 0.69657, 1e-5);
}

TEST(Dragonfly, FindsTheMinimumOfASphere) {
    DragonflySettings s;
    s.population = 30;
    s.iterations = 200;
    const DragonflyResult r = dragonfly(sphere(5, 2.5), s);
    ASSERT_TRUE(r.status.ok());
    EXPECT_EQ(r.evaluations, 30L * 200L);
    EXPECT_EQ(r.iterations, 200);
    // From a random start in [-10, 10]^5 (mean fitness ~ 200) down near the optimum.
    EXPECT_LT(r.best_fitness, 0.5);
    for (double v : r.best) EXPECT_NEAR(v, 2.5, 0.7);
}

TEST(Dragonfly, DeterministicForASeedAndThreadCount) {
    DragonflySettings s;
    s.population = 20;
    s.iterations = 50;
    s.seed = 42;
    const DragonflyResult a = dragonfly(sphere(8, 1.0), s);
    s.threads = 2;
    const DragonflyResult b = dragonfly(sphere(8, 1.0), s);
    s.threads = 7;  // more threads than cores, uneven split
    const DragonflyResult c = dragonfly(sphere(8, 1.0), s);
    EXPECT_EQ(a.best, b.best);
    EXPECT_EQ(a.best, c.best);
    EXPECT_EQ(a.best_fitness, b.best_fitness);
    s.seed = 43;
    EXPECT_NE(dragonfly(sphere(8, 1.0), s).best, a.best);
}

TEST(Dragonfly, StaysInsideTheBoxAndCancels) {
    DragonflyProblem p = sphere(3, 50.0);  // optimum outside the box: the best sits on it
    DragonflySettings s;
    s.population = 10;
    s.iterations = 100;
    const DragonflyResult r = dragonfly(p, s);
    for (double v : r.best) {
        EXPECT_LE(v, 10.0);
        EXPECT_GE(v, -10.0);
    }
    EXPECT_NEAR(r.best[0], 10.0, 1.0);
    std::atomic<bool> cancel{true};
    s.cancel = &cancel;
    const DragonflyResult c = dragonfly(p, s);
    EXPECT_EQ(c.status.code, StatusCode::Cancelled);
    EXPECT_EQ(c.iterations, 1);
    DragonflyProblem bad = p;
    bad.lower[1] = 20.0;
    EXPECT_EQ(dragonfly(bad, {}).status.code, StatusCode::BadInput);
}

}  // namespace
}  // namespace tensorcal
