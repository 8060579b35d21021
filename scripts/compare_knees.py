#!/usr/bin/env python3
"""Compare knee fits on the measured knee angle: for each fit_knee output folder, the fitted and
held-out RMS, and the swing peak and stance flexion peak of the model against the record's.

    scripts/compare_knees.py out/fit out/fit_single_axis

Stance flexion is the knee's largest angle before 40 % of the cycle (the loading response); the
swing peak its largest angle after 50 %. Reads fit.json, fit.csv and validation.csv.
"""
import csv
import json
import sys


def peaks(path):
    with open(path) as f:
        rows = [(float(r["phase_percent"]), float(r["knee_model_deg"]), float(r["knee_measured_deg"]))
                for r in csv.DictReader(f)]
    if not rows:
        raise SystemExit(f"{path}: no samples")
    stance = [r for r in rows if r[0] < 40]
    swing = [r for r in rows if r[0] > 50]
    return (max(r[1] for r in stance), max(r[2] for r in stance), max(r[1] for r in swing), max(r[2] for r in swing))


def main(folders):
    if not folders:
        raise SystemExit(__doc__)
    print("| fit | fitted values | RMS fitted / held-out [deg] | stance flexion model / measured [deg] |"
          " swing peak model / measured [deg] | held-out swing peak model / measured [deg] |")
    print("|---|---|---|---|---|---|")
    for folder in folders:
        try:
            with open(f"{folder}/fit.json") as f:
                fit = json.load(f)
            s_model, s_meas, w_model, w_meas = peaks(f"{folder}/fit.csv")
            _, _, v_model, v_meas = peaks(f"{folder}/validation.csv")
        except (OSError, KeyError, ValueError) as e:
            raise SystemExit(f"{folder}: {e}")
        values = ", ".join(f"{name} = {p['value']:.4g} {p['unit']}" for name, p in fit["parameters"].items())
        held_out = fit.get("validation", {}).get("rms_deg", float("nan"))
        print(f"| {fit.get('model', 'prosthesis')} ({folder}) | {values} | {fit['rms_deg']:.2f} / {held_out:.2f} |"
              f" {s_model:.1f} / {s_meas:.1f} | {w_model:.1f} / {w_meas:.1f} | {v_model:.1f} / {v_meas:.1f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
