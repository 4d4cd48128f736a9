#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""SciPy least_squares (MINPACK LM) versus `tensorcal-cli calibrate` on the same data and objective.

Usage: tests/bench/compare_scipy.py BUILD_BIN_DIR [--samples N] [--noise NT] [--repeat K]

Data: `tensorcal-cli simulate --scenario paper` (Table 1 errors). Both solvers start at the
identity with the same scaled parameters (P = I + dP / Fs, Q in nT) and minimise the same cost,
0.5 * sum r^2 with r in nT/m:
  components:     the 6 measured tensor entries per sample;
  ct entries:     0.5 * sum C_T^2 as 7 tensor entries per sample (both sides; TensorCal's
                  default `--ct-residual entries`);
  ct per-sample:  the paper's residual, C_T per sample, on both sides (`--ct-residual
                  per-sample`); SciPy with finite differences (its default) and with the analytic
                  Jacobian ("jac"), the derivatives TensorCal uses.
Rows marked "(jac)" give SciPy the analytic Jacobian; the closing summary takes, per objective,
SciPy's fastest row against TensorCal's default residual for it (the cost is what both minimise;
how it is split into residuals is each solver's own business).
The TensorCal time is the whole CLI process (start, read log, solve, covariance, write JSON);
both times are the best of --repeat runs (the machine is shared; the best run is the least
disturbed one). The load average is printed so a reader can judge the figures.
Max C_T is over the samples after the fit (nT/m).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.optimize import least_squares


def read_log(path):
    rows = [l for l in open(path) if not l.startswith("#")]
    header = rows[0].strip().split(",")
    data = np.array([[float(v) for v in r.strip().split(",")] for r in rows[1:]])
    col = {n: i for i, n in enumerate(header)}
    b = [data[:, [col[f"b{s}{a}"] for a in "xyz"]] for s in (1, 2, 3, 4)]
    return b


def residuals_factory(b, L=0.2):
    b1, b2, b3, b4 = b
    Fs = np.median(np.concatenate([np.linalg.norm(b1, axis=1), np.linalg.norm(b2, axis=1)]))
    d13, d24 = b1 - b3, b2 - b4

    def columns(x):
        dP3, Q3 = x[0:9].reshape(3, 3), x[9:12]
        dP4, Q4 = x[12:21].reshape(3, 3), x[21:24]
        gx = (d13 - (b3 @ dP3.T / Fs + Q3)) / L
        gy = (d24 - (b4 @ dP4.T / Fs + Q4)) / L
        return gx, gy

    def components(x):
        gx, gy = columns(x)
        return np.concatenate([gx, gy], axis=1).ravel()

    def entries(x):
        gx, gy = columns(x)
        r2 = np.sqrt(2.0)
        return np.stack([gx[:, 0], gx[:, 1], r2 * gx[:, 2], gy[:, 0], gy[:, 1], r2 * gy[:, 2],
                         gx[:, 0] + gy[:, 1]], axis=1).ravel()

    def ct(x):
        gx, gy = columns(x)
        zz = gx[:, 0] + gy[:, 1]
        s = (gx[:, 0] ** 2 + gx[:, 1] ** 2 + 2 * gx[:, 2] ** 2 + gy[:, 0] ** 2 + gy[:, 1] ** 2
             + 2 * gy[:, 2] ** 2 + zz ** 2)
        return np.sqrt(s)

    def linear_jac(rows_of):
        # Components and entries are linear in x: their Jacobian is a constant matrix.
        n = len(b3)
        J3 = np.zeros((n, 3, 12))  # d gx / d x3
        J4 = np.zeros((n, 3, 12))
        for k in range(3):
            J3[:, k, 3 * k:3 * k + 3] = -b3 / (Fs * L)
            J3[:, k, 9 + k] = -1.0 / L
            J4[:, k, 3 * k:3 * k + 3] = -b4 / (Fs * L)
            J4[:, k, 9 + k] = -1.0 / L
        gx = np.concatenate([J3, np.zeros_like(J3)], axis=2)
        gy = np.concatenate([np.zeros_like(J4), J4], axis=2)
        J = rows_of(gx, gy).reshape(-1, 24)
        return lambda x: J

    def component_rows(gx, gy):
        return np.concatenate([gx, gy], axis=1)

    def entry_rows(gx, gy):
        r2 = np.sqrt(2.0)
        return np.stack([gx[:, 0], gx[:, 1], r2 * gx[:, 2], gy[:, 0], gy[:, 1], r2 * gy[:, 2],
                         gx[:, 0] + gy[:, 1]], axis=1)

    def ct_jac(x):
        gx, gy = columns(x)
        zz = gx[:, 0] + gy[:, 1]
        c = ct(x)[:, None]
        wx = np.stack([gx[:, 0] + zz, gx[:, 1], 2 * gx[:, 2]], axis=1) / c  # dC/dgx
        wy = np.stack([gy[:, 0], gy[:, 1] + zz, 2 * gy[:, 2]], axis=1) / c
        J = np.zeros((len(c), 24))
        for k in range(3):
            J[:, 3 * k:3 * k + 3] = -wx[:, k:k + 1] * b3 / (Fs * L)
            J[:, 9 + k] = -wx[:, k] / L
            J[:, 12 + 3 * k:15 + 3 * k] = -wy[:, k:k + 1] * b4 / (Fs * L)
            J[:, 21 + k] = -wy[:, k] / L
        return J

    return {"components": components, "entries": entries, "ct": ct, "ct_jac": ct_jac,
            "components_jac": linear_jac(component_rows), "entries_jac": linear_jac(entry_rows)}


def run_cli(cli, log, args, out, repeat):
    wall = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        p = subprocess.run([cli, "calibrate", log, "-o", out, "--pipeline", "lm", "-q"] + args,
                           capture_output=True, text=True)
        wall = min(wall, time.perf_counter() - t0)
    try:  # the calibration file keeps the final cost at full precision
        with open(out) as f:
            cost = json.load(f)["fit"]["final_cost"]
    except (OSError, KeyError, ValueError):
        cost = float("nan")
    ct = re.findall(r"C_T after\s+max\s+(\S+)", p.stdout)
    return wall, cost, float(ct[0]) if ct else float("nan"), p.returncode


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bin")
    ap.add_argument("--samples", type=int, default=360)
    ap.add_argument("--noise", type=float, default=0.0)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f}; {a.samples} samples, noise {a.noise} nT; "
          f"best of {a.repeat}")
    cli = os.path.join(a.bin, "tensorcal-cli")
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "paper.csv")
        subprocess.run([cli, "simulate", "--scenario", "paper", "--samples", str(a.samples),
                        "--noise", str(a.noise), "-o", log], check=True, capture_output=True)
        res = residuals_factory(read_log(log))
        print(f"{'objective':<24} {'SciPy s':>8} {'SciPy cost':>11} {'max C_T':>9} {'nfev':>6} "
              f"{'TensorCal s':>11} {'TC cost':>10} {'TC max C_T':>10} {'time ratio':>10}")
        rows = [("components", "components", None, ["--objective", "components"]),
                ("components (jac)", "components", "components_jac",
                 ["--objective", "components"]),
                ("ct entries", "entries", None, ["--objective", "ct", "--ct-residual", "entries"]),
                ("ct entries (jac)", "entries", "entries_jac",
                 ["--objective", "ct", "--ct-residual", "entries"]),
                ("ct per-sample", "ct", None,
                 ["--objective", "ct", "--ct-residual", "per-sample"]),
                ("ct per-sample (jac)", "ct", "ct_jac",
                 ["--objective", "ct", "--ct-residual", "per-sample"])]
        best = {}  # objective -> (SciPy's fastest time, its cost, TensorCal's default time, cost)
        for label, fun, jac, args in rows:
            t_sp = float("inf")
            for _ in range(a.repeat):
                t0 = time.perf_counter()
                r = least_squares(res[fun], np.zeros(24), jac=res[jac] if jac else "2-point",
                                  method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15, x_scale="jac")
                t_sp = min(t_sp, time.perf_counter() - t0)
            ct_sp = res["ct"](r.x).max()
            t_tc, c_tc, ct_tc, rc = run_cli(cli, log, args, os.path.join(tmp, fun + ".json"),
                                            a.repeat)
            print(f"{label:<24} {t_sp:8.3f} {r.cost:11.3e} {ct_sp:9.2e} {r.nfev:6d} {t_tc:11.3f} "
                  f"{c_tc:10.3e} {ct_tc:10.2e} {t_tc / t_sp:9.1%}"
                  + ("" if rc == 0 else f"  (exit {rc})"))
            objective = "components" if fun == "components" else "ct"
            default_tc = "--ct-residual" not in args or "entries" in args
            sp = best.get(objective, (float("inf"), 0.0, float("inf"), 0.0))
            best[objective] = (min(sp[0], t_sp), r.cost if t_sp < sp[0] else sp[1],
                               min(sp[2], t_tc) if default_tc else sp[2],
                               c_tc if default_tc and t_tc < sp[2] else sp[3])
        # The objective is the cost; the residual layout is each solver's choice. SciPy's
        # fastest layout (with its analytic Jacobian) against TensorCal's default.
        print("\nper objective, SciPy's fastest residual layout against TensorCal's default:")
        for objective, (t_sp, c_sp, t_tc, c_tc) in best.items():
            print(f"  {objective:<11} SciPy {t_sp:7.3f} s (cost {c_sp:.9e})  TensorCal {t_tc:7.3f} s "
                  f"(cost {c_tc:.9e}, {(c_tc - c_sp) / c_sp:+.1e} relative)  ratio {t_tc / t_sp:6.1%}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
