#!/usr/bin/python3
"""\brief Two Seiche builds measured side by side in one run (docs/benchmarks.md, "Side by side
with 89befe8"): the flagship, two flagship runs started together, and the cost per
particle-step across sizes.

Each contender is a seiche binary with the case folder of its own commit (the shipped model
changes between commits, so each binary runs its own lake_ellipse.xml). Every measurement
alternates the contenders (A, B, A, B, ...), so a change in the machine's load touches both.

1. Flagship: `seiche run xml_cases/lake_ellipse.xml` as ./run.sh runs it (default threads, every
   frame, checkpoints), whole-process wall and CPU time, median of --flagship-rounds.
2. Two together: two flagship runs of one contender started at once, each with the default
   threads; the time until both have finished over the time of one run alone (the round's
   flagship run). OMP_WAIT_POLICY is left as the environment has it: Seiche picks passive when
   it is not set.
3. Cost per particle-step: run_throughput.py's measurement (lake at rest, dx = sqrt(pi a c / N),
   step cost from two step counts, start-up excluded) at each size and thread count.

Writes OUT/side_by_side.md and OUT/side_by_side.csv (default out/bench/side_by_side).

Usage: side_by_side.py --a NAME=SEICHE:CASE_DIR[:ARGUMENTS] --b NAME=SEICHE:CASE_DIR[:ARGUMENTS]
                       [--flagship-rounds 3]
                       [--particles 4400,1e5,1e6] [--threads 1,2] [--repeat 1] [--work 8e6]
                       [--skip flagship,together,throughput] [--flagship-max-steps N]
"""

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "accuracy"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import run_throughput as rt  # noqa: E402
import seiche_run as sr  # noqa: E402


class Contender:
    """NAME=SEICHE:CASE_DIR[:ARGUMENTS]: ARGUMENTS (space-separated) go to every run of it,
    e.g. `--backend native` (a build without the option is given none)."""

    def __init__(self, text):
        name, rest = text.split("=", 1)
        parts = rest.split(":", 2)
        seiche, case_dir = parts[0], parts[1]
        self.arguments = parts[2].split() if len(parts) > 2 else []
        self.name, self.seiche, self.case_dir = name, Path(seiche).resolve(), Path(case_dir).resolve()


def flagship_command(contender, folder, max_steps):
    command = [str(contender.seiche), "run", str(contender.case_dir / "lake_ellipse.xml"),
               "-o", str(folder), "--quiet"] + contender.arguments
    if max_steps:
        command += ["--max-steps", str(max_steps)]
    return command


