#!/usr/bin/env python3
"""The knee-fit tables of docs/amputees.md from the folders scripts/amputee_fits.sh wrote.

    python3 scripts/amputee_table.py out/amputees > out/amputees/fit_table.md

Per subject and knee model: the RMS, the largest stance flexion (0-40 % of the cycle) and the
swing peak with its timing, model and measured, the fitted values with their 95 % intervals, and
how k, c and the RMS move when the stride time changes by +-10 % and the sound heel strike by
+-5 % of the cycle. Also writes <out>/fit_table.json with the same numbers.
"""
import json
import os
import re
import sys

FITS = [("four_bar_kc", "four-bar, k c"), ("four_bar_kc_mount", "four-bar, k c mount"),
        ("single_axis_kc", "single-axis, k c"), ("single_axis_kc_alignment", "single-axis, k c alignment"),
        ("single_axis_kc_alignment_neutral", "single-axis, k c alignment neutral")]
VARIANTS = ["stride_time_minus10", "stride_time_plus10", "contralateral_minus5", "contralateral_plus5"]
SHORT = {"hydraulic_stiffness": "k", "hydraulic_damping": "c", "knee_stiffness": "k", "knee_damping": "c",
         "cylinder_lower_offset": "mount", "knee_stop_angle": "stop", "knee_alignment_offset": "alignment",
         "knee_neutral": "neutral"}


