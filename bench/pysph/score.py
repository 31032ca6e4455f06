#!/usr/bin/python3
"""\brief Scores PySPH's 1D wet-bed dam-break runs against Stoker and writes results.csv.

Reads OUT/runs.csv (from run_pysph.py); for each run loads PySPH's first and final output files
with PySPH's own loader (pysph.solver.utils.load), checks that the initial state is the one this
score assumes, and computes the mean depth error of docs/numerics.md: the integral over [0, 2000] of
|b~ - h_exact| divided by 2000, b~ the piecewise-linear interpolant of the particle depths (PySPH's
`dw`) sorted by position, h_exact Stoker's solution at t = 50 s with g = 9.81.

The case, as read from the example's source (create_particles): depth dw01 = 10 m on x < 1000 m
(`x < 1000.0`, spacing dx1) and dw02 = 5 m on 1000 <= x <= l1 + l2 = 2000 m (spacing dx2), so the
dam is at x0 = l1 = 1000 m and the fluid spans [0, 2000] m, closed by two fixed particles beyond
each end.

Usage: score.py [--runs OUT/runs.csv] [--csv bench/pysph/results.csv]
"""

import argparse
import csv
import datetime
import os
import platform
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from depth_error import mean_depth_error  # noqa: E402
from stoker import StokerDamBreak  # noqa: E402

DEPTH_LEFT, DEPTH_RIGHT = 10.0, 5.0
DAM_POSITION = 1000.0
DOMAIN = (0.0, 2000.0)
FINAL_TIME = 50.0
GRAVITY = 9.81

RESULT_COLUMNS = [
    "particles", "dx1", "run_time_s", "mean_depth_error_m", "particles_in_domain",
    "mean_depth_error_in_domain_m", "steps", "output_time_s", "compute_time_s", "solve_cpu_time_s", "mode",
    "load_average_1min",
]


def load_fluid(path):
    from pysph.solver.utils import load

    data = load(str(path))
    return data["arrays"]["fluid"], float(data["solver_data"]["t"])


def output_files(output_dir):
    from pysph.solver.utils import get_files

    files = get_files(str(output_dir), fname="rectangular_dambreak_wetbed_1d")
    if len(files) < 2:
        raise SystemExit("score: error: %s: fewer than two PySPH output files" % output_dir)
    return files[0], files[-1]


def check_initial_state(fluid, time, path):
    """The score assumes the example's defaults: fail loudly if the run used others."""
    x, depth = fluid.x, fluid.dw
    problems = []
    if time != 0.0:
        problems.append("first file is at t = %g, not 0" % time)
    if abs(x.min() - DOMAIN[0]) > 1e-9 or abs(x.max() - DOMAIN[1]) > 1e-6:
        problems.append("fluid spans [%g, %g], not %s" % (x.min(), x.max(), DOMAIN))
    left, right = x < DAM_POSITION, x >= DAM_POSITION
    if abs(depth[left] - DEPTH_LEFT).max() > 1e-12 or abs(depth[right] - DEPTH_RIGHT).max() > 1e-12:
        problems.append("initial depth is not %g | %g m about x0 = %g" % (DEPTH_LEFT, DEPTH_RIGHT, DAM_POSITION))
    if problems:
        raise SystemExit("score: error: %s: %s" % (path, "; ".join(problems)))


def score_run(output_dir, exact):
    first, final = output_files(output_dir)
    check_initial_state(*load_fluid(first), first)
    fluid, time = load_fluid(final)
    if abs(time - FINAL_TIME) > 1e-9:
        raise SystemExit("score: error: %s ends at t = %g, not %g" % (final, time, FINAL_TIME))
    x, depth = fluid.x, fluid.dw
    inside = (x >= DOMAIN[0]) & (x <= DOMAIN[1])
    every = mean_depth_error(x, depth, exact, time, *DOMAIN)
    in_domain = mean_depth_error(x[inside], depth[inside], exact, time, *DOMAIN)
    return x.size, every, int(inside.sum()), in_domain


def machine_description():
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    debian = Path("/etc/debian_version").read_text().strip() if Path("/etc/debian_version").exists() else "?"
    pysph = subprocess.run(
        ["dpkg-query", "-W", "-f=${Version}", "python3-pysph"], capture_output=True, text=True
    ).stdout
    return "%s, %d cores, Debian %s, Python %s, python3-pysph %s" % (
        cpu, os.cpu_count(), debian, platform.python_version(), pysph
    )


def main():
    repo = Path(__file__).resolve().parents[2]
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", type=Path, default=repo / "out" / "pysph" / "runs.csv")
    parser.add_argument("--csv", type=Path, default=Path(__file__).resolve().parent / "results.csv")
    options = parser.parse_args()
    exact = StokerDamBreak(DEPTH_LEFT, DEPTH_RIGHT, DAM_POSITION, GRAVITY)
    with open(options.runs, newline="") as runs_file:
        runs = list(csv.DictReader(runs_file))
    results = []
    for run in runs:
        particles, error, inside, error_inside = score_run(Path(run["output_dir"]), exact)
        run_time, output_time = float(run["run_time_s"]), float(run["output_time_s"])
        results.append({
            "particles": particles, "dx1": run["dx1"], "run_time_s": "%.3f" % run_time,
            "mean_depth_error_m": "%.5f" % error, "particles_in_domain": inside,
            "mean_depth_error_in_domain_m": "%.5f" % error_inside, "steps": run["steps"],
            "output_time_s": "%.3f" % output_time,
            "compute_time_s": "%.3f" % (run_time - output_time),
            "solve_cpu_time_s": "%.3f" % float(run["solve_cpu_time_s"]), "mode": run["mode"],
            "load_average_1min": run["load_average_1min"],
        })
        print("%-9s dx1=%-6s particles=%-5d (%-5d in [0, 2000])  run %7.3f s  mean depth error %.5f m"
              " (%.5f m in [0, 2000])" % (run["mode"], run["dx1"], particles, inside, run_time, error, error_inside))
    with open(options.csv, "w", newline="") as out:
        out.write("# PySPH rectangular_dambreak_wetbed_1d.py against Stoker 10 | 5 m,"
                  " x0 = 1000 m on [0, 2000] m, t = 50 s\n")
        out.write("# measured %s on %s\n" % (datetime.date.today().isoformat(), machine_description()))
        out.write("# run_time_s: PySPH's own 'Run took' (wall time of Solver.solve: no setup, no code"
                  " generation); output_time_s: its Solver.dump_output share; compute_time_s: the"
                  " difference; solve_cpu_time_s: CPU time of the same solve (solve_timed.py)\n")
        run_command = options.runs.parent / "run_command.txt"
        if run_command.exists():
            out.write("# runs: %s\n" % run_command.read_text().strip())
        writer = csv.DictWriter(out, fieldnames=RESULT_COLUMNS)
        writer.writeheader()
        writer.writerows(results)
    print("score: wrote %s" % options.csv)


if __name__ == "__main__":
    main()
