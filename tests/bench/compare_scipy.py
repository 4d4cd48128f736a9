#!/usr/bin/python3
"""SciPy least_squares (MINPACK LM) versus `tensorcal-cli calibrate` on the same data and objective.

Usage: tests/bench/compare_scipy.py BUILD_BIN_DIR [--samples N] [--noise NT]

Data: `tensorcal-cli simulate --scenario paper` (Table 1 errors). Both solvers start at the
identity with the same scaled parameters (P = I + dP / Fs, Q in nT) and minimise the same cost,
0.5 * sum r^2 with r in nT/m:
  components: the 6 measured tensor entries per sample;
  ct:         C_T per sample (SciPy, the paper's residual); TensorCal minimises the same cost
              0.5 * sum C_T^2 through the equivalent 7 squared tensor entries per sample.
The TensorCal time is the whole CLI process (read log, solve, covariance, write JSON).
"""
import argparse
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

    def ct(x):
        gx, gy = columns(x)
        zz = gx[:, 0] + gy[:, 1]
        s = (gx[:, 0] ** 2 + gx[:, 1] ** 2 + 2 * gx[:, 2] ** 2 + gy[:, 0] ** 2 + gy[:, 1] ** 2
             + 2 * gy[:, 2] ** 2 + zz ** 2)
        return np.sqrt(s)

    return {"components": components, "ct": ct}


def run_cli(cli, log, objective, out):
    t0 = time.perf_counter()
    p = subprocess.run([cli, "calibrate", log, "-o", out, "--pipeline", "lm", "--objective",
                        objective, "-q"], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    m = re.findall(r"stage levenberg-marquardt: .*?cost \S+ -> (\S+),", p.stdout)
    cost = float(m[-1]) if m else float("nan")
    return wall, cost, p.returncode


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bin")
    ap.add_argument("--samples", type=int, default=360)
    ap.add_argument("--noise", type=float, default=0.0)
    a = ap.parse_args()
    cli = os.path.join(a.bin, "tensorcal-cli")
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "paper.csv")
        subprocess.run([cli, "simulate", "--scenario", "paper", "--samples", str(a.samples),
                        "--noise", str(a.noise), "-o", log], check=True, capture_output=True)
        res = residuals_factory(read_log(log))
        print(f"{'objective':<11} {'SciPy s':>9} {'SciPy cost':>12} {'nfev':>6} "
              f"{'TensorCal s':>12} {'TensorCal cost':>15} {'time ratio':>11}")
        for name in ("components", "ct"):
            t0 = time.perf_counter()
            r = least_squares(res[name], np.zeros(24), method="lm", xtol=1e-15, ftol=1e-15,
                              gtol=1e-15, x_scale="jac")
            t_sp = time.perf_counter() - t0
            t_tc, c_tc, rc = run_cli(cli, log, name, os.path.join(tmp, name + ".json"))
            print(f"{name:<11} {t_sp:9.3f} {r.cost:12.4e} {r.nfev:6d} {t_tc:12.3f} "
                  f"{c_tc:15.4e} {t_tc / t_sp:10.1%}" + ("" if rc == 0 else f"  (exit {rc})"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
