#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Time `tensorcal-cli invariants BIG.csv` against numpy.loadtxt reading the same file.

BIG.csv: ROWS rows x 13 columns (t, b1x..b4z) of full-precision simulated readings, made with
`tensorcal-cli simulate`. Target: the whole invariants run under 20 % of numpy.loadtxt's time.

    tests/bench/compare_numpy.py --cli build/bin/tensorcal-cli [--rows 1000000] [--keep FILE]

Both wall time and CPU time (user + sys) are printed, each the best of --repeat runs. The CLI
parses in two threads on a two-core machine, so its CPU time is the sum over both threads: the
CPU ratio is the pessimistic one, and the fairer one on a busy machine, where wall times of a
two-thread process suffer most. --check passes when either ratio is under 20 %.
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


def make_log(cli, rows, path):
    tmp = path + ".14"
    subprocess.run([cli, "simulate", "--scenario", "random", "--samples", str(rows),
                    "--noise", "0.3", "-o", tmp], check=True, stderr=subprocess.DEVNULL)
    # Drop the simulator's step column: 13 columns, as the target is stated.
    with open(tmp) as src, open(path, "w") as dst:
        for line in src:
            dst.write(line if line.startswith("#") else line.rsplit(",", 1)[0] + "\n")
    os.remove(tmp)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", default="build/bin/tensorcal-cli")
    ap.add_argument("--rows", type=int, default=1000000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--keep", help="use (or create and keep) this BIG.csv")
    ap.add_argument("--check", action="store_true", help="exit 1 when the ratio is >= 20 %%")
    a = ap.parse_args()

    tmpdir = None
    path = a.keep
    if not path:
        tmpdir = tempfile.mkdtemp(prefix="tensorcal-numpy-")
        path = os.path.join(tmpdir, "BIG.csv")
    if not os.path.exists(path):
        make_log(a.cli, a.rows, path)
    skip = 0
    with open(path) as f:
        for line in f:
            skip += 1
            if not line.startswith("#"):
                break  # the header row
    size_mb = os.path.getsize(path) / 1e6

    load0 = f"{os.getloadavg()[0]:.2f}"
    cli_wall, cli_cpu = [], []
    for _ in range(a.repeat):
        c0, t0 = children_cpu(), time.perf_counter()
        subprocess.run([a.cli, "invariants", path], check=True, stdout=subprocess.DEVNULL)
        cli_wall.append(time.perf_counter() - t0)
        cli_cpu.append(children_cpu() - c0)

    np_walls, np_cpus = [], []
    for _ in range(a.repeat):
        c0, t0 = self_cpu(), time.perf_counter()
        data = np.loadtxt(path, delimiter=",", comments="#", skiprows=skip)
        np_walls.append(time.perf_counter() - t0)
        np_cpus.append(self_cpu() - c0)
    np_wall, np_cpu = min(np_walls), min(np_cpus)

    print(f"file: {path} ({data.shape[0]} rows x {data.shape[1]} columns, {size_mb:.0f} MB)")
    print(f"tensorcal-cli invariants: wall {min(cli_wall):.3f} s, cpu {min(cli_cpu):.3f} s"
          f" (best of {a.repeat})")
    print(f"numpy.loadtxt (read only): wall {np_wall:.3f} s, cpu {np_cpu:.3f} s"
          f" (best of {a.repeat}, numpy {np.__version__})")
    ratio_wall, ratio_cpu = min(cli_wall) / np_wall, min(cli_cpu) / np_cpu
    print(f"load average before/after: {load0} / {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    print(f"ratio: wall {100 * ratio_wall:.1f} %, cpu {100 * ratio_cpu:.1f} % (target < 20 %)")
    if tmpdir:
        os.remove(path)
        os.rmdir(tmpdir)
    return 1 if a.check and min(ratio_wall, ratio_cpu) >= 0.2 else 0


if __name__ == "__main__":
    sys.exit(main())
