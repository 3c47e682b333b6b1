"""Campaigns: a figure's grid of runs as a file, its results committed as
they complete (tools/sweep --campaign).

A campaign file (scenarios/paper/campaigns/*.yaml) holds:

    description: what the figure shows            (optional)
    scenario: ../base.yaml                        relative to the campaign file
    variant: lattice                              (optional) the scenario's variant
    set:                                          swept keys: every combination is one run
      modules.shape_clumps.packing.volume_fraction: [0.50, 0.53, 0.56, 0.58]
      domain.shear_rate: [3/s, 30/s]
    fixed: {modules.friction_luding.mu: 0.5}      (optional) keys every run gets
    threads: 2                                    (optional) OpenMP threads per run
    results: ../../../docs/reproduction/mu_of_Iv  (optional) relative to the campaign file;
                                                  default docs/reproduction/<campaign>

Each completed run's summary.json is copied to RESULTS/<run>.summary.json
and the campaign's table RESULTS/<campaign>.csv rewritten from all of them,
so that the committed results are the campaign's state: a run whose
committed summary says it completed is not run again, on any machine.
"""
import itertools
import os
import shutil
import signal
import subprocess
import time

import yaml

from oobleck_runs import (ROOT, check_all, command, read_summary, read_summary_file, refuse, run_name, summary_row,
                          write_table)

KEYS = {"description", "scenario", "variant", "set", "fixed", "threads", "results"}


def as_value(value):
    """A YAML value as the text of a --set: scalars as written, lists and blocks in flow style."""
    if isinstance(value, (list, dict)):
        return yaml.safe_dump(value, default_flow_style=True).strip()
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


class Campaign:
    def __init__(self, path):
        self.path = os.path.abspath(path)
        self.name = os.path.splitext(os.path.basename(path))[0]
        where = f"campaign {path}"
        try:
            with open(path) as f:
                data = yaml.safe_load(f)
        except OSError as e:
            refuse(f"{where}: cannot read it ({e.strerror})")
        except yaml.YAMLError as e:
            refuse(f"{where}: malformed YAML: {e}")
        if not isinstance(data, dict):
            refuse(f"{where}: must be a block of keys ({', '.join(sorted(KEYS))})")
        for key in data:
            if key not in KEYS:
                refuse(f"{where}: unknown key '{key}'; a campaign has {', '.join(sorted(KEYS))}")
        base = os.path.dirname(self.path)
        if not isinstance(data.get("scenario"), str):
            refuse(f"{where}: scenario: must name the scenario file, relative to the campaign")
        self.scenario = os.path.normpath(os.path.join(base, data["scenario"]))
        if not os.path.isfile(self.scenario):
            refuse(f"{where}: scenario: '{data['scenario']}' is no file ({self.scenario})")
        swept = data.get("set")
        if not isinstance(swept, dict) or not swept:
            refuse(f"{where}: set: must map each swept key to its list of values")
        self.axes = []
        for key, values in swept.items():
            values = values if isinstance(values, list) else [values]
            if not values:
                refuse(f"{where}: set: {key} has no values")
            self.axes.append((str(key), [as_value(v) for v in values]))
        fixed = data.get("fixed") or {}
        if not isinstance(fixed, dict):
            refuse(f"{where}: fixed: must map each key to its value")
        self.fixed = [f"{k}={as_value(v)}" for k, v in fixed.items()]
        if data.get("variant") is not None:
            if not isinstance(data["variant"], str):
                refuse(f"{where}: variant: must name one of the scenario's variants")
            self.fixed.append(f"variant={data['variant']}")
        self.threads = data.get("threads", 1)
        if not isinstance(self.threads, int) or self.threads < 1:
            refuse(f"{where}: threads: must be a positive whole number, not {self.threads!r}")
        results = data.get("results")
        self.results = (os.path.normpath(os.path.join(base, results)) if isinstance(results, str)
                        else os.path.join(ROOT, "docs", "reproduction", self.name))
        self.description = data.get("description", "")

    def grid(self):
        """Every combination of the swept values, as points of (key, value)."""
        keys = [k for k, _ in self.axes]
        return [list(zip(keys, values)) for values in itertools.product(*[v for _, v in self.axes])]

    def committed(self, point):
        """The committed summary of a point's run, or None."""
        return read_summary_file(os.path.join(self.results, run_name(point) + ".summary.json"))

    def done(self, point):
        summary = self.committed(point)
        return summary is not None and summary.get("complete", False)

    def record(self, point, directory, grid, commit):
        """Copies a completed run's summary into the results, rewrites the table, and commits both if asked."""
        os.makedirs(self.results, exist_ok=True)
        target = os.path.join(self.results, run_name(point) + ".summary.json")
        shutil.copyfile(os.path.join(directory, "summary.json"), target + ".part")
        os.replace(target + ".part", target)
        table = self.write_table(grid)
        if commit:
            finished = sum(self.done(p) for p in grid)
            paths = [os.path.relpath(target, self.results), os.path.relpath(table, self.results)]
            subprocess.run(["git", "add", "--"] + paths, cwd=self.results, check=True)
            subprocess.run(["git", "commit", "-q", "-m",
                            f"campaign {self.name}: {run_name(point)} ({finished} of {len(grid)} runs)", "--"] + paths,
                           cwd=self.results, check=True)

    def write_table(self, grid):
        rows = [row for row in (summary_row(p, self.committed(p)) for p in grid) if row]
        path = os.path.join(self.results, f"{self.name}.csv")
        if rows:
            write_table(rows, path)
        return path


