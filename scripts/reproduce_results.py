#!/usr/bin/env python3
"""Recompute the project's committed results and compare them with what is committed.

  scripts/reproduce_results.sh --list                  every result, its cost and its command
  scripts/reproduce_results.sh --check NAME...         recompute in a scratch folder, compare
  scripts/reproduce_results.sh --update NAME...        check, and when it holds, replace the
                                                       committed files with the recomputed ones
  --all instead of names: every result (about an hour on 2 cores); --keep keeps the scratch folder.
  BUILD_DIR: the build whose programs the commands run (default build/).

The results are listed in scripts/results.yaml. A result holds when every compared quantity is
within its tolerance; round-off may move the bits.

Tolerances (by the quantity's name in the JSON or CSV):
  angles (a name with "deg")                          0.01 deg
  angular rates (a name with "deg_s")                 0.1 deg/s (0.01 in the sections' 10 deg/s)
  Floquet multipliers (largest_modulus, eigenvalues,
    leading_re, leading_im)                           1e-3
  fixed points (fixed_point_state.json's section
    coordinates, in the map's scaled norm: 1 on
    angles and internal states, 0.1 s on rates)       1e-6
  residuals and settling costs (names with
    "residual" or "cost")                             1e-6 absolute
  a fitted parameter's value                          0.1 of its standard error
  periods, counts, outcomes, verdicts                 exact (a period of a point listed in the
                                                      folder's parent changes_round_off.csv may
                                                      change: it is round-off sensitive)
  period spreads (names with "spread")                0.01 (the sections' units: 1 deg, 10 deg/s)
  a point without a period, a continuation step that
    did not converge (chaotic)                        only its verdict (period, converged)
  every other number                                  1e-3 relative (1e-9 absolute near zero)
  wall times, solver statistics, evaluation counts,
    fingerprints, paths and free text                 not compared
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REGISTRY = os.path.join(ROOT, "scripts", "results.yaml")

IGNORED = ("wall", "seconds", "command", "fingerprint", "journal", "reused", "cvode", "note", "describe",
           "description", "timestamp", "source", "path", "file", "message", "evaluations", "simulations",
           "iterations", "map_evaluations", "history", "steps_per", "rhs", "jac", "swarm", "candidates",
           "subject_file", "reference", "inputs", "t_end_s", "ended_early")
MULTIPLIERS = ("largest_modulus", "eigenvalues", "leading_re", "leading_im")
EXACT_INTEGER = ("period", "strides", "contact_phases", "outcome", "converged", "stable", "identified",
                 "met", "bounded", "at_bound", "index", "i1", "i2")


def load_registry():
    with open(REGISTRY) as f:
        return {r["name"]: r for r in yaml.safe_load(f)["results"]}


def ignored(path):
    return any(any(word in str(p).lower() for word in IGNORED) for p in path)


def tolerance(path):
    """(kind, value) for a quantity at `path` (a list of keys or a CSV column)."""
    name = str(path[-1]).lower()
    joined = ".".join(str(p).lower() for p in path)
    if any(m in joined for m in MULTIPLIERS):
        return ("abs", 1e-3)
    if "deg_s" in name or "deg_per_s" in name:  # rates: 0.01 in the section's unit of 10 deg/s
        return ("abs", 0.1)
    if "deg" in name or "_deg" in joined:
        return ("abs", 0.01)
    if "residual" in name or "cost" in name:
        return ("abs", 1e-6)
    if "spread" in name:  # a period's scatter (units of 1 deg, 10 deg/s): round-off-level when periodic
        return ("abs", 0.01)
    return ("rel", 1e-3)


class Comparison:
    def __init__(self):
        self.failures = []
        self.checked = 0
        self.worst = {}  # kind -> (excess ratio, where, committed, recomputed)

    def number(self, where, path, committed, recomputed, kind=None):
        self.checked += 1
        kind, tol = kind or tolerance(path)
        if not (math.isfinite(committed) and math.isfinite(recomputed)):
            if not (math.isnan(committed) and math.isnan(recomputed)) and committed != recomputed:
                self.failures.append(f"{where}: {committed} -> {recomputed}")
            return
        diff = abs(recomputed - committed)
        bound = tol if kind == "abs" else max(tol * abs(committed), 1e-9)
        ratio = diff / bound
        if ratio > self.worst.get(kind, (-1,))[0]:
            self.worst[kind] = (ratio, where, committed, recomputed)
        if diff > bound:
            self.failures.append(f"{where}: {committed!r} -> {recomputed!r} (tolerance {tol} {kind})")

    def exact(self, where, committed, recomputed):
        self.checked += 1
        if committed != recomputed:
            self.failures.append(f"{where}: {committed!r} -> {recomputed!r} (must be equal)")


def compare_json(cmp, where, committed, recomputed, path=()):
    if path and ignored(path):
        return
    if isinstance(committed, dict):
        if not isinstance(recomputed, dict):
            cmp.failures.append(f"{where}: an object became {type(recomputed).__name__}")
            return
        # A fitted parameter: its value within 0.1 standard error.
        if "std_error" in committed and "value" in committed and isinstance(committed.get("std_error"), (int, float)):
            se = committed["std_error"]
            if se and math.isfinite(se):
                cmp.number(f"{where}.value", path + ("value",), committed["value"], recomputed.get("value", math.nan),
                           kind=("abs", 0.1 * se))
                committed = {k: v for k, v in committed.items() if k not in ("value", "std_error")}
        for key, value in committed.items():
            if key not in recomputed:
                if not ignored(path + (key,)):
                    cmp.failures.append(f"{where}.{key}: missing in the recomputed file")
                continue
            compare_json(cmp, f"{where}.{key}", value, recomputed[key], path + (key,))
        return
    if isinstance(committed, list):
        if not isinstance(recomputed, list) or len(committed) != len(recomputed):
            cmp.failures.append(f"{where}: a list of {len(committed)} became "
                                f"{len(recomputed) if isinstance(recomputed, list) else type(recomputed).__name__}")
            return
        for i, (a, b) in enumerate(zip(committed, recomputed)):
            compare_json(cmp, f"{where}[{i}]", a, b, path + (path[-1] if path else "",))
        return
    if isinstance(committed, bool) or isinstance(recomputed, bool):
        cmp.exact(where, committed, recomputed)
    elif isinstance(committed, (int, float)) and isinstance(recomputed, (int, float)):
        name = str(path[-1]).lower() if path else ""
        if isinstance(committed, int) and isinstance(recomputed, int) and any(e in name for e in EXACT_INTEGER):
            cmp.exact(where, committed, recomputed)
        else:
            cmp.number(where, path, float(committed), float(recomputed))
    elif committed is None or recomputed is None:
        if committed != recomputed:
            cmp.failures.append(f"{where}: {committed!r} -> {recomputed!r}")
    elif isinstance(committed, str) and path and str(path[-1]) in ("outcome", "verdict"):
        cmp.exact(where, committed.split(":")[0], str(recomputed).split(":")[0])


def compare_fixed_point(cmp, where, committed, recomputed):
    """The section coordinates in the map's scaled norm (1 on angles and states, 0.1 s on rates)."""
    names, a, b = committed["section_names"], committed["section_coordinates"], recomputed["section_coordinates"]
    if names != recomputed["section_names"]:
        cmp.failures.append(f"{where}: the section coordinates' names differ")
        return
    norm = math.sqrt(sum(((x - y) * (0.1 if n.startswith("d") else 1.0)) ** 2 for n, x, y in zip(names, a, b)))
    cmp.number(f"{where} (scaled norm of the difference)", ("fixed_point",), 0.0, norm, kind=("abs", 1e-6))