def load(path):
    try:
        with open(os.path.join(path, "fit.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def value_text(name, p):
    v, unit = p["value"], p["unit"]
    scale, shown = (1000, "mm") if unit == "m" else ((57.29578, "deg") if unit == "rad" else (1, unit))
    text = f"{SHORT.get(name, name)} = {v * scale:.4g}"
    iv = p.get("interval_95")
    if iv:
        lo = "open" if iv["lower"] is None else f"{iv['lower'] * scale:.4g}"
        hi = "open" if iv["upper"] is None else f"{iv['upper'] * scale:.4g}"
        text += f" [{lo}, {hi}]"
    return text + f" {shown}"


def subject_info(out, code):
    info = {}
    try:
        with open(os.path.join(out, "records", code + ".subject.yaml")) as f:
            for line in f:
                m = re.match(r"(\w+): \{(value|text): \"?([^,\"]+)", line)
                if m:
                    info[m.group(1)] = m.group(3)
    except OSError:
        pass
    return info


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/amputees"
    fits_dir = os.path.join(out, "fits")
    codes = sorted(d for d in os.listdir(fits_dir) if os.path.isdir(os.path.join(fits_dir, d)))
    rows, table = [], {}
    print("| subject (knee) | model, free | RMS [deg] | stance max model / measured [deg] | swing peak model / measured [deg @ %] | fitted (95 % interval) |")
    print("|---|---|---|---|---|---|")
    for code in codes:
        info = subject_info(out, code)
        table[code] = {"knee": info.get("knee"), "fits": {}}
        for key, label in FITS:
            j = load(os.path.join(fits_dir, code, key))
            if j is None:
                print(f"| {code} ({info.get('knee', '?')}) | {label} | failed | | | |")
                continue
            f = j["knee_features"]
            m, x = f["model"], f["measured"]
            order = {"k": 0, "c": 1}
            values = "; ".join(value_text(n, j["parameters"][n])
                               for n in sorted(j["parameters"], key=lambda n: order.get(SHORT.get(n, n), 2)))
            nested = j.get("nested_fit")
            rms = f"{j['rms_deg']:.2f}" + (f" (nested {nested['rms_deg']:.2f})" if nested else "")
            print(f"| {code} ({info.get('knee', '?')}) | {label} | {rms} | {m['stance_max_deg']:.1f} / {x['stance_max_deg']:.1f} | "
                  f"{m['swing_peak_deg']:.1f} @ {m['swing_peak_percent']:.0f} / {x['swing_peak_deg']:.1f} @ {x['swing_peak_percent']:.0f} | {values} |")
            table[code]["fits"][key] = {"rms_deg": j["rms_deg"], "knee_features": f,
                                        "parameters": {n: p["value"] for n, p in j["parameters"].items()},
                                        "nested_rms_deg": nested["rms_deg"] if nested else None}
    print()
    print("Sensitivity of the k, c fits: value at stride time -10 % / +10 % and sound heel strike -5 / +5 % of the cycle, against the fit on the estimates.")
    print()
    print("| subject | model | k | c | RMS [deg] |")  # the k, c columns of each fit
    print("|---|---|---|---|---|")
    for code in codes:
        for key in ("four_bar_kc", "single_axis_kc", "single_axis_kc_alignment_neutral"):
            base = load(os.path.join(fits_dir, code, key))
            if base is None:
                continue
            order = {"k": 0, "c": 1}
            names = sorted(base["parameters"], key=lambda n: order.get(SHORT.get(n, n), 2))
            cells = {n: [] for n in names}
            rms = []
            for v in VARIANTS:
                j = load(os.path.join(fits_dir, code, key + "_" + v))
                for n in names:
                    cells[n].append("-" if j is None else f"{j['parameters'][n]['value']:.4g}")
                rms.append("-" if j is None else f"{j['rms_deg']:.2f}")
                if j is not None:
                    table[code]["fits"].setdefault(key, {}).setdefault("sensitivity", {})[v] = {
                        "rms_deg": j["rms_deg"], "parameters": {n: p["value"] for n, p in j["parameters"].items()}}
            fmt = lambda n: f"{base['parameters'][n]['value']:.4g} ({' / '.join(cells[n][:2])}; {' / '.join(cells[n][2:])})"
            print(f"| {code} | {key.replace('_kc', ', k c').replace('_', ' ')} | {fmt(names[0])} | {fmt(names[1])} | "
                  f"{base['rms_deg']:.2f} ({' / '.join(rms[:2])}; {' / '.join(rms[2:])}) |")
    print()
    print("The single-axis knee's k, c fitted to stance (0-50 % of the cycle) and to swing (55-100 %) alone, with 95 % intervals: "
          "where they do not overlap, no constant k, c follows both.")
    print()
    print("| subject (knee) | stance: k [N m/rad] | stance: c [N m s/rad] | stance RMS [deg] | swing: k | swing: c | swing RMS [deg] | one k, c for both? |")
    print("|---|---|---|---|---|---|---|---|")

    def interval(p):
        iv = p.get("interval_95") or {}
        lo, hi = iv.get("lower"), iv.get("upper")
        return (lo if lo is not None else float("-inf")), (hi if hi is not None else float("inf"))

    def cell(p):
        lo, hi = interval(p)
        fmt = lambda v: "open" if abs(v) == float("inf") else f"{v:.3g}"
        return f"{p['value']:.3g} [{fmt(lo)}, {fmt(hi)}]"

    for code in codes:
        st = load(os.path.join(fits_dir, code, "single_axis_kc_window_0_50"))
        sw = load(os.path.join(fits_dir, code, "single_axis_kc_window_55_100"))
        if st is None or sw is None:
            continue
        k_name, c_name = "knee_stiffness", "knee_damping"
        overlap = all(max(interval(st["parameters"][n])[0], interval(sw["parameters"][n])[0]) <=
                      min(interval(st["parameters"][n])[1], interval(sw["parameters"][n])[1]) for n in (k_name, c_name))
        print(f"| {code} ({table[code]['knee']}) | {cell(st['parameters'][k_name])} | {cell(st['parameters'][c_name])} | {st['rms_deg']:.2f} | "
              f"{cell(sw['parameters'][k_name])} | {cell(sw['parameters'][c_name])} | {sw['rms_deg']:.2f} | {'yes' if overlap else 'no'} |")
        table[code]["windows"] = {"stance_0_50": {n: st["parameters"][n]["value"] for n in (k_name, c_name)},
                                  "swing_55_100": {n: sw["parameters"][n]["value"] for n in (k_name, c_name)},
                                  "intervals_overlap": overlap}
    with open(os.path.join(out, "fit_table.json.tmp"), "w") as f:
        json.dump(table, f, indent=2)
    os.replace(os.path.join(out, "fit_table.json.tmp"), os.path.join(out, "fit_table.json"))


if __name__ == "__main__":
    main()