def probe(oobleck, scenario, point, fixed, threads, seconds, directory):
    """Runs one point for `seconds` of wall time, then stops it (SIGINT: it
    writes its output so far). Returns (set-up seconds, seconds per fluid step,
    the fluid steps it took, the run's fluid steps), or None when it took no step."""
    shutil.rmtree(directory, ignore_errors=True)
    os.makedirs(directory)
    cmd = command(oobleck, scenario, point, directory, threads, fixed)
    start = time.monotonic()
    with open(os.path.join(directory, "run.log"), "w") as log:
        process = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        try:
            process.wait(timeout=seconds)
        except subprocess.TimeoutExpired:
            process.send_signal(signal.SIGINT)
            process.wait()
    elapsed = time.monotonic() - start
    summary = read_summary(directory)
    with open(os.path.join(directory, "run.log")) as f:
        head = f.read()
    total = None
    for line in head.splitlines():
        if line.startswith("scenario '") and " fluid steps" in line:
            total = int(line.rsplit(": ", 1)[1].split()[0])
            break
    if summary is None or total is None or not summary.get("steps"):
        return None
    per_step = summary["wall_time_s"] / summary["steps"]
    return max(0.0, elapsed - summary["wall_time_s"]), per_step, summary["steps"], total


def dry_run(campaign, grid, oobleck, jobs, seconds, scratch):
    """Lists the campaign's runs, checks the first pending one (oobleck
    check), and estimates the pending ones' time from a probe of it (and from
    the committed runs, when there are some); no probe at seconds <= 0."""
    pending = [p for p in grid if not campaign.done(p)]
    check_all(oobleck, campaign.scenario, pending[:1], campaign.fixed, tool=f"campaign {campaign.name}")
    print(f"campaign {campaign.name}: {len(grid)} runs of {os.path.relpath(campaign.scenario, ROOT)}, "
          f"{len(grid) - len(pending)} committed in {os.path.relpath(campaign.results, ROOT)}")
    for point in grid:
        print(f"  {'committed' if campaign.done(point) else 'pending  '}  {run_name(point)}")
    if not pending or seconds <= 0:
        return
    measured = probe(oobleck, campaign.scenario, pending[0], campaign.fixed, campaign.threads, seconds,
                     os.path.join(scratch, "probe"))
    shutil.rmtree(os.path.join(scratch, "probe"), ignore_errors=True)
    if measured is None:
        refuse(f"campaign {campaign.name}: the probe took no fluid step in {seconds:g} s (its set-up is longer); "
               "give --probe-seconds more")
    setup, per_step, probed, total = measured
    per_run = setup + per_step * total
    finished = [campaign.committed(p) for p in grid if campaign.done(p)]
    lines = [f"probe of {run_name(pending[0])}: set-up {setup:.0f} s, {per_step * 1e3:.1f} ms per fluid step over "
             f"its first {probed} steps, {total} fluid steps a run: {per_run / 3600:.2f} h a run (from the start-up, "
             "whose contacts and sub-steps are not yet those of the steady state)"]
    if finished:
        per_step_done = sum(s["wall_time_s"] / s["steps"] for s in finished) / len(finished)
        per_run = setup + per_step_done * total
        lines.append(f"the {len(finished)} committed runs took {per_step_done * 1e3:.1f} ms per fluid step: "
                     f"{per_run / 3600:.2f} h a run")
    hours = per_run * len(pending) / 3600
    for line in lines:
        print(f"  {line}")
    print(f"  estimate: {len(pending)} pending runs x {per_run / 3600:.2f} h = {hours * campaign.threads:.1f} core-hours, "
          f"{hours / max(1, jobs):.1f} h of wall time at {jobs} run(s) of {campaign.threads} thread(s) at a time")