def read_csv(path):
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(rows))


def sensitive_points(folder):
    """(value1, value2) of the points whose period round-off changes (changes_round_off.csv)."""
    listing = os.path.join(os.path.dirname(folder.rstrip("/")), "changes_round_off.csv")
    if not os.path.exists(listing):
        return set()
    name = os.path.basename(folder.rstrip("/"))
    return {point_key(r["value1"], r["value2"]) for r in read_csv(listing) if r["folder"] == name}


def as_number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def point_key(value1, value2):
    """A sweep point's parameters as a set key (nan, the second value of a 1-D sweep, as None)."""
    def norm(v):
        x = as_number(v)
        return None if x is None or math.isnan(x) else x
    return (norm(value1), norm(value2))


def compare_csv(cmp, where, committed_rows, recomputed_rows, sensitive):
    if len(committed_rows) != len(recomputed_rows):
        cmp.failures.append(f"{where}: {len(committed_rows)} rows became {len(recomputed_rows)}")
        return
    for i, (a, b) in enumerate(zip(committed_rows, recomputed_rows)):
        point = point_key(a.get("value1"), a.get("value2"))
        round_off_sensitive = point in sensitive
        # A point without a period, or a continuation step that did not converge: its samples,
        # spreads and state are chaotic in round-off; only its verdict is compared.
        chaotic = (a.get("period") is not None and as_number(a["period"]) is not None and as_number(a["period"]) < 1) or \
            a.get("converged") == "0"
        for column, value in a.items():
            if column is None or ignored((column,)):
                continue
            other = b.get(column)
            x, y = as_number(value), as_number(other)
            label = f"{where} row {i} {column}"
            if column == "period":
                if not round_off_sensitive:
                    cmp.exact(label, value, other)
                continue
            if round_off_sensitive and (column.startswith(("knee", "foot")) or column.startswith("spread")
                                        or column.startswith("section") or column == "rms_knee_deg"):
                continue
            if chaotic and column not in ("converged", "k", "c", "index", "value1", "value2", "outcome"):
                continue
            if column.startswith("spread"):
                if x is not None and y is not None:
                    cmp.number(label, (column,), x, y, kind=("abs", 0.01))
                continue
            if column.startswith("s_"):  # a continuation's fixed point coordinates
                if x is not None and y is not None:
                    cmp.number(label, (column,), x, y, kind=("abs", 1e-5 if column.startswith("s_d") else 1e-6))
                continue
            if x is None or y is None:
                if any(e in column.lower() for e in EXACT_INTEGER):
                    cmp.exact(label, value, other)
                continue
            if any(e == column.lower() for e in EXACT_INTEGER) or column.lower() in ("foot", "type", "point"):
                cmp.exact(label, value, other)
            else:
                cmp.number(label, (column,), x, y)


