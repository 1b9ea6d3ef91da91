#!/usr/bin/python3
"""Measured quantities of the Gerris VOF impact runs (definitions: README.md, section 'Quantities').

    /usr/bin/python3 post.py caseA_L8 caseB_L8 [caseA_L9 ...]   # -> <name>.csv
    /usr/bin/python3 post.py --table [names]                     # markdown table at 0.5..10 us
    /usr/bin/python3 post.py --compare [caseA caseB]             # L9 - L8 at common times

reads run_<name>/cells-*.txt (text dumps of all leaf cells: x y z T U V Lv, Gerris units) and
writes <name>.csv next to this script.  Needs numpy and scipy (ndimage.label).
"""
import glob
import math
import os
import re
import sys

import numpy as np
from scipy import ndimage

D_UM = 60.0              # droplet diameter d in um (length unit)
T_UNIT_S = 0.75e-6       # d/U0 in s (time unit)
DT_OUT_S = 0.25e-6       # output interval
BOX = 4.0                # box size in d
CASES = {                # droplet-centre x (d) and number of boxes, as in run.sh
    "caseA": dict(xc=8.0, nbox=4),
    "caseB": dict(xc=6.0, nbox=5),
    "caseAh": dict(xc=0.0, nbox=2, half=True),   # case A's right half (symmetry plane at x = 0)
}
FOUR = np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]])   # 4-connectivity


def parse_name(name):
    m = re.match(r"(case[AB]h?)_L(\d+)$", name)
    if not m or m.group(1) not in CASES:
        raise SystemExit("name must look like caseA_L8 (cases %s), got %r" % (", ".join(CASES), name))
    c = CASES[m.group(1)]
    return m.group(1), int(m.group(2)), c["xc"], c["nbox"]


def mirrored(G):
    """A half run's grid with its mirror image left of the symmetry plane (U changes sign): the full
    case's grid, droplet centre at the middle, so every measure reads as for the full domain."""
    F = dict(G)
    F["T"] = np.concatenate([G["T"][:, ::-1], G["T"]], axis=1)
    F["U"] = np.concatenate([-G["U"][:, ::-1], G["U"]], axis=1)
    F["V"] = np.concatenate([G["V"][:, ::-1], G["V"]], axis=1)
    return F


def case_grid(case, path, level):
    """(grid of one dump, droplet-centre x in d to measure from, boxes along x): a half run mirrored."""
    c = CASES[case]
    G = load_grid(path, level, c["nbox"])
    if c.get("half"):
        return mirrored(G), c["xc"] + c["nbox"] * BOX, 2 * c["nbox"]
    return G, c["xc"], c["nbox"]


def dump_files(rundir):
    """[(k, time_in_d/U0, path)], k = output index (time = k * 0.25 us)."""
    out = []
    for p in glob.glob(os.path.join(rundir, "cells-*.txt")):
        t = float(os.path.basename(p)[6:-4])
        k = int(round(t * T_UNIT_S / DT_OUT_S))
        out.append((k, t, p))
    return sorted(out)


def load_grid(path, level, nbox):
    """Resample a leaf-cell dump onto the uniform finest grid.

    Returns dict with T, U, V arrays of shape (nz, nx) (row 0 = first cell row on the wall),
    h (finest cell in d), ncells and the cell-summed liquid area (sum T D^2)."""
    a = np.loadtxt(path, comments="#", ndmin=2)
    xg, yg, T, U, V, lv = a[:, 0], a[:, 1], a[:, 3], a[:, 4], a[:, 5], a[:, 6].astype(int)
    x = xg + BOX / 2          # Gerris box 1 is centred on the origin
    z = yg + BOX / 2          # substrate at z = 0
    n1 = 2 ** level
    h = BOX / n1
    nx, nz = nbox * n1, n1
    G = {k: np.zeros((nz, nx)) for k in ("T", "U", "V")}
    size = BOX / 2.0 ** lv
    for L in np.unique(lv):
        s = lv == L
        n = 2 ** (level - L)                       # finest pixels per cell side
        if n < 1:
            raise SystemExit("%s: cell finer than level %d" % (path, level))
        i0 = np.rint((x[s] - size[s] / 2) / h).astype(int)
        j0 = np.rint((z[s] - size[s] / 2) / h).astype(int)
        for di in range(n):
            for dj in range(n):
                for key, val in (("T", T), ("U", U), ("V", V)):
                    G[key][j0 + dj, i0 + di] = val[s]
    G["h"] = h
    G["ncells"] = len(T)
    G["area_cells"] = float(np.sum(T * size ** 2))
    return G


