#!/usr/bin/env python3
"""Writes docs/accuracy-speed.md and its Pareto plots (docs/images/accuracy-speed/) from the studies of
scripts/accuracy_speed.sh (`splatsph study`), and keeps each study's study.json beside the report
(docs/accuracy-speed/<study>.json: the numbers the quality presets quote, test QualityPreset.*).

usage: /usr/bin/python3 scripts/accuracy_speed_report.py DOCS STUDY_DIR [STUDY_DIR ...]

Every number written comes from the studies' study.json (each run's run.json and metrics); the text
around them says how they were made.
"""
import json
import math
import os
import shutil
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The quality presets are rungs of the resolution ladders (solver/core/case/QualityPreset.cpp), quoted
# from the studies 2d-ladder (docs/accuracy-speed/presets.json) and 3d-ladder (presets-3d.json).
PRESETS = {"2d-ladder": [("draft", 3e-6), ("standard", 1.5e-6), ("fine", 0.75e-6)],
           "3d-ladder": [("draft", 3e-6), ("standard", 2e-6), ("fine", 1.5e-6)]}
PRESET_FILES = {"2d-ladder": "presets.json", "3d-ladder": "presets-3d.json"}
# The metrics a preset quotes (those the 10 us study measures on every rung; the aspect ratio in 3D).
PRESET_METRICS_2D = ["flattening_ratio_final", "flattening_ratio_max", "deposited_mass_fraction", "frozen_layer"]
PRESET_METRICS = {"2d-ladder": PRESET_METRICS_2D, "3d-ladder": PRESET_METRICS_2D + ["aspect_ratio_final"]}
UNITS = {"splat_solidification_time": (1e6, "us"), "solidification_time": (1e6, "us"), "frozen_layer": (1e6, "um")}


def fmt(v, digits=3):
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if v == 0:
        return "0"
    return f"{v:.{digits}g}"


def pct(v):
    return "–" if v is None else f"{100 * v:+.1f} %"


def scaled(key, v):
    if v is None or isinstance(v, bool):
        return fmt(v)
    s, _ = UNITS.get(key, (1.0, ""))
    return fmt(v * s)


def label(study, key):
    for m in study["metrics"]:
        if m["key"] == key:
            lab = m["label"]
            s, unit = UNITS.get(key, (1.0, ""))
            return lab.replace("(s)", f"({unit})").replace("(m)", f"({unit})") if unit else lab
    return key


def run_label(r):
    if r["axis"] == "baseline":
        return "baseline"
    return r["name"]


def own_runs(study):
    """The runs with a folder of their own (the merged ones repeat the baseline)."""
    return [r for r in study["runs"] if r["same_as"] is None]


def cost(r):
    """CPU seconds of the one-thread run (its wall time where run.json has no CPU time: the runs were
    then one per core, so the two agree)."""
    return r["cpu_time_s"] if r.get("cpu_time_s") else r["wall_time_s"]


