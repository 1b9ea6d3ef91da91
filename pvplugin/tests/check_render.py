"""Rendered PNGs have the requested size, show each phase in its colour, a scale bar and a montage.

    pvpython check_render.py SPLAT_RENDER RUN.pvd OUTDIR [--expect-phases all|any] [--views side,section]

Runs the `splat-render` launcher (which must find a display: run this under xvfb-run) with flat
shading, then reads the PNGs back:
  * every frame is exactly the requested WxH, the montage is columns*W x rows*H;
  * pixels of each phase colour (from the shipped preset, within a small tolerance) are counted:
    with --expect-phases all every frame of the section view shows each phase on at least
    MIN_PIXELS pixels; the liquid area falls and the solid area grows from the first to the last
    frame when the run's phase mass fractions do (so the colours are not swapped);
  * the scale bar is a horizontal dark run (full width at half maximum) of scale_bar_m / metres_per_pixel pixels (+-3) in the
    bottom band;
  * in the side view the substrate is one flat band of its colour, without gaps between the wall
    particles (which drew a moire in the top view);
  * the temperature colouring gives the same size and a different image.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

WIDTH, HEIGHT = 360, 240
MIN_PIXELS = 40      # a few particle discs at this size
TOLERANCE = 8        # per channel, out of 255 (edges are blended)
SUBSTRATE = (140, 140, 140)  # splat_scene.SUBSTRATE_COLOR, 0.55 of 255
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def read_png(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[::-1]  # row 0 = top
    return a[:, :, :3].astype(int)


def phase_colours(preset_path):
    with open(preset_path) as f:
        c = json.load(f)[0]["IndexedColors"]
    return [np.array([round(255 * v) for v in c[3 * k:3 * k + 3]]) for k in range(3)]


def count(img, rgb):
    return int(np.sum(np.all(np.abs(img - rgb) <= TOLERANCE, axis=2)))


def substrate_coverage(img):
    """Share of substrate-coloured pixels inside the substrate band's rows (the rows where that colour
    spans a fifth of the width, their first and last left out), each row from its first to its last
    such pixel."""
    sub = np.all(np.abs(img[..., :3].astype(int) - np.array(SUBSTRATE)) <= TOLERANCE, axis=2)
    rows = np.nonzero(sub.sum(axis=1) > 0.2 * img.shape[1])[0][1:-1]
    if len(rows) == 0:
        return 0.0
    shares = []
    for r in rows:
        cols = np.nonzero(sub[r])[0]
        shares.append(sub[r, cols[0]:cols[-1] + 1].mean())
    return float(np.mean(shares))


def render(launcher, run, out, color, views, extra=()):
    cmd = [launcher, run, "-o", out, "--views", views, "--color", color, "--size", "%dx%d" % (WIDTH, HEIGHT),
           "--shading", "flat", "--no-movie", "--montage-times", "auto"] + list(extra)
    print("+ " + " ".join(cmd))
    res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    print(res.stdout)
    check(res.returncode == 0, "splat-render --color %s exits 0 (got %d)" % (color, res.returncode))
    with open(os.path.join(out, "render.json")) as f:
        return json.load(f)


def scale_bar_run(img):
    """Length in pixels of the scale bar: the longest horizontal run of pixels darker than half
    tone in the bottom 13 % of the image (the full width at half maximum, so that antialiased ends
    count as the renderer's coverage says)."""
    band = img[int(0.87 * img.shape[0]):]
    dark = np.all(band < 128, axis=2)
    best = 0
    for row in dark:
        run = longest = 0
        for v in row:
            run = run + 1 if v else 0
            longest = max(longest, run)
        best = max(best, longest)
    return best


def main():
    p = argparse.ArgumentParser()
    p.add_argument("launcher")
    p.add_argument("run")
    p.add_argument("out")
    p.add_argument("--expect-phases", choices=("all", "any"), default="all")
    p.add_argument("--views", default="side,section,oblique")
    a = p.parse_args()
    preset = os.path.join(os.path.dirname(os.path.abspath(a.launcher)), "..", "presets", "SplatSPH_Phase.json")
    colours = phase_colours(preset)
    manifest = render(a.launcher, a.run, os.path.join(a.out, "phase"), "phase", a.views)
    views = list(manifest["views"])
    check(len(manifest["frames"]) >= 2, "%d frames rendered" % len(manifest["frames"]))
    counts = {}
    for fr in manifest["frames"]:
        for view, path in fr["files"].items():
            img = read_png(path)
            check(img.shape[:2] == (HEIGHT, WIDTH), "%s is %dx%d" % (os.path.basename(os.path.dirname(path)) + "/" +
                                                                     os.path.basename(path), img.shape[1], img.shape[0]))
            counts[(view, fr["index"])] = [count(img, c) for c in colours]
    section = "section" if "section" in views else views[0]
    idx = [fr["index"] for fr in manifest["frames"]]
    for i in idx:
        c = counts[(section, i)]
        label = "%s frame %d: solid/mushy/liquid pixels %s" % (section, i, c)
        if a.expect_phases == "all":
            check(min(c) >= MIN_PIXELS, label + " each >= %d" % MIN_PIXELS)
        else:
            check(max(c) >= MIN_PIXELS, label + " some phase >= %d" % MIN_PIXELS)
    first, last = counts[(section, idx[0])], counts[(section, idx[-1])]
    diag = os.path.join(os.path.dirname(a.run), "diagnostics.csv")
    if a.expect_phases == "all" and os.path.isfile(diag):
        d = np.genfromtxt(diag, delimiter=",", names=True)
        if d["liquid_fraction"][-1] < d["liquid_fraction"][0] and d["solid_fraction"][-1] > d["solid_fraction"][0]:
            check(last[2] < first[2], "liquid area shrinks (%d -> %d px) as the liquid fraction falls" % (first[2], last[2]))
            check(last[0] > first[0], "solid area grows (%d -> %d px) as the solid fraction rises" % (first[0], last[0]))
    for view in views:
        info = manifest["views"][view]
        want = info["scale_bar_m"] / info["metres_per_pixel"]
        got = scale_bar_run(read_png(manifest["frames"][0]["files"][view]))
        check(abs(got - want) <= 3, "%s: scale bar %s is %d px (expected %.1f)" % (view, info["scale_bar_label"], got, want))
        m = manifest["montages"].get(view)
        check(m is not None and os.path.isfile(m["file"]), "%s: montage written" % view)
        if m:
            n = len(m["indices"])
            cols = min(3, n)
            rows = (n + cols - 1) // cols
            shape = read_png(m["file"]).shape[:2]
            check(shape == (rows * HEIGHT, cols * WIDTH), "%s: montage of %d panels is %dx%d" % (view, n, shape[1], shape[0]))
    if "side" in views:
        cov = substrate_coverage(read_png(manifest["frames"][0]["files"]["side"]))
        check(cov >= 0.98, "side: the substrate band is %.1f %% its flat colour (>= 98 %%: no gaps)" % (100 * cov))
    temp = render(a.launcher, a.run, os.path.join(a.out, "temperature"), "temperature", views[0])
    t_img = read_png(temp["frames"][0]["files"][views[0]])
    p_img = read_png(manifest["frames"][0]["files"][views[0]])
    check(t_img.shape == p_img.shape, "temperature image has the same size")
    check(np.mean(np.any(t_img != p_img, axis=2)) > 0.005, "temperature colouring differs from phase colouring")
    lo, hi = temp["temperature_range"]
    check(hi - lo >= 1.0, "default temperature range %.6g..%.6g K spans at least 1 K (not round-off noise)" % (lo, hi))
    # --temperature-range must reach the colour map (ParaView's ColorBy used to rescale it to the data).
    narrow = render(a.launcher, a.run, os.path.join(a.out, "temperature-narrow"), "temperature", views[0],
                    ["--temperature-range", "%.17g" % (hi + 1000.0), "%.17g" % (hi + 2000.0)])
    check(narrow["temperature_range"] == [hi + 1000.0, hi + 2000.0], "--temperature-range is recorded")
    n_img = read_png(narrow["frames"][0]["files"][views[0]])
    check(np.mean(np.any(n_img != t_img, axis=2)) > 0.001,
          "--temperature-range above every particle changes the colours (every droplet particle at the map's bottom)")
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
