#!/usr/bin/python3
"""Depth and velocity of a 1D dam break from a CSV (particles or cells) against the exact
Stoker (wet bed) or Ritter (dry bed) solution (formulas: docs/numerics.md, tests/support).

  scripts/plot_dam_break.py RUN.csv [RUN2.csv ...] --hl 1 --hr 0.5 --x0 1 --t 0.1 -o dam.png
  [--x-column x --depth-column b --velocity-column v --label NAME ...]

Each CSV needs a header; the default columns are x, b and v (what fv1d --csv and the validation
tests write). --hr 0 selects Ritter. Prints the L1 and mean depth error of each run (linear
interpolant of the samples sorted by x, constant beyond the end values).
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def stoker_middle_celerity(hl, hr, g):
    """Bisection on 2 (cl - cm) = (hm - hr) sqrt(g (hm + hr) / (2 hm hr)), cm in (cr, cl)."""
    low, high = math.sqrt(g * hr), math.sqrt(g * hl)
    for _ in range(200):
        mid = 0.5 * (low + high)
        hm = mid * mid / g
        residual = 2 * (math.sqrt(g * hl) - mid) - (hm - hr) * math.sqrt(g * (hm + hr) / (2 * hm * hr))
        low, high = (mid, high) if residual > 0 else (low, mid)
    return 0.5 * (low + high)


def exact_dam_break(x, t, hl, hr, x0, g):
    """Depth and velocity arrays of Stoker's (hr > 0) or Ritter's (hr = 0) solution at time t."""
    x = np.asarray(x, dtype=float)
    cl = math.sqrt(g * hl)
    xi = (x - x0) / t
    fan_h = (2 * cl - xi) ** 2 / (9 * g)
    fan_u = 2 * (cl + xi) / 3
    if hr > 0:
        cm = stoker_middle_celerity(hl, hr, g)
        hm, um = cm * cm / g, 2 * (cl - cm)
        shock = hm * um / (hm - hr)
        h = np.select([xi < -cl, xi < um - cm, xi < shock], [hl, fan_h, hm], hr)
        u = np.select([xi < -cl, xi < um - cm, xi < shock], [0.0, fan_u, um], 0.0)
    else:
        h = np.select([xi < -cl, xi < 2 * cl], [hl, fan_h], 0.0)
        u = np.select([xi < -cl, xi < 2 * cl], [0.0, fan_u], 0.0)
    return h, u


def read_columns(path, names):
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    return [np.array([float(row[name]) for row in rows]) for name in names]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--hl", type=float, default=1.0)
    parser.add_argument("--hr", type=float, default=0.5)
    parser.add_argument("--x0", type=float, default=1.0)
    parser.add_argument("--length", type=float, default=2.0)
    parser.add_argument("--t", type=float, default=0.1)
    parser.add_argument("--g", type=float, default=9.81)
    parser.add_argument("--x-column", default="x")
    parser.add_argument("--depth-column", default="b")
    parser.add_argument("--velocity-column", default="v")
    parser.add_argument("--label", action="append", help="one per run, in order")
    parser.add_argument("-o", "--output", default="dam_break.png")
    args = parser.parse_args()

    fine = np.linspace(0.0, args.length, 20001)
    h_exact, u_exact = exact_dam_break(fine, args.t, args.hl, args.hr, args.x0, args.g)
    figure, (depth_axes, velocity_axes) = plt.subplots(2, 1, sharex=True, figsize=(8, 7))
    depth_axes.plot(fine, h_exact, "k-", lw=1.2, label="exact")
    velocity_axes.plot(fine, u_exact, "k-", lw=1.2, label="exact")
    for k, path in enumerate(args.runs):
        x, b, v = read_columns(path, [args.x_column, args.depth_column, args.velocity_column])
        order = np.argsort(x)
        x, b, v = x[order], b[order], v[order]
        label = args.label[k] if args.label and k < len(args.label) else path
        # constant beyond the end values, as docs/numerics.md ("Accuracy baselines") says
        interpolant = np.interp(fine, x, b)
        l1 = np.trapz(np.abs(interpolant - h_exact), fine)
        print(f"{label}: {len(x)} samples, L1 depth error {l1:.4g} m^2, mean {l1 / args.length:.4g} m")
        depth_axes.plot(x, b, ".", ms=3, label=f"{label} (L1 {l1:.3g})")
        velocity_axes.plot(x, v, ".", ms=3, label=label)
    kind = "Stoker" if args.hr > 0 else "Ritter"
    depth_axes.set_title(f"dam break {args.hl:g} | {args.hr:g} m at t = {args.t:g} s against {kind}")
    depth_axes.set_ylabel("depth b [m]")
    velocity_axes.set_ylabel("velocity v [m/s]")
    velocity_axes.set_xlabel("x [m]")
    for axes in (depth_axes, velocity_axes):
        axes.grid(alpha=0.3)
        axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(args.output, dpi=130)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
