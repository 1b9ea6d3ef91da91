#!/usr/bin/env python3
"""Writes docs/reproduction.md and its figures (docs/images/reproduction/) from the runs of
scripts/reproduce.sh: the seed study against the project's model and the study's model as published.

usage: /usr/bin/python3 scripts/reproduction_report.py OUT DOCS

OUT is the folder of the sweeps (out/reproduction), DOCS the docs folder. Every number written comes
from those runs (their summary.csv, metrics.csv, run.json and case.resolved.toml); the study's own
values (Table 2, Figs. 9-11, the 1.39 aspect ratio, the 300 us) are quoted as the study gives them.
"""
import csv
import json
import math
import os
import shutil
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ANGLES = [0, 10, 15, 30, 40, 45, 60, 75]
STUDY_SPLASH = {0: True, 10: True, 15: True, 30: True, 40: True, 45: False, 60: False, 75: False}
STUDY_CRITICAL_ANGLE = 44.0  # deg, the study's Eq. 18 value
STUDY_ASPECT_RATIO = 1.39  # 3D at 45 deg (Fig. 7)
STUDY_SOLID_US = 300.0  # 2D and 3D at 45 deg (Figs. 4, 6)

MODELS = [  # (sweep, label)
    ("physical-2d", "physical, dx 1.5 um"),
    ("physical-2d-dx3", "physical, dx 3 um"),
    ("as-published-2d", "as published, dx 1.5 um"),
    ("as-published-2d-dx3", "as published, dx 3 um"),
]


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(v):
    try:
        x = float(v)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


class Run:
    """One run of a sweep: its summary row, case, record and metrics over time."""

    def __init__(self, sweep_dir, row):
        self.row = row
        self.dir = os.path.join(sweep_dir, row["run"])
        self.name = row["run"]
        with open(os.path.join(self.dir, "case.resolved.toml"), "rb") as f:
            self.case = tomllib.load(f)
        with open(os.path.join(self.dir, "run.json")) as f:
            self.record = json.load(f)
        path = os.path.join(self.dir, "metrics_summary.json")
        self.summary = json.load(open(path)) if os.path.exists(path) else {}
        self.series = {}
        path = os.path.join(self.dir, "metrics.csv")
        if os.path.exists(path):
            rows = read_csv(path)
            for k in rows[0].keys() if rows else []:
                self.series[k] = [num(r[k]) for r in rows]

    def get(self, key):
        return num(self.row.get(key))

    @property
    def angle(self):
        return self.case["droplet"]["impact_angle"]

    @property
    def speed(self):
        return self.case["droplet"]["speed"]

    @property
    def end(self):
        return self.row.get("end", "")

    @property
    def over(self):
        return self.end in ("completed", "finished", "unstable", "step_limit")

    @property
    def splashed(self):
        v = self.row.get("splashed", "")
        return None if v == "" else v.lower() == "true"

    @property
    def wall(self):
        return self.get("wall_time_s")

    @property
    def final_us(self):
        t = self.get("final_time")
        return None if t is None else t * 1e6

    def left_fraction(self):
        """Share of the droplet's particles the solver no longer counts as deposit at the end (frozen
        ejecta: left the box over the substrate, or not chained to the frozen splat), from DepositParticles."""
        dep = [x for x in self.series.get("DepositParticles", []) if x is not None]
        return 1.0 - dep[-1] / dep[0] if len(dep) >= 2 and dep[0] > 0 else None

    def unstable_step(self):
        return self.record.get("steps")


def load_sweep(out, name):
    path = os.path.join(out, name, "summary.csv")
    if not os.path.exists(path):
        return []
    runs = []
    for row in read_csv(path):
        if os.path.exists(os.path.join(out, name, row["run"], "case.resolved.toml")) and \
                os.path.exists(os.path.join(out, name, row["run"], "run.json")):
            runs.append(Run(os.path.join(out, name), row))
    return runs


def by_angle(runs):
    return {int(round(r.angle)): r for r in runs}


# --- the study's correlations, from the case's own properties -------------------------------------------
def material(run):
    return run.case["material"]


def reynolds(m, d, v):
    return m["density"] * d * v / m["viscosity"]


def weber(m, d, v):
    return m["density"] * d * v * v / m["surface_tension"]


