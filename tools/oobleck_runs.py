"""Running oobleck from the Python tools: one run per point (a list of
(key, value) --set overrides), in a local process pool, resumable. The key
"variant" chooses one of the scenario's variants (oobleck run --variant), so
a tool sweeps variants as it sweeps any key.

A run whose summary.json says it completed is skipped; one that stopped early
(a signal, a crash after a checkpoint) continues from its checkpoint. Each
run writes DIR/<run_name(point)>/ with its run.log. Used by tools/sweep and
tools/speed_accuracy.
"""
import concurrent.futures
import csv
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


def split_values(text):
    """'1,2,[3, 4]' -> ['1', '2', '[3, 4]']: commas inside brackets or braces stay."""
    values, depth, current = [], 0, ""
    for ch in text:
        if ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        if ch == "," and depth == 0:
            values.append(current.strip())
            current = ""
        else:
            current += ch
    if current.strip():
        values.append(current.strip())
    return values


def parse_axes(items, tool="oobleck_runs"):
    """['KEY=V1,V2', ...] -> [(KEY, [V1, V2]), ...]."""
    axes = []
    for item in items:
        if "=" not in item:
            sys.exit(f"{tool}: --set '{item}' must be KEY=V1,V2,...")
        key, text = item.split("=", 1)
        values = split_values(text)
        if not values:
            sys.exit(f"{tool}: --set {key} has no values")
        axes.append((key.strip(), values))
    return axes


def read_summary_file(path):
    """A summary.json as a dict, or None when the file does not exist."""
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def read_summary(directory):
    return read_summary_file(os.path.join(directory, "summary.json"))


def summary_row(point, summary):
    """One table row of a run: the point's values, then the steady-state mean
    and error of each entry of its summary's "rheology" block (NAME,
    NAME_err), its dimensionless groups, steps, strain and wall time; None
    while the run has no summary."""
    if summary is None:
        return None
    row = {key: value for key, value in point}
    row["run"] = run_name(point)
    row["complete"] = summary.get("complete", False)
    for name, value in summary.get("rheology", {}).items():
        row[name] = value.get("mean")
        row[name + "_err"] = value.get("err")
    for name, value in summary.get("dimensionless", {}).items():
        row.setdefault(name, value)
    for name in ("steps", "strain", "wall_time_s"):
        row[name] = summary.get(name)
    return row


def write_table(rows, path):
    """Writes rows (dicts) as CSV, the columns in the order they first appear."""
    columns = []
    for row in rows:
        columns += [c for c in row if c not in columns]
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)


def overrides(point, fixed=()):
    """The command-line options of a point: --set KEY=VALUE, or --variant NAME for the key "variant"."""
    items = list(fixed) + [f"{k}={v}" for k, v in point]
    return sum((["--variant", item.partition("=")[2]] if item.partition("=")[0].strip() == "variant" else ["--set", item]
                for item in items), [])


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
            refuse(f"{tool}: point {run_name(point)} is refused:\n{checked.stderr.strip()}")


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


def run_all(oobleck, scenario, points, out, jobs=None, threads=1, fixed=(), tool="oobleck_runs", on_done=None):
    """Runs every point, `jobs` at a time (default: cores / threads), and prints
    each outcome; on_done(point, directory), if given, follows each run that
    completed."""
    jobs = jobs or max(1, (os.cpu_count() or 1) // threads)
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(run_one, oobleck, scenario, point, out, threads, fixed): point for point in points}
        for future in concurrent.futures.as_completed(futures):
            directory, status = future.result()
            print(f"{tool}: {os.path.basename(directory)}: {status}", flush=True)
            if on_done and status in ("ok", "skipped (complete)"):
                on_done(futures[future], directory)


def refuse(message):
    """Bad input: the message on stderr and exit status 2, as oobleck's own."""
    print(message, file=sys.stderr)
    sys.exit(2)
