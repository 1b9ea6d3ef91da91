#!/usr/bin/python3
"""Plots of the Gerris VOF reference.

    /usr/bin/python3 plot.py

caseA.png / caseB.png: spread factor, fraction of liquid below 20 um and detached (ejected)
fraction vs time, from every curve file of the case that exists (caseX_L8, caseX_L9, caseX_L10, and
case A's half-domain runs caseAh_L9, caseAh_L10).
caseX_L<level>_shapes.png: liquid volume fraction T at 1, 2, 5 and 10 us from the text dumps
(run_caseX_L<level>/, not kept in git), with the T = 0.5 contour.
"""
import csv
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import post

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = {  # curve files per case, with their line style
    "caseA": [("caseA_L8", dict(color="C0", ls="-")), ("caseA_L9", dict(color="C3", ls="--")),
              ("caseAh_L9", dict(color="C2", ls="-.")), ("caseAh_L10", dict(color="k", ls="-"))],
    "caseB": [("caseB_L8", dict(color="C0", ls="-")), ("caseB_L9", dict(color="C3", ls="--")),
              ("caseB_L10", dict(color="k", ls="-"))],
}


def read_csv(name):
    p = os.path.join(HERE, name + ".csv")
    if not os.path.exists(p):
        return None
    with open(p) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def curves(case, title):
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    for name, st in RUNS[case]:
        d = read_csv(name)
        if d is None:
            continue
        t = d["time_s"] * 1e6
        c, lev, _, _ = post.parse_name(name)
        lab = "L%d (d/%d)%s" % (lev, 2 ** (lev - 2), ", half" if post.CASES[c].get("half") else "")
        ax[0].plot(t, d["wet_len_over_d"], label=lab + " wetted length", **st)
        ax[0].plot(t, d["ext_over_d"], color=st["color"], ls=":", label=lab + " total x-extent")
        ax[1].plot(t, d["frac_below20"], label=lab, **st)
        ax[2].plot(t, d["ejected_frac"], label=lab + " (T>0.01 pieces)", **st)
        ax[2].plot(t, d["ejected_frac_thr05"], color=st["color"], ls=":", label=lab + " (T>0.5 pieces)")
    ax[0].set_ylabel("spread factor  L / d")
    ax[1].set_ylabel("liquid fraction with z < 20 um")
    ax[2].set_ylabel("detached (ejected) liquid fraction")
    for a in ax:
        a.set_xlabel("t  [us]")
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
        a.set_xlim(0, 10)
    ax[1].set_ylim(0, 1.02)
    ax[2].set_ylim(0, max(0.05, ax[2].get_ylim()[1]))
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, case + ".png"), dpi=110)
    plt.close(fig)


def shapes(name, times_us=(1, 2, 5, 10)):
    case, level, _, _ = post.parse_name(name)
    files = {k: p for k, t, p in post.dump_files(os.path.join(HERE, "run_" + name))}
    ks = [int(round(t / 0.25)) for t in times_us]
    ks = [k for k in ks if k in files]
    if not ks:
        return
    fig, ax = plt.subplots(len(ks), 1, figsize=(13, 2.8 * len(ks)), squeeze=False)
    for a, k in zip(ax[:, 0], ks):
        G, xc, nbox = post.case_grid(case, files[k], level)  # a half run mirrored: drawn as the full case
        lx = post.BOX * nbox * post.D_UM
        r = post.measures(G, xc)
        ext = [-xc * post.D_UM, lx - xc * post.D_UM, 0, post.BOX * post.D_UM]
        T = G["T"]
        h = G["h"] * post.D_UM
        xs = ext[0] + (np.arange(T.shape[1]) + 0.5) * h
        zs = (np.arange(T.shape[0]) + 0.5) * h
        cols = np.nonzero((T > 0.01).any(axis=0))[0]
        rows = np.nonzero((T > 0.01).any(axis=1))[0]
        x0, x1 = xs[cols.min()] - 20, xs[cols.max()] + 20
        z1 = max(zs[rows.max()] + 10, 30.0)
        a.imshow(T, origin="lower", extent=ext, cmap="Blues", vmin=0, vmax=1,
                 interpolation="nearest", aspect="auto")
        a.contour(xs, zs, T, levels=[0.5], colors="k", linewidths=0.6)
        a.axhline(20, color="C1", lw=0.6, ls="--")
        a.set_xlim(x0, x1)
        a.set_ylim(0, z1)
        bb = a.get_window_extent()
        exag = ((x1 - x0) / bb.width) / (z1 / bb.height)
        a.set_title("%s  t = %.2f us   wetted L/d = %.2f   below 20 um = %.3f   ejected = %.3f   "
                    "mass err = %+.1e   (z stretched x%.1f)" % (name, k * 0.25, r["wet_len_over_d"],
                    r["frac_below20"], r["ejected_frac"], r["mass_err"], exag), fontsize=9)
        a.set_ylabel("z [um]")
    ax[-1, 0].set_xlabel("x - x_impact [um]   (cropped to the liquid; dashed: z = 20 um)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, name + "_shapes.png"), dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    curves("caseA", "case A: normal impact, YSZ d = 60 um, 80 m/s (2D planar VOF, Gerris)")
    curves("caseB", "case B: 45 deg impact, YSZ d = 60 um, 80 m/s, +x downstream (2D planar VOF, Gerris)")
    for c in ("caseA", "caseB"):
        for name, _ in RUNS[c]:
            if os.path.isdir(os.path.join(HERE, "run_" + name)):
                shapes(name)
