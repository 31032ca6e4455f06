#!/usr/bin/python3
"""\brief Accuracy against run time (issue 6): Seiche's 1D dam breaks at N = 100 ... 12800
particles against their exact solutions, and the lake at rest's residual speed at three
resolutions, each timed as the whole `seiche run` process (medians of repeated runs).

- dam_break_1d (1 | 0.5 m, x0 = 1 on [0, 2] m, t = 0.1 s) with --set dx=L/N, scored against
  Stoker: L1 of depth and of velocity over [0, L] (docs/numerics.md, "Accuracy baselines").
- dam_break_dry_1d (1 m column on [0, 5] m of a [0, 10] m channel, t = 0.5 s) with
  --set dx=x0/N (N particles in the column), scored against Ritter: L1 of depth over [0, L] (the
  particle solution is dry beyond its foremost particle), of velocity over the region wet in both
  [0, min(tip, exact front)], and the front position error: foremost particle minus the exact
  front x0 + 2 cl t (docs/numerics.md trap 4: the thin tip lags).
- lake_at_rest (the elliptic bed, no wind) at three spacings to t_end (default 25 h): the largest
  max_speed and max_surface_deviation over all output times (diagnostics.csv).

Writes into OUT (default out/bench/accuracy): dam_break.csv, lake_at_rest.csv, accuracy.md (the
tables), dam_break_error_vs_time.png and lake_at_rest_speed_vs_time.png.

Usage: run_accuracy.py [--seiche PATH] [--out DIR] [--repeat 3] [--threads 1] [--sizes 100,...]
                       [--lake-dx 50,25,12.5] [--lake-end-time 90000] [--lake-repeat N]
                       [--case-dir xml_cases] [--tiny]
"""

import argparse
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import seiche_run as sr  # noqa: E402
from exact_1d import (RitterDamBreak, StokerDamBreak, depth_profile, l1_error,  # noqa: E402
                      velocity_profile)

WET = dict(case="dam_break_1d", hl=1.0, hr=0.5, x0=1.0, L=2.0, t_end=0.1)
DRY = dict(case="dam_break_dry_1d", hl=1.0, x0=5.0, L=10.0, t_end=0.5)
DAM_BREAK_COLUMNS = ["case", "particles", "dx", "steps", "wall_time_s", "cpu_time_s", "l1_depth",
                     "l1_velocity", "front_error", "repeats", "load_average_1min"]
LAKE_COLUMNS = ["dx", "particles", "steps", "end_time_s", "wall_time_s", "cpu_time_s",
                "max_speed", "final_max_speed", "max_surface_deviation", "repeats",
                "load_average_1min"]


def score_dam_break(setup, frame, time):
    """L1 of depth and velocity (and the dry front's position error) of one final frame."""
    x, depth, velocity = frame["points"][:, 0], frame["b"], frame["v"][:, 0]
    if "hr" in setup:
        exact = StokerDamBreak(setup["hl"], setup["hr"], setup["x0"])
        return (l1_error(x, depth, depth_profile(exact), time, 0.0, setup["L"]),
                l1_error(x, velocity, velocity_profile(exact), time, 0.0, setup["L"]), math.nan)
    exact = RitterDamBreak(setup["hl"], setup["x0"])
    tip, front = float(x.max()), exact.wave_positions(time)[1]
    # Beyond its foremost particle the particle solution is dry: depth 0 there, not the tip's
    # depth held constant (which would score the dry bed as wet).
    x_dry = list(x) + [tip + 1e-9 * max(1.0, abs(tip))]
    depth_dry = list(depth) + [0.0]
    return (l1_error(x_dry, depth_dry, depth_profile(exact), time, 0.0, setup["L"]),
            l1_error(x, velocity, velocity_profile(exact), time, 0.0, min(tip, front)),
            tip - front)


def run_dam_break(options, setup, particles):
    spacing = "L/%d" % particles if "hr" in setup else "x0/%d" % particles
    settings = {k: setup[k] for k in ("hl", "hr", "x0", "L", "t_end") if k in setup}
    settings["dx"] = spacing
    folder = options.out / setup["case"] / ("N_%d" % particles)
    load = sr.load_average()
    runs = sr.repeated_runs(options.seiche, options.case_dir / (setup["case"] + ".xml"), folder,
                            settings, options.repeat, options.threads,
                            single_run_above_s=options.single_run_above)
    frame_path, time = sr.last_frame_path(folder)
    if abs(time - setup["t_end"]) > 1e-9 * setup["t_end"]:
        raise sr.SeicheError("%s: last frame at t = %g, not %g" % (folder, time, setup["t_end"]))
    frame = sr.read_frame(frame_path)
    l1_depth, l1_velocity, front_error = score_dam_break(setup, frame, time)
    row = dict(case=setup["case"], particles=frame["points"].shape[0], dx=setup[
        "L" if "hr" in setup else "x0"] / particles, steps=sr.steps_of(folder),
        wall_time_s="%.4f" % sr.median_wall(runs), cpu_time_s="%.4f" % sr.median_cpu(runs),
        l1_depth="%.6e" % l1_depth, l1_velocity="%.6e" % l1_velocity,
        front_error="%.6e" % front_error, repeats=len(runs), load_average_1min="%.2f" % load)
    print("%-17s N=%-6d steps=%-6d wall %8.3f s  cpu %8.3f s  L1(b) %.3e  L1(v) %.3e" % (
        setup["case"], particles, row["steps"], sr.median_wall(runs), sr.median_cpu(runs),
        l1_depth, l1_velocity), flush=True)
    return row


