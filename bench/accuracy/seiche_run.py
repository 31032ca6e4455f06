"""\brief Running Seiche from the benchmark drivers: one timed process, repeats and medians, and
reading what a run leaves behind (diagnostics.csv, the last .vtp frame of the .pvd collection).

A run is timed as the whole process (start-up, compile, output and checkpoint included): wall
time from just before the fork to the end of the child, and its CPU time (user + system, from
wait4's resource usage). On a shared machine the wall time includes waiting for a core, so both
are recorded; the drivers report medians of repeated runs.
"""

import csv
import math
import os
import platform
import statistics
import subprocess
import time
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[2]


@dataclass
class TimedRun:
    """One finished `seiche run`: its folder, timings and exit code."""

    output_dir: Path
    wall_time_s: float
    cpu_time_s: float
    exit_code: int
    stderr: str
    stepping_time_s: float = None  # run.log: from the "frame 0" line to the last line


def stepping_time(output_dir):
    """Wall seconds from the initial frame's log line to the run's last log line (run.log's
    millisecond timestamps): the time steps plus the final frame and checkpoint, without the
    start-up (reading, compiling, filling, calibrating). None if run.log has no such lines."""
    from datetime import datetime

    def stamp(line):
        return datetime.strptime(line.split(" ", 1)[0], "%Y-%m-%dT%H:%M:%S.%fZ").timestamp()

    log = Path(output_dir) / "run.log"
    if not log.exists():
        return None
    lines = [line for line in log.read_text().splitlines() if line[:4].isdigit()]
    first = next((line for line in lines if " frame 0 at t = " in line), None)
    if first is None or not lines:
        return None
    return stamp(lines[-1]) - stamp(first)


class SeicheError(RuntimeError):
    """A run that did not exit with 0, with what it printed."""


def default_seiche():
    """build/seiche if it exists (what ./run.sh builds), else the first build-*/seiche found."""
    candidate = REPOSITORY / "build" / "seiche"
    if candidate.exists():
        return candidate
    for other in sorted(REPOSITORY.glob("build*/seiche")):
        return other
    return candidate


def run_seiche(seiche, case, output_dir, settings, threads=1, extra_arguments=()):
    """Runs `seiche run CASE -o DIR --quiet --threads N --set K=V ...` and times it.

    `settings` maps parameter names to values (strings are passed as expressions, e.g. "L/800").
    Raises SeicheError when the exit code is not 0.
    """
    command = [str(seiche), "run", str(case), "-o", str(output_dir), "--quiet",
               "--threads", str(threads)]
    for name, value in settings.items():
        command += ["--set", "%s=%s" % (name, value)]
    command += list(extra_arguments)
    start = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    stderr = process.stderr.read()
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.perf_counter() - start
    process.returncode = os.waitstatus_to_exitcode(status)
    run = TimedRun(Path(output_dir), wall, usage.ru_utime + usage.ru_stime, process.returncode, stderr)
    if run.exit_code != 0:
        raise SeicheError("seiche exited with %d: %s\n%s" % (run.exit_code, " ".join(command), stderr))
    run.stepping_time_s = stepping_time(output_dir)
    return run


def repeated_runs(seiche, case, output_dir, settings, repeat, threads=1, extra_arguments=(),
                  single_run_above_s=None):
    """Up to `repeat` runs into the same folder (each overwrites the last); returns the TimedRuns.
    With `single_run_above_s`, a first run longer than that (wall) is not repeated (long runs on
    a shared machine: the tables say how many runs each median is of)."""
    runs = [run_seiche(seiche, case, output_dir, settings, threads, extra_arguments)]
    while len(runs) < repeat and (single_run_above_s is None or runs[0].wall_time_s <= single_run_above_s):
        runs.append(run_seiche(seiche, case, output_dir, settings, threads, extra_arguments))
    return runs


def median_wall(runs):
    return statistics.median(run.wall_time_s for run in runs)


def median_stepping(runs):
    """Median of the runs' stepping_time_s (start-up excluded; see stepping_time)."""
    return statistics.median(run.stepping_time_s for run in runs)


def median_cpu(runs):
    return statistics.median(run.cpu_time_s for run in runs)


def read_diagnostics(output_dir):
    """diagnostics.csv as a list of rows, each a dict of floats by column name."""
    with open(Path(output_dir) / "diagnostics.csv", newline="") as table:
        return [{name: float(value) for name, value in row.items()} for row in csv.DictReader(table)]


def last_frame_path(output_dir):
    """The last DataSet of the only <case>.pvd in the folder (the water), and its time."""
    collections = [p for p in Path(output_dir).glob("*.pvd")]
    # Other particle sets write <case>_<set>.pvd; the water's collection has the shortest name.
    collection = min(collections, key=lambda p: len(p.name))
    datasets = ElementTree.parse(collection).getroot().find("Collection").findall("DataSet")
    last = datasets[-1]
    return collection.parent / last.get("file"), float(last.get("timestep"))


def read_frame(vtp_path):
    """Points (N x 3) and every point-data array of a .vtp frame, as numpy arrays."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(vtp_path))
    reader.Update()
    polydata = reader.GetOutput()
    if polydata.GetNumberOfPoints() == 0:
        raise SeicheError("%s: no particles (unreadable frame?)" % vtp_path)
    fields = {"points": vtk_to_numpy(polydata.GetPoints().GetData()).copy()}
    point_data = polydata.GetPointData()
    for index in range(point_data.GetNumberOfArrays()):
        fields[point_data.GetArrayName(index)] = vtk_to_numpy(point_data.GetArray(index)).copy()
    return fields


def steps_of(output_dir):
    """The step count of the run: the last row of diagnostics.csv."""
    return int(read_diagnostics(output_dir)[-1]["step"])


def load_average():
    return os.getloadavg()[0]


def machine_description():
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as info:
            for line in info:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    openmp = ", ".join("%s=%s" % (k, os.environ[k]) for k in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT")
                       if k in os.environ) or "OpenMP wait policy: libgomp's default"
    return "%s, %d cores, %s, Python %s, %s" % (cpu, os.cpu_count(), platform.platform(terse=True),
                                              platform.python_version(), openmp)


def seiche_version(seiche):
    result = subprocess.run([str(seiche), "--version"], capture_output=True, text=True)
    return result.stdout.strip() or "unknown"


def write_csv(path, columns, rows, comments=()):
    """A CSV table with '# ' comment lines first (what was measured, where, when)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as table:
        for line in comments:
            table.write("# %s\n" % line)
        writer = csv.DictWriter(table, fieldnames=columns, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)


def markdown_table(columns, rows, headers=None):
    """A GitHub markdown table of `rows` (dicts) in the order of `columns`."""
    headers = headers or columns
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    for row in rows:
        lines.append("| " + " | ".join(str(row[c]) for c in columns) + " |")
    return "\n".join(lines) + "\n"


def significant(value, digits=3):
    """A number with `digits` significant digits, for tables ('nan' kept)."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "nan"
    return "%.*g" % (digits, value)