def measures(G, xc):
    T, U, V, h = G["T"], G["U"], G["V"], G["h"]
    nz, nx = T.shape
    r = {}
    total = T.sum()                                 # liquid area / h^2
    r["area_d2"] = total * h * h
    r["mass_err"] = r["area_d2"] / (math.pi / 4) - 1.0

    # pieces (4-connected), T > 0.01 and T > 0.5
    lab, npc = ndimage.label(T > 0.01, structure=FOUR)
    sums = ndimage.sum(T, lab, index=np.arange(1, npc + 1)) if npc else np.zeros(0)
    wall_ids = np.unique(lab[0][lab[0] > 0])
    attached = np.isin(lab, wall_ids) & (lab > 0)
    r["n_pieces"] = npc
    r["n_wall_pieces"] = len(wall_ids)
    r["ejected_frac"] = (T[(lab > 0) & ~attached].sum()) / total
    r["main_piece_frac"] = (sums.max() / total) if npc else 0.0
    lab5, np5 = ndimage.label(T > 0.5, structure=FOUR)
    wall5 = np.unique(lab5[0][lab5[0] > 0])
    att5 = np.isin(lab5, wall5) & (lab5 > 0)
    r["n_pieces_thr05"] = np5
    r["ejected_frac_thr05"] = T[(lab5 > 0) & ~att5].sum() / total
    r["unassigned_frac_thr05"] = T[lab5 == 0].sum() / total

    # wetted row (z < h)
    wet = np.nonzero(T[0] > 0.5)[0]
    if len(wet):
        i_lo, i_hi = wet.min(), wet.max()
        r["wet_len_over_d"] = (i_hi - i_lo + 1) * h
        r["wet_cov_over_d"] = len(wet) * h
        x_up, x_down = i_lo * h - xc, (i_hi + 1) * h - xc
    else:
        r["wet_len_over_d"] = r["wet_cov_over_d"] = 0.0
        x_up = x_down = float("nan")
    # wetted coverage at a fixed height, the level-8 first row d/64 (two rows at level 9): a column is
    # wet when its mean T below z = d/64 exceeds 0.5, so every level (and the SPH test) counts the same
    # layer of liquid on the wall
    nrow = max(1, int(round((1.0 / 64) / h)))
    r["wet_cov_d64_over_d"] = int((T[:nrow].mean(axis=0) > 0.5).sum()) * h
    r["x_down_um"] = x_down * D_UM
    r["x_up_um"] = x_up * D_UM
    r["x_mid_um"] = 0.5 * (x_up + x_down) * D_UM

    # extents
    cols = np.nonzero((T > 0.5).any(axis=0))[0]
    r["ext_over_d"] = (cols.max() - cols.min() + 1) * h if len(cols) else 0.0
    cols = np.nonzero(((T > 0.5) & attached).any(axis=0))[0]
    r["ext_attached_over_d"] = (cols.max() - cols.min() + 1) * h if len(cols) else 0.0

    # heights: top cell with T > 0.01 in each column, z_bottom + T h
    def hmax(mask):
        m = mask & (T > 0.01)
        colany = m.any(axis=0)
        if not colany.any():
            return 0.0
        jtop = nz - 1 - np.argmax(m[::-1, :], axis=0)
        ii = np.nonzero(colany)[0]
        return float(np.max(jtop[ii] * h + T[jtop[ii], ii] * h))
    r["hmax_um"] = hmax(np.ones_like(T, bool)) * D_UM
    r["hmax_attached_um"] = hmax(attached) * D_UM

    # film thickness at the middle of the wetted length (3 columns, wall-attached liquid)
    if len(wet):
        ic = int(math.floor((0.5 * (x_up + x_down) + xc) / h))
        cs = [c for c in (ic - 1, ic, ic + 1) if 0 <= c < nx]
        r["film_mid_um"] = float(np.mean([(T[:, c] * attached[:, c]).sum() * h for c in cs])) * D_UM
    else:
        r["film_mid_um"] = float("nan")

    # fraction of liquid below z = 20 um (row crossing 20 um weighted by its fraction)
    zlim = 20.0 / D_UM
    zb = np.arange(nz) * h
    w = np.clip((zlim - zb) / h, 0.0, 1.0)
    r["frac_below20"] = float((T * w[:, None]).sum() / total)

    liq = T > 0.5
    r["umax_liq_over_U0"] = float(np.sqrt(U[liq] ** 2 + V[liq] ** 2).max()) if liq.any() else 0.0

    # closest approach of liquid (T > 0.01) to the open boundaries (left, right, top), in um
    any_l = np.nonzero((T > 0.01).any(axis=0))[0]
    any_r = np.nonzero((T > 0.01).any(axis=1))[0]
    gaps = [any_l.min() * h, (nx - 1 - any_l.max()) * h, (nz - 1 - any_r.max()) * h]
    r["gap_to_boundary_um"] = min(gaps) * D_UM
    r["h_cell_um"] = h * D_UM
    r["ncells"] = G["ncells"]
    return r


