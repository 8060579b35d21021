"""The knee-angle fit of the README (fit_knee on the bundled record), from Python: fits the
hydraulic cylinder's k and c to the measured knee angle and plots the fitted knee against the
measured one over the gait cycle, as build/apps/fit_knee's fit.png does.

    PYTHONPATH=build/python python3 examples/knee_fit.py --out out/knee_fit.png
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import gaitgen


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/knee_fit.png", help="the figure (PNG)")
    parser.add_argument("--cycle", type=int, default=2, help="measured cycle (heel strike n to n+1)")
    args = parser.parse_args()

    fit = gaitgen.fit_knee(cycle=args.cycle)
    best = fit["best"]
    phase = 100 * best["phase"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(phase, np.degrees(best["knee_measured"]), "o", ms=3, label="measured (bundled record, cycle %d)" % args.cycle)
    ax.plot(phase, np.degrees(best["knee_model"]), "-", label="model, k = %.0f N/m, c = %.1f N s/m" % (fit["k"], fit["c"]))
    ax.set_xlabel("gait cycle [%]")
    ax.set_ylabel("prosthetic knee angle [deg]")
    ax.set_title("Knee-angle fit: RMS %.2f deg after %d simulations" % (fit["rms_deg"], fit["simulations"]))
    ax.legend()
    ax.grid(alpha=0.3)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print("k = %.1f +- %.1f N/m, c = %.2f +- %.2f N s/m, RMS %.3f deg -> %s" % (
        fit["k"], fit["se_k"], fit["c"], fit["se_c"], fit["rms_deg"], args.out))


if __name__ == "__main__":
    main()