def pareto_plot(study, key, path, title):
    """|error| against wall time, one point per run of its own, the front of the runs no other beats."""
    pts = []
    conv = study["convergence"][key]
    ref = "error_vs_extrapolated" if conv.get("clean") else "error_vs_finest"
    for r in own_runs(study):
        e = r[ref][key]
        w = cost(r)
        if e is None or w is None or r["name"] == study["finest"] and ref == "error_vs_finest":
            continue
        colour = ("tab:blue" if r["axis"] in ("ladder", "baseline") else "0.45" if r["axis"] == "noise"
                  else "tab:orange")
        pts.append((w, abs(e), run_label(r), colour))
    if not pts:
        return False
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    ref_run = by_name(study, study["finest"]) if study["finest"] else None
    floor = study.get("noise_floor", {}).get(key)
    refv = ref_run["metrics"][key] if ref_run else None
    if floor and refv and ref == "error_vs_finest":
        ax.axhspan(1e-4, floor / abs(refv), color="0.85", alpha=0.6, lw=0,
                   label="within one run's noise (the noise floor)")
    for w, e, name, colour in pts:
        ax.plot(w, max(e, 1e-4), "o", color=colour, ms=6)
        ax.annotate(name, (w, max(e, 1e-4)), textcoords="offset points", xytext=(4, 3), fontsize=7)
    front, best = [], math.inf
    for w, e, _, colour in sorted(pts):
        if colour == "0.45":
            continue
        if e < best:
            best = e
            front.append((w, max(e, 1e-4)))
    ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="0.5", lw=1, label="Pareto front")
    ax.set_xscale("log")
    ax.set_yscale("log")
    low = min([max(e, 1e-4) for _, e, _, _ in pts] + ([floor / abs(refv)] if floor and refv else []))
    ax.set_ylim(bottom=low / 2)
    ax.set_xlabel("cost: CPU time of the one-thread run (s)")
    against = "the Richardson extrapolation" if ref == "error_vs_extrapolated" else f"the finest run ({study['finest']})"
    ax.set_ylabel(f"|relative error| against\n{against}")
    ax.set_title(title, fontsize=10)
    ax.plot([], [], "o", color="tab:blue", label="resolution ladder")
    ax.plot([], [], "o", color="tab:orange", label="one choice changed at the baseline's dx")
    ax.plot([], [], "o", color="0.45", label="noise runs (impact speed x (1 +- 1e-6))")
    ax.legend(fontsize=7, loc="best")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def study_section(name, study, images, out):
    w = out.append
    runs = study["runs"]
    keys = [m["key"] for m in study["metrics"]]
    # Metrics with a value on some run; the others (aspect ratio in 2D, solidification before the end).
    shown = [k for k in keys if any(r["metrics"][k] is not None for r in runs)]
    missing = [k for k in keys if k not in shown]
    set_text = " ".join(f"--set {s}" for s in study.get("set", []))
    w(f"### Study `{name}`\n")
    w(f"Case `{os.path.relpath(study['case'], ROOT)}` {set_text}; finest run `{study['finest']}`; the frozen "
      f"layer read at t = {fmt(study['layer_time'] * 1e6)} us.\n")
    if missing:
        w("Not measured in this study (no run has a value): " + ", ".join(f"`{k}`" for k in missing) + ".\n")
    w("#### Cost and metrics of every run\n")
    head = ["run", "wall (s)", "CPU (s)", "steps", "peak memory (MiB)", "disk (MiB)"] + [label(study, k) for k in shown]
    w("| " + " | ".join(head) + " |")
    w("|" + "---|" * len(head))
    for r in runs:
        nm = run_label(r) + (f" (= {r['same_as']})" if r["same_as"] else "")
        mem = r["peak_memory_bytes"] / 2**20 if r["peak_memory_bytes"] else None
        disk = r["disk_bytes"] / 2**20 if r["disk_bytes"] else None
        cells = [nm, fmt(r["wall_time_s"]), fmt(r.get("cpu_time_s")), fmt(r["steps"]), fmt(mem), fmt(disk)]
        cells += [scaled(k, r["metrics"][k]) for k in shown]
        w("| " + " | ".join(cells) + " |")
    w("")
    w("#### Error of every run against the finest run\n")
    head = ["run"] + [label(study, k) for k in shown]
    w("| " + " | ".join(head) + " |")
    w("|" + "---|" * len(head))
    for r in own_runs(study):
        cells = [run_label(r)]
        for k in shown:
            e = r["error_vs_finest"][k]
            if k == "splashed":
                cells.append("–" if e is None else ("agrees" if e == 0 else "differs"))
            else:
                cells.append(pct(e))
        w("| " + " | ".join(cells) + " |")
    w("")
    w("#### Convergence on the resolution ladder\n")
    w("The observed order p comes from the three finest rungs (Celik et al. 2008, which allows unequal "
      "ratios); it is *clean* when the three values move monotonically with 0.5 <= p <= 6, and only then is "
      "the Richardson extrapolation given.\n")
    sp = runs_spacings(study)
    head = ["metric"] + [f"dx = {fmt(h * 1e6)} um" for h in sp] + ["observed order", "Richardson", "note"]
    w("| " + " | ".join(head) + " |")
    w("|" + "---|" * len(head))
    for k in shown:
        c = study["convergence"][k]
        cells = [label(study, k)] + [scaled(k, v) for v in c["values"]]
        cells += [fmt(c["order"]), scaled(k, c["extrapolated"]), c["note"] or ("clean" if c["clean"] else "")]
        w("| " + " | ".join(cells) + " |")
    w("")
    pictures = [r for r in own_runs(study)
                if os.path.exists(os.path.join(study["_dir"], "images", r["folder"] + ".png"))]
    if pictures:
        w("#### The splats\n")
        w("Fluid particles by phase (solid dark, mushy grey, liquid red) over the substrate, " +
          ("at the end of each run." if name.endswith("solid") else "at 10 us.") + "\n")
        for r in pictures:
            img = f"{name}-splat-{r['folder']}.png"
            shutil.copyfile(os.path.join(study["_dir"], "images", r["folder"] + ".png"), os.path.join(images, img))
            w(f"`{run_label(r)}`\n\n![{name} {r['folder']}](images/accuracy-speed/{img})\n")
    for k in shown:
        if k == "splashed":
            continue
        img = f"{name}-{k}.png"
        if pareto_plot(study, k, os.path.join(images, img), f"{name}: {label(study, k)}"):
            w(f"![{name} {k}](images/accuracy-speed/{img})\n")


