// SPDX-License-Identifier: GPL-3.0-or-later
#include "tensorcal/dragonfly.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

namespace tensorcal {
namespace {

using Vec = std::vector<double>;

// Evaluates fitness for all agents, split in contiguous ranges over the threads.
void evaluateAll(const DragonflyProblem& p, const std::vector<Vec>& X, Vec& fitness, int threads) {
    const int n = static_cast<int>(X.size());
    const int t = std::max(1, std::min(threads, n));
    auto run = [&](int begin, int end) {
        for (int i = begin; i < end; ++i) fitness[i] = p.fitness(X[i].data());
    };
    if (t == 1) {
        run(0, n);
        return;
    }
    std::vector<std::thread> pool;
    const int per = (n + t - 1) / t;
    for (int k = 1; k < t; ++k)
        pool.emplace_back(run, std::min(n, k * per), std::min(n, (k + 1) * per));
    run(0, std::min(n, per));
    for (auto& th : pool) th.join();
}

bool allWithin(const Vec& a, const Vec& b, const Vec& r) {
    for (std::size_t k = 0; k < a.size(); ++k)
        if (std::abs(a[k] - b[k]) > r[k]) return false;
    return true;
}

}  // namespace

double levySigma(double beta) {
    return std::pow(std::tgamma(1 + beta) * std::sin(M_PI * beta / 2) /
                        (std::tgamma((1 + beta) / 2) * beta * std::pow(2.0, (beta - 1) / 2)),
                    1.0 / beta);
}

DragonflyResult dragonfly(const DragonflyProblem& p, const DragonflySettings& s) {
    DragonflyResult res;
    const std::size_t dim = p.lower.size();
    if (dim == 0 || p.upper.size() != dim || !p.fitness || s.population < 1 || s.iterations < 1) {
        res.status = Status::error(StatusCode::BadInput,
                                   "dragonfly: empty box, mismatched bounds, no fitness, or "
                                   "population/iterations < 1");
        return res;
    }
    for (std::size_t k = 0; k < dim; ++k)
        if (!(p.lower[k] < p.upper[k])) {
            res.status = Status::error(
                StatusCode::BadInput,
                "dragonfly: lower bound not below upper bound in dimension " + std::to_string(k));
            return res;
        }
    std::mt19937_64 rng(s.seed);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::normal_distribution<double> N(0.0, 1.0);
    auto rand = [&] { return U(rng); };

    const int n = s.population, T = s.iterations;
    const Vec& lb = p.lower;
    const Vec& ub = p.upper;
    Vec range(dim), delta_max(dim), r(dim);
    for (std::size_t k = 0; k < dim; ++k) {
        range[k] = ub[k] - lb[k];
        delta_max[k] = range[k] / 10.0;
    }
    std::vector<Vec> X(n, Vec(dim)), dX(n, Vec(dim));
    for (auto& x : X)
        for (std::size_t k = 0; k < dim; ++k) x[k] = lb[k] + rand() * range[k];
    for (auto& x : dX)
        for (std::size_t k = 0; k < dim; ++k) x[k] = lb[k] + rand() * range[k];

    Vec food(dim, 0.0), enemy(dim, 0.0), fitness(n);
    double food_fit = std::numeric_limits<double>::infinity();
    double enemy_fit = -std::numeric_limits<double>::infinity();
    const double beta = 1.5, sigma = levySigma(beta);
    Vec S(dim), A(dim), C(dim), F(dim), E(dim);

    for (int t = 1; t <= T; ++t) {
        for (std::size_t k = 0; k < dim; ++k) r[k] = range[k] / 4 + range[k] * (double(t) / T) * 2;
        const double w = 0.9 - t * (0.5 / T);
        const double my_c = std::max(0.0, 0.1 - t * (0.1 / (T / 2.0)));
        const double sw = 2 * rand() * my_c, aw = 2 * rand() * my_c, cw = 2 * rand() * my_c;
        const double fw = 2 * rand(), ew = my_c;

        evaluateAll(p, X, fitness, s.threads);
        res.evaluations += n;
        for (int i = 0; i < n; ++i) {
            if (fitness[i] < food_fit) {
                food_fit = fitness[i];
                food = X[i];
            }
            if (fitness[i] > enemy_fit) {
                bool inside = true;
                for (std::size_t k = 0; k < dim; ++k)
                    inside = inside && X[i][k] < ub[k] && X[i][k] > lb[k];
                if (inside) {
                    enemy_fit = fitness[i];
                    enemy = X[i];
                }
            }
        }
        // Agents move one after another, each seeing the others' new positions (as in DA.m).
        for (int i = 0; i < n; ++i) {
            Vec& x = X[i];
            Vec& dx = dX[i];
            int neighbours = 0;
            std::fill(S.begin(), S.end(), 0.0);
            std::fill(A.begin(), A.end(), 0.0);
            std::fill(C.begin(), C.end(), 0.0);
            for (int j = 0; j < n; ++j) {
                bool near = true;
                for (std::size_t k = 0; k < dim && near; ++k) {
                    const double dist = std::abs(x[k] - X[j][k]);
                    near = dist <= r[k] && dist != 0.0;
                }
                if (!near) continue;
                ++neighbours;
                for (std::size_t k = 0; k < dim; ++k) {
                    S[k] += X[j][k] - x[k];
                    A[k] += dX[j][k];
                    C[k] += X[j][k];
                }
            }
            for (std::size_t k = 0; k < dim; ++k) {
                if (neighbours > 1) {
                    S[k] = -S[k];
                    A[k] /= neighbours;
                    C[k] = C[k] / neighbours - x[k];
                } else {
                    S[k] = 0.0;
                    A[k] = dx[k];
                    C[k] = 0.0;
                }
            }
            const bool food_near = allWithin(x, food, r);
            const bool enemy_near = allWithin(x, enemy, r);
            for (std::size_t k = 0; k < dim; ++k) {
                F[k] = food_near ? food[k] - x[k] : 0.0;
                E[k] = enemy_near ? enemy[k] + x[k] : 0.0;
            }
            for (std::size_t k = 0; k < dim; ++k) {
                if (x[k] > ub[k]) {
                    x[k] = lb[k];
                    dx[k] = rand();
                }
                if (x[k] < lb[k]) {
                    x[k] = ub[k];
                    dx[k] = rand();
                }
            }
            auto clampStep = [&](std::size_t k) {
                dx[k] = std::clamp(dx[k], -delta_max[k], delta_max[k]);
                x[k] += dx[k];
            };
            if (!food_near) {
                if (neighbours > 1) {
                    for (std::size_t k = 0; k < dim; ++k) {
                        const double r1 = rand(), r2 = rand(), r3 = rand();
                        dx[k] = w * dx[k] + r1 * A[k] + r2 * C[k] + r3 * S[k];
                        clampStep(k);
                    }
                } else {  // Levy flight
                    Vec u(dim), v(dim);
                    for (std::size_t k = 0; k < dim; ++k) u[k] = N(rng) * sigma;
                    for (std::size_t k = 0; k < dim; ++k) v[k] = N(rng);
                    for (std::size_t k = 0; k < dim; ++k) {
                        const double step = 0.01 * u[k] / std::pow(std::abs(v[k]), 1.0 / beta);
                        x[k] += step * x[k];
                        dx[k] = 0.0;
                    }
                }
            } else {
                for (std::size_t k = 0; k < dim; ++k) {
                    dx[k] = (aw * A[k] + cw * C[k] + sw * S[k] + fw * F[k] + ew * E[k]) + w * dx[k];
                    clampStep(k);
                }
            }
            for (std::size_t k = 0; k < dim; ++k) x[k] = std::clamp(x[k], lb[k], ub[k]);
        }
        res.iterations = t;
        const bool stop =
            (s.cancel && s.cancel->load()) || (s.progress && !s.progress(t, T, food_fit));
        if (stop) {
            res.status =
                Status::error(StatusCode::Cancelled, makeMessage(MessageCode::CalDaCancelled));
            break;
        }
    }
    res.best = food;
    res.best_fitness = food_fit;
    return res;
}

}  // namespace tensorcal
