"""Example: scripted extraction of splat metrics from a SplatSPH run with the SplatSPH plugin.

    pvpython extract_metrics.py RUN.pvd -o metrics.csv [--plugin SplatSPH.so]

Loads the run, applies the plugin's filters at every time step and writes one CSV row per step:
the columns of `splatsph metrics` (Splat Metrics Over Time: D, flattening ratio, thickness,
phase fractions, front height, fragments, ...), with the same names and the same formatting
(17 significant digits, empty cell for NaN), followed by columns from the other filters:

  SectionXXMaxThickness, SectionYYMaxThickness   max of the thickness profile along X-X' / Y-Y', m
  SectionXXSlabParticles                         particles in the X-X' slab
  FrontPoints                                    points of the phase-front contour
  FragmentClusters                               droplet clusters (main splat + ejecta + debris)

The plugin is found from --plugin, $SPLAT_PLUGIN, or the build/install tree next to this file
(share/splatsph/examples -> lib/paraview-5.11/plugins/SplatSPH/SplatSPH.so).
"""
import argparse
import math
import os
import sys

from paraview import servermanager as sm
from paraview import simple as pv

HERE = os.path.dirname(os.path.abspath(__file__))
PLUGIN_RELATIVE = os.path.join("lib", "paraview-5.11", "plugins", "SplatSPH", "SplatSPH.so")


def find_plugin(explicit):
    for path in (explicit, os.environ.get("SPLAT_PLUGIN"),
                 os.path.normpath(os.path.join(HERE, "..", "..", "..", PLUGIN_RELATIVE))):
        if path and os.path.isfile(path):
            return path
    raise SystemExit("extract_metrics: SplatSPH plugin not found; pass --plugin PATH or set SPLAT_PLUGIN")


def table_columns(table):
    """{name: [values]} of a vtkTable, in column order."""
    out = {}
    for c in range(table.GetNumberOfColumns()):
        col = table.GetColumn(c)
        out[table.GetColumnName(c)] = [col.GetTuple1(r) for r in range(table.GetNumberOfRows())]
    return out


def profile_max(polydata):
    arr = polydata.GetPointData().GetArray("Thickness")
    if arr is None or arr.GetNumberOfTuples() == 0:
        return float("nan")
    return arr.GetRange(0)[1]


def per_time_columns(reader, times):
    """Columns from Splat Cross Section (X-X' and Y-Y'), Splat Phase Front and Splat Fragments."""
    section_xx = pv.SplatCrossSection(Input=reader, SectionMode=0)
    section_yy = pv.SplatCrossSection(Input=reader, SectionMode=1)
    front = pv.SplatPhaseFront(Input=reader)
    fragments = pv.SplatFragments(Input=reader)
    cols = {k: [] for k in ("SectionXXMaxThickness", "SectionYYMaxThickness", "SectionXXSlabParticles",
                            "FrontPoints", "FragmentClusters")}
    for t in times:
        for proxy in (section_xx, section_yy, front, fragments):
            proxy.UpdatePipeline(t)
        cols["SectionXXMaxThickness"].append(profile_max(sm.Fetch(section_xx, idx=1)))
        cols["SectionYYMaxThickness"].append(profile_max(sm.Fetch(section_yy, idx=1)))
        cols["SectionXXSlabParticles"].append(float(sm.Fetch(section_xx).GetNumberOfPoints()))
        cols["FrontPoints"].append(float(sm.Fetch(front).GetNumberOfPoints()))
        cols["FragmentClusters"].append(table_columns(sm.Fetch(fragments, idx=1))["Clusters"][0])
    for proxy in (section_xx, section_yy, front, fragments):
        pv.Delete(proxy)
    return cols


def write_csv(path, columns):
    names = list(columns)
    rows = len(columns[names[0]])
    with open(path, "w") as f:
        f.write(",".join(names) + "\n")
        for r in range(rows):
            f.write(",".join(("%.17g" % columns[n][r]) if math.isfinite(columns[n][r]) else "" for n in names) + "\n")


def main(argv):
    p = argparse.ArgumentParser(description="Splat metrics of every time step of a SplatSPH run, as CSV.")
    p.add_argument("run", metavar="RUN.pvd")
    p.add_argument("-o", "--output", default="metrics.csv", metavar="CSV")
    p.add_argument("--plugin", metavar="PATH")
    a = p.parse_args(argv)
    if not os.path.isfile(a.run):
        raise SystemExit("extract_metrics: %s: no such file" % a.run)
    pv.LoadPlugin(find_plugin(a.plugin), remote=False)
    reader = pv.PVDReader(FileName=a.run)
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    if not times:
        raise SystemExit("extract_metrics: %s has no time steps" % a.run)

    over_time = pv.SplatMetricsOverTime(Input=reader)  # the table of `splatsph metrics`
    over_time.UpdatePipeline()
    columns = table_columns(sm.Fetch(over_time))
    if len(columns.get("Time", [])) != len(times):
        raise SystemExit("extract_metrics: Splat Metrics Over Time gave %d rows for %d time steps"
                         % (len(columns.get("Time", [])), len(times)))
    columns.update(per_time_columns(reader, times))
    write_csv(a.output, columns)
    print("extract_metrics: %d time step(s), %d column(s) -> %s" % (len(times), len(columns), a.output))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