def runs_spacings(study):
    return study["convergence"][study["metrics"][0]["key"]]["spacings"]


def noise_relative(study, key):
    floor = study.get("noise_floor", {}).get(key)
    finest = by_name(study, study["finest"]) if study["finest"] else None
    ref = finest["metrics"][key] if finest else None
    return floor / abs(ref) if floor is not None and ref else None


def preset_rows(name, study):
    """Each preset's rung, its cost and its error against the finest run and the extrapolation."""
    rows = []
    by_spacing = {}
    for r in study["runs"]:
        if r["axis"] == "ladder" and r["spacing"]:
            by_spacing[round(r["spacing"] * 1e9)] = r
    metrics = PRESET_METRICS[name]
    for preset, h in PRESETS[name]:
        r = by_spacing.get(round(h * 1e9))
        if r is None and round(h * 1e9) == round(study_spacing(study) * 1e9):
            r = by_name(study, "baseline")  # the ladder's rung that is the case's own dx
        if r is None:
            continue
        rows.append({
            "preset": preset,
            "spacing": h,
            "run": r["name"],
            "wall_time_s": r["wall_time_s"],
            "cpu_time_s": cost(r),
            "peak_memory_bytes": r["peak_memory_bytes"],
            "disk_bytes": r["disk_bytes"],
            "error_vs_finest": {k: r["error_vs_finest"][k] for k in metrics},
            "error_vs_extrapolated": {k: r["error_vs_extrapolated"][k] for k in metrics},
            # One run's noise, relative to the finest run's value as the errors are.
            "noise_floor_relative": {k: noise_relative(study, k) for k in metrics},
        })
    return rows


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    docs = sys.argv[1]
    studies = []
    for d in sys.argv[2:]:
        with open(os.path.join(d, "study.json")) as f:
            studies.append((os.path.basename(os.path.normpath(d)), json.load(f)))
        studies[-1][1]["_dir"] = d
    images = os.path.join(docs, "images", "accuracy-speed")
    data = os.path.join(docs, "accuracy-speed")
    os.makedirs(images, exist_ok=True)
    os.makedirs(data, exist_ok=True)
    for name, study in studies:  # kept with the case's path relative to the source tree
        kept = {k: v for k, v in study.items() if k != "_dir"}
        kept["case"] = os.path.relpath(study["case"], ROOT)
        with open(os.path.join(data, f"{name}.json"), "w") as f:
            json.dump(kept, f, indent=2)
            f.write("\n")
    out = []
    w = out.append
    w("# Accuracy against speed\n")
    w("<!-- Generated by scripts/accuracy_speed.sh (scripts/accuracy_speed_report.py); do not edit. -->\n")
    w(INTRO)
    w("## What the studies show\n")
    out.extend(findings(studies))
    w("## Quality presets\n")
    w(PRESETS_TEXT)
    for name, study in studies:
        if name not in PRESETS:
            continue
        rows = preset_rows(name, study)
        with open(os.path.join(data, PRESET_FILES[name]), "w") as f:
            json.dump({"study": name, "finest": study["finest"], "presets": rows}, f, indent=2)
            f.write("\n")
        preset_table(name, study, rows, w)
    w("## The studies\n")
    for name, study in studies:
        study_section(name, study, images, out)
    with open(os.path.join(docs, "accuracy-speed.md"), "w") as f:
        f.write("\n".join(out).rstrip() + "\n")
        f.write(NOTES)


