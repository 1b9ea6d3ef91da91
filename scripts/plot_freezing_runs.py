"""Side views of 2D impact runs, fluid coloured by liquid fraction, the frozen skin on the substrate.

pvpython scripts/plot_freezing_runs.py OUT.png LABEL:RUN_DIR:TIME_US [...] [--x=X0,X1] [--z=Z0,Z1] [--plan]

One panel per LABEL:RUN_DIR:TIME_US (the frame of RUN_DIR/frames nearest TIME_US, microseconds). Dark
particles are solid (liquid fraction 0); the green marks under the fluid are substrate cells holding a
frozen skin (physics.contact_freezing = "skin", the FrozenSkin array). Needs matplotlib
(python3-matplotlib, installed by scripts/setup.sh). --plan: a 3D run seen from above (x-y; --z then
limits y), the fluid drawn top-down so the uppermost particle shows. docs/physics-models.md, "Freezing at the contact".
"""
import glob
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402


def frame_near(run_dir, t_us):
    """The frame file whose time (from the run's .pvd index) is nearest t_us, and that time."""
    pvd = glob.glob(run_dir + "/*.pvd")
    if not pvd:
        sys.exit("plot_freezing_runs: no .pvd in " + run_dir)
    entries = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', open(pvd[0]).read())
    t, f = min(((float(a) * 1e6, b) for a, b in entries), key=lambda e: abs(e[0] - t_us))
    return run_dir + "/" + f, t


def main(argv):
    xl, zl, specs, plan = (-350.0, 850.0), (-3.0, 40.0), [], False
    for a in argv[2:]:
        if a == "--plan":
            plan = True
            continue
        if a.startswith("--x="):
            xl = tuple(float(v) for v in a[4:].split(","))
        elif a.startswith("--z="):
            zl = tuple(float(v) for v in a[4:].split(","))
        else:
            specs.append(a.split(":"))
    if len(argv) < 3 or not specs:
        sys.exit(__doc__)
    panel = 12.0 * (zl[1] - zl[0]) / (xl[1] - xl[0]) + 0.45  # inches: the equal-aspect strip and its title
    fig, axs = plt.subplots(len(specs), 1, figsize=(13, panel * len(specs) + 0.4), constrained_layout=True)
    axs = axs if len(specs) > 1 else [axs]
    sc = None
    for ax, (label, run_dir, t_us) in zip(axs, specs):
        fn, t = frame_near(run_dir, float(t_us))
        r = vtkXMLPolyDataReader()
        r.SetFileName(fn)
        r.Update()
        pd = r.GetOutput()
        x = vtk_to_numpy(pd.GetPoints().GetData()) * 1e6
        arr = lambda n: vtk_to_numpy(pd.GetPointData().GetArray(n)) if pd.GetPointData().GetArray(n) else None
        fluid = arr("Kind") == 0
        if plan:
            order = fluid.nonzero()[0][x[fluid, 2].argsort()]  # lowest first: the top of the splat is drawn last
            sc = ax.scatter(x[order, 0], x[order, 1], s=1.0, c=arr("LiquidFraction")[order], cmap="plasma", vmin=0, vmax=1)
            ax.set_aspect("equal")
            ax.set_xlim(*xl)
            ax.set_ylim(*zl)
            ax.set_title("%s, t = %.1f us (seen from above)" % (label, t), fontsize=8)
            ax.tick_params(labelsize=7)
            continue
        sc = ax.scatter(x[fluid, 0], x[fluid, 2], s=0.6, c=arr("LiquidFraction")[fluid], cmap="plasma", vmin=0, vmax=1)
        top = (~fluid) & (x[:, 2] > -1.5)
        ax.scatter(x[top, 0], 0 * x[top, 0] - 1.0, s=0.4, c="0.75")
        skin = arr("FrozenSkin")
        if skin is not None:
            held = top & (skin > 0)
            ax.scatter(x[held, 0], 0 * x[held, 0] - 1.0, s=2, c=skin[held] * 1e6, cmap="Greens", vmin=0, vmax=1.5)
        ax.set_aspect("equal")
        ax.set_xlim(*xl)
        ax.set_ylim(*zl)
        ax.set_title("%s, t = %.1f us" % (label, t), fontsize=8)
        ax.tick_params(labelsize=7)
    axs[-1].set_xlabel("x (um)", fontsize=8)
    fig.colorbar(sc, ax=axs, fraction=0.01, pad=0.005, aspect=40, label="liquid fraction")
    fig.savefig(argv[1], dpi=90, bbox_inches="tight")


if __name__ == "__main__":
    main(sys.argv)
