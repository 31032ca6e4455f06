#!/usr/bin/python3
"""\brief Throughput of the lake step (issue 6): lake_ellipse at about 4.5e3, 4.5e4, 4.5e5 and
2e6 particles, on 1 and 2 threads: particle-steps per second, pair interactions per second, and
the cost per particle-step across sizes (it must grow linearly: within 25 %).

Each size is lake_ellipse.xml with dx = sqrt(pi a c / N) (a = 700 m, c = 1250 m: N particles on
the ellipse's area) and --set frames=1 (no output between the initial frame and the end), run
twice with --max-steps k1 and --max-steps k2. The wall time T of a run is taken from its run.log
(millisecond timestamps): from the initial frame's line to the last line, i.e. the steps, the
final frame and the checkpoint, without the start-up (reading, compiling, filling,
calibrating), which at 2e6 particles is 100 times the steps measured and whose noise would
swamp them. Both runs write the same final frame and checkpoint, so the step cost is
(T(k2) - T(k1)) / (k2 - k1), T the median over --repeat runs. The CPU time can only be had for
the whole process, so the CPU step cost is the same difference of whole-process CPU times
(start-up included in both terms, so it cancels only on average). k2 - k1 is chosen so that
each size does about --work particle-steps.

Pair interactions: Seiche's log does not count pairs, so they are counted here from the final
frame: for a random sample of particles, the neighbours j != i closer than max(R_i, R_j) (the
neighbour-list rule of docs/architecture.md), mean over the sample. Wall mirror images are not in
the frame, so near the wall the count is low; the fraction of such particles shrinks with size.
Pair interactions per second = particles x mean neighbours / step time (one interaction per
neighbour pair and step, as DualSPHysics counts them); a step runs several pair passes (the
`pair pass` stages of the plan's groups in run.log, at least one per depth iteration), listed in
the table.

Writes into OUT (default out/bench/throughput): throughput.csv, throughput.md,
throughput_cost_per_particle_step.png.

Why --set wx=0 --set wy=0: the k2 - k1 steps cover 4.4 h of the lake at 4.5e3 particles but
9 min at 4.5e4 and seconds at 2e6 (dt shrinks with dx), so with the wind each size measures a
different state of the flow; the depth group iterates once at rest and up to its cap of 3 in
the developed flow, 3 to 5 pair passes per step. Without wind every size does the same work
per particle-step (the same passes, the wind terms evaluated as zeros).

Usage: run_throughput.py [--seiche PATH] [--out DIR] [--particles 4500,45000,450000,2000000]
                         [--threads 1,2] [--repeat 3] [--work 4e6] [--first-steps 2] [--set K=V]
                         [--case-dir xml_cases] [--tiny]
"""

import argparse
import csv
import math
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "accuracy"))

import seiche_run as sr  # noqa: E402

SEMI_AXES = (700.0, 1250.0)
COLUMNS = ["target_particles", "particles", "dx", "threads", "steps_first", "steps_second",
           "wall_first_s", "wall_second_s", "step_wall_s", "step_cpu_s", "particle_steps_per_s",
           "particle_steps_per_cpu_s", "mean_neighbours", "support_radius_over_dx",
           "pair_interactions_per_s", "pair_interactions_per_cpu_s", "pair_passes_per_step",
           "cost_per_particle_step_ns", "cost_ratio_to_smallest", "cpu_cost_per_particle_step_ns",
           "cpu_cost_ratio_to_smallest", "repeats", "load_average_1min"]


def pair_passes_per_step(run_log):
    """Pair-pass stages in the plan's equation groups (one depth iteration each)."""
    count, in_group = 0, False
    for line in Path(run_log).read_text().splitlines():
        text = line.split(" ", 1)[-1]
        if re.match(r"group '", text):
            in_group = True
        elif re.match(r"(initial|time step|diagnostic|output only|frame|integrates)", text.strip()) \
                and not text.startswith("  "):
            in_group = False
        if in_group and "[pair pass" in text:
            count += 1
    return count


