#!/usr/bin/python3
"""SPH against the Gerris VOF reference, one figure per scene (docs/images/vof-normal.png, vof-45.png).

The SPH curves come from the VOF comparison test, which writes them when SPLAT_VOF_CURVES is set
(others through SPLAT_VOF_SET, each into its own folder):
  curves=$(mktemp -d)
  SPLAT_VOF_CURVES=$curves OMP_NUM_THREADS=1 build/bin/splat_physics_tests --gtest_filter='*ImpactAgainstVof*'
  /usr/bin/python3 tests/data/reference/vof/plot_sph_vs_vof.py docs/images "$curves"
(the test's resolutions, 2, 1.5 and 1 um; the runs with the speed perturbed, *_speed+-1e-6.csv, are not drawn).
The VOF spread is the wetted coverage at the test's fixed height d/64 (wet_cov_d64_over_d where the
curve file has it, else wet_cov_over_d, the same at level 8).
"""
import glob
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = [("vof-normal.png", "normal impact", "caseA", "Normal"), ("vof-45.png", "45 deg from the normal", "caseB", "Oblique45")]


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


# the VOF curves drawn per scene (the finest is the tests' yardstick)
VOF_RUNS = {
    "caseA": [("caseA_L8", "VOF L8 (64 cells/d)", "k:"), ("caseA_L9", "VOF L9 (128 cells/d)", "k--"),
              ("caseAh_L10", "VOF L10 (256 cells/d, half domain)", "k-")],
    "caseB": [("caseB_L8", "VOF L8 (64 cells/d)", "k:"), ("caseB_L9", "VOF L9 (128 cells/d)", "k--"),
              ("caseB_L10", "VOF L10 (256 cells/d)", "k-")],
}
COLOURS = {2.0: "tab:orange", 1.5: "tab:blue", 1.0: "tab:green", 0.75: "tab:purple"}


def main(out, dirs):
    for png, title, vof, sph in SCENES:
        fig, axs = plt.subplots(1, 3, figsize=(13, 3.6))
        for name, label, style in VOF_RUNS[vof]:
            path = os.path.join(HERE, name + ".csv")
            if not os.path.exists(path):
                continue
            v = read(path)
            t = [1e6 * x for x in v["time_s"]]
            axs[0].plot(t, v.get("wet_cov_d64_over_d", v["wet_cov_over_d"]), style, label=label)
            axs[1].plot(t, v["frac_below20"], style, label=label)
            axs[2].plot(t, v["ejected_frac"], style, label=label)
        runs = [read(p) for d in dirs for p in glob.glob(os.path.join(d, sph + "Dx*.csv")) if "_speed" not in p]
        for s in sorted(runs, key=lambda s: -s["dx_m"][0]):  # coarsest first
            t = [1e6 * x for x in s["time_s"]]
            dx = round(1e6 * s["dx_m"][0], 2)
            label = "SPH dx = %g um" % dx
            colour = COLOURS.get(dx, None)
            axs[0].plot(t, s["covered_spread_factor"], "o-", color=colour, ms=3, label=label)
            axs[1].plot(t, s["near_wall_mass_fraction"], "o-", color=colour, ms=3, label=label)
            axs[2].plot(t, s["detached_mass_fraction"], "o-", color=colour, ms=3, label=label)
        axs[0].set_ylabel("spread factor (wetted length / d)")
        axs[1].set_ylabel("liquid fraction below z = 20 um")
        axs[2].set_ylabel("detached fraction")
        axs[2].set_ylim(bottom=-0.005)
        for ax in axs:
            ax.set_xlabel("t [us]")
            ax.grid(alpha=0.3)
        axs[0].legend(fontsize=8)
        fig.suptitle("2D YSZ droplet, d = 60 um, 80 m/s, %s: SPH (coherent-film numerics) vs Gerris VOF" % title)
        fig.tight_layout()
        fig.savefig(os.path.join(out, png), dpi=90)
        print("wrote", os.path.join(out, png))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
