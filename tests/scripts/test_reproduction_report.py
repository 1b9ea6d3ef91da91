#!/usr/bin/env python3
"""scripts/reproduction_report.py on hand-made sweeps: every verdict, number and flag of the report comes
from the runs' files (summary.csv, run.json, metrics.csv, case.resolved.toml), Eq. 18 and the Neumann
root agree with the solver's (splatsph check: 80.43 deg for YSZ at 80 m/s; NeumannFront.h: 0.78)."""
import csv
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import reproduction_report as rr  # noqa: E402

CASE = """[material]
density = 5890.0
viscosity = 0.008
surface_tension = 0.45
conductivity_solid = 2.0
conductivity_liquid = 2.32
specific_heat_solid = 580.0
specific_heat_liquid = 713.0
melting_temperature = 2950.0
latent_heat = 707000.0
[droplet]
diameter = 6e-05
speed = %g
impact_angle = %g
temperature = 3000.0
[substrate]
temperature = 500.0
"""

COLUMNS = ["run", "droplet.impact_angle", "state", "end", "wall_time_s", "steps", "frames", "final_time",
           "flattening_ratio_final", "flattening_ratio_max", "splashed", "ejected_mass_fraction",
           "solidification_time"]


def make_sweep(out, name, runs):
    """runs: (angle, end, steps, final_time, xi_final, splashed, ejected, solid_time)."""
    d = os.path.join(out, name)
    os.makedirs(d)
    with open(os.path.join(d, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for angle, end, steps, t_end, xi, splashed, ejected, solid in runs:
            run = "impact_angle=%g" % angle
            rd = os.path.join(d, run)
            os.makedirs(rd)
            with open(os.path.join(rd, "case.resolved.toml"), "w") as c:
                c.write(CASE % (80.0, angle))
            with open(os.path.join(rd, "run.json"), "w") as j:
                j.write('{"end": "%s", "steps": %d}' % (end, steps))
            with open(os.path.join(rd, "metrics.csv"), "w") as m:
                m.write("Time,FlatteningRatio,FrontHeightMean,AspectRatio,DepositParticles\n")
                m.write("0,1,,,1200\n1e-06,%g,1.5e-06,,1000\n%g,%g,3e-06,,800\n" % (xi * 0.9, t_end, xi))
            w.writerow([run, angle, "done", end, 10.0, steps, 3, t_end, xi, xi * 1.1,
                        "" if splashed is None else str(splashed).lower(), ejected, solid])


def main():
    with tempfile.TemporaryDirectory() as tmp:
        out, docs = os.path.join(tmp, "out"), os.path.join(tmp, "docs")
        os.makedirs(docs)
        make_sweep(out, "physical-2d", [(0, "finished", 100, 1e-4, 8.4, True, 0.0926, 1.02e-4),
                                        (45, "finished", 100, 9.4e-5, 3.5, False, 0.004, 9.4e-5)])
        make_sweep(out, "physical-2d-dx3", [(0, "finished", 50, 1e-4, 8.0, True, 0.2, 9e-5),
                                            (45, "finished", 50, 9e-5, 3.0, True, 0.3, 8e-5)])
        make_sweep(out, "as-published-2d", [(0, "unstable", 120, 1.2e-7, 1.0, None, 0.0, None),
                                            (45, "interrupted", 40, 2e-6, 2.0, None, 0.0, None)])
        assert rr.main(["x", out, docs]) == 0
        md = open(os.path.join(docs, "reproduction.md")).read()
        problems = []

        def expect(cond, what):
            if not cond:
                problems.append(what)

        expect("critical angle of **80.4 deg**" in md, "Eq. 18 angle for sigma = 0.45 N/m is not 80.4 deg")
        expect("needs sigma = 17.5 N/m" in md, "sigma for 44 deg is not 17.5 N/m")
        table2 = [line for line in md.splitlines() if line.startswith("| 0 | 547 |")]
        expect(len(table2) == 1, "no Table 2 row for 0 deg with K = 547")
        row0 = [c.strip() for c in table2[0].split("|")[1:-1]] if table2 else []
        expect(row0[5:7] == ["splash (9 %; 33 % off)", "splash (20 %; 33 % off)"], "0 deg physical cells: %s" % row0[5:7])
        expect(row0[7] == "unstable at 0.12 us (step 120)", "0 deg as-published cell: %s" % row0[7:8])
        row45 = [line for line in md.splitlines() if line.startswith("| 45 | 354 |")][0].split("|")[1:-1]
        expect([c.strip() for c in row45[2:5]] == ["deposit", "splash", "deposit"],
               "45 deg study / Eq. 18 cells: %s" % row45[2:5])
        expect(row45[5].strip() == "deposit (0 %; 33 % off)" and row45[7].strip().startswith("not finished (interrupted"),
               "45 deg run cells: %s" % row45[5:8])
        held = [line for line in md.splitlines() if line.startswith("| 45 | ") and "held" not in line
                and "(" in line and "/" in line and "**no**" in line]
        expect(len(held) == 1, "the 45 deg verdict that changed with dx is not flagged")
        expect("- physical: the verdict held at 1 of 2 angles." in md, "the held count is wrong")
        expect("- physical, dx 1.5 um: 2 of 2" in md, "the agreement count is wrong")
        lam, _ = rr.neumann_lambda({"density": 5890.0, "conductivity_solid": 2.0, "conductivity_liquid": 2.32,
                                    "specific_heat_solid": 580.0, "specific_heat_liquid": 713.0,
                                    "melting_temperature": 2950.0, "latent_heat": 7.07e5}, 500.0, 3000.0)
        expect(abs(lam - 0.78) < 0.005, "Neumann lambda %.4f, the solver's is 0.78" % lam)
        for png in ("xi-angle", "xi-time", "xi-re", "front", "solidification", "aspect-ratio"):
            expect(os.path.getsize(os.path.join(docs, "images", "reproduction", png + ".png")) > 5000,
                   png + ".png missing or empty")
        if problems:
            print("FAILED:\n  " + "\n  ".join(problems))
            print(md[:3000])
            return 1
        print("reproduction report: all checks passed")
        return 0


if __name__ == "__main__":
    sys.exit(main())