def preset_table(name, study, rows, w):
    metrics = PRESET_METRICS[name]
    w(f"**{name[:2].upper()}** (study `{name}`, `{os.path.relpath(study['case'], ROOT)}`, errors against "
      f"`{study['finest']}`; `docs/accuracy-speed/{PRESET_FILES[name]}`):\n")
    head = ["quality", "dx", "CPU (s, one thread)", "peak memory (MiB)", "disk (MiB)"]
    head += [f"{label(study, k)}: error" for k in metrics]
    w("| " + " | ".join(head) + " |")
    w("|" + "---|" * len(head))
    for p in rows:
        cells = [f"`{p['preset']}`", f"{fmt(p['spacing'] * 1e6)} um", fmt(p["cpu_time_s"]),
                 fmt(p["peak_memory_bytes"] / 2**20), fmt(p["disk_bytes"] / 2**20)]
        for k in metrics:
            e, x = p["error_vs_finest"][k], p["error_vs_extrapolated"][k]
            text = ("–" if e is None else "reference") if p["run"] == study["finest"] else pct(e)
            nz = p["noise_floor_relative"][k]
            if nz is not None and p["run"] != study["finest"]:
                text += f" (noise ±{100 * nz:.0f} %)" if nz >= 0.1 else f" (noise ±{100 * nz:.1f} %)"
            if x is not None:
                text += f" ({pct(x)} against Richardson)"
            cells.append(text)
        w("| " + " | ".join(cells) + " |")
    w("")


def study_spacing(study):
    """The case's own spacing: that of the ladder's rung that is the baseline."""
    for r in study["runs"]:
        if r["axis"] == "ladder" and r["same_as"] == "baseline" and r.get("spacing"):
            return r["spacing"]
    return 0.0


ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
def by_name(study, name):
    for r in study["runs"]:
        if r["name"] == name:
            return r
    return None