def mean_neighbours(frame, sample_size, seed=1):
    """Mean count of j != i with |x_i - x_j| < max(R_i, R_j) over a random sample of i."""
    import numpy as np
    from scipy.spatial import cKDTree

    points, radius = frame["points"][:, :2], frame["R"]
    tree = cKDTree(points)
    rng = np.random.default_rng(seed)
    sample = rng.choice(points.shape[0], size=min(sample_size, points.shape[0]), replace=False)
    candidates = tree.query_ball_point(points[sample], r=float(radius.max()))
    counts = []
    for i, near in zip(sample, candidates):
        near = np.asarray(near)
        near = near[near != i]
        distance = np.linalg.norm(points[near] - points[i], axis=1)
        counts.append(int(np.count_nonzero(distance < np.maximum(radius[i], radius[near]))))
    return float(np.mean(counts))


def timed(options, spacing, threads, steps, folder):
    settings = {"dx": "%.10g" % spacing, "frames": 1}
    settings.update(options.settings)
    return sr.repeated_runs(options.seiche, options.case_dir / "lake_ellipse.xml", folder, settings,
                            options.repeat, threads,
                            ["--max-steps", str(steps)] + getattr(options, "extra_arguments", []),
                            single_run_above_s=options.single_run_above)


def measure(options, target, threads):
    spacing = math.sqrt(math.pi * SEMI_AXES[0] * SEMI_AXES[1] / target)
    extra = max(options.min_extra_steps, int(round(options.work / target)))
    first, second = options.first_steps, options.first_steps + extra
    base = options.out / ("N_%d_threads_%d" % (target, threads))
    load = sr.load_average()
    runs_first = timed(options, spacing, threads, first, base / "first")
    runs_second = timed(options, spacing, threads, second, base / "second")
    steps_done = [sr.steps_of(base / name) for name in ("first", "second")]
    if steps_done != [first, second]:
        raise sr.SeicheError("%s: ran %s steps, asked for %d and %d" % (base, steps_done, first, second))
    frame = sr.read_frame(sr.last_frame_path(base / "second")[0])
    particles = frame["points"].shape[0]
    step_wall = (sr.median_stepping(runs_second) - sr.median_stepping(runs_first)) / extra
    step_cpu = (sr.median_cpu(runs_second) - sr.median_cpu(runs_first)) / extra
    neighbours = mean_neighbours(frame, options.sample)
    row = dict(target_particles=target, particles=particles, dx="%.4g" % spacing, threads=threads,
               steps_first=first, steps_second=second,
               wall_first_s="%.3f" % sr.median_wall(runs_first),
               wall_second_s="%.3f" % sr.median_wall(runs_second),
               step_wall_s="%.6g" % step_wall, step_cpu_s="%.6g" % step_cpu,
               particle_steps_per_s="%.4g" % (particles / step_wall),
               mean_neighbours="%.2f" % neighbours,
               support_radius_over_dx="%.4f" % (float(frame["R"].mean()) / spacing),
               pair_interactions_per_s="%.4g" % (particles * neighbours / step_wall),
               pair_passes_per_step=pair_passes_per_step(base / "second" / "run.log"),
               cost_per_particle_step_ns="%.2f" % (1e9 * step_wall / particles),
               cost_ratio_to_smallest="",
               cpu_cost_per_particle_step_ns="%.2f" % (1e9 * step_cpu / particles),
               cpu_cost_ratio_to_smallest="", repeats="%d/%d" % (len(runs_first), len(runs_second)), load_average_1min="%.2f" % load)
    print("N=%-8d threads=%d steps %d/%d  step %.4g s wall, %.4g s CPU  %.3g particle-steps/s"
          "  %.1f neighbours  %.3g pairs/s  %.1f ns per particle-step" % (
              particles, threads, first, second, step_wall, step_cpu, particles / step_wall,
              neighbours, particles * neighbours / step_wall, 1e9 * step_wall / particles), flush=True)
    return row