def dig(data, key):
    for part in key.split("."):
        data = data[part]
    return data


def check_expect(cmp, out, e):
    label = f"{e.get('json') or e.get('rms')}: {e.get('key') or 'RMS of ' + ' - '.join(e['columns'])}"
    if "rms" in e:
        rows = read_csv(os.path.join(out, e["rms"]))
        a, b = e["columns"]
        value = math.sqrt(sum((float(r[a]) - float(r[b])) ** 2 for r in rows) / len(rows))
    else:
        with open(os.path.join(out, e["json"])) as f:
            value = dig(json.load(f), e["key"])
    cmp.checked += 1
    unit = e.get("unit", "")
    if "equals" in e:
        ok = value == e["equals"]
        stated = f"{e['equals']}"
    elif "range" in e:
        lo, hi = e["range"]
        ok = lo <= value <= hi
        stated = f"in [{lo}, {hi}] {unit}"
    else:
        ok = abs(value - e["value"]) <= e["within"]
        stated = f"{e['value']} +- {e['within']} {unit}"
    line = f"{label} = {value:.6g} {unit}, stated {stated}" if isinstance(value, float) else f"{label} = {value}, stated {stated}"
    print(("  ok    " if ok else "  FAIL  ") + line)
    if not ok:
        cmp.failures.append(line)


def run(result, out):
    # The build the commands use: build/ by default, BUILD_DIR when set (the tests' own build).
    command = result["command"].replace("{out}", out)
    build = os.environ.get("BUILD_DIR", "build")
    if command.startswith("build/"):
        command = build.rstrip("/") + "/" + command[len("build/"):]
    print(f"{result['name']}: {command}  (about {result['cost']})", flush=True)
    log = out + ".log"
    start = time.time()
    with open(log, "w") as f:
        status = subprocess.call(command, shell=True, cwd=ROOT, stdout=f, stderr=subprocess.STDOUT)
    elapsed = time.time() - start
    if status != 0:
        print(f"  FAIL  the command exited {status} after {elapsed:.0f} s (log: {log})")
        return False, elapsed
    return True, elapsed


