"""The example extraction script's CSV matches `splatsph metrics` on the same run.

    pvpython check_example_csv.py SPLATSPH EXAMPLE.py PLUGIN.so RUN.pvd WORKDIR

Runs `splatsph metrics` on a copy of the run folder (it writes metrics.csv next to the .pvd) and
the example under pvpython, then compares: the example's first columns are exactly the metrics
columns, every value agrees to 1e-9 relative (empty cells, NaN, on both sides), and the extra
columns from the other filters are filled (slab particles > 0, at least one cluster).
"""
import csv
import math
import os
import shutil
import subprocess
import sys

failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def same(a, b):
    if a == "" or b == "":
        return a == b
    x, y = float(a), float(b)
    return math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-300) or (math.isnan(x) and math.isnan(y))


def main(splatsph, example, plugin, run, work):
    shutil.rmtree(work, ignore_errors=True)
    run_copy = os.path.join(work, "run")
    shutil.copytree(os.path.dirname(os.path.abspath(run)), run_copy)
    pvd = os.path.join(run_copy, os.path.basename(run))
    res = subprocess.run([splatsph, "metrics", pvd], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    print(res.stdout)
    check(res.returncode == 0, "splatsph metrics exits 0 (got %d)" % res.returncode)
    ref_csv = os.path.join(run_copy, "metrics.csv")
    out_csv = os.path.join(work, "example.csv")
    # The example runs as users run it, under pvpython (sys.executable is ParaView's vtkpython
    # stand-in, which is not installed as a file).
    pvpython = os.environ.get("SPLAT_PVPYTHON") or shutil.which("pvpython") or sys.executable
    res = subprocess.run([pvpython, "--dr", example, pvd, "-o", out_csv, "--plugin", plugin],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    print(res.stdout)
    check(res.returncode == 0, "example exits 0 (got %d)" % res.returncode)
    if failures:
        return 1
    ref_names, ref_rows = read(ref_csv)
    names, rows = read(out_csv)
    check(names[:len(ref_names)] == ref_names, "example CSV starts with the %d metrics columns" % len(ref_names))
    check(len(rows) == len(ref_rows) and len(rows) >= 2, "%d rows in both (%d in splatsph metrics)" % (len(rows), len(ref_rows)))
    bad = [(r, ref_names[c], rows[r][c], ref_rows[r][c]) for r in range(min(len(rows), len(ref_rows)))
           for c in range(len(ref_names)) if not same(rows[r][c], ref_rows[r][c])]
    check(not bad, "all %d values agree (first differences: %s)" % (len(ref_rows) * len(ref_names), bad[:5]))
    extra = {n: [row[names.index(n)] for row in rows] for n in names[len(ref_names):]}
    check(all(float(v) > 0 for v in extra.get("SectionXXSlabParticles", [""])), "SectionXXSlabParticles > 0 in every row")
    check(all(float(v) >= 1 for v in extra.get("FragmentClusters", [""])), "FragmentClusters >= 1 in every row")
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 6:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