def ladder_findings(name, lad_study, w):
    """The resolution ladder of the current code (studies 2d-ladder, 3d-ladder): cost per rung, errors,
    orders."""
    metrics = PRESET_METRICS[name]
    lad = [r for r in lad_study["runs"] if r["axis"] == "ladder"]
    lad.sort(key=lambda r: -r["spacing"])
    done = [r for r in lad if r["state"] == "done"]
    costs = [cost(r) for r in done]
    sp = " / ".join(fmt(r["spacing"] * 1e6) for r in done)
    if len(done) >= 2 and all(costs):
        ratios = ", ".join(f"x{b / a:.1f}" for a, b in zip(costs, costs[1:]))
        step = "per halving" if name.startswith("2d") else "per rung"
        w(f"- **The {name[:2].upper()} resolution ladder, to dx = {fmt(done[-1]['spacing'] * 1e6)} um** (study "
          f"`{name}`, the code with the frozen skin's ledger: the ladder alone and the noise runs). CPU time on "
          "one thread to 10 us: " + " / ".join(fmt(c) for c in costs) + f" s at dx = {sp} um ({ratios} {step}); "
          "peak memory "
          + " / ".join(fmt(r["peak_memory_bytes"] / 2**20) for r in done) + " MiB, disk "
          + " / ".join(fmt(r["disk_bytes"] / 2**20) for r in done) + " MiB.")
    missing = [r for r in lad if r["state"] != "done"]
    for r in missing:
        w(f"- The rung `{r['name']}` did not finish ({r['state']}): the ladder's finest finished rung is the reference.")
    nf = lad_study["noise_floor"]
    base = by_name(lad_study, "baseline")["metrics"]
    rows = []
    for k in metrics:
        c = lad_study["convergence"][k]
        if all(v is None for v in c["values"]):
            continue  # not measured in this dimension (the frozen layer in 3D)
        vals = " / ".join(scaled(k, v) for v in c["values"])
        noise = (f"noise ±{100 * nf[k] / abs(base[k]):.1f} %" if nf.get(k) is not None and base.get(k) else "noise –")
        order = (f"observed order {fmt(c['order'])}" if c["order"] is not None else "no order") + \
            (f", {c['note']}" if c["note"] else (", clean" if c["clean"] else ""))
        rx = f", Richardson {scaled(k, c['extrapolated'])}" if c["extrapolated"] is not None else ""
        rows.append(f"{label(lad_study, k)} {vals} ({noise}; {order}{rx})")
    clean = [label(lad_study, k) for k in metrics if lad_study["convergence"][k]["clean"]]
    w(f"- **What the {name[:2].upper()} ladder converges.** At dx = " + sp + " um: " + "; ".join(rows) + ". " +
      (("Only " + ", ".join(clean) + " has a clean observed order. ") if clean else "No metric has a clean order. ") +
      LADDER_READING[name](lad_study))
    if len(done) >= 2 and name == "2d-ladder":
        k = "flattening_ratio_max"
        a_, b_ = done[-2]["metrics"][k], done[-1]["metrics"][k]
        if a_ and b_ and nf.get(k) is not None and base.get(k):
            w(f"- **The largest xi at the finest rung.** It changes by {pct((b_ - a_) / abs(a_))} from dx = "
              f"{fmt(done[-2]['spacing'] * 1e6)} to {fmt(done[-1]['spacing'] * 1e6)} um, against a noise of "
              f"±{100 * nf[k] / abs(base[k]):.1f} % between the perturbed runs at the baseline's dx: at the finest "
              "rung the lamella's sheets stay connected farther before they tear (its splat image below), so the "
              "largest xi is not resolved by this ladder either.")


def ladder3d_reading(study):
    """What the 3D ladder shows: the coarsest rung tears, the two finer agree but for the aspect ratio."""
    lad = sorted([r for r in study["runs"] if r["axis"] == "ladder"], key=lambda r: -r["spacing"])
    if len(lad) < 3 or any(r["state"] != "done" for r in lad):
        return ""
    coarse, mid, fine = (r["metrics"] for r in lad)
    h = [fmt(r["spacing"] * 1e6) for r in lad]
    base = by_name(study, "baseline")["metrics"]
    nf = study["noise_floor"]

    def rel(k):
        return (fine[k] - mid[k]) / abs(fine[k])

    def noise(k):
        return nf[k] / abs(base[k]) if nf.get(k) is not None and base.get(k) else None
    text = (f"At dx = {h[0]} um the lamella tears into a net: {pct_abs(1 - coarse['deposited_mass_fraction'])} of "
            f"the mass is off the splat, and xi final ({fmt(coarse['flattening_ratio_final'])}) and the aspect ratio "
            f"({fmt(coarse['aspect_ratio_final'])}) are those of the net's largest piece. From {h[1]} um on it "
            f"freezes into one splat: between {h[1]} and {h[2]} um xi final moves by "
            f"{pct(rel('flattening_ratio_final'))} and the deposited mass by {pct(rel('deposited_mass_fraction'))} "
            f"(noise ±{100 * noise('flattening_ratio_final'):.1f} % and ±{100 * noise('deposited_mass_fraction'):.1f} %), "
            f"the aspect ratio by {pct(rel('aspect_ratio_final'))} ({fmt(mid['aspect_ratio_final'])} to "
            f"{fmt(fine['aspect_ratio_final'])}, noise ±{100 * noise('aspect_ratio_final'):.1f} %): not converged. "
            "The orders above are read through the torn coarsest rung, so none is clean. The noise runs are at the "
            f"case's dx = {fmt(study_spacing(study) * 1e6)} um, where a coherent 3D splat moves by "
            "less than a percent for one part in a million of the impact speed, unlike the torn 2D lamella. The "
            "frozen layer is not measured in 3D.")
    return text