def start(command):
    return subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def finish(process, began):
    """(wall s, CPU s) of a started process; raises SeicheError on a non-zero exit."""
    stderr = process.stderr.read()
    _, status, usage = os.wait4(process.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise sr.SeicheError("%s failed:\n%s" % (" ".join(process.args), stderr))
    return time.perf_counter() - began, usage.ru_utime + usage.ru_stime


def flagship_alone(contender, folder, max_steps):
    began = time.perf_counter()
    return finish(start(flagship_command(contender, folder, max_steps)), began)


def flagship_together(contender, folder, max_steps):
    """Wall time until both of two runs started at once have finished."""
    began = time.perf_counter()
    processes = [start(flagship_command(contender, folder / name, max_steps)) for name in ("first", "second")]
    for process in processes:
        finish(process, began)
    return time.perf_counter() - began


def measure_flagships(options, contenders):
    alone = {c.name: [] for c in contenders}
    together = {c.name: [] for c in contenders}
    for round_index in range(options.flagship_rounds):
        for c in contenders:
            folder = options.out / c.name / "flagship"
            if "flagship" not in options.skip:
                wall, cpu = flagship_alone(c, folder, options.flagship_max_steps)
                alone[c.name].append((wall, cpu))
                print("%s round %d: flagship %.1f s wall, %.1f s CPU" % (c.name, round_index + 1, wall, cpu), flush=True)
            if "together" not in options.skip:
                both = flagship_together(c, options.out / c.name / "together", options.flagship_max_steps)
                together[c.name].append(both)
                print("%s round %d: two together %.1f s wall" % (c.name, round_index + 1, both), flush=True)
    return alone, together


def flagship_lines(options, contenders, alone, together):
    lines = ["| build | flagship wall (s), median | flagship CPU (s) | runs | two together (s), median |"
             " two together / one alone |", "|---|---|---|---|---|---|"]
    for c in contenders:
        walls = [w for w, _ in alone[c.name]]
        cpus = [u for _, u in alone[c.name]]
        wall = statistics.median(walls) if walls else float("nan")
        both = statistics.median(together[c.name]) if together[c.name] else float("nan")
        lines.append("| %s | %.1f | %.1f | %s | %.1f | %.2f |" % (
            c.name, wall, statistics.median(cpus) if cpus else float("nan"),
            ", ".join("%.1f" % w for w in walls), both, both / wall))
    a, b = contenders
    if alone[a.name] and alone[b.name]:
        ratio = statistics.median(w for w, _ in alone[a.name]) / statistics.median(w for w, _ in alone[b.name])
        lines.append("")
        lines.append("Flagship wall, %s over %s: %.2fx." % (a.name, b.name, ratio))
    return lines


def measure_throughput(options, contenders):
    rows = []
    for threads in options.threads:
        for target in options.particles:
            for c in contenders:
                options.seiche, options.case_dir = c.seiche, c.case_dir
                options.extra_arguments = c.arguments
                saved = options.out
                options.out = saved / c.name / "throughput"
                row = rt.measure(options, target, threads)
                options.out = saved
                row["build"] = c.name
                rows.append(row)
    return rows


def throughput_lines(contenders, rows):
    a, b = contenders
    lines = ["| particles | threads | %s ns per particle-step | %s ns per particle-step | %s / %s |"
             " neighbours (%s, %s) |" % (a.name, b.name, a.name, b.name, a.name, b.name),
             "|---|---|---|---|---|---|"]
    keyed = {(r["build"], r["target_particles"], r["threads"]): r for r in rows}
    for (build, target, threads), r in sorted(keyed.items(), key=lambda k: (k[0][2], k[0][1])):
        if build != a.name or (b.name, target, threads) not in keyed:
            continue
        other = keyed[(b.name, target, threads)]
        cost_a, cost_b = float(r["cost_per_particle_step_ns"]), float(other["cost_per_particle_step_ns"])
        lines.append("| %d | %d | %.0f | %.0f | %.2f | %s, %s |" % (
            r["particles"], threads, cost_a, cost_b, cost_a / cost_b, r["mean_neighbours"],
            other["mean_neighbours"]))
    return lines


def parse_options():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--a", required=True, help="NAME=SEICHE:CASE_DIR")
    parser.add_argument("--b", required=True, help="NAME=SEICHE:CASE_DIR")
    parser.add_argument("--out", type=Path, default=sr.REPOSITORY / "out" / "bench" / "side_by_side")
    parser.add_argument("--flagship-rounds", type=int, default=3)
    parser.add_argument("--flagship-max-steps", type=int, default=0, help="0: the whole 25 h")
    parser.add_argument("--particles", default="4400,1e5,1e6")
    parser.add_argument("--threads", default="1,2")
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--work", type=float, default=8e6)
    parser.add_argument("--skip", default="", help="comma-separated: flagship, together, throughput")
    options = parser.parse_args()
    options.particles = [int(float(s)) for s in options.particles.split(",") if s]
    options.threads = [int(s) for s in options.threads.split(",") if s]
    options.skip = set(s for s in options.skip.split(",") if s)
    options.out = options.out.resolve()
    # What run_throughput.measure reads besides seiche, case_dir and out.
    options.first_steps, options.min_extra_steps, options.sample = 2, 4, 20000
    options.single_run_above = None
    options.settings = {"wx": "0", "wy": "0"}
    return options


def main():
    options = parse_options()
    contenders = [Contender(options.a), Contender(options.b)]
    text = ["<!-- written by bench/throughput/side_by_side.py -->", "",
            "%s (%s), %s (%s); %s; load %.2f at the start  " % (
                contenders[0].name, sr.seiche_version(contenders[0].seiche), contenders[1].name,
                sr.seiche_version(contenders[1].seiche), sr.machine_description(), sr.load_average()),
            "command: %s" % " ".join(["bench/throughput/side_by_side.py"] + sys.argv[1:]), ""]
    options.out.mkdir(parents=True, exist_ok=True)
    if not {"flagship", "together"} <= options.skip:
        alone, together = measure_flagships(options, contenders)
        text += flagship_lines(options, contenders, alone, together) + [""]
        (options.out / "side_by_side.md").write_text("\n".join(text) + "\n")
    if "throughput" not in options.skip:
        rows = measure_throughput(options, contenders)
        sr.write_csv(options.out / "side_by_side.csv", rt.COLUMNS + ["build"], rows, text[2:4])
        text += throughput_lines(contenders, rows) + [""]
    (options.out / "side_by_side.md").write_text("\n".join(text) + "\n")
    print("\n".join(text))


if __name__ == "__main__":
    try:
        main()
    except sr.SeicheError as error:
        sys.exit("side_by_side: error: %s" % error)
