"""Plots of SplatSPH runs against time (matplotlib; run by `splatsph metrics --plot` and `splatsph compare`).

    /usr/bin/python3 splat_plots.py PLOT_INPUTS.json

PLOT_INPUTS.json (written by the command, solver/app/RunPlots.h) lists the runs: each run's metrics
table (`splatsph metrics`), its diagnostics.csv, dimension, the flattening correlation that applies and
the Neumann front of its material. Writes into the "output" folder:
  flattening.png  flattening ratio xi = D/d of the main splat, with the correlation (3D) as a line
  mass.png        deposited (1 - ejected) and ejected mass fractions
  phases.png      solid / mushy / liquid mass fractions
  front.png       frozen-layer (front) height, mean with min-max band, and the Neumann solution
  speed.png       largest fluid speed (diagnostics.csv)
  energy.png      kinetic energy, internal energy and substrate heat change, total change (diagnostics.csv)
  plots.json      every file and the exact series drawn in it, as drawn (times in s, heights in µm;
                  tests compare them with the tables)
Exit codes: 0 done; 2 bad input (names the file); 3 matplotlib missing or the folder not writable.
"""
import csv
import json
import math
import os
import sys

EXIT_INPUT, EXIT_OUTPUT = 2, 3


class PlotError(Exception):
    def __init__(self, message, code=EXIT_INPUT):
        super().__init__(message)
        self.code = code


