#!/usr/bin/python3
"""A lake's depth-averaged velocity field and free surface after 25 h, SPH beside the grid reference.

    plot_lakes.py OUT.png SEICHE_RUN_FOLDER LAKE_GRID_FOLDER [TITLE]

SEICHE_RUN_FOLDER: a `seiche run` output (its last frame: particle positions, v, eta);
LAKE_GRID_FOLDER: a `lake_grid --out` folder (fields.csv: x, y, z, b, eta, vx, vy per wet cell).
Left: the particles' velocity (arrows, every few particles) over their free surface (colour);
right: the same for the grid cells. Same colour scale and arrow scale on both."""
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from frames import read_frame, read_table  # noqa: E402


def arrow_subset(x, y, on_a_grid, arrows=600):
    """Indices of about `arrows` points to draw velocity arrows at: every k-th cell along both
    axes of a grid (every k-th row-major cell would draw columns), every n-th particle."""
    if not on_a_grid:
        return np.arange(0, len(x), max(1, len(x) // arrows))
    cell = np.min(np.diff(np.unique(x)))
    k = max(1, int(np.ceil(np.sqrt(len(x) / arrows))))
    column = np.rint((x - x.min()) / cell).astype(int)
    row = np.rint((y - y.min()) / cell).astype(int)
    return np.nonzero((column % k == 0) & (row % k == 0))[0]


def main():
    output, run_folder, grid_folder = sys.argv[1:4]
    title = sys.argv[4] if len(sys.argv) > 4 else os.path.basename(os.path.normpath(run_folder))
    pvd = sorted(glob.glob(os.path.join(run_folder, "*.pvd")))[0]
    time, frame = read_frame(pvd)
    px, py = frame["points"][:, 0], frame["points"][:, 1]
    pu, pv, peta = frame["v"][:, 0], frame["v"][:, 1], frame["eta"]
    grid = read_table(os.path.join(grid_folder, "fields.csv"))
    gx, gy, gu, gv, geta = grid["x"], grid["y"], grid["vx"], grid["vy"], grid["eta"]
    # The grid reference's mean surface level is 0 like the particles' (volume conserved).
    low = min(peta.min(), geta.min())
    high = max(peta.max(), geta.max())
    speed_scale = max(np.hypot(pu, pv).max(), np.hypot(gu, gv).max())
    figure, axes = plt.subplots(1, 2, figsize=(12, 6.2), sharex=True, sharey=True)
    for ax, (x, y, u, v, eta, name) in zip(
            axes, [(px, py, pu, pv, peta, "SPH (Seiche)"), (gx, gy, gu, gv, geta, "grid reference")]):
        shown = ax.tricontourf(x, y, eta * 100, levels=np.linspace(low * 100, high * 100, 21),
                               cmap="coolwarm")
        shown_arrows = arrow_subset(x, y, name == "grid reference")
        ax.quiver(x[shown_arrows], y[shown_arrows], u[shown_arrows], v[shown_arrows],
                  scale=20 * speed_scale, width=0.002)
        ax.set_aspect("equal")
        ax.set_title("%s: max |v| %.3f m/s, eta %.1f..%.1f cm" % (
            name, np.hypot(u, v).max(), eta.min() * 100, eta.max() * 100), fontsize=9)
        ax.set_xlabel("x (m)")
    axes[0].set_ylabel("y (m)")
    figure.colorbar(shown, ax=axes, label="free surface eta (cm)", shrink=0.8)
    figure.suptitle("%s at t = %.0f h" % (title, time / 3600))
    figure.savefig(output, dpi=100)


if __name__ == "__main__":
    main()
