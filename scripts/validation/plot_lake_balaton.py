#!/usr/bin/python3
"""lake_balaton under the default wind: the particles coloured by speed with the stream function
at 25 h, the stream function of SPH beside the grid reference's, and the set-up between the
lake's two ends over time beside the grid's and the linear estimate.

    plot_lake_balaton.py OUT_FOLDER SEICHE_RUN_FOLDER GRID_FOLDER

SEICHE_RUN_FOLDER: the wind run of tests/swe/lake_balaton_test.cpp (build/test_scratch/swe/
lake_balaton_PID: the `seiche run` output with psi.csv and probe_ends.csv); GRID_FOLDER: the
test's lake_balaton_grid folder beside it (psi.csv, probes.csv). Writes OUT_FOLDER/
lake_balaton_speed_psi.png, lake_balaton_vs_grid.png and lake_balaton_setup.png."""
import glob
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from frames import read_frame, read_table  # noqa: E402
from plot_lake_island import outline, psi_levels, rings, water_mesh  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(HERE, "..", "..", "xml_cases", "lake_balaton.xml")
SHORE = os.path.join(HERE, "..", "..", "xml_cases", "data", "lake_balaton_shore.geojson")
MEAN_DEPTH, GRAVITY = 3.2, 9.81


def case_parameter(name):
    with open(CASE) as handle:
        match = re.search(r'<parameter name="%s"[^>]*>([^<]+)</parameter>' % name, handle.read())
    return float(match.group(1))


def wind_coefficient(speed):  # docs/numerics.md (Dean & Dalrymple)
    return 1.2e-6 if speed < 5.6 else 1.2e-6 + 2.25e-6 * (1 - 5.6 / speed) ** 2


def linear_setup(ends):
    """tau L / (rho g h) along the line between the two probe points, h the mean depth."""
    speed, source = case_parameter("wind"), math.radians(case_parameter("wind_from"))
    wx, wy = -speed * math.sin(source), -speed * math.cos(source)
    along = ends[1] - ends[0]
    length = np.hypot(*along)
    stress = wind_coefficient(speed) * speed * (wx * along[0] + wy * along[1]) / length
    return stress * length / (GRAVITY * MEAN_DEPTH)


def setup_series(table):
    """Times and eta(north-east end) - eta(south-west end) of a probe table (t, point, eta)."""
    t, point, eta = table["t"], table["point"].astype(int), table["eta"]
    return t[point == 0], eta[point == 1] - eta[point == 0]


def main():
    out_folder, run_folder, grid_folder = sys.argv[1:4]
    lake_rings = rings(SHORE)
    origin = np.array([512000.0, 152000.0])
    pvd = sorted(glob.glob(os.path.join(run_folder, "*.pvd")))[0]
    time, frame = read_frame(pvd)
    px, py = frame["points"][:, 0], frame["points"][:, 1]
    speed = np.hypot(frame["v"][:, 0], frame["v"][:, 1])
    sph = read_table(os.path.join(run_folder, "psi.csv"))
    grid = read_table(os.path.join(grid_folder, "psi.csv"))
    levels = psi_levels(sph["psi"], grid["psi"])
    km = lambda values: values / 1000.0  # noqa: E731
    os.makedirs(out_folder, exist_ok=True)

    # 1. The particles coloured by speed, the stream function's contours over them.
    figure, ax = plt.subplots(figsize=(12, 6.4))
    shown = ax.scatter(km(px - origin[0]), km(py - origin[1]), c=speed, s=0.6, cmap="viridis")
    mesh = water_mesh(km(sph["x"] - origin[0]), km(sph["y"] - origin[1]),
                      [km(r - origin) for r in lake_rings])
    ax.tricontour(mesh, sph["psi"], levels=levels[::2], colors="k", linewidths=0.6)
    outline(ax, [km(r - origin) for r in lake_rings], np.zeros(2))
    ax.set_aspect("equal")
    ax.set_xlabel("EOV x - 512 km (km)")
    ax.set_ylabel("EOV y - 152 km (km)")
    figure.colorbar(shown, ax=ax, label="depth-averaged speed |v| (m/s)", shrink=0.7)
    ax.set_title("lake_balaton at t = %.0f h, 12 m/s from the south-west: %d particles, max |v| "
                 "%.3f m/s; stream function (black)" % (time / 3600, len(px), speed.max()),
                 fontsize=9)
    figure.savefig(os.path.join(out_folder, "lake_balaton_speed_psi.png"), dpi=110)

    # 2. The stream function of SPH and of the grid reference, same levels.
    figure, axes = plt.subplots(2, 1, figsize=(11, 11), sharex=True, sharey=True)
    for ax, (table, name) in zip(axes, [(sph, "SPH (Seiche)"), (grid, "grid reference")]):
        mesh = water_mesh(km(table["x"] - origin[0]), km(table["y"] - origin[1]),
                          [km(r - origin) for r in lake_rings])
        filled = ax.tricontourf(mesh, table["psi"], levels=levels, cmap="RdBu_r")
        ax.tricontour(mesh, table["psi"], levels=levels, colors="k", linewidths=0.25)
        outline(ax, [km(r - origin) for r in lake_rings], np.zeros(2))
        ax.set_aspect("equal")
        ax.set_ylabel("EOV y - 152 km (km)")
        ax.set_title("%s: psi %.0f .. %.0f m^3/s" % (name, table["psi"].min(), table["psi"].max()),
                     fontsize=9)
    axes[1].set_xlabel("EOV x - 512 km (km)")
    figure.colorbar(filled, ax=axes, label="stream function psi (m^3/s, > 0 counter-clockwise)",
                    shrink=0.6)
    figure.suptitle("lake_balaton at t = %.0f h, SPH beside lake_grid on the same files" %
                    (time / 3600))
    figure.savefig(os.path.join(out_folder, "lake_balaton_vs_grid.png"), dpi=90)

    # 3. The set-up between the ends over time.
    probe = read_table(os.path.join(run_folder, "probe_ends.csv"))
    ends = np.array([[probe["x"][probe["point"] == p][0], probe["y"][probe["point"] == p][0]]
                     for p in (0, 1)])
    period, t_end = case_parameter("seiche_period"), time
    figure, ax = plt.subplots(figsize=(9, 4.5))
    for table, name, style in ((probe, "SPH (Seiche)", "o-"),
                               (read_table(os.path.join(grid_folder, "probes.csv")),
                                "grid reference", "-")):
        t, setup = setup_series(table)
        ax.plot(t / 3600, setup, style, markersize=3, label=name)
    ax.axhline(linear_setup(ends), color="grey", linestyle="--",
               label="linear estimate tau L / (rho g h), h = %.1f m" % MEAN_DEPTH)
    ax.axvspan((t_end - period) / 3600, t_end / 3600, color="0.9",
               label="last seiche period (averaged)")
    ax.axvline(period / 3600, color="k", linewidth=0.5)
    ax.text(period / 3600, 0.02, " end of the ramp", fontsize=8)
    ax.set_xlabel("t (h)")
    ax.set_ylabel("eta(north-east end) - eta(south-west end) (m)")
    ax.set_title("lake_balaton: the wind's set-up between the probes 2 km inside each end",
                 fontsize=10)
    ax.legend(fontsize=8, loc="lower right")
    figure.tight_layout()
    figure.savefig(os.path.join(out_folder, "lake_balaton_setup.png"), dpi=100)


if __name__ == "__main__":
    main()
