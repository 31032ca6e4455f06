#!/usr/bin/python3
"""\brief PySPH side by side, Seiche's half (issue 6): dam_break_1d posed as PySPH's
rectangular_dambreak_wetbed_1d (10 m | 5 m, dam at x0 = 1000 m on [0, 2000] m, t = 50 s, h = 1.5 dx)
at PySPH's particle counts and finer, scored exactly as bench/pysph/score.py scores PySPH, and set
against bench/pysph/results.csv.

Seiche runs `dam_break_1d.xml --set hl=10 --set hr=5 --set x0=1000 --set L=2000 --set t_end=50
--set dx=L/N --set hdx=1.5 --set frames=5` (docs/pysph.md, "Running Seiche's dam_break_1d to
match": N = 150 ... 2400 particles, the case's graded start unless --set gives the even lattice,
against PySPH's 1500/dx1 + 1 equal-mass particles), its own cfl, on 1 thread (PySPH's runs are
serial) and on 2. Timing: the whole process (start-up, compile,
output, checkpoint), median of --repeat runs; PySPH's figure is its own "Run took" (setup and code
generation excluded), from results.csv. Score: mean depth error = (1/2000) integral over
[0, 2000] of |b~ - h_exact| (bench/pysph/depth_error.py, the very function score.py calls), b~ the
piecewise-linear interpolant of all particle depths, h_exact Stoker's at t = 50 s.

Headlines: at equal particle count, Seiche's error over PySPH's; and how much sooner Seiche
reaches PySPH's best error (its finest run): PySPH's run time over the time of the cheapest
1-thread Seiche run whose error is at most that.

Writes into OUT (default out/bench/pysph_side_by_side): seiche_vs_pysph.csv, side_by_side.md,
seiche_vs_pysph_error_vs_time.png.

Usage: run_pysph_side_by_side.py [--seiche PATH] [--out DIR] [--repeat 3] [--threads 1,2]
                                 [--sizes 150,...,19200] [--pysph-results CSV]
                                 [--set KEY=VALUE ...] [--tiny]
  --set KEY=VALUE is passed to every Seiche run (repeatable); the even lattice:
  --set layout=x --set layout_stretch=1 --set cell_volumes=0
"""

import argparse
import csv
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import seiche_run as sr  # noqa: E402
from exact_1d import StokerDamBreak  # noqa: E402  (also puts bench/pysph on the path)
from depth_error import mean_depth_error  # noqa: E402

PROBLEM = dict(hl=10, hr=5, x0=1000, L=2000, t_end=50, hdx=1.5, frames=5)
DOMAIN = (0.0, 2000.0)
COLUMNS = ["code", "threads", "particles", "dx", "steps", "wall_time_s", "cpu_time_s",
           "mean_depth_error_m", "repeats", "load_average_1min"]


def read_pysph(path):
    with open(path, newline="") as table:
        rows = list(csv.DictReader(line for line in table if not line.startswith("#")))
    return [dict(code="PySPH", threads=1, particles=int(r["particles"]), dx=float(r["dx1"]),
                 steps=int(r["steps"]), wall_time_s=float(r["run_time_s"]),
                 cpu_time_s=float(r["solve_cpu_time_s"]),
                 mean_depth_error_m=float(r["mean_depth_error_m"]), repeats="best of 3",
                 load_average_1min=r["load_average_1min"]) for r in rows]


def read_earlier_seiche_rows(path):
    with open(path, newline="") as table:
        rows = [r for r in csv.DictReader(line for line in table if not line.startswith("#"))
                if r["code"] == "Seiche"]
    for r in rows:
        for key in ("threads", "particles", "steps"):
            r[key] = int(r[key])
        for key in ("dx", "wall_time_s", "cpu_time_s", "mean_depth_error_m"):
            r[key] = float(r[key])
    return rows


def run_seiche_point(options, particles, threads):
    folder = options.out / ("N_%d_threads_%d" % (particles, threads))
    settings = {**PROBLEM, "dx": "L/%d" % particles, **options.settings}
    load = sr.load_average()
    runs = sr.repeated_runs(options.seiche, options.case_dir / "dam_break_1d.xml", folder, settings,
                            options.repeat, threads, single_run_above_s=options.single_run_above)
    frame_path, time = sr.last_frame_path(folder)
    if abs(time - PROBLEM["t_end"]) > 1e-9:
        raise sr.SeicheError("%s: last frame at t = %g, not %g" % (folder, time, PROBLEM["t_end"]))
    frame = sr.read_frame(frame_path)
    exact = StokerDamBreak(PROBLEM["hl"], PROBLEM["hr"], PROBLEM["x0"], 9.81)
    error = mean_depth_error(frame["points"][:, 0], frame["b"], exact, time, *DOMAIN)
    row = dict(code="Seiche", threads=threads, particles=frame["points"].shape[0],
               dx=PROBLEM["L"] / particles, steps=sr.steps_of(folder),
               wall_time_s=sr.median_wall(runs), cpu_time_s=sr.median_cpu(runs),
               mean_depth_error_m=error, repeats=len(runs), load_average_1min="%.2f" % load)
    print("Seiche %d thread(s) N=%-6d steps=%-6d wall %8.3f s  cpu %8.3f s  mean depth error %.5f m"
          % (threads, particles, row["steps"], row["wall_time_s"], row["cpu_time_s"], error), flush=True)
    return row


