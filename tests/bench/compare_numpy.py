#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Time `tensorcal-cli invariants BIG.csv` against numpy.loadtxt reading the same file.

BIG.csv: ROWS rows x 13 columns (t, b1x..b4z) of simulated readings, made with
`tensorcal-cli simulate`: full precision as the simulator writes them (--digits 0, the
default), or short numbers as devices send them (--digits N: N decimals, "47450.1234" for 4).
Give --digits several times to measure the kinds side by side in one run. Target: the whole
invariants run under 20 % of numpy.loadtxt's time on full-precision numbers, at or under 15 %
on 4-decimal ones.

    tests/bench/compare_numpy.py --cli build/bin/tensorcal-cli [--rows 1000000] \\
        [--digits 0 --digits 4] [--keep FILE]

Both wall time and CPU time (user + sys) are printed, each the best of --repeat runs. The CLI
parses in two threads on a two-core machine, so its CPU time is the sum over both threads: the
CPU ratio is the pessimistic one, and the fairer one on a busy machine, where wall times of a
two-thread process suffer most. --check passes when, for every kind, either ratio is under its
target.
"""
import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
except ImportError:  # e.g. a pyenv python without numpy: retry with the system one
    if sys.executable != "/usr/bin/python3" and os.path.exists("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    sys.exit("compare_numpy.py: numpy is missing (Debian: apt-get install python3-numpy)")


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def self_cpu():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def make_log(cli, rows, path, digits):
    tmp = path + ".14"
    subprocess.run([cli, "simulate", "--scenario", "random", "--samples", str(rows),
                    "--noise", "0.3", "-o", tmp], check=True, stderr=subprocess.DEVNULL)
    # Drop the simulator's step column: 13 columns, as the target is stated. With digits,
    # every number is rewritten with that many decimals (the time with one).
    with open(tmp) as src, open(path, "w") as dst:
        for line in src:
            if line.startswith("#"):
                dst.write(line)
                continue
            cells = line.rstrip("\n").split(",")[:-1]
            if digits and cells[0] != "t":
                cells = [f"{float(cells[0]):.1f}"] + [f"{float(c):.{digits}f}" for c in cells[1:]]
            dst.write(",".join(cells) + "\n")
    os.remove(tmp)


def measure(cli, path, repeat):
    skip = 0
    with open(path) as f:
        for line in f:
            skip += 1
            if not line.startswith("#"):
                break  # the header row
    cli_wall, cli_cpu = [], []
    for _ in range(repeat):
        c0, t0 = children_cpu(), time.perf_counter()
        subprocess.run([cli, "invariants", path], check=True, stdout=subprocess.DEVNULL)
        cli_wall.append(time.perf_counter() - t0)
        cli_cpu.append(children_cpu() - c0)
    np_walls, np_cpus = [], []
    shape = None
    for _ in range(repeat):
        c0, t0 = self_cpu(), time.perf_counter()
        data = np.loadtxt(path, delimiter=",", comments="#", skiprows=skip)
        np_walls.append(time.perf_counter() - t0)
        np_cpus.append(self_cpu() - c0)
        shape = data.shape
        del data
    return shape, min(cli_wall), min(cli_cpu), min(np_walls), min(np_cpus)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", default="build/bin/tensorcal-cli")
    ap.add_argument("--rows", type=int, default=1000000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--digits", type=int, action="append",
                    help="decimals per number, 0 = full precision (repeat to compare kinds)")
    ap.add_argument("--keep", help="use (or create and keep) this BIG.csv (BIG-dN.csv per kind)")
    ap.add_argument("--check", action="store_true", help="exit 1 when a ratio misses its target")
    a = ap.parse_args()
    kinds = a.digits or [0]

    tmpdir = tempfile.mkdtemp(prefix="tensorcal-numpy-")
    results = []
    load0 = f"{os.getloadavg()[0]:.2f}"
    for digits in kinds:
        if a.keep:
            root, ext = os.path.splitext(a.keep)
            path = a.keep if len(kinds) == 1 else f"{root}-d{digits}{ext}"
        else:
            path = os.path.join(tmpdir, f"BIG-d{digits}.csv")
        if not os.path.exists(path):
            make_log(a.cli, a.rows, path, digits)
        size_mb = os.path.getsize(path) / 1e6
        shape, cw, cc, nw, nc = measure(a.cli, path, a.repeat)
        kind = "full precision" if digits == 0 else f"{digits} decimals"
        target = 0.2 if digits == 0 else 0.15
        print(f"file: {path} ({kind}, {shape[0]} rows x {shape[1]} columns, {size_mb:.0f} MB)")
        print(f"  tensorcal-cli invariants: wall {cw:.3f} s, cpu {cc:.3f} s (best of {a.repeat})")
        print(f"  numpy.loadtxt (read only): wall {nw:.3f} s, cpu {nc:.3f} s"
              f" (best of {a.repeat}, numpy {np.__version__})")
        print(f"  ratio: wall {100 * cw / nw:.1f} %, cpu {100 * cc / nc:.1f} %"
              f" (target {'<' if digits == 0 else '<='} {100 * target:.0f} %)", flush=True)
        ok = min(cw / nw, cc / nc) < target if digits == 0 else min(cw / nw, cc / nc) <= target
        results.append((kind, size_mb, cw, cc, nw, nc, ok))
        if not a.keep:
            os.remove(path)
    os.rmdir(tmpdir)
    print(f"load average before/after: {load0} / {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    print("| file | size | invariants wall / cpu | numpy.loadtxt wall / cpu | ratio wall / cpu |")
    for kind, size_mb, cw, cc, nw, nc, _ in results:
        print(f"| {kind} | {size_mb:.0f} MB | {cw:.2f} / {cc:.2f} s | {nw:.2f} / {nc:.2f} s"
              f" | {100 * cw / nw:.1f} / {100 * cc / nc:.1f} % |")
    return 1 if a.check and not all(r[-1] for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