def run_lake(options, spacing):
    folder = options.out / "lake_at_rest" / ("dx_%g" % spacing)
    load = sr.load_average()
    runs = sr.repeated_runs(options.seiche, options.case_dir / "lake_at_rest.xml", folder,
                            {"dx": spacing, "t_end": options.lake_end_time}, options.lake_repeat,
                            options.threads, single_run_above_s=options.single_run_above)
    rows = sr.read_diagnostics(folder)
    row = dict(dx=spacing, particles=int(rows[-1]["particles"]), steps=int(rows[-1]["step"]),
               end_time_s=rows[-1]["t"], wall_time_s="%.3f" % sr.median_wall(runs),
               cpu_time_s="%.3f" % sr.median_cpu(runs),
               max_speed="%.4e" % max(r["max_speed"] for r in rows),
               final_max_speed="%.4e" % rows[-1]["max_speed"],
               max_surface_deviation="%.4e" % max(r["max_surface_deviation"] for r in rows),
               repeats=len(runs), load_average_1min="%.2f" % load)
    print("lake_at_rest      dx=%-6g particles=%-6d steps=%-6d wall %8.2f s  max speed %s m/s"
          "  max |eta| %s m" % (spacing, row["particles"], row["steps"], sr.median_wall(runs),
                                row["max_speed"], row["max_surface_deviation"]), flush=True)
    return row


def observed_orders(rows, key):
    """log2(e(N) / e(2N)) next to each row (blank for the first)."""
    orders = [""]
    for coarse, fine in zip(rows[:-1], rows[1:]):
        ratio = float(coarse[key]) / float(fine[key]) if float(fine[key]) > 0 else math.nan
        orders.append("%.2f" % math.log2(ratio) if ratio > 0 else "nan")
    return orders


def markdown(dam_rows, lake_rows, comments):
    text = ["<!-- written by bench/accuracy/run_accuracy.py -->", ""]
    text += ["%s  " % line for line in comments] + [""]
    for case in (WET["case"], DRY["case"]):
        rows = [r for r in dam_rows if r["case"] == case]
        if not rows:
            continue
        depth_orders, velocity_orders = observed_orders(rows, "l1_depth"), observed_orders(rows, "l1_velocity")
        table = []
        for row, depth_order, velocity_order in zip(rows, depth_orders, velocity_orders):
            table.append(dict(N=row["particles"], steps=row["steps"],
                              wall=sr.significant(float(row["wall_time_s"])),
                              cpu=sr.significant(float(row["cpu_time_s"])),
                              b=sr.significant(float(row["l1_depth"])), ob=depth_order,
                              v=sr.significant(float(row["l1_velocity"])), ov=velocity_order,
                              front=sr.significant(float(row["front_error"]), 2), runs=row["repeats"]))
        columns = ["N", "steps", "wall", "cpu", "runs", "b", "ob", "v", "ov"]
        headers = ["N", "steps", "wall time (s)", "CPU time (s)", "runs", "L1 depth", "order",
                   "L1 velocity", "order"]
        if case == DRY["case"]:
            columns.append("front")
            headers.append("front error (m)")
        text += ["### %s" % case, "", sr.markdown_table(columns, table, headers)]
    if lake_rows:
        table = [dict(dx=r["dx"], n=r["particles"], steps=r["steps"],
                      wall=sr.significant(float(r["wall_time_s"])),
                      cpu=sr.significant(float(r["cpu_time_s"])), speed=r["max_speed"],
                      final=r["final_max_speed"], eta=r["max_surface_deviation"], runs=r["repeats"])
                 for r in lake_rows]
        text += ["### lake_at_rest (to t = %g s)" % lake_rows[0]["end_time_s"], "",
                 sr.markdown_table(["dx", "n", "steps", "wall", "cpu", "runs", "speed", "final", "eta"], table,
                                   ["dx (m)", "particles", "steps", "wall time (s)", "CPU time (s)", "runs",
                                    "max speed (m/s)", "speed at the end (m/s)", "max abs(eta) (m)"])]
    return "\n".join(text)


