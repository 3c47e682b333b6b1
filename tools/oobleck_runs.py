"""Running oobleck from the Python tools: one run per point (a list of
(key, value) --set overrides), in a local process pool, resumable.

A run whose summary.json says it completed is skipped; one that stopped early
(a signal, a crash after a checkpoint) continues from its checkpoint. Each
run writes DIR/<run_name(point)>/ with its run.log. Used by tools/sweep and
tools/speed_accuracy.
"""
import concurrent.futures
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OOBLECK = os.path.join(ROOT, "build", "oobleck")


def run_name(point):
    """[('modules.critical_load.force', '1e-10N')] -> 'force=1e-10N'."""
    def clean(s):
        return re.sub(r"[^A-Za-z0-9.+-]+", "", s)
    return "_".join(f"{clean(key.split('.')[-1])}={clean(value)}" for key, value in point) or "base"


def read_summary(directory):
    path = os.path.join(directory, "summary.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def overrides(point, fixed=()):
    return sum((["--set", item] for item in fixed), []) + sum((["--set", f"{k}={v}"] for k, v in point), [])


def command(oobleck, scenario, point, directory, threads, fixed=()):
    cmd = [oobleck, "run", scenario, "--out", directory, "--threads", str(threads)] + overrides(point, fixed)
    if os.path.isdir(directory):
        checkpoints = sorted(f for f in os.listdir(directory) if f.endswith(".checkpoint"))
        if checkpoints:
            cmd += ["--restart", os.path.join(directory, checkpoints[0])]
    return cmd


def check_all(oobleck, scenario, points, fixed=(), tool="oobleck_runs"):
    """`oobleck check` every point before any run: a refused one stops the tool."""
    for point in points:
        checked = subprocess.run([oobleck, "check", scenario] + overrides(point, fixed), capture_output=True, text=True)
        if checked.returncode != 0:
            sys.exit(f"{tool}: point {run_name(point)} is refused:\n{checked.stderr.strip()}")


def run_one(oobleck, scenario, point, out, threads, fixed=()):
    directory = os.path.join(out, run_name(point))
    summary = read_summary(directory)
    if summary is not None and summary.get("complete"):
        return directory, "skipped (complete)"
    os.makedirs(directory, exist_ok=True)
    cmd = command(oobleck, scenario, point, directory, threads, fixed)
    with open(os.path.join(directory, "run.log"), "w") as log:
        status = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT).returncode
    return directory, "ok" if status == 0 else f"failed with status {status} (see {directory}/run.log)"


def run_all(oobleck, scenario, points, out, jobs=None, threads=1, fixed=(), tool="oobleck_runs"):
    """Runs every point, `jobs` at a time (default: cores / threads), and prints each outcome."""
    jobs = jobs or max(1, (os.cpu_count() or 1) // threads)
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(run_one, oobleck, scenario, point, out, threads, fixed) for point in points]
        for future in concurrent.futures.as_completed(futures):
            directory, status = future.result()
            print(f"{tool}: {os.path.basename(directory)}: {status}", flush=True)