def add_cpu_rates(rows):
    """Rates per CPU-second (steadier than wall time on a loaded machine; with 2 threads they
    count both threads' CPU time, spinning included)."""
    for r in rows:
        step_cpu, particles = float(r["step_cpu_s"]), float(r["particles"])
        r["particle_steps_per_cpu_s"] = "%.4g" % (particles / step_cpu)
        r["pair_interactions_per_cpu_s"] = "%.4g" % (particles * float(r["mean_neighbours"]) / step_cpu)


def add_cost_ratios(rows):
    for threads in set(r["threads"] for r in rows):
        mine = sorted((r for r in rows if r["threads"] == threads), key=lambda r: r["particles"])
        for cost, ratio in (("cost_per_particle_step_ns", "cost_ratio_to_smallest"),
                            ("cpu_cost_per_particle_step_ns", "cpu_cost_ratio_to_smallest")):
            smallest = float(mine[0][cost])
            for r in mine:
                r[ratio] = "%.2f" % (float(r[cost]) / smallest)


def linearity_lines(rows):
    lines = []
    for threads in sorted(set(r["threads"] for r in rows)):
        for cost, what in (("cost_per_particle_step_ns", "wall"), ("cpu_cost_per_particle_step_ns", "CPU")):
            costs = [float(r[cost]) for r in rows if r["threads"] == threads]
            spread = max(costs) / min(costs) - 1.0
            lines.append("%d thread%s: %s time per particle-step from %.1f to %.1f ns across sizes,"
                         " largest over smallest %.2f (target: within 25 %%)." % (
                             threads, "s" if threads > 1 else "", what, min(costs), max(costs),
                             1.0 + spread))
    serial = {r["particles"]: r for r in rows if r["threads"] == 1}
    parallel = {r["particles"]: r for r in rows if r["threads"] == 2}
    speedups = ["%d: %.2fx" % (n, float(serial[n]["step_wall_s"]) / float(parallel[n]["step_wall_s"]))
                for n in sorted(serial) if n in parallel]
    if speedups:
        lines.append("Two threads over one (step time): " + ", ".join(speedups) + ".")
    return lines


def markdown(rows, comments):
    table = [dict(n=r["particles"], dx=r["dx"], threads=r["threads"],
                  steps="%s / %s" % (r["steps_first"], r["steps_second"]),
                  step=sr.significant(float(r["step_wall_s"])),
                  cpu=sr.significant(float(r["step_cpu_s"])),
                  ps=r["particle_steps_per_s"], nb=r["mean_neighbours"],
                  pips=r["pair_interactions_per_s"], passes=r["pair_passes_per_step"],
                  cps=r["particle_steps_per_cpu_s"], cpips=r["pair_interactions_per_cpu_s"],
                  cost=r["cost_per_particle_step_ns"], ratio=r["cost_ratio_to_smallest"],
                  cpucost=r["cpu_cost_per_particle_step_ns"], cpuratio=r["cpu_cost_ratio_to_smallest"],
                  load=r["load_average_1min"]) for r in rows]
    text = ["<!-- written by bench/throughput/run_throughput.py -->", ""]
    text += ["%s  " % line for line in comments] + [""] + linearity_lines(rows) + [""]
    text.append(sr.markdown_table(
        ["n", "dx", "threads", "steps", "step", "cpu", "ps", "cps", "nb", "pips", "cpips", "passes",
         "cost", "ratio", "cpucost", "cpuratio", "load"], table,
        ["particles", "dx (m)", "threads", "steps k1 / k2", "step wall (s)", "step CPU (s)",
         "particle-steps/s", "particle-steps per CPU-s", "neighbours", "pair interactions/s",
         "pair interactions per CPU-s", "pair passes per step",
         "wall ns per particle-step", "wall cost / smallest", "CPU ns per particle-step",
         "CPU cost / smallest", "load"]))
    return "\n".join(text)


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axis = plt.subplots(figsize=(6, 4.2))
    for threads, marker in ((1, "o"), (2, "s")):
        mine = sorted((r for r in rows if r["threads"] == threads), key=lambda r: r["particles"])
        for key, style, what in (("cost_per_particle_step_ns", "-", "wall"),
                                 ("cpu_cost_per_particle_step_ns", "--", "CPU")):
            # A negative wall difference (the load changed between the two runs) is not a cost.
            points = [(r["particles"], float(r[key])) for r in mine if float(r[key]) > 0]
            if points:
                axis.semilogx([p[0] for p in points], [p[1] for p in points], marker=marker,
                              linestyle=style, label="%d thread%s, %s time" % (
                                  threads, "s" if threads > 1 else "", what))
    axis.set_ylim(bottom=0)
    axis.set_xlabel("particles")
    axis.set_ylabel("time per particle-step (ns)")
    axis.set_title("lake_ellipse step: cost per particle-step")
    axis.grid(True, which="both", alpha=0.3)
    axis.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def publish(options, rows, comments):
    add_cpu_rates(rows)
    add_cost_ratios(rows)
    sr.write_csv(options.out / "throughput.csv", COLUMNS, rows, comments)
    (options.out / "throughput.md").write_text(markdown(rows, comments))
    plot(rows, options.out / "throughput_cost_per_particle_step.png")