def critical_angle(m, d, v, sigma=None):
    """Eq. 18: splash below arccos(25.75 sigma^0.4 mu^0.2 rho^-0.6 d^-0.6 V^-1), degrees."""
    s = m["surface_tension"] if sigma is None else sigma
    c = 25.75 * s ** 0.4 * m["viscosity"] ** 0.2 * m["density"] ** -0.6 * d ** -0.6 / v
    return math.degrees(math.acos(c)) if c <= 1 else 0.0


def sigma_for_critical_angle(m, d, v, theta):
    c = math.cos(math.radians(theta))
    return (c * v / (25.75 * m["viscosity"] ** 0.2 * m["density"] ** -0.6 * d ** -0.6)) ** 2.5


def neumann_lambda(m, t_wall, t_liquid):
    """Two-phase Stefan root, as physics/phase/NeumannFront.h."""
    a_s = m["conductivity_solid"] / (m["density"] * m["specific_heat_solid"])
    a_l = m["conductivity_liquid"] / (m["density"] * m["specific_heat_liquid"])
    ss = m["specific_heat_solid"] * (m["melting_temperature"] - t_wall) / m["latent_heat"]
    sl = m["specific_heat_liquid"] * (t_liquid - m["melting_temperature"]) / m["latent_heat"]
    r = math.sqrt(a_s / a_l)

    def g(x):
        return ss * math.exp(-x * x) / math.erf(x) - sl / r * math.exp(-x * x * r * r) / math.erfc(x * r) \
            - x * math.sqrt(math.pi)

    lo, hi = 1e-6, 5.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if g(mid) > 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi), a_s


# --- formatting ----------------------------------------------------------------------------------------
def f(x, digits=2):
    return "n/a" if x is None else ("%.*f" % (digits, x))


def verdict(run):
    if run is None:
        return "not run"
    if run.end == "unstable":
        return "unstable at %s us (step %s)" % (f(run.final_us, 2), run.unstable_step())
    if not run.over:
        return "not finished (%s at %s us)" % (run.end or "not started", f(run.final_us, 1))
    s = run.splashed
    if s is None:
        return "n/a"
    text = ("splash" if s else "deposit") + " (%.0f %%" % (100 * (run.get("ejected_mass_fraction") or 0.0))
    left = run.left_fraction()
    return text + ("; %.0f %% off)" % (100 * left) if left is not None else ")")


def yes(b):
    return "splash" if b else "deposit"


# --- figures -------------------------------------------------------------------------------------------
def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def finish(fig, ax, path, xlabel, ylabel, title, legend=8, ncol=1, grid=True):
    """Labels, legend and grid of one of the report's plots, then saves it."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=legend, ncol=ncol)
    if grid:
        ax.grid(alpha=0.3, which="both")
    save(fig, path)


def points(run, key, scale=1.0):
    """(t in us, scale * value) of a metric over the run's frames where it is defined."""
    if run is None or key not in run.series:
        return []
    return [(t * 1e6, v * scale) for t, v in zip(run.series["Time"], run.series[key]) if t is not None and v is not None]


def fig_xi_angle(models, path):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for k, ((name, label), style) in enumerate(zip(MODELS, ["o-", "o--", "s-", "s--"])):
        runs = [r for r in models.get(name, []) if r.over and r.end != "unstable"]
        if not runs:
            continue
        runs.sort(key=lambda r: r.angle)
        colour = "C%d" % k
        ax.plot([r.angle for r in runs], [r.get("flattening_ratio_max") for r in runs], style, color=colour,
                label=label + ": max")
        ax.plot([r.angle for r in runs], [r.get("flattening_ratio_final") for r in runs], style, color=colour,
                alpha=0.35, label=label + ": final")
    finish(fig, ax, path, "impact angle from the normal (deg)", "flattening ratio  xi = D/d",
           "xi against the impact angle (2D; the study's Fig. 9 covers 45-75 deg)", legend=7, ncol=2)


def fig_xi_time(runs, path):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for label, run in runs:
        if run is None or "FlatteningRatio" not in run.series:
            continue
        t = [x * 1e6 for x in run.series["Time"]]
        ax.plot(t, run.series["FlatteningRatio"], label=label)
    ax.set_xscale("symlog", linthresh=1.0)
    finish(fig, ax, path, "time (us)", "flattening ratio  xi", "xi(t) at 45 deg in 2D and 3D (the study's Fig. 10)")