def plot_dam_break(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(2, 2, figsize=(11, 8.5))
    for row, (time_key, time_label) in enumerate((("wall_time_s", "wall time, whole process (s, median)"),
                                                  ("cpu_time_s", "CPU time, whole process (s, median)"))):
        for axis, case, title in ((axes[row][0], WET["case"], "wet dam break against Stoker"),
                                  (axes[row][1], DRY["case"], "dry dam break against Ritter")):
            selected = [r for r in rows if r["case"] == case]
            if not selected:
                axis.set_visible(False)
                continue
            times = [float(r[time_key]) for r in selected]
            for key, label, marker in (("l1_depth", "L1 depth (m$^2$)", "o"),
                                       ("l1_velocity", "L1 velocity (m$^2$/s)", "s")):
                axis.loglog(times, [float(r[key]) for r in selected], marker=marker, label=label)
            for r, t in zip(selected, times):
                axis.annotate(str(r["particles"]), (t, float(r["l1_depth"])), textcoords="offset points",
                              xytext=(4, 4), fontsize=7)
            axis.set_xlabel(time_label)
            axis.set_ylabel("L1 error")
            axis.set_title(title)
            axis.grid(True, which="both", alpha=0.3)
            axis.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def plot_lake(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axis = plt.subplots(figsize=(5.5, 4.2))
    times = [float(r["wall_time_s"]) for r in rows]
    axis.loglog(times, [float(r["max_speed"]) for r in rows], marker="o", label="max speed over the run")
    axis.loglog(times, [float(r["final_max_speed"]) for r in rows], marker="s", label="max speed at the end")
    for r, t in zip(rows, times):
        axis.annotate("dx = %g m" % float(r["dx"]), (t, float(r["max_speed"])), textcoords="offset points",
                      xytext=(4, 4), fontsize=7)
    axis.axhline(1e-3, color="grey", linestyle="--", linewidth=0.8)
    axis.set_xlabel("run time, whole process (s, median)")
    axis.set_ylabel("spurious speed (m/s)")
    axis.set_title("lake at rest to t = %g h" % (float(rows[0]["end_time_s"]) / 3600))
    axis.grid(True, which="both", alpha=0.3)
    axis.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def publish(options, dam_rows, lake_rows, comments):
    options.out.mkdir(parents=True, exist_ok=True)
    if dam_rows:
        sr.write_csv(options.out / "dam_break.csv", DAM_BREAK_COLUMNS, dam_rows, comments)
        plot_dam_break(dam_rows, options.out / "dam_break_error_vs_time.png")
    if lake_rows:
        sr.write_csv(options.out / "lake_at_rest.csv", LAKE_COLUMNS, lake_rows, comments)
        plot_lake(lake_rows, options.out / "lake_at_rest_speed_vs_time.png")
    (options.out / "accuracy.md").write_text(markdown(dam_rows, lake_rows, comments))


def parse_options():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seiche", type=Path, default=None)
    parser.add_argument("--out", type=Path, default=sr.REPOSITORY / "out" / "bench" / "accuracy")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--single-run-above", type=float, default=None, metavar="SECONDS",
                        help="do not repeat a point whose first run took longer (wall)")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--sizes", default="100,200,400,800,1600,3200,6400,12800")
    parser.add_argument("--lake-dx", default="50,25,12.5")
    parser.add_argument("--lake-end-time", type=float, default=25 * 3600.0)
    parser.add_argument("--lake-repeat", type=int, default=None, help="default: --repeat")
    parser.add_argument("--case-dir", type=Path, default=sr.REPOSITORY / "xml_cases")
    parser.add_argument("--skip", default="", help="comma list of wet,dry,lake to leave out")
    parser.add_argument("--tiny", action="store_true",
                        help="smoke mode: N = 100, 200; lake dx 200, 150, 100 to 1 h; one run each")
    options = parser.parse_args()
    if options.tiny:
        options.sizes, options.lake_dx, options.lake_end_time, options.repeat = "100,200", "200,150,100", 3600.0, 1
    options.seiche = (options.seiche or sr.default_seiche()).resolve()
    options.lake_repeat = options.lake_repeat or options.repeat
    options.sizes = [int(s) for s in options.sizes.split(",") if s]
    options.lake_dx = [float(s) for s in options.lake_dx.split(",") if s]
    options.skip = set(s for s in options.skip.split(",") if s)
    options.out = options.out.resolve()
    return options


def main():
    options = parse_options()
    comments = ["%s; %s" % (sr.seiche_version(options.seiche), sr.machine_description()),
                "threads %d; up to %d runs per point (medians); wall = whole process, CPU = user + system"
                % (options.threads, options.repeat),
                "command: %s" % " ".join(["bench/accuracy/run_accuracy.py"] + sys.argv[1:])]
    dam_rows, lake_rows = [], []
    for name, setup in (("wet", WET), ("dry", DRY)):
        if name not in options.skip:
            for n in options.sizes:
                dam_rows.append(run_dam_break(options, setup, n))
                publish(options, dam_rows, lake_rows, comments)  # a killed sweep keeps its points
    if "lake" not in options.skip:
        for spacing in options.lake_dx:
            lake_rows.append(run_lake(options, spacing))
            publish(options, dam_rows, lake_rows, comments)
    print("run_accuracy: wrote %s" % options.out)


if __name__ == "__main__":
    try:
        main()
    except sr.SeicheError as error:
        sys.exit("run_accuracy: error: %s" % error)