def check(result, scratch):
    out = os.path.join(scratch, result["name"])
    ok, elapsed = run(result, out)
    cmp = Comparison()
    if not ok:
        return False, out
    for e in result.get("expect", []):
        check_expect(cmp, out, e)
    folder = result.get("folder")
    sensitive = sensitive_points(os.path.join(ROOT, folder)) if folder else set()
    for name in result.get("compare", []):
        committed_file, recomputed_file = os.path.join(ROOT, folder, name), os.path.join(out, name)
        if not os.path.exists(recomputed_file):
            cmp.failures.append(f"{name}: not written by the command")
            continue
        if result.get("sensitive"):
            continue
        if name.endswith(".json"):
            with open(committed_file) as f:
                a = json.load(f)
            with open(recomputed_file) as f:
                b = json.load(f)
            if name == "fixed_point_state.json":
                compare_fixed_point(cmp, name, a, b)
            else:
                compare_json(cmp, name, a, b)
        else:
            compare_csv(cmp, name, read_csv(committed_file), read_csv(recomputed_file), sensitive)
    if result.get("sensitive"):
        print(f"  (round-off sensitive: recomputed in {elapsed:.0f} s, not compared; files in {out})")
        return True, out
    for kind, (ratio, where, a, b) in sorted(cmp.worst.items()):
        print(f"  closest to its {kind} tolerance: {where}: {a!r} -> {b!r} ({ratio:.2g} of it)")
    for f in cmp.failures[:20]:
        print(f"  FAIL  {f}")
    if len(cmp.failures) > 20:
        print(f"  ... {len(cmp.failures) - 20} more")
    verdict = "holds" if not cmp.failures else f"does NOT hold ({len(cmp.failures)} differences)"
    print(f"  {result['name']}: {verdict}; {cmp.checked} quantities compared, {elapsed:.0f} s", flush=True)
    return not cmp.failures, out


def update(result, out):
    """The recomputed files replace the committed ones that exist (figures included); in text files
    the scratch folder's path becomes the committed folder's (the recorded command names it)."""
    folder = os.path.join(ROOT, result["folder"])
    replaced = 0
    for name in sorted(os.listdir(folder)):
        fresh, target = os.path.join(out, name), os.path.join(folder, name)
        if not (os.path.isfile(target) and os.path.isfile(fresh)):
            continue
        if name.endswith((".json", ".csv", ".md", ".txt")):
            with open(fresh) as f:
                text = f.read().replace(out, result["folder"])
            with open(target + ".tmp", "w") as f:
                f.write(text)
        else:
            shutil.copyfile(fresh, target + ".tmp")
        os.replace(target + ".tmp", target)
        replaced += 1
    print(f"  updated {replaced} files of {result['folder']}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("--list", action="store_true", help="list every result with its cost and command")
    parser.add_argument("--check", action="store_true", help="recompute the named results and compare")
    parser.add_argument("--update", action="store_true", help="check, and replace the committed files of those that hold")
    parser.add_argument("--all", action="store_true", help="every result")
    parser.add_argument("--keep", action="store_true", help="keep the scratch folder")
    parser.add_argument("names", nargs="*")
    a = parser.parse_args()
    registry = load_registry()
    if a.list or not (a.check or a.update):
        for r in registry.values():
            print(f"{r['name']:28s} {r['cost']:>7s}  {r.get('folder', '(README row)')}\n{'':37s}{r['command']}")
        return 0
    names = list(registry) if a.all else a.names
    unknown = [n for n in names if n not in registry]
    if unknown or not names:
        print(f"reproduce_results: unknown result(s) {', '.join(unknown) or '(none given)'}; --list shows them",
              file=sys.stderr)
        return 2
    scratch = tempfile.mkdtemp(prefix="reproduce_results_")
    failed = []
    try:
        for n in names:
            ok, out = check(registry[n], scratch)
            if not ok:
                failed.append(n)
            elif a.update and registry[n].get("folder"):
                update(registry[n], out)
    finally:
        if a.keep:
            print(f"scratch folder kept: {scratch}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)
    print(f"{len(names) - len(failed)} of {len(names)} results hold" + (f"; not: {', '.join(failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BrokenPipeError:  # --list | head
        sys.exit(0)
