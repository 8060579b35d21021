#!/usr/bin/python3
"""The figure of TF19's damping study (docs/amputees.md section 3) from its two search journals.

    /usr/bin/python3 scripts/damping_study_figure.py docs/results/amputee_tf19/damping_study

Every walk of both searches that walked its 6 strides: the sound knee's RMS against the knee's
damping in swing (damping_knee + damping_per_stiffness_knee k_min_knee, the stiffness network's
floor), coloured by the search's cost, and against the sound foot's force peak; the start is the
black ring (TF19's committed gait in the first two searches). Writes <folder>/damping_study.png and <folder>/damping_study.json
(how many walks, the best cost, the lowest knee RMS and its cost in each search).
"""
import csv
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SEARCHES = [("search_whole", "space_whole.yaml", "cpg_start.yaml", "the whole space (35 parameters)"),
            ("search_sound_leg", "space_sound_leg.yaml", "cpg_start.yaml", "the sound knee and ankle (20)"),
            ("search_low_swing_damping", "space_sound_leg_fixed_knee_damping.yaml", "cpg_start_low_swing_damping.yaml",
             "knee damping fixed at 5 + 0.04 k (18)")]


def fail(message):
    print(f"damping_study_figure: {message}", file=sys.stderr)
    sys.exit(2)


def free_names(space):
    names = re.findall(r"\{name:\s*\"?([^,\"]+)\"?\s*,", open(space).read())
    if not names:
        fail(f"'{space}' lists no free parameters")
    return names


def base_value(cpg, name):
    m = re.search(rf"^{re.escape(name)}:\s*{{value:\s*([-+0-9.eE]+)", open(cpg).read(), re.M)
    if not m:
        fail(f"'{cpg}' has no entry '{name}'")
    return float(m.group(1))


def walks(folder, search, space, cpg):
    journal = os.path.join(folder, search, "search_journal.csv")
    try:
        rows = list(csv.DictReader(open(journal)))
    except OSError as e:
        fail(f"cannot read '{journal}' (rerun the search of docs/amputees.md): {e.strerror}")
    names = free_names(os.path.join(folder, space))

    def value(row, name):
        return float(row[f"x{names.index(name)}"]) if name in names else base_value(cpg, name)

    out = []
    for row in rows:
        if row["strides"] != "6" and row["index"] != "0":
            continue
        swing_damping = value(row, "damping_knee") + value(row, "damping_per_stiffness_knee") * value(row, "k_min_knee")
        out.append({"cost": float(row["cost"]), "knee": float(row["knee_rms_deg"]),
                    "peak": float(row["force_peak_healthy_bw"]), "swing_damping": swing_damping,
                    "index": int(row["index"]), "walked": row["strides"] == "6"})
    return len(rows), out


def main():
    if len(sys.argv) != 2:
        fail("usage: damping_study_figure.py FOLDER (docs/results/amputee_tf19/damping_study)")
    folder = sys.argv[1]
    fig, axes = plt.subplots(len(SEARCHES), 2, figsize=(11, 4.2 * len(SEARCHES)), sharey=True, layout="constrained")
    summary = {}
    for row_axes, (search, space, cpg, title) in zip(axes, SEARCHES):
        total, ok = walks(folder, search, space, os.path.join(folder, cpg))
        start = next(w for w in ok if w["index"] == 0)
        ok = [w for w in ok if w["walked"]]
        best_knee = min(ok, key=lambda w: w["knee"])
        summary[search] = {"walks": total, "walked_all_strides": len(ok), "best_cost": min(w["cost"] for w in ok),
                           "start_cost": start["cost"], "start_knee_rms_deg": start["knee"],
                           "lowest_knee_rms_deg": best_knee["knee"], "its_cost": best_knee["cost"],
                           "its_swing_damping": best_knee["swing_damping"]}
        colour = [min(w["cost"], 20.0) for w in ok]
        for ax, key, label in [(row_axes[0], "swing_damping", "knee damping in swing [N m s/rad]"),
                               (row_axes[1], "peak", "sound foot's vertical force peak [body weights]")]:
            points = ax.scatter([w[key] for w in ok], [w["knee"] for w in ok], c=colour, cmap="viridis", s=6,
                                vmin=10.8, vmax=20.0)
            if start["walked"]:
                ax.scatter([start[key]], [start["knee"]], s=90, facecolors="none", edgecolors="black", linewidths=1.5,
                           label=f"start (cost {start['cost']:.2f})")
            ax.axhline(8.0, color="grey", linestyle="--", linewidth=1, label="target 8 deg")
            ax.set_xlabel(label)
            ax.set_title(f"{title}: {len(ok)} walks", fontsize=10)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8, loc="upper right")
        row_axes[0].set_ylabel("sound knee RMS vs TF19 [deg]")
    fig.colorbar(points, ax=axes, label="search cost (clipped at 20)")
    fig.suptitle("TF19's damping study: the sound knee's RMS against its swing damping and the sound foot's force peak",
                 fontsize=11)
    png = os.path.join(folder, "damping_study.png")
    fig.savefig(png + ".tmp.png", dpi=100)
    os.replace(png + ".tmp.png", png)
    path = os.path.join(folder, "damping_study.json")
    with open(path + ".tmp", "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    os.replace(path + ".tmp", path)
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
