"""Each SplatSPH proxy runs on a run and gives non-empty, plausible output (pvpython/pvbatch).

    pvpython check_proxies.py PLUGIN.so RUN.pvd

For every time step checked (first, middle, last) and every filter of the plugin, each output
port must hold data: particles in the slab and the particles output, a non-empty front where the
frame has both solid and liquid, one metrics row per frame, one row per time step over time.
Physical cross-checks against the frame itself (computed here with numpy): droplet mass, phase
mass fractions, and that the cross-section slab only holds particles within half the slab width.
"""
import math
import sys

import numpy as np
from paraview import servermanager as sm
from paraview import simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy

FILTERS = ("SplatPhaseFront", "SplatCrossSection", "SplatFragments", "SplatMetrics", "SplatMetricsOverTime")
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def fetch(proxy, port=0):
    proxy.UpdatePipeline(proxy_time[0])
    return sm.Fetch(proxy, arg1=None, arg2=None, idx=port) if port else sm.Fetch(proxy)


def column(table, name):
    arr = table.GetColumnByName(name)
    if arr is None:
        raise KeyError("table has no column '%s'" % name)
    return vtk_to_numpy(arr).astype(float)


def point_array(data, name):
    return vtk_to_numpy(data.GetPointData().GetArray(name))


def main(plugin, run):
    pv.LoadPlugin(plugin, remote=False)
    for name in FILTERS:
        check(hasattr(pv, name), "proxy %s is defined by the plugin" % name)
    if failures:
        return 1
    reader = pv.PVDReader(FileName=run)
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    check(len(times) >= 2, "%s has %d time steps" % (run, len(times)))
    front = pv.SplatPhaseFront(Input=reader)
    section = pv.SplatCrossSection(Input=reader)
    fragments = pv.SplatFragments(Input=reader)
    metrics = pv.SplatMetrics(Input=reader)
    for t in (times[0], times[len(times) // 2], times[-1]):
        proxy_time[0] = t
        frame = fetch(reader)
        kind = point_array(frame, "Kind")
        phase = point_array(frame, "Phase")
        mass = point_array(frame, "Mass")
        drop = kind == 0
        tag = "t=%.3g s" % t
        m_drop = mass[drop].sum()
        # phase front: non-empty where the droplet has both solid and liquid particles
        both = (phase[drop] == 0).any() and (phase[drop] == 2).any()
        f0, f1 = fetch(front, 0), fetch(front, 1)
        if both:
            check(f0.GetNumberOfPoints() > 0, "%s: SplatPhaseFront front has %d points" % (tag, f0.GetNumberOfPoints()))
            h = f0.GetFieldData().GetArray("FrontHeightMean").GetValue(0)
            zmax = frame.GetBounds()[5]
            check(0.0 < h < zmax, "%s: front height %.3g m lies inside the droplet (0, %.3g)" % (tag, h, zmax))
        check(f1.GetNumberOfPoints() > 0, "%s: SplatPhaseFront grid has %d points" % (tag, f1.GetNumberOfPoints()))
        # cross section: slab particles within SlabWidth/2 of the plane, and a profile
        s0, s1 = fetch(section, 0), fetch(section, 1)
        check(0 < s0.GetNumberOfPoints() <= frame.GetNumberOfPoints(),
              "%s: SplatCrossSection slab keeps %d of %d particles" % (tag, s0.GetNumberOfPoints(), frame.GetNumberOfPoints()))
        check(s1.GetNumberOfPoints() > 0, "%s: SplatCrossSection profile has %d points" % (tag, s1.GetNumberOfPoints()))
        fd = s1.GetFieldData()
        if s0.GetNumberOfPoints() and fd.GetArray("SectionOrigin") is not None:
            o = np.array(fd.GetArray("SectionOrigin").GetTuple3(0))
            n = np.array(fd.GetArray("SectionNormal").GetTuple3(0))
            h_frame = frame.GetFieldData().GetArray("SmoothingLength").GetValue(0)
            d = np.abs((vtk_to_numpy(s0.GetPoints().GetData()) - o) @ n)
            check(d.max() <= 0.5 * h_frame * (1 + 1e-9), "%s: slab half width %.3g <= h/2 = %.3g" % (tag, d.max(), 0.5 * h_frame))
        # fragments: particles with roles and a one-row table whose droplet mass is the frame's
        p0, p1 = fetch(fragments, 0), fetch(fragments, 1)
        check(p0.GetNumberOfPoints() == frame.GetNumberOfPoints() and p0.GetPointData().GetArray("FragmentRole") is not None,
              "%s: SplatFragments labels all %d particles" % (tag, frame.GetNumberOfPoints()))
        check(p1.GetNumberOfRows() == 1, "%s: SplatFragments table has %d row(s)" % (tag, p1.GetNumberOfRows()))
        if p1.GetNumberOfRows() == 1:
            dm = column(p1, "DropletMass")[0]
            check(math.isclose(dm, m_drop, rel_tol=1e-9), "%s: fragment DropletMass %.6g == frame %.6g" % (tag, dm, m_drop))
        # metrics: one row; phase mass fractions equal the frame's
        m = fetch(metrics)
        check(m.GetNumberOfRows() == 1, "%s: SplatMetrics has %d row(s)" % (tag, m.GetNumberOfRows()))
        for k, name in enumerate(("SolidMassFraction", "MushyMassFraction", "LiquidMassFraction")):
            want = mass[drop & (phase == k)].sum() / m_drop
            got = column(m, name)[0]
            check(abs(got - want) < 1e-12, "%s: %s %.6f == %.6f from the frame" % (tag, name, got, want))
    over = pv.SplatMetricsOverTime(Input=reader)
    over.UpdatePipeline()
    table = sm.Fetch(over)
    check(table.GetNumberOfRows() == len(times), "SplatMetricsOverTime has %d rows for %d steps" % (table.GetNumberOfRows(), len(times)))
    if table.GetNumberOfRows() == len(times):
        check(np.allclose(column(table, "Time"), times, rtol=1e-12, atol=0), "SplatMetricsOverTime Time column is the .pvd times")
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


proxy_time = [0.0]
if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
