"""The splat-render launcher fails clearly: missing ParaView, missing X/Xvfb, bad arguments.

    pvpython check_render_errors.py SPLAT_RENDER RUN.pvd

Each case runs the launcher with a controlled environment and checks the exit code and that the
message names what is missing and the Debian package that provides it.
"""
import os
import shutil
import subprocess
import sys
import tempfile

failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def run(cmd, env):
    res = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    return res.returncode, res.stderr


def main(launcher, run_pvd):
    base = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "SPLAT_PVBATCH")}
    pvbatch = shutil.which("pvbatch")
    with tempfile.TemporaryDirectory() as tmp:
        # a PATH with the basic tools only: no pvbatch, no xvfb-run
        bare = os.path.join(tmp, "bin")
        os.makedirs(bare)
        for tool in ("dirname", "cat"):
            os.symlink(shutil.which(tool), os.path.join(bare, tool))
        env = dict(base, PATH=bare)
        rc, err = run([launcher, run_pvd, "-o", os.path.join(tmp, "out")], env)
        check(rc == 3, "no pvbatch: exit 3 (got %d)" % rc)
        check("pvbatch" in err and "python3-paraview" in err, "no pvbatch: message names pvbatch and python3-paraview: %r" % err)

        env = dict(base, PATH=bare, SPLAT_PVBATCH=pvbatch)
        rc, err = run([launcher, run_pvd, "-o", os.path.join(tmp, "out")], env)
        check(rc == 4, "no DISPLAY, no xvfb-run: exit 4 (got %d)" % rc)
        check("DISPLAY" in err and "xvfb" in err and "xauth" in err,
              "no display: message names DISPLAY, xvfb and xauth: %r" % err)

        os.symlink(shutil.which("xvfb-run"), os.path.join(bare, "xvfb-run"))
        rc, err = run([launcher, run_pvd, "-o", os.path.join(tmp, "out")], env)
        check(rc == 4 and "xauth" in err, "xvfb-run without xauth: exit 4 naming xauth (got %d: %r)" % (rc, err))

        # with the full PATH: argument and input errors come from splat_render.py (exit 2)
        env = dict(base)
        cases = [
            (["--views", "front"], "unknown view 'front'"),
            (["--size", "big"], "--size must be WxH"),
            (["--every", "0"], "--every must be >= 1"),
            (["--color", "pressure"], "invalid choice: 'pressure'"),
            (["--montage-times", "1e9"], "outside the run"),
        ]
        for extra, text in cases:
            rc, err = run([launcher, run_pvd, "-o", os.path.join(tmp, "out")] + extra, env)
            check(rc == 2 and text in err, "%s: exit 2 with %r (got %d: %r)" % (" ".join(extra), text, rc, err[-300:]))
        # a .pvd that lists a frame that is not there: refused before ParaView aborts on it
        import xml.etree.ElementTree as ET
        tree = ET.parse(run_pvd)
        collection = tree.getroot().find("Collection")
        base = os.path.dirname(os.path.abspath(run_pvd))
        for d in collection.iter("DataSet"):
            d.set("file", os.path.join(base, d.get("file")))
        ET.SubElement(collection, "DataSet", timestep="1", group="", part="0", file=os.path.join(tmp, "gone.vtp"))
        holed = os.path.join(tmp, "holed.pvd")
        tree.write(holed)
        rc, err = run([launcher, holed, "-o", os.path.join(tmp, "out-holed")], env)
        check(rc == 2 and "frames are missing" in err and "gone.vtp" in err,
              "missing frame: exit 2 naming it (got %d: %r)" % (rc, err[-300:]))
        check(not os.path.exists(os.path.join(tmp, "out-holed")), "missing frame: no output folder made")
        rc, err = run([launcher, run_pvd, "-o", "/proc/splat-render-test"], env)
        check(rc == 2 and "cannot write to the output folder /proc/splat-render-test" in err and "Traceback" not in err,
              "unwritable -o: exit 2, one line, no traceback (got %d: %r)" % (rc, err[-300:]))
        rc, err = run([launcher, os.path.join(tmp, "missing.pvd"), "-o", os.path.join(tmp, "out")], env)
        check(rc == 2 and "missing.pvd" in err, "missing run: exit 2 naming the file (got %d: %r)" % (rc, err[-300:]))
        rc, err = run([launcher, run_pvd, "-o", os.path.join(tmp, "out"), "--plugin", os.path.join(tmp, "no.so")], env)
        check(rc == 5 and "no.so" in err, "missing plugin: exit 5 naming it (got %d: %r)" % (rc, err[-300:]))
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