def headlines(seiche_rows, pysph_rows):
    """Equal-count error ratios and the time-to-PySPH's-best speed-ups (wall and CPU)."""
    serial = sorted((r for r in seiche_rows if r["threads"] == 1), key=lambda r: r["particles"])
    lines, pairs = [], []
    for p in pysph_rows:
        # PySPH's N = 1500/dx1 + 1 against Seiche's L/dx: the nearest Seiche count.
        match = min(serial, key=lambda r: abs(r["particles"] - p["particles"]), default=None)
        if match is not None and abs(match["particles"] - p["particles"]) <= 1:
            pairs.append(dict(n="%d / %d" % (match["particles"], p["particles"]),
                              seiche=sr.significant(match["mean_depth_error_m"], 3),
                              pysph=sr.significant(p["mean_depth_error_m"], 3),
                              ratio="%.2f" % (match["mean_depth_error_m"] / p["mean_depth_error_m"]),
                              steps="%d / %d" % (match["steps"], p["steps"]),
                              wall="%.1f" % (p["wall_time_s"] / match["wall_time_s"]),
                              cpu="%.1f" % (p["cpu_time_s"] / match["cpu_time_s"])))
    best = min(pysph_rows, key=lambda r: r["mean_depth_error_m"]) if pysph_rows else None
    reached = [r for r in serial if best and r["mean_depth_error_m"] <= best["mean_depth_error_m"]]
    if best and reached:
        by_wall = min(reached, key=lambda r: r["wall_time_s"])
        by_cpu = min(reached, key=lambda r: r["cpu_time_s"])
        lines.append("PySPH's best error %.4f m (%d particles, run time %.2f s, solve CPU %.2f s) is"
                     " reached by Seiche (1 thread) in %.3f s wall (%d particles, error %.4f m) and"
                     " %.3f s CPU (%d particles, error %.4f m): %.0fx sooner by wall time, %.0fx by"
                     " CPU time." % (
                         best["mean_depth_error_m"], best["particles"], best["wall_time_s"],
                         best["cpu_time_s"], by_wall["wall_time_s"], by_wall["particles"],
                         by_wall["mean_depth_error_m"], by_cpu["cpu_time_s"], by_cpu["particles"],
                         by_cpu["mean_depth_error_m"], best["wall_time_s"] / by_wall["wall_time_s"],
                         best["cpu_time_s"] / by_cpu["cpu_time_s"]))
    elif best:
        lines.append("No Seiche run reached PySPH's best error %.4f m." % best["mean_depth_error_m"])
    return pairs, lines


def markdown(seiche_rows, pysph_rows, comments):
    rows = []
    for r in sorted(pysph_rows + seiche_rows, key=lambda r: (r["code"], r["threads"], r["particles"])):
        rows.append(dict(code=r["code"], threads=r["threads"], n=r["particles"],
                         dx="%.4g" % r["dx"], steps=r["steps"],
                         wall=sr.significant(r["wall_time_s"]), cpu=sr.significant(r["cpu_time_s"]),
                         error="%.5f" % r["mean_depth_error_m"], runs=r["repeats"]))
    pairs, lines = headlines(seiche_rows, pysph_rows)
    text = ["<!-- written by bench/accuracy/run_pysph_side_by_side.py -->", ""]
    text += ["%s  " % line for line in comments] + [""]
    text += lines + [""]
    if pairs:
        text += ["At equal particle count (Seiche / PySPH; ratios PySPH over Seiche for times):", "",
                 sr.markdown_table(["n", "seiche", "pysph", "ratio", "steps", "wall", "cpu"], pairs,
                                   ["particles", "Seiche error (m)", "PySPH error (m)",
                                    "error ratio Seiche/PySPH", "steps", "wall-time ratio",
                                    "CPU-time ratio"])]
    text += ["All runs (PySPH: dx is its dx1; time its own 'Run took' and solve CPU time):", "",
             sr.markdown_table(["code", "threads", "n", "dx", "steps", "wall", "cpu", "runs", "error"], rows,
                               ["code", "threads", "particles", "dx (m)", "steps", "run time (s)",
                                "CPU time (s)", "runs", "mean depth error (m)"])]
    return "\n".join(text)