def read_table(path, what):
    """Columns of a CSV as lists of floats (empty cells: NaN)."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise PlotError("%s '%s' cannot be read: %s" % (what, path, e.strerror or e))
    if len(rows) < 2:
        raise PlotError("%s '%s' has no rows" % (what, path))
    names = rows[0]
    cols = {n: [] for n in names}
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(names):
            raise PlotError("%s '%s' line %d has %d fields, the header %d" % (what, path, line, len(row), len(names)))
        for n, v in zip(names, row):
            try:
                cols[n].append(float(v) if v != "" else float("nan"))
            except ValueError:
                raise PlotError("%s '%s' line %d: '%s' in column %s is not a number" % (what, path, line, v, n))
    return cols


def need(cols, names, path):
    for n in names:
        if n not in cols:
            raise PlotError("'%s' has no column %s" % (path, n))


def us(ts):
    return [1e6 * t for t in ts]


class Figure:
    """One plot file: series are drawn and recorded for plots.json."""

    def __init__(self, plt, name, title, ylabel):
        self.plt, self.name = plt, name
        self.fig, self.ax = plt.subplots(figsize=(7.5, 4.2), dpi=120)
        self.ax.set_title(title, fontsize=11)
        self.ax.set_xlabel("t (µs)")
        self.ax.set_ylabel(ylabel)
        self.ax.grid(True, alpha=0.3)
        self.series = []
        self.notes = []

    def line(self, run, quantity, t, y, label, **style):
        self.ax.plot(us(t), y, label=label, **style)
        self.series.append({"run": run, "quantity": quantity, "time": t, "values": y})

    def note(self, text):
        if text and text not in self.notes:
            self.notes.append(text)

    def save(self, folder):
        if self.notes:
            self.ax.text(0.01, 0.01, "\n".join(self.notes), transform=self.ax.transAxes, fontsize=7.5,
                         va="bottom", ha="left", color="0.3")
        if self.ax.get_legend_handles_labels()[0]:
            self.ax.legend(fontsize=7.5, loc="best")
        path = os.path.join(folder, self.name + ".png")
        self.fig.tight_layout()
        self.fig.savefig(path)
        self.plt.close(self.fig)
        return path


def finite(v):
    return [x if math.isfinite(x) else None for x in v]


def main(argv):
    if len(argv) != 2:
        raise PlotError("usage: splat_plots.py PLOT_INPUTS.json")
    try:
        with open(argv[1]) as f:
            inputs = json.load(f)
    except (OSError, ValueError) as e:
        raise PlotError("plot inputs '%s' cannot be read: %s" % (argv[1], e))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise PlotError("the plots need matplotlib: apt-get install python3-matplotlib "
                        "(bash scripts/setup.sh installs it)", EXIT_OUTPUT)
    folder = inputs["output"]
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as e:
        raise PlotError("cannot create the plot folder %s: %s" % (folder, e.strerror or e), EXIT_OUTPUT)
    runs = inputs["runs"]
    many = len(runs) > 1
    figs = {
        "flattening": Figure(plt, "flattening", "Flattening ratio of the main splat", "ξ = D / d"),
        "mass": Figure(plt, "mass", "Deposited and ejected mass", "mass fraction of the droplet"),
        "phases": Figure(plt, "phases", "Phases", "mass fraction of the droplet"),
        "front": Figure(plt, "front", "Frozen layer (liquid-fraction 0.5 front) over the substrate", "height (µm)"),
        "speed": Figure(plt, "speed", "Largest fluid speed", "speed (m/s)"),
        "energy": Figure(plt, "energy", "Energy budget (change since t = 0)", "energy (J, per m of depth in 2D)"),
    }
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, run in enumerate(runs):
        label = run["label"]
        col = colours[k % len(colours)]
        pre = label + ": " if many else ""
        m = read_table(run["metrics_csv"], "metrics table")
        need(m, ["Time", "FlatteningRatio", "EjectedMassFraction", "SolidMassFraction", "MushyMassFraction",
                 "LiquidMassFraction", "FrontHeightMean", "FrontHeightMin", "FrontHeightMax"], run["metrics_csv"])
        t = m["Time"]
        f = figs["flattening"]
        f.line(label, "FlatteningRatio", t, finite(m["FlatteningRatio"]), pre + "SPH" if many else "SPH", color=col)
        if run.get("correlation"):
            c = run["correlation"]
            f.ax.axhline(c["value"], color=col, ls="--", lw=1, label=(pre + c["label"]))
        f.note(run.get("correlation_note", ""))
        f = figs["mass"]
        ej = m["EjectedMassFraction"]
        f.line(label, "DepositedMassFraction", t, finite([1.0 - x for x in ej]), pre + "deposited", color=col)
        f.line(label, "EjectedMassFraction", t, finite(ej), pre + "ejected", color=col, ls="--")
        f = figs["phases"]
        for q, ls in (("SolidMassFraction", "-"), ("MushyMassFraction", ":"), ("LiquidMassFraction", "--")):
            f.line(label, q, t, finite(m[q]), pre + q.replace("MassFraction", "").lower(), color=col, ls=ls)
        f = figs["front"]
        f.line(label, "FrontHeightMean", t, finite([1e6 * x for x in m["FrontHeightMean"]]), pre + "SPH mean",
               color=col)
        lo = [1e6 * x for x in m["FrontHeightMin"]]
        hi = [1e6 * x for x in m["FrontHeightMax"]]
        f.ax.fill_between(us(t), lo, hi, color=col, alpha=0.15, lw=0, label=pre + "SPH min-max")
        if run.get("neumann"):
            n = run["neumann"]
            tn = [x for x in t if x >= 0]
            s = [1e6 * 2 * n["lambda"] * math.sqrt(n["alpha_s"] * x) for x in tn]
            f.line(label, "NeumannFront", tn, s, pre + n["label"], color=col, ls="--", lw=1)
        f.note(run.get("neumann_note", ""))
        if run.get("diagnostics_csv"):
            d = read_table(run["diagnostics_csv"], "diagnostics")
            need(d, ["time", "max_speed", "kinetic_energy", "internal_energy", "total_energy", "substrate_heat"],
                 run["diagnostics_csv"])
            td = d["time"]
            figs["speed"].line(label, "max_speed", td, d["max_speed"], pre + "max speed" if many else "max speed",
                               color=col)
            f = figs["energy"]
            for q, ls in (("kinetic_energy", "-"), ("internal_energy", ":"), ("substrate_heat", "-."),
                          ("total_energy", "--")):
                v = [x - d[q][0] for x in d[q]]
                f.line(label, q, td, v, pre + q.replace("_", " "), color=col, ls=ls)
        else:
            figs["speed"].note("%sno diagnostics.csv beside the run" % pre)
            figs["energy"].note("%sno diagnostics.csv beside the run" % pre)
    files = {}
    try:
        for name, fig in figs.items():
            files[name] = fig.save(folder)
        record = {"files": files, "series": {name: fig.series for name, fig in figs.items()},
                  "notes": {name: fig.notes for name, fig in figs.items()}}
        with open(os.path.join(folder, "plots.json"), "w") as out:
            json.dump(record, out)
    except OSError as e:
        raise PlotError("cannot write the plots into %s: %s" % (folder, e.strerror or e), EXIT_OUTPUT)
    print("plots: %d files in %s (%s)" % (len(files), folder, ", ".join(os.path.basename(p) for p in files.values())))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except PlotError as e:
        print("error: plots: %s" % e, file=sys.stderr)
        sys.exit(e.code)
