#!/usr/bin/python3
"""\brief Where PySPH's dam-break depth error comes from: per-region L1 shares and state biases.

For each run in OUT/runs.csv, splits the mean depth error over [0, 2000] m into regions around the
exact waves (fan head, fan tail, shock: +-50 m) and the constant states between them, and prints
the mean particle depth of the three constant states against the exact values. It also prints
the 1D cubic-spline kernel sum on a uniform lattice at h = 1.5 dx, sum_k dx W(k dx, h), with
W = (2 / (3 h)) {1 - 1.5 q^2 + 0.75 q^3 (q < 1); 0.25 (2 - q)^3 (1 <= q < 2)} (the M4 cubic
spline, Monaghan & Lattanzio 1985, A&A 149, 135; 1D normalisation 2/3), and the mean error of the
exact profile scaled by that sum: a summation depth carries the lattice bias (docs/numerics.md,
trap 2).

Usage: error_breakdown.py [--runs OUT/runs.csv]
"""

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from depth_error import l1_depth_error, mean_depth_error  # noqa: E402
from score import DAM_POSITION, DEPTH_LEFT, DEPTH_RIGHT, DOMAIN, FINAL_TIME, load_fluid, output_files  # noqa: E402
from stoker import StokerDamBreak  # noqa: E402


def cubic_spline_1d(r, h):
    q = np.abs(r) / h
    inner = 1.0 - 1.5 * q**2 + 0.75 * q**3
    outer = 0.25 * np.clip(2.0 - q, 0.0, None) ** 3
    return (2.0 / (3.0 * h)) * np.where(q < 1.0, inner, outer)


def lattice_sum(h_over_dx):
    k = np.arange(-10, 11, dtype=float)
    return float(np.sum(cubic_spline_1d(k, h_over_dx)))


def main():
    repo = Path(__file__).resolve().parents[2]
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", type=Path, default=repo / "out" / "pysph" / "runs.csv")
    options = parser.parse_args()
    exact = StokerDamBreak(DEPTH_LEFT, DEPTH_RIGHT, DAM_POSITION)
    head, tail, shock = exact.wave_positions(FINAL_TIME)
    edges = [DOMAIN[0], head - 50, head + 50, tail - 50, tail + 50, shock - 50, shock + 50, DOMAIN[1]]
    names = ["left state", "fan head", "fan", "fan tail", "plateau", "shock", "right state"]
    print("mean depth error shares (m), regions between x =", " ".join("%.0f" % e for e in edges))
    print("%-6s %s  %-7s  %s" % ("dx1", " ".join("%11s" % n for n in names), "total",
                                  "state depths: left | middle | right"))
    with open(options.runs, newline="") as runs_file:
        runs = list(csv.DictReader(runs_file))
    for run in runs:
        fluid, time = load_fluid(output_files(Path(run["output_dir"]))[1])
        x, depth = fluid.x, fluid.dw
        shares = [l1_depth_error(x, depth, exact, time, a, b) / (DOMAIN[1] - DOMAIN[0])
                  for a, b in zip(edges[:-1], edges[1:])]

        def mean_between(a, b):
            return depth[(x > a) & (x < b)].mean()

        print("%-6s %s  %.5f  %.4f | %.4f | %.4f" % (
            run["dx1"], " ".join("%11.5f" % s for s in shares), sum(shares),
            mean_between(150.0, head - 50), mean_between(tail + 50, shock - 50),
            mean_between(shock + 50, DOMAIN[1] - 150)))
    print("exact states: %.4f | %.4f | %.4f" % (DEPTH_LEFT, exact.middle_depth, DEPTH_RIGHT))
    bias = lattice_sum(1.5)
    fine = np.linspace(DOMAIN[0], DOMAIN[1], 200_001)
    profile = np.array([exact.depth(p, FINAL_TIME) for p in fine])
    print("cubic-spline lattice sum at h = 1.5 dx: %.6f; exact profile times it: mean error %.5f m"
          % (bias, mean_depth_error(fine, bias * profile, exact, FINAL_TIME, *DOMAIN)))


if __name__ == "__main__":
    main()
