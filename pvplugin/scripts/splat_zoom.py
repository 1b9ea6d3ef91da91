"""A zoomed side view of a 2D run at chosen times: fluid particles coloured by phase over the substrate.

The renderer (splat_render.py) frames every droplet particle in equal aspect; a 2D splat is then a few pixels
high. This draws a window of it with matplotlib, for figures (docs/images/ysz-2d-45deg-splat.png):
  pvpython pvplugin/scripts/splat_zoom.py RUN.pvd OUT.png --times 0,1,2,5,10,94 --x=-150,700 --z=-5,60
"""
import argparse
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

PHASE_COLOURS = {0: "#3b4a6b", 1: "#c8c8c8", 2: "#cc5a3c"}  # solid, mushy, liquid (as the renderer)


def frames(pvd):
    text = open(pvd).read()
    entries = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)
    base = os.path.dirname(os.path.abspath(pvd))
    return [(float(t), os.path.join(base, f)) for t, f in entries]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("pvd")
    ap.add_argument("png")
    ap.add_argument("--times", default="0,1,2,5,10", help="times in us (nearest frames)")
    ap.add_argument("--x", default="-150,650", help="x window in um")
    ap.add_argument("--z", default="-5,60", help="z window in um")
    a = ap.parse_args()
    x0, x1 = (float(v) for v in a.x.split(","))
    z0, z1 = (float(v) for v in a.z.split(","))
    fs = frames(a.pvd)
    times = [float(t) for t in a.times.split(",")]
    fig, axs = plt.subplots(len(times), 1, figsize=(12, 1.6 * len(times)), squeeze=False)
    for ax, t in zip(axs[:, 0], times):
        tf, path = min(fs, key=lambda e: abs(e[0] * 1e6 - t))
        r = vtkXMLPolyDataReader()
        r.SetFileName(path)
        r.Update()
        pd = r.GetOutput()
        x = vtk_to_numpy(pd.GetPoints().GetData()) * 1e6
        kind = vtk_to_numpy(pd.GetPointData().GetArray("Kind"))
        phase = vtk_to_numpy(pd.GetPointData().GetArray("Phase"))
        wall = kind != 0
        ax.scatter(x[wall, 0], x[wall, 2], s=0.4, c="0.75", linewidths=0)
        for p, colour in PHASE_COLOURS.items():
            sel = (kind == 0) & (phase == p)
            ax.scatter(x[sel, 0], x[sel, 2], s=2.0, c=colour, linewidths=0)
        ax.set_xlim(x0, x1)
        ax.set_ylim(z0, z1)
        ax.set_aspect("equal")
        ax.text(0.005, 0.8, "t = %.1f us" % (tf * 1e6), transform=ax.transAxes, fontsize=8)
        ax.tick_params(labelsize=7)
    axs[-1, 0].set_xlabel("x [um]  (solid: dark, mushy: grey, liquid: red)", fontsize=8)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)
    print("wrote", a.png)


if __name__ == "__main__":
    main()
