// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Dragonfly Algorithm (Mirjalili 2016), a faithful port of the reference DA.m (method notes
// section 5). Deterministic for a seed: every random draw is made on the calling thread from
// one std::mt19937_64 in a fixed order; only fitness evaluations run on worker threads, so the
// result does not depend on the thread count.
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "tensorcal/status.h"

namespace tensorcal {

struct DragonflyProblem {
    std::vector<double> lower, upper;  // search box, one entry per dimension (lower < upper)
    // Fitness to minimise; called concurrently from several threads, so it must be pure.
    std::function<double(const double* x)> fitness;
};

struct DragonflySettings {
    int population = 40;
    int iterations = 300;
    std::uint64_t seed = 1;
    int threads = 1;  // fitness evaluation threads (>= 1)
    // Called after every iteration with (iteration, iterations, best fitness); false cancels.
    std::function<bool(int, int, double)> progress;
    const std::atomic<bool>* cancel = nullptr;  // checked every iteration
};

struct DragonflyResult {
    Status status;             // Cancelled when stopped early (best so far is still returned)
    std::vector<double> best;  // food position
    double best_fitness = 0.0;
    int iterations = 0;
    long evaluations = 0;
};

DragonflyResult dragonfly(const DragonflyProblem& problem, const DragonflySettings& settings);

// Mirjalili's Levy step scale for beta = 1.5 (~0.69657).
double levySigma(double beta = 1.5);

}  // namespace tensorcal