COLS = ["time_s", "wet_len_over_d", "wet_cov_over_d", "wet_cov_d64_over_d", "x_down_um", "x_up_um", "x_mid_um",
        "ext_over_d", "ext_attached_over_d", "hmax_um", "hmax_attached_um", "film_mid_um",
        "frac_below20", "ejected_frac", "ejected_frac_thr05", "unassigned_frac_thr05",
        "n_pieces", "n_wall_pieces", "n_pieces_thr05", "main_piece_frac", "area_d2",
        "mass_err", "umax_liq_over_U0", "gap_to_boundary_um", "h_cell_um", "ncells"]


def process(name, here):
    case, level, _, _ = parse_name(name)
    files = dump_files(os.path.join(here, "run_" + name))
    if not files:
        raise SystemExit("no dumps in run_%s" % name)
    rows = []
    for k, t, p in files:
        G, x0, _ = case_grid(case, p, level)
        r = measures(G, x0)
        r["time_s"] = k * DT_OUT_S
        rows.append(r)
    out = os.path.join(here, name + ".csv")
    with open(out, "w") as f:
        f.write(",".join(COLS) + "\n")
        for r in rows:
            f.write(",".join(("%d" % r[c]) if c in ("n_pieces", "n_wall_pieces", "n_pieces_thr05", "ncells")
                             else ("%.6g" % r[c]) for c in COLS) + "\n")
    print("%s: %d dumps -> %s (last t = %.2f us, max |mass_err| = %.2e)"
          % (name, len(rows), out, rows[-1]["time_s"] * 1e6, max(abs(r["mass_err"]) for r in rows)))
    return rows


def read_csv(path):
    import csv
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {round(float(r["time_s"]) * 1e6, 4): r for r in rows}


TABLE_COLS = [("wet_len_over_d", "%.2f"), ("frac_below20", "%.3f"), ("ejected_frac", "%.3f"),
              ("hmax_um", "%.1f"), ("film_mid_um", "%.2f"), ("x_down_um", "%.0f"),
              ("x_up_um", "%.0f"), ("mass_err", "%+.1e")]


def table(names, here, times=(0.5, 1, 2, 3, 5, 10)):
    """Markdown table of the main curves at the given times (us)."""
    print("| run | t [us] | " + " | ".join(c for c, _ in TABLE_COLS) + " |")
    print("|---|---|" + "---|" * len(TABLE_COLS))
    for n in names:
        p = os.path.join(here, n + ".csv")
        if not os.path.exists(p):
            continue
        d = read_csv(p)
        for t in times:
            if t in d:
                print("| %s | %g | " % (n, t) + " | ".join(f % float(d[t][c]) for c, f in TABLE_COLS) + " |")


def compare(case, here, cols=("wet_len_over_d", "frac_below20", "ejected_frac", "hmax_um",
                                "film_mid_um", "x_down_um", "x_up_um")):
    """L9 minus L8 at the common output times (markdown)."""
    a = read_csv(os.path.join(here, case + "_L8.csv"))
    b = read_csv(os.path.join(here, case + "_L9.csv"))
    ts = sorted(set(a) & set(b))
    print("| %s t [us] | " % case + " | ".join("%s L8 / L9 / diff" % c for c in cols) + " |")
    print("|---|" + "---|" * len(cols))
    for t in ts:
        if t == 0:
            continue
        cells = []
        for c in cols:
            x8, x9 = float(a[t][c]), float(b[t][c])
            cells.append("%.3g / %.3g / %+.3g" % (x8, x9, x9 - x8))
        print("| %g | " % t + " | ".join(cells) + " |")


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    args = sys.argv[1:]
    if args[:1] == ["--table"]:
        table(args[1:] or ["caseA_L8", "caseA_L9", "caseB_L8", "caseB_L9"], here)
    elif args[:1] == ["--compare"]:
        for c in args[1:] or ["caseA", "caseB"]:
            if os.path.exists(os.path.join(here, c + "_L9.csv")):
                compare(c, here)
                print()
    else:
        for n in args or ["caseA_L8", "caseB_L8"]:
            process(n, here)