def fig_xi_re(points, m, d, path):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    if points:
        re = [p[0] for p in points]
        ax.plot(re, [p[1] for p in points], "o-", label="physical model, 2D normal impact: max xi")
        ax.plot(re, [p[2] for p in points], "o--", alpha=0.5, label="physical model, 2D normal impact: final xi")
        lo, hi = min(re) * 0.8, max(re) * 1.2
        xs = [lo * (hi / lo) ** (k / 60.0) for k in range(61)]
        for a in (0.2, 0.167, 0.125):
            ax.plot(xs, [1.2941 * x ** a for x in xs], ":", label="xi = 1.2941 Re^%g (Eq. 20, 3D disk)" % a)
        # Pasandideh-Fard et al. (1996), 3D, contact angle 90 deg (the study gives none).
        pf = []
        for x in xs:
            v = x * m["viscosity"] / (m["density"] * d)
            we = weber(m, d, v)
            pf.append(math.sqrt((we + 12) / (3 * (1 - math.cos(math.radians(90))) + 4 * we / math.sqrt(x))))
        ax.plot(xs, pf, "-.", label="Pasandideh-Fard 1996 (3D, no freezing, theta_a = 90 deg)")
        ax.set_xscale("log")
    finish(fig, ax, path, "Reynolds number  rho d V / mu", "flattening ratio  xi",
           "xi against Re, normal impact (the study's Fig. 11)", legend=7)


def fig_front(runs, m, t_wall, t_liquid, path):
    lam, a_s = neumann_lambda(m, t_wall, t_liquid)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    tmax = 0.0
    for label, run in runs:
        pts = points(run, "FrontHeightMean", 1e6)
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], label=label + ": mean front height")
            tmax = max(tmax, pts[-1][0])
    tmax = tmax or 100.0
    ts = [tmax * k / 200.0 for k in range(201)]
    ax.plot(ts, [2 * lam * math.sqrt(a_s * t * 1e-6) * 1e6 for t in ts], "k--",
            label="Neumann s = 2 lambda sqrt(alpha_s t), lambda = %.3f" % lam)
    finish(fig, ax, path, "time (us)", "frozen-layer thickness (um)",
           "Frozen layer at 45 deg (2D) against the Neumann solution")
    return lam, a_s


def fig_solidification(models, path):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    width = 0.2
    for k, (name, label) in enumerate(MODELS):
        runs = by_angle(models.get(name, []))
        xs, ys = [], []
        for i, a in enumerate(ANGLES):
            r = runs.get(a)
            t = r.get("solidification_time") if r else None
            if t is not None:
                xs.append(i + (k - 1.5) * width)
                ys.append(t * 1e6)
        if xs:
            ax.bar(xs, ys, width, label=label)
    ax.axhline(STUDY_SOLID_US, color="k", ls="--", label="the study, 45 deg: about 300 us")
    ax.set_xticks(range(len(ANGLES)), [str(a) for a in ANGLES])
    finish(fig, ax, path, "impact angle (deg)", "complete solidification of the deposit (us)", "Solidification time",
           legend=7, grid=False)


def fig_aspect(run, path):
    fig, ax = plt.subplots(figsize=(7, 3.6))
    pts = points(run, "AspectRatio")
    if pts:
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label="physical model, 3D, dx 3 um")
    ax.axhline(STUDY_ASPECT_RATIO, color="k", ls="--", label="the study: 1.39 (final splat, 300 us)")
    finish(fig, ax, path, "time (us)", "aspect ratio (major / minor axis)", "3D splat at 45 deg: aspect ratio")


