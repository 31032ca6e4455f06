#!/usr/bin/python3
"""lake_island after 25 h: the particles coloured by speed with the stream function, and the
stream function of SPH beside the grid reference's.

    plot_lake_island.py OUT_FOLDER SEICHE_RUN_FOLDER LAKE_GRID_FOLDER [SHORELINE.geojson]

SEICHE_RUN_FOLDER: the `seiche run` output of xml_cases/lake_island.xml with the psi.csv that
tests/swe/lake_island_test.cpp writes into it (x, y, psi per wet cell of the 25 m grid);
LAKE_GRID_FOLDER: a `lake_grid --bed files ... --out` folder (fields.csv with psi).
Writes OUT_FOLDER/lake_island_speed_psi.png and OUT_FOLDER/lake_island_vs_grid.png.
The shoreline (default xml_cases/data/lake_island_shore.geojson) outlines the shore and the
island; coordinates are shown relative to the island's centre."""
import glob
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as tri
import numpy as np
from matplotlib.path import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from frames import read_frame, read_table  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SHORE = os.path.join(HERE, "..", "..", "xml_cases", "data", "lake_island_shore.geojson")


def rings(path):
    """The outer ring and the interior rings (n x 2 arrays) of the file's one polygon."""
    with open(path) as handle:
        polygon = json.load(handle)["features"][0]["geometry"]["coordinates"]
    return [np.array(ring) for ring in polygon]


def water_mesh(x, y, lake_rings):
    """A Delaunay triangulation of the points with the triangles over land masked out."""
    mesh = tri.Triangulation(x, y)
    cx, cy = x[mesh.triangles].mean(axis=1), y[mesh.triangles].mean(axis=1)
    centres = np.column_stack([cx, cy])
    water = Path(lake_rings[0]).contains_points(centres)
    for hole in lake_rings[1:]:
        water &= ~Path(hole).contains_points(centres)
    mesh.set_mask(~water)
    return mesh


def outline(ax, lake_rings, origin):
    for ring in lake_rings:
        closed = np.vstack([ring, ring[:1]]) - origin
        ax.plot(closed[:, 0], closed[:, 1], "k-", linewidth=0.8)


def psi_levels(*fields):
    top = max(np.abs(f).max() for f in fields)
    return np.linspace(-top, top, 25)


def main():
    out_folder, run_folder, grid_folder = sys.argv[1:4]
    lake_rings = rings(sys.argv[4] if len(sys.argv) > 4 else DEFAULT_SHORE)
    origin = lake_rings[1].mean(axis=0) if len(lake_rings) > 1 else lake_rings[0].mean(axis=0)
    pvd = sorted(glob.glob(os.path.join(run_folder, "*.pvd")))[0]
    time, frame = read_frame(pvd)
    px, py = frame["points"][:, 0], frame["points"][:, 1]
    speed = np.hypot(frame["v"][:, 0], frame["v"][:, 1])
    sph = read_table(os.path.join(run_folder, "psi.csv"))
    grid = read_table(os.path.join(grid_folder, "fields.csv"))
    levels = psi_levels(sph["psi"], grid["psi"])
    os.makedirs(out_folder, exist_ok=True)

    # 1. The particles coloured by speed, the stream function's contours over them.
    figure, ax = plt.subplots(figsize=(9, 7))
    shown = ax.scatter(px - origin[0], py - origin[1], c=speed, s=4, cmap="viridis")
    mesh = water_mesh(sph["x"] - origin[0], sph["y"] - origin[1], [r - origin for r in lake_rings])
    contours = ax.tricontour(mesh, sph["psi"], levels=levels[::2], colors="k", linewidths=0.9)
    ax.clabel(contours, contours.levels[::2], fontsize=7, fmt="%.0f")
    outline(ax, lake_rings, origin)
    ax.set_aspect("equal")
    ax.set_xlabel("x - x_island (m)")
    ax.set_ylabel("y - y_island (m)")
    figure.colorbar(shown, ax=ax, label="depth-averaged speed |v| (m/s)", shrink=0.8)
    ax.set_title("lake_island at t = %.0f h: %d particles, max |v| %.3f m/s; stream function "
                 "(black, m^3/s)" % (time / 3600, len(px), speed.max()), fontsize=9)
    figure.savefig(os.path.join(out_folder, "lake_island_speed_psi.png"), dpi=110)

    # 2. The stream function of SPH and of the grid reference, same levels.
    figure, axes = plt.subplots(1, 2, figsize=(13, 5.6), sharex=True, sharey=True)
    for ax, (table, name) in zip(axes, [(sph, "SPH (Seiche)"), (grid, "grid reference")]):
        mesh = water_mesh(table["x"] - origin[0], table["y"] - origin[1],
                          [r - origin for r in lake_rings])
        filled = ax.tricontourf(mesh, table["psi"], levels=levels, cmap="RdBu_r")
        ax.tricontour(mesh, table["psi"], levels=levels, colors="k", linewidths=0.3)
        outline(ax, lake_rings, origin)
        ax.set_aspect("equal")
        ax.set_xlabel("x - x_island (m)")
        ax.set_title("%s: psi %.1f .. %.1f m^3/s" % (name, table["psi"].min(),
                                                      table["psi"].max()), fontsize=9)
    axes[0].set_ylabel("y - y_island (m)")
    figure.colorbar(filled, ax=axes, label="stream function psi (m^3/s, > 0 counter-clockwise)",
                    shrink=0.8)
    figure.suptitle("lake_island at t = %.0f h, SPH beside lake_grid on the same files" %
                    (time / 3600))
    figure.savefig(os.path.join(out_folder, "lake_island_vs_grid.png"), dpi=100)


if __name__ == "__main__":
    main()