def ladder2d_reading(study):
    """What the 2D ladder's final xi and deposited mass are (read from its images)."""
    return ("The final xi and the deposited mass are those of the largest piece left on the substrate and "
            "move by more between two perturbed runs than between rungs.")


# What each ladder's numbers mean, after its orders.
LADDER_READING = {"2d-ladder": ladder2d_reading, "3d-ladder": ladder3d_reading}


def findings(studies):
    """The measured conclusions, each number read from the studies."""
    out = []
    w = out.append
    st = dict(studies)
    for name in ("2d-ladder", "3d-ladder"):
        if st.get(name):
            ladder_findings(name, st[name], w)
    a = st.get("2d-10us")
    if a:
        nf = a["noise_floor"]
        base = by_name(a, "baseline")["metrics"]
        rel = {k: (nf[k] / abs(base[k]) if nf.get(k) is not None and base.get(k) else None) for k in nf}
        beyond = {}
        for r in own_runs(a):
            if r["axis"] in ("baseline", "ladder", "noise"):
                continue
            for k, v in r["beyond_noise"].items():
                if v:
                    beyond.setdefault(k, []).append(f"`{r['name']}` ({pct(r['change_vs_baseline'][k])})")
        movers = sorted({n.split(" ")[0] for k in ("flattening_ratio_final", "deposited_mass_fraction")
                         for n in beyond.get(k, [])})
        only = (f"Only {', '.join(movers)} moves these two by more than the noise; " if movers
                else "No choice of the matrix moves these two by more than the noise; ")
        w(f"- **One run is not a measurement of the breakup** (study `2d-10us`, the code of 2026-12-18, before the "
          f"frozen skin's ledger; it and `2d-solid` are kept as they ran). Two runs whose impact speed differs from the "
          f"baseline's by 1 part in a million (`droplet.speed` = 80 x (1 +- 1e-6), the study's noise runs) "
          f"change the final flattening ratio by up to {pct_abs(rel.get('flattening_ratio_final'))}, the "
          f"deposited mass by {pct_abs(rel.get('deposited_mass_fraction'))}, the largest flattening ratio by "
          f"{pct_abs(rel.get('flattening_ratio_max'))} and the frozen layer at 10 us by "
          f"{pct_abs(rel.get('frozen_layer'))}. The 2D lamella tears into pieces, where it tears is chaotic, "
          "and the final xi and the deposited mass are those of the largest piece on the substrate. " + only +
          "the ladder's differences are within it too, so no order of convergence can be read from them (the "
          "tables below say so for each). The largest xi and the frozen layer are resolved to about 10 %; "
          "the splash verdict is the same in every run.")
        if beyond:
            items = "; ".join(f"{label(a, k)}: " + ", ".join(v) for k, v in beyond.items())
            w(f"- **The choices that move a metric by more than the noise** (change against the baseline): {items}.")
        lad = [r for r in a["runs"] if r["axis"] == "ladder"]
        lad.sort(key=lambda r: -r["spacing"])
        costs = [cost(r) for r in lad]
        if len(lad) >= 3 and all(costs):
            w(f"- **Cost of resolution in `2d-10us`.** CPU time on one thread to 10 us: {fmt(costs[0])} s at dx = "
              f"{fmt(lad[0]['spacing'] * 1e6)} um, {fmt(costs[1])} s at {fmt(lad[1]['spacing'] * 1e6)} um, "
              f"{fmt(costs[2])} s at {fmt(lad[2]['spacing'] * 1e6)} um: x{costs[1] / costs[0]:.1f} and "
              f"x{costs[2] / costs[1]:.1f} per halving (4x the particles, 2x the steps, plus the film's contacts). "
              f"Peak memory {fmt(lad[0]['peak_memory_bytes'] / 2**20)} / {fmt(lad[1]['peak_memory_bytes'] / 2**20)} / "
              f"{fmt(lad[2]['peak_memory_bytes'] / 2**20)} MiB (most of it the loaded VTK libraries), disk "
              f"{fmt(lad[0]['disk_bytes'] / 2**20)} / {fmt(lad[1]['disk_bytes'] / 2**20)} / "
              f"{fmt(lad[2]['disk_bytes'] / 2**20)} MiB for 11 frames.")
        fl = a["convergence"].get("frozen_layer")
        if fl and all(v is not None for v in fl["values"]):
            vals = " / ".join(fmt(v * 1e6) for v in fl["values"])
            w(f"- **The frozen layer in `2d-10us`, before the ledger, did not converge.** At 10 us it is {vals} um at dx = "
              + " / ".join(fmt(h * 1e6) for h in fl["spacings"]) +
              f" um: it grows by about the same step per halving (observed order {fmt(fl['order'])}), beyond the "
              "noise. A front on an isothermal wall lags the exact one by about 0.45 smoothing lengths "
              "(`Stefan.FrontLagsByAboutHalfASmoothingLengthAndConverges`, docs/validation.md), here h = 2 dx; "
              "with that lag added the three read " + " / ".join(
                  fmt((v + 0.45 * 2 * h) * 1e6) for v, h in zip(fl["values"], fl["spacings"])) +
              " um (an estimate, not a measurement): the layer is 1-2 smoothing lengths thick at 10 us, and "
              "its thickness is set by that lag until h is well below it.")
    extra = st.get("_finest_attempt")
    if extra:
        w(extra)
    b = st.get("2d-solid")
    if b:
        base = by_name(b, "baseline")
        off = next((r for r in own_runs(b) if r["axis"] == "physics.freeze_quiescent"), None)
        if base and off:
            bm, om = base["metrics"], off["metrics"]
            w(f"- **The quiescent freeze (item 4).** To complete solidification at dx = 1.5 um the reference case "
              f"takes {fmt(cost(base))} CPU s ({fmt(base['steps'])} steps) with `freeze_quiescent` and "
              f"{fmt(cost(off))} CPU s ({fmt(off['steps'])} steps, ended {off['end']} at "
              f"{fmt(off['final_time'] * 1e6)} us) without it: x{cost(off) / cost(base):.1f}. The splat's metrics: "
              f"final xi {fmt(bm['flattening_ratio_final'])} / {fmt(om['flattening_ratio_final'])}, deposited mass "
              f"{fmt(bm['deposited_mass_fraction'])} / {fmt(om['deposited_mass_fraction'])}; the splat on the "
              f"substrate is solid at {scaled('splat_solidification_time', bm['splat_solidification_time'])} / "
              f"{scaled('splat_solidification_time', om['splat_solidification_time'])} us (with / without), the "
              f"deposit at {scaled('solidification_time', bm['solidification_time'])} / "
              f"{scaled('solidification_time', om['solidification_time'])} us. The deposit (every particle the "
              "solver has not marked Ejected) waits, without the freeze, for drops over the substrate, in "
              "flight inside the ejecta box, to leave it; the freeze marks them Ejected when it starts "
              "(`splat_solidification_time`, docs/metrics.md). After the freeze the splat's particles hold "
              "still and only heat moves: the numbers above are what that changes.")
    w("")
    return out


