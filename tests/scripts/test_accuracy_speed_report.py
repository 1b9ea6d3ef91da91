#!/usr/bin/env python3
"""scripts/accuracy_speed_report.py on studies: the presets' numbers, the noise floor and the run tables of
docs/accuracy-speed.md come from the studies' study.json (here the committed 2d-10us study, given as both
the 2D ladder the 2D presets quote and the 2d-10us study, with one number changed so that a report that
did not read it would show, and the committed 3d-ladder study for the 3D presets)."""
import json
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import accuracy_speed_report as ar  # noqa: E402


def main():
    with open(os.path.join(ROOT, "docs", "accuracy-speed", "2d-10us.json")) as f:
        study = json.load(f)
    study["case"] = os.path.join(os.path.abspath(ROOT), study["case"])
    base = next(r for r in study["runs"] if r["name"] == "baseline")
    base["wall_time_s"] = 123.456  # the draft/standard tables must show what the file says
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    with open(os.path.join(ROOT, "docs", "accuracy-speed", "3d-ladder.json")) as f:
        study3 = json.load(f)
    study3["case"] = os.path.join(os.path.abspath(ROOT), study3["case"])
    with tempfile.TemporaryDirectory() as tmp:
        dirs = []
        for name, st in (("2d-ladder", study), ("3d-ladder", study3), ("2d-10us", study)):
            dirs.append(os.path.join(tmp, name))
            os.makedirs(dirs[-1])
            with open(os.path.join(dirs[-1], "study.json"), "w") as f:
                json.dump(st, f)
        docs = os.path.join(tmp, "docs")
        sys.argv = ["accuracy_speed_report.py", docs] + dirs
        ar.main()
        md = open(os.path.join(docs, "accuracy-speed.md")).read()
        presets = json.load(open(os.path.join(docs, "accuracy-speed", "presets.json")))
        presets3 = json.load(open(os.path.join(docs, "accuracy-speed", "presets-3d.json")))
        kept = json.load(open(os.path.join(docs, "accuracy-speed", "2d-10us.json")))
    check(not kept["case"].startswith("/"), "the kept study names its case relative to the tree")
    by = {p["preset"]: p for p in presets["presets"]}
    check(set(by) == {"draft", "standard", "fine"}, "three presets")
    for name, run in (("draft", "spacing=3e-6"), ("standard", "spacing=1.5e-6"), ("fine", "spacing=0.75e-6")):
        r = next(x for x in study["runs"] if x["name"] == run)
        for k in ar.PRESET_METRICS["2d-ladder"]:
            check(by[name]["error_vs_finest"][k] == r["error_vs_finest"][k], f"{name} {k} error from the study")
    by3 = {p["preset"]: p for p in presets3["presets"]}
    for name, run in (("draft", "spacing=3e-6"), ("standard", "spacing=2e-6"), ("fine", "spacing=1.5e-6")):
        r = next(x for x in study3["runs"] if x["name"] == run)
        for k in ar.PRESET_METRICS["3d-ladder"]:
            check(by3[name]["error_vs_finest"][k] == r["error_vs_finest"][k], f"3D {name} {k} error from the study")
    check("aspect_ratio_final" in by3["standard"]["error_vs_finest"], "the 3D presets quote the aspect ratio")
    # The standard rung is the baseline's folder: its wall time is the baseline's.
    check("| baseline | 123 |" in md, "the run table shows the baseline's wall time from study.json")
    fl = study["noise_floor"]["flattening_ratio_final"] / abs(base["metrics"]["flattening_ratio_final"])
    check(f"change the final flattening ratio by up to {100 * fl:.0f} %" in md, "the noise floor from the study")
    for r in study["runs"]:
        check(f"| {r['name']}" in md, f"run {r['name']} in the table")
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        return 1
    print("accuracy-speed report: presets, noise floor and run tables come from study.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
