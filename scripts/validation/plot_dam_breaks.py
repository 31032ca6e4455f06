#!/usr/bin/python3
"""Depth and velocity of the 1D dam breaks against the exact solutions, from Seiche's output.

    plot_dam_breaks.py wet OUT.png RUN_FOLDER...   # dam_break_1d runs (e.g. N = 100 ... 800)
    plot_dam_breaks.py wet OUT.png --hr 0.01 RUN_FOLDER...   # runs with --set hr=0.01 (hl = 1 m)
    plot_dam_breaks.py wet OUT.png --hr 0.01 --xlim 1.15 1.45 RUN_FOLDER...   # a window of x
    plot_dam_breaks.py dry OUT.png RUN_FOLDER...   # dam_break_dry_1d runs

Each RUN_FOLDER is a `seiche run ... -o RUN_FOLDER` output; its last frame is plotted (labelled by
the folder's name) over the exact Stoker or Ritter profile at that time."""
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from exact import ritter, stoker  # noqa: E402
from frames import read_frame  # noqa: E402


def last_frame(folder):
    pvd = sorted(glob.glob(os.path.join(folder, "*.pvd")))[0]
    time, frame = read_frame(pvd)
    order = np.argsort(frame["points"][:, 0])
    return time, frame["points"][order, 0], frame["b"][order], frame["v"][order, 0]


def main():
    kind, output, folders = sys.argv[1], sys.argv[2], sys.argv[3:]
    hr = 0.5
    if folders[:1] == ["--hr"]:
        hr, folders = float(folders[1]), folders[2:]
    window = None
    if folders[:1] == ["--xlim"]:
        window, folders = (float(folders[1]), float(folders[2])), folders[3:]
    figure, (depth_axes, velocity_axes) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    time = None
    for folder in folders:
        time, x, depth, velocity = last_frame(folder)
        label = os.path.basename(os.path.normpath(folder))
        depth_axes.plot(x, depth, ".-", ms=2, lw=0.7, label=label)
        velocity_axes.plot(x, velocity, ".-", ms=2, lw=0.7, label=label)
    if kind == "wet":
        xs = np.linspace(0, 2, 4001)
        h, u = stoker(xs, time, hr=hr)
        name, limits = "Stoker", (0.4, 1.5)
    else:
        xs = np.linspace(0, 10, 4001)
        h, u = ritter(xs, time)
        name, limits = "Ritter", (2.0, 8.6)
    depth_axes.plot(xs, h, "k-", lw=1, label=name + " (exact)")
    velocity_axes.plot(xs, u, "k-", lw=1, label=name + " (exact)")
    depth_axes.set_ylabel("depth b (m)")
    velocity_axes.set_ylabel("velocity (m/s)")
    velocity_axes.set_xlabel("x (m)")
    depth_axes.set_xlim(*(window or limits))
    if window:
        depth_axes.set_ylim(0, 1.4 * h[(xs > window[0]) & (xs < window[1])].max())
    if kind == "wet":
        depth_axes.set_title("wet dam break, hl = 1 m, hr = %g m, at t = %.3g s" % (hr, time))
    else:
        depth_axes.set_title("dry dam break at t = %.3g s" % time)
    depth_axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(output, dpi=110)


if __name__ == "__main__":
    main()