def plot(seiche_rows, pysph_rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    series = [("PySPH (serial)", pysph_rows, "o")]
    for threads in sorted(set(r["threads"] for r in seiche_rows)):
        series.append(("Seiche, %d thread%s (whole process)" % (threads, "s" if threads > 1 else ""),
                       sorted((r for r in seiche_rows if r["threads"] == threads),
                              key=lambda r: r["particles"]), "s" if threads == 1 else "^"))
    for axis, key, what in ((axes[0], "wall_time_s", "wall time (s): PySPH its 'Run took', Seiche the process"),
                            (axes[1], "cpu_time_s", "CPU time (s): PySPH its solve, Seiche the process")):
        for label, rows, marker in series:
            if not rows:
                continue
            axis.loglog([r[key] for r in rows], [r["mean_depth_error_m"] for r in rows],
                        marker=marker, label=label)
            if marker != "^":
                for r in rows:
                    axis.annotate(str(r["particles"]), (r[key], r["mean_depth_error_m"]),
                                  textcoords="offset points", xytext=(4, 4), fontsize=7)
        axis.set_xlabel(what)
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=8)
    axes[0].set_ylabel("mean depth error over [0, 2000] m (m)")
    figure.suptitle("1D wet dam break 10 | 5 m, t = 50 s, against Stoker")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def publish(options, seiche_rows, pysph_rows, comments):
    options.out.mkdir(parents=True, exist_ok=True)
    formatted = []
    for r in pysph_rows + seiche_rows:
        formatted.append(dict(r, wall_time_s="%.4f" % r["wall_time_s"], cpu_time_s="%.4f" % r["cpu_time_s"],
                              mean_depth_error_m="%.6f" % r["mean_depth_error_m"]))
    sr.write_csv(options.out / "seiche_vs_pysph.csv", COLUMNS, formatted, comments)
    plot(seiche_rows, pysph_rows, options.out / "seiche_vs_pysph_error_vs_time.png")
    (options.out / "side_by_side.md").write_text(markdown(seiche_rows, pysph_rows, comments))


def parse_options():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seiche", type=Path, default=None)
    parser.add_argument("--out", type=Path,
                        default=sr.REPOSITORY / "out" / "bench" / "pysph_side_by_side")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--single-run-above", type=float, default=None, metavar="SECONDS",
                        help="do not repeat a point whose first run took longer (wall)")
    parser.add_argument("--threads", default="1,2")
    parser.add_argument("--sizes", default="150,300,600,1200,2400,4800,9600,19200")
    parser.add_argument("--pysph-results", type=Path,
                        default=sr.REPOSITORY / "bench" / "pysph" / "results.csv")
    parser.add_argument("--case-dir", type=Path, default=sr.REPOSITORY / "xml_cases")
    parser.add_argument("--add-seiche-rows", type=Path, default=None, metavar="CSV",
                        help="also list the Seiche rows of an earlier seiche_vs_pysph.csv")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="sets",
                        help="pass --set KEY=VALUE to every Seiche run (repeatable)")
    parser.add_argument("--tiny", action="store_true", help="smoke mode: N = 150, 1 thread, one run")
    options = parser.parse_args()
    options.settings = {}
    for item in options.sets:
        key, equals, value = item.partition("=")
        if not equals or not key:
            parser.error("--set %s: expected KEY=VALUE" % item)
        options.settings[key] = value
    if options.tiny:
        options.sizes, options.threads, options.repeat = "150", "1", 1
    options.seiche = (options.seiche or sr.default_seiche()).resolve()
    options.sizes = [int(s) for s in options.sizes.split(",") if s]
    options.threads = [int(s) for s in options.threads.split(",") if s]
    options.out = options.out.resolve()
    return options


def main():
    options = parse_options()
    comments = ["%s; %s" % (sr.seiche_version(options.seiche), sr.machine_description()),
                "Seiche: up to %d runs per point (medians), wall = whole process, CPU = user + system;"
                " PySPH: %s" % (options.repeat, options.pysph_results.relative_to(sr.REPOSITORY)
                                if options.pysph_results.is_relative_to(sr.REPOSITORY)
                                else options.pysph_results),
                "command: %s" % " ".join(["bench/accuracy/run_pysph_side_by_side.py"] + sys.argv[1:])]
    pysph_rows = read_pysph(options.pysph_results)
    seiche_rows = read_earlier_seiche_rows(options.add_seiche_rows) if options.add_seiche_rows else []
    if options.add_seiche_rows:
        comments.append("with the Seiche rows of %s" % options.add_seiche_rows)
    for threads in options.threads:
        for n in options.sizes:
            seiche_rows.append(run_seiche_point(options, n, threads))
            publish(options, seiche_rows, pysph_rows, comments)  # after every point: a killed
            # sweep keeps what it measured
    for line in headlines(seiche_rows, pysph_rows)[1]:
        print(line)
    print("run_pysph_side_by_side: wrote %s" % options.out)


if __name__ == "__main__":
    try:
        main()
    except sr.SeicheError as error:
        sys.exit("run_pysph_side_by_side: error: %s" % error)