def parse_options():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seiche", type=Path, default=None)
    parser.add_argument("--out", type=Path, default=sr.REPOSITORY / "out" / "bench" / "throughput")
    parser.add_argument("--particles", default="4500,45000,450000,2000000")
    parser.add_argument("--threads", default="1,2")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--work", type=float, default=4e6, help="particle-steps between k1 and k2")
    parser.add_argument("--first-steps", type=int, default=2)
    parser.add_argument("--single-run-above", type=float, default=None, metavar="SECONDS",
                        help="do not repeat a step count whose first run took longer (wall)")
    parser.add_argument("--merge", default="", metavar="CSV,CSV",
                        help="run nothing: merge the rows of earlier throughput.csv files into OUT")
    parser.add_argument("--min-extra-steps", type=int, default=4)
    parser.add_argument("--sample", type=int, default=20000, help="particles sampled for neighbours")
    parser.add_argument("--case-dir", type=Path, default=sr.REPOSITORY / "xml_cases")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="a case parameter for every run (repeatable), e.g. wx=0 for the lake"
                             " at rest: the same work per step at every size")
    parser.add_argument("--tiny", action="store_true",
                        help="smoke mode: 300 and 1200 particles, 1 thread, one run, 2e4 particle-steps")
    options = parser.parse_args()
    if options.tiny:
        options.particles, options.threads, options.repeat, options.work = "300,1200", "1", 1, 2e4
    options.seiche = (options.seiche or sr.default_seiche()).resolve()
    options.settings = dict(item.split("=", 1) for item in options.set)
    options.particles = [int(float(s)) for s in options.particles.split(",") if s]
    options.threads = [int(s) for s in options.threads.split(",") if s]
    options.out = options.out.resolve()
    return options


def main():
    options = parse_options()
    comments = ["%s; %s" % (sr.seiche_version(options.seiche), sr.machine_description()),
                "up to %d runs per step count (medians of whole-process times), step cost ="
                " difference of two step counts" % options.repeat,
                "command: %s" % " ".join(["bench/throughput/run_throughput.py"] + sys.argv[1:])]
    if options.merge:
        rows = []
        for path in options.merge.split(","):
            with open(path, newline="") as table:
                rows += list(csv.DictReader(line for line in table if not line.startswith("#")))
        for r in rows:
            r["threads"], r["particles"] = int(r["threads"]), int(r["particles"])
        rows.sort(key=lambda r: (r["threads"], r["particles"]))
        comments[-1] = "merged from %s" % options.merge
        publish(options, rows, comments)
    else:
        rows = []
        for threads in options.threads:
            for target in options.particles:
                rows.append(measure(options, target, threads))
                publish(options, rows, comments)  # a killed sweep keeps what it measured
    for line in linearity_lines(rows):
        print(line)
    print("run_throughput: wrote %s" % options.out)


if __name__ == "__main__":
    try:
        main()
    except sr.SeicheError as error:
        sys.exit("run_throughput: error: %s" % error)