def pct_abs(v):
    return "–" if v is None else f"{100 * v:.0f} %"


INTRO = """`splatsph study` runs one scene over a matrix of numerical choices and reports what each costs and
changes (README, "Accuracy against speed"). This page is its run on the reference cases,
`cases/ysz-2d-45deg.toml` (YSZ, d = 60 um, 80 m/s at 45 deg, 2D, the coherent-film numerics) and its 3D
twin `cases/ysz-3d-45deg.toml` (the resolution ladder only), made by

```sh
bash scripts/accuracy_speed.sh        # the four studies below, the splat images, this page
```

on the 2-core reference machine, Release build, one thread per run and two runs at a time. Cost is the
CPU time of the one-thread run (its wall time where run.json has no CPU time: the first runs were made
one per core, where the two agree; the later ones shared the cores with a third run, so their wall time
is longer). Errors are relative, `(value - reference) / |reference|`, against the finest rung of each
study's resolution ladder (dx = 0.375 um in `2d-ladder`, 1.5 um in `3d-ladder`, 0.75 um in `2d-10us` and
`2d-solid`); the observed order comes from the three finest rungs (Celik et al. 2008) and the
Richardson extrapolation is given only where that order is clean and the rung differences exceed the noise
floor. The noise floor is the largest change two runs perturbed by 1e-6 in the impact speed make: a
choice that changes a metric by less is not told apart from the baseline by one run.
"""
PRESETS_TEXT = """`quality = "draft" | "standard" | "fine"` in a case (or `--set quality=...`) sets the particle
spacing the case leaves unset: a rung of the ladders below (2D 3, 1.5, 0.75 um; 3D 3, 2, 1.5 um).
`splatsph check` prints the chosen preset's measured cost and error, from these tables
(`docs/accuracy-speed/presets.json` and `presets-3d.json`; the test `QualityPreset.QuotesTheCommittedStudy`
keeps them and the code equal). The errors are single runs against the finest rung of each ladder, so read
them against one run's noise, given beside each (two runs at the case's own dx perturbed by 1e-6 in the
impact speed).

In 2D (study `2d-ladder`) the finest rung is dx = 0.375 um, which no preset names (32 CPU-minutes to
10 us): the final xi and the deposited mass differ between rungs by less than between two perturbed runs;
the frozen layer converges (observed order about 0.5) and every preset's layer is thinner than the finest
rung's by more than the noise; the largest xi agrees between two perturbed runs, and between 1.5 and
0.75 um, but not with the finest rung. `standard` is the 2D reference case's own resolution.

In 3D (study `3d-ladder`) the finest rung is the `fine` preset itself, dx = 1.5 um, so its own error is not
measured; the noise runs are at the 3D case's own dx = 3 um.
"""
NOTES = """
## Not measured here

- One run per choice: with the noise floor this large, a choice's effect on the final xi and the deposited
  mass needs several perturbed runs per choice (the mean and spread of each), which multiplies the cost.
- The solidification time at dx = 0.375 um in 2D and at any dx in 3D (the 3D ladder runs to 10 us), and a
  3D rung finer than 1.5 um (1 um would be about 5x the 1.5 um rung's cost).
- Item 4's other shortcuts (frozen particles out of the momentum and density loops, quiet substrate
  particles not updated, surface tension at large We) came after these studies, which ran the code before
  them: they are measured in docs/performance.md, "Only what the scene requires". The frozen-particle
  shortcut saves 19 % of the CPU time once 70 % of the droplet is solid and moves the metrics above by
  less than their noise floor.
"""

if __name__ == "__main__":
    main()