# --- the report ----------------------------------------------------------------------------------------
def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    out, docs = argv[1], argv[2]
    models = {name: load_sweep(out, name) for name, _ in MODELS}
    speeds = load_sweep(out, "speeds-2d")
    three_d = load_sweep(out, "physical-3d")
    phys = by_angle(models["physical-2d"])
    if not phys:
        sys.stderr.write("reproduction_report.py: no runs in %s/physical-2d: run scripts/reproduce.sh first\n" % out)
        return 2
    ref = phys.get(45) or next(iter(phys.values()))
    m = material(ref)
    d, v = ref.case["droplet"]["diameter"], ref.case["droplet"]["speed"]
    t_wall, t_liquid = ref.case["substrate"]["temperature"], ref.case["droplet"]["temperature"]
    img = os.path.join(docs, "images", "reproduction")
    os.makedirs(img, exist_ok=True)

    theta_c = critical_angle(m, d, v)
    sigma_44 = sigma_for_critical_angle(m, d, v, STUDY_CRITICAL_ANGLE)
    pub = by_angle(models["as-published-2d"])
    phys3, pub3 = by_angle(models["physical-2d-dx3"]), by_angle(models["as-published-2d-dx3"])

    L = []
    w = L.append
    w("# Reproducing the seed study")
    w("")
    w("Generated by `bash scripts/reproduce.sh` (runs the sweeps below, then "
      "`/usr/bin/python3 scripts/reproduction_report.py out/reproduction docs`); do not edit by hand. Every number "
      "comes from those runs; the study's values are quoted as it gives them.")
    w("")
    w("Two models are run over the study's scenes (2D unless said; a 60 um YSZ droplet at %g m/s and %g K onto "
      "a %g K isothermal substrate):" % (v, t_liquid, t_wall))
    w("")
    w("- **physical**: the project's model, `cases/ysz-2d-45deg.toml` (Wendland C2 at h = 2dx, continuity "
      "density with delta-SPH, delta+ shifting, Morris viscosity, conduction with the real k, the frozen skin; "
      "docs/physics-models.md, \"Coherent film\"), validated against a VOF solution of the impact;")
    w("- **as published**: the study's numerical model, `cases/study/ysz-2d-as-published.toml` "
      "(`model = \"as_published\"`: summation density, cubic spline at h = dx, Eq. 3, c0 = 250 m/s, "
      "dt at most the study's 1 ns, shorter where the CFL limit asks, since the fixed 1 ns step blows up at the "
      "first contact; conduction for Eqs. 7-11 and no surface tension for Eqs. 4-5, because neither runs at "
      "the 1 ns step: docs/physics-models.md, \"The study's model as published\").")
    w("")
    w("Single-phase SPH has no ambient gas: a corona splash cannot appear, only break-up of the lamella "
      "and drops thrown off it. A run splashed when its ejecta (clusters not connected to the splat, "
      "at least 5 particles) carry more than 1 % of the droplet's mass in some frame (docs/metrics.md, "
      "\"Fragments and splash\"). The tables give, in brackets, the mass in fragments in the last frame and "
      "the share the solver counts as off the splat (particles that left the box over the substrate, or were "
      "not chained to it when it froze). The two differ where the 2D splat is a chain of pieces more than "
      "1.5 dx apart lying on the substrate: each piece counts as a fragment, though it never left.")
    w("")

    # Table 2
    w("## Table 2: splash or deposit against the impact angle")
    w("")
    w("Eq. 18 with this case's sigma = %g N/m gives a critical angle of **%.1f deg** (splash below it); the "
      "study's 44 deg needs sigma = %.1f N/m with its other values (../shared/reference/physics.md, problem 1)."
      % (m["surface_tension"], theta_c, sigma_44))
    w("")
    w("| angle | K (Eq. 14) | study | Eq. 18, sigma = %g N/m | Eq. 18, the study's 44 deg | physical, dx 1.5 um | "
      "physical, dx 3 um | as published, dx 1.5 um | as published, dx 3 um |" % m["surface_tension"])
    w("|---|---|---|---|---|---|---|---|---|")
    for a in ANGLES:
        vn = v * math.cos(math.radians(a))
        k = math.sqrt(weber(m, d, vn)) * reynolds(m, d, vn) ** 0.25
        w("| %d | %.0f | %s | %s | %s | %s | %s | %s | %s |" % (
            a, k, yes(STUDY_SPLASH[a]), yes(a < theta_c), yes(a < STUDY_CRITICAL_ANGLE), verdict(phys.get(a)),
            verdict(phys3.get(a)), verdict(pub.get(a)), verdict(pub3.get(a))))
    w("")

    # agreement counts and the two-resolution check
    def agree(runs):
        n = sum(1 for a in ANGLES if a in runs and runs[a].splashed is not None and runs[a].end != "unstable"
                and runs[a].splashed == STUDY_SPLASH[a])
        tot = sum(1 for a in ANGLES if a in runs and runs[a].splashed is not None and runs[a].end != "unstable")
        return n, tot

    w("Agreement with the study's verdict (runs that finished):")
    w("")
    for name, label in MODELS:
        n, tot = agree(by_angle(models[name]))
        w("- %s: %d of %d" % (label, n, tot))
    w("")
    w("### The verdict at two resolutions (dx = 1.5 and 3 um)")
    w("")
    w("| angle | physical: held? | as published: held? |")
    w("|---|---|---|")
    held_counts = {}
    for a in ANGLES:
        cells = []
        for fine, coarse, key in ((phys, phys3, "physical"), (pub, pub3, "as published")):
            rf, rc = fine.get(a), coarse.get(a)
            if not rf or not rc or rf.end == "unstable" or rc.end == "unstable" or rf.splashed is None \
                    or rc.splashed is None:
                cells.append("no verdict to compare")
                continue
            held = rf.splashed == rc.splashed
            held_counts.setdefault(key, [0, 0])
            held_counts[key][0] += held
            held_counts[key][1] += 1
            cells.append(("yes" if held else "**no**") + " (%s / %s)" % (yes(rf.splashed), yes(rc.splashed)))
        w("| %d | %s | %s |" % (a, cells[0], cells[1]))
    w("")
    for key, (n, tot) in held_counts.items():
        w("- %s: the verdict held at %d of %d angles." % (key, n, tot))
    w("")

    # why the verdicts differ
    differ = [a for a in ANGLES if a in phys and phys[a].over and phys[a].splashed is not None
              and phys[a].splashed != STUDY_SPLASH[a]]
    if differ:
        w("### Where the physical model's verdict differs from the study's")
        w("")
        for a in differ:
            r = phys[a]
            w("- %d deg: %s; the study: %s. Ejected mass %s of the droplet at the end (largest %s), %s fragments "
              "at the end (most %s)." % (
                  a, yes(r.splashed), yes(STUDY_SPLASH[a]), f(r.get("ejected_mass_fraction")),
                  f(r.get("ejected_mass_fraction_max")), r.row.get("fragments", "?"), r.row.get("fragments_max", "?")))
        w("")
        w("Eq. 18 with a realistic sigma predicts splashing at every angle of Table 2 (critical angle %.1f deg), "
          "as these runs do; the study's 44 deg follows from Eq. 18 only with sigma = %.1f N/m. In 2D the lamella "
          "is a sheet that, once the frozen layer has taken its lower part, leaves a liquid film about one particle "
          "thick that breaks into drops (docs/physics-models.md, \"Freezing at the contact\"); without an ambient "
          "gas the drops fly on and count as ejecta." % (theta_c, sigma_44))
        w("")

    # Fig. 9
    fig_xi_angle(models, os.path.join(img, "xi-angle.png"))
    w("## Flattening ratio against the angle (Fig. 9)")
    w("")
    w("![xi against the angle](images/reproduction/xi-angle.png)")
    w("")
    w("| angle | physical: max / final xi | as published: max / final xi |")
    w("|---|---|---|")
    for a in ANGLES:
        cells = []
        for runs in (phys, pub):
            r = runs.get(a)
            cells.append("n/a" if r is None else "%s / %s" % (f(r.get("flattening_ratio_max")),
                                                               f(r.get("flattening_ratio_final"))))
        w("| %d | %s | %s |" % (a, cells[0], cells[1]))
    w("")
    trend = [phys[a].get("flattening_ratio_final") for a in (45, 60, 75) if a in phys]
    if len(trend) == 3 and None not in trend:
        grows = trend[0] < trend[1] < trend[2]
        w("The study's xi grows over 45, 60 and 75 deg. The physical model's final xi there: %s, %s, %s: %s." % (
            f(trend[0]), f(trend[1]), f(trend[2]), "it grows too" if grows else "it does not grow monotonically"))
        w("")

    # Fig. 10
    r3 = three_d[0] if three_d else None
    fig_xi_time([("physical 2D, dx 1.5 um", phys.get(45)), ("as published 2D, dx 1.5 um", pub.get(45)),
                 ("physical 3D, dx 3 um", r3)], os.path.join(img, "xi-time.png"))
    w("## Flattening ratio over time at 45 deg, 2D and 3D (Fig. 10)")
    w("")
    w("![xi(t)](images/reproduction/xi-time.png)")
    w("")
    if r3 is not None:
        per_us = (r3.wall or 0.0) / r3.final_us if r3.final_us else None
        w("The 3D run stops at %s us (%s steps, %s s on 2 threads: %s s of wall time per us of flow), so the "
          "300 us to solidification are out of reach on this machine. At its end xi = %s, against %s in 2D at the "
          "same time." % (
              f(r3.final_us, 1), r3.record.get("steps"), f(r3.wall, 0), f(per_us, 0),
              f(r3.series.get("FlatteningRatio", [None])[-1]), f(xi_at(phys.get(45), (r3.get("final_time") or 0.0)))))
    else:
        w("No 3D run (scripts/reproduce.sh --no-3d).")
    w("")

    # Fig. 11
    points = []
    for r in sorted(speeds + ([phys[0]] if 0 in phys else []), key=lambda r: r.speed):
        points.append((reynolds(m, d, r.speed), r.get("flattening_ratio_max"), r.get("flattening_ratio_final"),
                       r))
    fig_xi_re([p[:3] for p in points if p[1] is not None], m, d, os.path.join(img, "xi-re.png"))
    w("## Flattening ratio against Re, normal impact (Fig. 11)")
    w("")
    w("![xi against Re](images/reproduction/xi-re.png)")
    w("")
    w("Every correlation is for 3D axisymmetric spreading; the runs are 2D (a cylinder, which conserves area, "
      "not volume), so they are compared with the correlations' trend, not their values "
      "(../shared/reference/physics.md, problem 6). The study's Eq. 20 mixes Madejski's prefactor with "
      "Jones' exponent.")
    w("")
    w("| V (m/s) | Re | max xi | final xi | 1.2941 Re^0.125 | splash | solid at (us) | wall (s) |")
    w("|---|---|---|---|---|---|---|---|")
    for re, xmax, xfin, r in points:
        st = r.get("solidification_time")
        w("| %g | %.0f | %s | %s | %.2f | %s | %s | %s |" % (r.speed, re, f(xmax), f(xfin), 1.2941 * re ** 0.125,
                                                           verdict(r), f(st * 1e6 if st else None, 1), f(r.wall, 0)))
    w("")

    # aspect ratio
    fig_aspect(r3, os.path.join(img, "aspect-ratio.png"))
    w("## 3D aspect ratio at 45 deg (the study: 1.39)")
    w("")
    w("![aspect ratio](images/reproduction/aspect-ratio.png)")
    w("")
    if r3 is not None:
        ar = [a for a in r3.series.get("AspectRatio", []) if a is not None]
        w("The 3D run's aspect ratio at its last frame (%s us): %s; the study's 1.39 is the final splat at "
          "300 us, which this run does not reach." % (f(r3.final_us, 1), f(ar[-1] if ar else None)))
        w("")

    # frozen layer
    lam, a_s = fig_front([("physical", phys.get(45)), ("as published", pub.get(45))], m, t_wall, t_liquid,
                         os.path.join(img, "front.png"))
    w("## Frozen layer against the Neumann solution (45 deg, 2D)")
    w("")
    w("![frozen layer](images/reproduction/front.png)")
    w("")
    rows = []
    for t_us in (1, 2, 5, 10, 20):
        s = 2 * lam * math.sqrt(a_s * t_us * 1e-6) * 1e6
        cells = [f(front_at(run, t_us * 1e-6)) for run in (phys.get(45), pub.get(45))]
        rows.append("| %d | %.2f | %s | %s |" % (t_us, s, cells[0], cells[1]))
    w("| t (us) | Neumann (um) | physical (um) | as published (um) |")
    w("|---|---|---|---|")
    L.extend(rows)
    w("")
    w("The Neumann front is that of a liquid half-space on an isothermal wall (lambda = %.3f); under a splat a "
      "few um thick the front slows once the liquid above it has lost its superheat, and stops at the "
      "splat's thickness. The mean front height is taken over the particles the solver counts as deposit; until "
      "the splat freezes these include drops in flight over the substrate, whose own liquid/solid boundaries lie "
      "tens of um up. That is what the as-published curve measures: its droplet is a spray (Table 2), and the "
      "curve is not a frozen layer." % lam)
    w("")

    # solidification time
    fig_solidification(models, os.path.join(img, "solidification.png"))
    w("## Solidification time (the study: about 300 us at 45 deg)")
    w("")
    w("![solidification time](images/reproduction/solidification.png)")
    w("")
    w("| angle | " + " | ".join(label for _, label in MODELS) + " |")
    w("|---|" + "---|" * len(MODELS))
    for a in ANGLES:
        cells = []
        for name, _ in MODELS:
            r = by_angle(models[name]).get(a)
            st = r.get("solidification_time") if r else None
            why = (r.summary.get("null_reasons") or {}).get("solidification_time", "") if r else ""
            cells.append("n/a" if r is None else (f(st * 1e6, 1) if st else "not solid (%s at %s us%s)" % (
                r.end, f(r.final_us, 1), ": " + why if why else "")))
        w("| %d | %s |" % (a, " | ".join(cells)))
    w("")

    # images
    w("## The splats (in the style of the study's Figs. 2-4 and 6)")
    w("")
    w("Each image: the run at 1 us, 10 us and its last frame, zoomed on the substrate from -450 to 900 um and "
      "up to 70 um (phase: solid dark, mushy grey, liquid red; pvplugin/scripts/splat_zoom.py; the vertical "
      "scale is stretched).")
    w("")
    for name, label in (("physical-2d", "physical"), ("as-published-2d", "as published")):
        for a in ANGLES:
            src = os.path.join(out, "images", name, "impact_angle=%d.png" % a)
            if not os.path.exists(src):
                continue
            dst = "%s-%02d.png" % (name, a)
            shutil.copyfile(src, os.path.join(img, dst))
            w("**%s, %d deg**" % (label, a))
            w("")
            w("![%s %d deg](images/reproduction/%s)" % (label, a, dst))
            w("")
    src = os.path.join(out, "images", "physical-3d", "montage_oblique-phase.png")
    if os.path.exists(src):
        shutil.copyfile(src, os.path.join(img, "physical-3d.png"))
        w("**physical, 3D, 45 deg** (the study's Fig. 6; `splatsph render`, oblique view)")
        w("")
        w("![physical 3D 45 deg](images/reproduction/physical-3d.png)")
        w("")

    # wall time
    w("## Wall time of every run")
    w("")
    w("One thread per run, two runs at a time on the 2-core machine (the 3D run: two threads), Release build.")
    w("")
    w("| sweep | run | end | simulated (us) | steps | wall (s) |")
    w("|---|---|---|---|---|---|")
    total = 0.0
    for name in [n for n, _ in MODELS] + ["speeds-2d", "physical-3d"]:
        for r in load_sweep(out, name):
            total += r.wall or 0.0
            w("| %s | %s | %s | %s | %s | %s |" % (name, r.name, r.end, f(r.final_us, 1), r.row.get("steps", ""),
                                                  f(r.wall, 0)))
    w("")
    w("Total: %.0f s of run time." % total)
    w("")
    with open(os.path.join(docs, "reproduction.md"), "w") as fo:
        fo.write("\n".join(L))
    print("wrote %s and %s/" % (os.path.join(docs, "reproduction.md"), img))
    return 0


def xi_at(run, t):
    return value_at(run, "FlatteningRatio", t)


def front_at(run, t):
    v = value_at(run, "FrontHeightMean", t)
    return None if v is None else v * 1e6


def value_at(run, key, t):
    """The value of a metric at the frame nearest to t (None without it)."""
    if run is None or key not in run.series:
        return None
    times = run.series["Time"]
    best = min(range(len(times)), key=lambda i: abs(times[i] - t))
    if abs(times[best] - t) > 0.51e-6 + 1e-12:
        return None
    return run.series[key][best]


if __name__ == "__main__":
    sys.exit(main(sys.argv))
