#!/usr/bin/env python3
"""The tracking floor of a reference made of H harmonics, for each joint angle of a gait record.

    python3 scripts/harmonic_floor.py docs/results/amputee_tf19/records/TF19_sound.csv

For the record's cycle (between two heel strikes of its events file, CODE_events.csv beside
CODE.csv), each of thigh_angle, knee_angle and ankle_angle is fitted by least squares with a
truncated Fourier series of the cycle's period, s(t) = c0 + sum_{k=1..H} a_k cos(k w t) +
b_k sin(k w t), and the RMS of what the series leaves is printed in degrees for H = 1..N.

A joint driven towards a reference of H harmonics cannot track the record closer than that
residual unless the joint's own dynamics add the missing harmonics. The Matsuoka pairs of the
walker's CPG sit near the lower edge of their oscillation range, where 99 % of their output's power
is in the fundamental (params/cpg.yaml, mutual_inhibition), so H = 1 is the floor of a joint that
follows its reference (docs/amputees.md section 3).

Output: one line per angle and H, and with --json FILE the same numbers as JSON.
"""
import argparse
import csv
import json
import math
import os
import sys

ANGLES = ["thigh_angle", "knee_angle", "ankle_angle"]


def fail(message):
    print(f"harmonic_floor: {message}", file=sys.stderr)
    sys.exit(2)


def read_record(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"cannot read '{path}': {e.strerror}")
    if not rows:
        fail(f"'{path}' has no data rows")
    for name in ["t"] + ANGLES:
        if name not in rows[0]:
            fail(f"'{path}' has no column '{name}'")
    table = {}
    for name in ["t"] + ANGLES:
        column = []
        for line, row in enumerate(rows, start=2):
            try:
                value = float(row[name])
            except (TypeError, ValueError):
                fail(f"'{path}' line {line}: column '{name}' is not a number: {row[name]!r}")
            if not math.isfinite(value):
                fail(f"'{path}' line {line}: column '{name}' is not finite")
            column.append(value)
        table[name] = column
    return table


def heel_strikes(path, method):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"cannot read the events file '{path}': {e.strerror}")
    strikes = {}
    for line, row in enumerate(rows, start=2):
        if row.get("event") != "heel_strike":
            continue
        try:
            strikes.setdefault(row.get("method", ""), []).append(float(row["t"]))
        except (TypeError, ValueError, KeyError):
            fail(f"'{path}' line {line}: a heel strike without a time")
    if not strikes:
        fail(f"'{path}' has no heel strikes")
    chosen = method if method is not None else next(iter(strikes))
    if chosen not in strikes:
        fail(f"'{path}' has no heel strikes of method '{chosen}' (it has: {', '.join(strikes)})")
    return sorted(strikes[chosen])


def solve(matrix, rhs):
    """Gaussian elimination with partial pivoting of a small dense system."""
    n = len(rhs)
    a = [row[:] + [rhs[i]] for i, row in enumerate(matrix)]
    for col in range(n):
        pivot = max(range(col, n), key=lambda r: abs(a[r][col]))
        if abs(a[pivot][col]) < 1e-12:
            raise ValueError("singular normal equations: too few samples for the harmonics")
        a[col], a[pivot] = a[pivot], a[col]
        for r in range(col + 1, n):
            factor = a[r][col] / a[col][col]
            for c in range(col, n + 1):
                a[r][c] -= factor * a[col][c]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (a[r][n] - sum(a[r][c] * x[c] for c in range(r + 1, n))) / a[r][r]
    return x


def residual_rms(t, values, period, harmonics):
    """RMS of values minus their least-squares series of `harmonics` harmonics of `period`."""
    w = 2 * math.pi / period

    def basis(time):
        row = [1.0]
        for k in range(1, harmonics + 1):
            row += [math.cos(k * w * time), math.sin(k * w * time)]
        return row

    rows = [basis(time) for time in t]
    size = 2 * harmonics + 1
    normal = [[sum(r[i] * r[j] for r in rows) for j in range(size)] for i in range(size)]
    rhs = [sum(r[i] * v for r, v in zip(rows, values)) for i in range(size)]
    coefficients = solve(normal, rhs)
    squares = [(v - sum(c * b for c, b in zip(coefficients, r))) ** 2 for r, v in zip(rows, values)]
    return math.sqrt(sum(squares) / len(squares))


def floors(record, events, cycle, max_harmonics, method=None):
    table = read_record(record)
    strikes = heel_strikes(events, method)
    if cycle < 1 or cycle + 1 > len(strikes):
        fail(f"cycle {cycle} needs heel strikes {cycle} and {cycle + 1}; '{events}' has {len(strikes)}")
    start, end = strikes[cycle - 1], strikes[cycle]
    period = end - start
    picked = [i for i, time in enumerate(table["t"]) if start <= time < end]
    if len(picked) < 2 * max_harmonics + 1:
        fail(f"cycle {cycle} of '{record}' has {len(picked)} samples, fewer than the {2 * max_harmonics + 1} "
             f"that {max_harmonics} harmonics need")
    t = [table["t"][i] - start for i in picked]
    result = {"record": record, "cycle": [start, end], "samples": len(picked), "residual_rms_deg": {}}
    for name in ANGLES:
        values = [math.degrees(table[name][i]) for i in picked]
        result["residual_rms_deg"][name] = {str(h): residual_rms(t, values, period, h)
                                            for h in range(1, max_harmonics + 1)}
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("record", help="a record CSV with t [s] and thigh_angle, knee_angle, ankle_angle [rad]")
    parser.add_argument("--events", help="its events file (default: <record stem>_events.csv)")
    parser.add_argument("--events-method", help="heel strikes of this method (default: the file's first)")
    parser.add_argument("--cycle", type=int, default=1, help="the cycle, 1-based (default 1)")
    parser.add_argument("--harmonics", type=int, default=3, help="up to this many harmonics (default 3)")
    parser.add_argument("--json", help="also write the numbers to this JSON file")
    args = parser.parse_args()
    if args.harmonics < 1:
        fail(f"--harmonics = {args.harmonics}: at least 1")
    events = args.events or os.path.splitext(args.record)[0] + "_events.csv"
    result = floors(args.record, events, args.cycle, args.harmonics, args.events_method)
    for name, by_h in result["residual_rms_deg"].items():
        for h, value in by_h.items():
            print(f"{name:12s} {h} harmonic{'s' if h != '1' else ' '}: residual RMS {value:6.2f} deg")
    if args.json:
        temporary = args.json + ".tmp"
        with open(temporary, "w") as f:
            json.dump(result, f, indent=2)
            f.write("\n")
        os.replace(temporary, args.json)


if __name__ == "__main__":
    main()
