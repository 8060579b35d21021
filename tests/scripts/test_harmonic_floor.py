#!/usr/bin/env python3
"""scripts/harmonic_floor.py on records with known answers (run by ctest: Scripts.HarmonicFloor).

A knee angle 10 + 20 sin(wt) + 6 cos(2wt) + 3 sin(3wt) deg over one cycle leaves
sqrt((6^2 + 3^2) / 2) = 4.743 deg after one harmonic, 3 / sqrt(2) = 2.121 deg after two and
nothing after three; the cycle is cut from the events file's heel strikes, and bad input is
refused with a message naming the file and line.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "harmonic_floor.py")


def write_record(folder, period=1.3, samples=100, offset=0.4, bad_line=None):
    w = 2 * math.pi / period
    path = os.path.join(folder, "S.csv")
    with open(path, "w") as f:
        f.write("t,hip_y,thigh_angle,knee_angle,ankle_angle\n")
        # one cycle before the heel strike at `offset`, then three cycles
        n = int(round(samples * (3 + offset / period)))
        for i in range(n):
            t = i * period / samples
            s = t - offset
            knee = 10 + 20 * math.sin(w * s) + 6 * math.cos(2 * w * s) + 3 * math.sin(3 * w * s)
            thigh = 5 + 25 * math.cos(w * s)
            ankle = 2 * math.sin(w * s) + 4 * math.sin(2 * w * s)
            knee_text = "x" if bad_line == i + 2 else repr(math.radians(knee))
            f.write(f"{t},0.9,{math.radians(thigh)},{knee_text},{math.radians(ankle)}\n")
    with open(os.path.join(folder, "S_events.csv"), "w") as f:
        f.write("event,t,method\n")
        for k in range(3):
            f.write(f"heel_strike,{offset + k * period},record\n")
    return path


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def main():
    with tempfile.TemporaryDirectory() as folder:
        record = write_record(folder)
        out = os.path.join(folder, "floor.json")
        r = run(record, "--json", out, "--cycle", "2")
        assert r.returncode == 0, r.stderr
        result = json.load(open(out))
        knee = result["residual_rms_deg"]["knee_angle"]
        assert abs(knee["1"] - math.sqrt((36 + 9) / 2)) < 1e-6, knee
        assert abs(knee["2"] - 3 / math.sqrt(2)) < 1e-6, knee
        assert knee["3"] < 1e-6, knee
        thigh = result["residual_rms_deg"]["thigh_angle"]
        assert all(v < 1e-6 for v in thigh.values()), thigh
        ankle = result["residual_rms_deg"]["ankle_angle"]
        assert abs(ankle["1"] - 4 / math.sqrt(2)) < 1e-6 and ankle["2"] < 1e-6, ankle
        assert result["samples"] == 100, result["samples"]

        r = run(record, "--cycle", "3")
        assert r.returncode == 2 and "cycle 3 needs heel strikes 3 and 4" in r.stderr, r.stderr

        bad = write_record(folder, bad_line=7)
        r = run(bad)
        assert r.returncode == 2 and "line 7" in r.stderr and "knee_angle" in r.stderr, r.stderr
        assert not os.path.exists(out + ".tmp")
    print("harmonic_floor: known answers hold")


if __name__ == "__main__":
    main()
