"""Render image batches of a SplatSPH run offscreen (pvbatch script).

    xvfb-run -a pvbatch splat_render.py RUN.pvd -o DIR [--views oblique,side,top,section]
        [--color phase|temperature] [--every N] [--size WxH] [--montage-times T1,T2,...|auto|none]
        [--movie|--no-movie] [--plugin PATH]

Writes DIR/<view>-<color>/frame_NNNNNN.png (NNNNNN = frame index in the .pvd) with a time label
and a scale bar in µm, DIR/montage_<view>-<color>.png (chosen times, panels (a), (b), ...),
DIR/<view>-<color>.mp4 when ffmpeg is on PATH, and DIR/render.json listing everything.
Normally started through `splatsph render` or the `splat-render` wrapper, which find pvbatch and
start Xvfb when there is no display.

Exit codes: 0 done, 2 bad arguments or input, 5 plugin not loadable, 6 rendering failed.
"""
import argparse
import json
import os
import sys
import time as wallclock

SCRIPT_DIR = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, SCRIPT_DIR)
from splat_camera import VIEW_DIRECTIONS  # noqa: E402
from splat_errors import EXIT_PLUGIN, EXIT_RENDER, RenderError  # noqa: E402
from splat_montage import write_montage, write_movie  # noqa: E402

PLUGIN_RELATIVE = os.path.join("lib", "paraview-5.11", "plugins", "SplatSPH", "SplatSPH.so")


def parse_size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError("--size must be WxH in pixels, e.g. 1280x720 (got '%s')" % text)
    if not (16 <= w <= 8192 and 16 <= h <= 8192):
        raise argparse.ArgumentTypeError("--size %s: each side must be 16..8192 pixels" % text)
    return w, h


def parse_views(text):
    views = [v.strip() for v in text.split(",") if v.strip()]
    bad = [v for v in views if v not in VIEW_DIRECTIONS]
    if bad or not views:
        raise argparse.ArgumentTypeError("--views: unknown view '%s'; allowed: %s (comma-separated)"
                                         % (",".join(bad), ",".join(sorted(VIEW_DIRECTIONS))))
    return views


def parse_args(argv):
    p = argparse.ArgumentParser(prog="splatsph render", description="Render PNG batches of a SplatSPH run.")
    p.add_argument("run", metavar="RUN.pvd", help="the run's .pvd index")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder (created)")
    p.add_argument("--views", type=parse_views, default=None,
                   help="comma-separated: oblique, side, top, section (default: oblique in 3D, side in 2D)")
    p.add_argument("--color", choices=("phase", "temperature"), default="phase")
    p.add_argument("--every", type=int, default=1, metavar="N", help="render every N-th frame (default 1)")
    p.add_argument("--size", type=parse_size, default=None, metavar="WxH",
                   help="pixels (default 1280x720 in 3D; in 2D 1920 wide and as tall as the run's extent needs, "
                        "360..1080)")
    p.add_argument("--montage-times", default="auto", metavar="T1,T2,...",
                   help="times in µs for the montage (nearest frames), 'auto' (6 where the kinetic energy and the "
                        "solid fraction change, from diagnostics.csv; evenly in time without it) or 'none'")
    p.add_argument("--movie", dest="movie", action="store_true", default=True, help="encode a movie with ffmpeg (default)")
    p.add_argument("--no-movie", dest="movie", action="store_false")
    p.add_argument("--plugin", metavar="PATH", help="SplatSPH plugin library (default: found next to this script)")
    p.add_argument("--shading", choices=("sphere", "flat"), default="sphere",
                   help="particle look: shaded spheres or flat discs in the exact map colour")
    p.add_argument("--section-width", type=float, metavar="M",
                   help="half-thickness of the section slab in m (default: one ParticleSpacing)")
    p.add_argument("--temperature-range", type=float, nargs=2, metavar=("TMIN", "TMAX"),
                   help="colour range in K (default: the substrate's temperature to the droplet's highest)")
    a = p.parse_args(argv)
    if a.every < 1:
        p.error("--every must be >= 1 (got %d)" % a.every)
    return a


def find_plugin(explicit):
    """The plugin library: --plugin, $SPLAT_PLUGIN, the build/install tree around this script, PV_PLUGIN_PATH."""
    if explicit:
        if not os.path.isfile(explicit):
            raise RenderError("--plugin %s: no such file" % explicit, EXIT_PLUGIN)
        return explicit
    candidates = []
    if os.environ.get("SPLAT_PLUGIN"):
        candidates.append(os.environ["SPLAT_PLUGIN"])
    candidates.append(os.path.normpath(os.path.join(SCRIPT_DIR, "..", "..", "..", PLUGIN_RELATIVE)))
    for d in os.environ.get("PV_PLUGIN_PATH", "").split(os.pathsep):
        if d:
            candidates += [os.path.join(d, "SplatSPH.so"), os.path.join(d, "SplatSPH", "SplatSPH.so")]
    return next((c for c in candidates if os.path.isfile(c)), None)


def find_preset(name):
    for d in (os.path.join(SCRIPT_DIR, "..", "presets"), os.path.join(SCRIPT_DIR, "presets")):
        path = os.path.normpath(os.path.join(d, name))
        if os.path.isfile(path):
            return path
    raise RenderError("preset %s not found next to %s (expected in ../presets)" % (name, SCRIPT_DIR), EXIT_RENDER)


def field_value(source, name, default=None):
    info = source.FieldData.get(name) if hasattr(source.FieldData, "get") else None
    if info is None:
        try:
            info = source.FieldData[name]
        except (KeyError, AttributeError):
            info = None
    if info is None:
        if default is None:
            raise RenderError("%s: field data '%s' missing (see docs/output-format.md)" % (source.FileName, name))
        return default
    return info.GetRange(0)[0]


def select_montage_times(spec, times):
    """Indices of the frames nearest to the requested µs times ('auto': 6 spread evenly, 'none': [])."""
    if spec == "none":
        return []
    if spec == "auto":
        n = min(6, len(times))
        return sorted({round(i * (len(times) - 1) / max(1, n - 1)) for i in range(n)})
    try:
        wanted = [float(v) * 1e-6 for v in spec.split(",") if v.strip()]
    except ValueError:
        raise RenderError("--montage-times '%s': give times in µs separated by commas, 'auto' or 'none'" % spec)
    if not wanted:
        raise RenderError("--montage-times is empty; give times in µs, 'auto' or 'none'")
    out = []
    for t in wanted:
        if t < times[0] - 1e-12 or t > times[-1] + 1e-12:
            raise RenderError("--montage-times: %g µs is outside the run (%g..%g µs)" % (t * 1e6, times[0] * 1e6, times[-1] * 1e6))
        i = min(range(len(times)), key=lambda k: abs(times[k] - t))
        if i not in out:
            out.append(i)
    return out


def check_frames_exist(run):
    """Every DataSet the .pvd lists must exist: ParaView would abort (or render blank) on a missing one."""
    import xml.etree.ElementTree as ET
    try:
        root = ET.parse(run).getroot()
    except ET.ParseError as e:
        raise RenderError("%s: not a complete .pvd file (%s)" % (run, e))
    files = [d.get("file") for d in root.iter("DataSet")]
    if not files or None in files:
        raise RenderError("%s: lists no frames (DataSet elements with a 'file' attribute)" % run)
    base = os.path.dirname(os.path.abspath(run))
    missing = [f for f in files if not os.path.isfile(f if os.path.isabs(f) else os.path.join(base, f))]
    if missing:
        raise RenderError("%s: %d of %d frames are missing: %s%s" % (
            run, len(missing), len(files), ", ".join(missing[:3]), ", ..." if len(missing) > 3 else ""))


def activity_montage(run, times, n=6):
    """Frame indices for an automatic montage where the flow changes, not evenly in time.

    From the run's diagnostics.csv (next to the .pvd): the cumulative change of kinetic energy and of
    solid fraction, each normalised to 1 over the run, split into n - 1 equal parts; the first and the
    last frame are always in. A splat that freezes early then gets its panels during the impact
    instead of five of six after it has set. None when there is no usable diagnostics file.
    """
    import csv
    path = os.path.join(os.path.dirname(os.path.abspath(run)), "diagnostics.csv")
    try:
        with open(path) as f:
            rows = [(float(r["time"]), float(r["kinetic_energy"]), float(r["solid_fraction"])) for r in csv.DictReader(f)]
    except (OSError, KeyError, ValueError):
        return None
    if len(rows) < 2 or len(times) < 2:
        return None
    progress = [0.0] * len(rows)
    for col in (1, 2):
        steps = [abs(rows[k][col] - rows[k - 1][col]) for k in range(1, len(rows))]
        total = sum(steps)
        if total > 0:
            acc = 0.0
            for k, s in enumerate(steps, start=1):
                acc += s / total
                progress[k] += acc
    if progress[-1] <= 0:
        return None
    wanted = []
    for j in range(n):
        target = progress[-1] * j / (n - 1)
        k = next(k for k in range(len(rows)) if progress[k] >= target - 1e-12)
        t = rows[k][0]
        wanted.append(min(range(len(times)), key=lambda i: abs(times[i] - t)))
    wanted[0], wanted[-1] = 0, len(times) - 1  # the start and the final state are always shown
    return sorted(set(wanted))


def main(argv):
    args = parse_args(argv)
    if not os.path.isfile(args.run):
        raise RenderError("%s: no such file (give the run's .pvd index, e.g. out/smoke-2d/smoke-2d.pvd)" % args.run)
    if not args.run.lower().endswith(".pvd"):
        raise RenderError("%s: not a .pvd file (give the run's index, e.g. out/smoke-2d/smoke-2d.pvd)" % args.run)
    check_frames_exist(args.run)
    try:
        os.makedirs(args.output, exist_ok=True)
        probe = os.path.join(args.output, ".splat-render-write-test")
        open(probe, "w").close()
        os.remove(probe)
    except OSError as e:
        raise RenderError("cannot write to the output folder %s: %s" % (args.output, e.strerror or e))
    from splat_scene import Scene  # imports paraview.simple

    plugin = find_plugin(args.plugin)
    scene = Scene(args, plugin, find_preset)
    times = scene.times
    indices = list(range(0, len(times), args.every))
    montage_indices = None
    if args.montage_times == "auto":
        montage_indices = activity_montage(args.run, times)
    if montage_indices is None:
        montage_indices = select_montage_times(args.montage_times, times)
    render_indices = sorted(set(indices) | set(montage_indices))
    os.makedirs(args.output, exist_ok=True)
    tag = "-" + args.color
    for view in scene.views:
        os.makedirs(os.path.join(args.output, view + tag), exist_ok=True)
    manifest = {"run": os.path.abspath(args.run), "color": args.color, "size": list(args.size),
                "temperature_range": getattr(scene, "temperature_range_used", None),
                "views": {}, "frames": [], "plugin": plugin, "montages": {}, "movies": {}}
    start = wallclock.time()
    for i in render_indices:
        files = scene.render_frame(times[i], lambda view: os.path.join(args.output, view + tag, "frame_%06d.png" % i))
        manifest["frames"].append({"index": i, "time": times[i], "files": files, "in_batch": i in indices})
    manifest["render_seconds"] = wallclock.time() - start
    for view in scene.views:
        manifest["views"][view] = scene.view_info(view)
        if montage_indices:
            path = os.path.join(args.output, "montage_%s%s.png" % (view, tag))
            w, h = args.size
            # Wide 2D strips stack in one column; others tile three across, like the study's figures.
            write_montage([os.path.join(args.output, view + tag, "frame_%06d.png" % i) for i in montage_indices], path,
                          columns=1 if w >= 3 * h else 3)
            manifest["montages"][view] = {"file": path, "indices": montage_indices,
                                          "times": [times[i] for i in montage_indices]}
        if args.movie and len(indices) > 1:
            movie = write_movie(os.path.join(args.output, view + tag), os.path.join(args.output, view + tag + ".mp4"))
            if movie is None:
                print("splat-render: note: ffmpeg not found, no movie written (apt-get install ffmpeg; "
                      "bash scripts/setup.sh installs it)", file=sys.stderr)
            else:
                manifest["movies"][view] = movie
    with open(os.path.join(args.output, "render.json"), "w") as f:
        json.dump(manifest, f, indent=2)
    print("splat-render: %d frame(s) x %d view(s) in %.1f s -> %s"
          % (len(render_indices), len(scene.views), manifest["render_seconds"], args.output))
    return 0


if __name__ == "__main__":
    try:
        code = main(sys.argv[1:])
    except RenderError as e:
        print("splat-render: error: %s" % e, file=sys.stderr)
        code = e.code
    if "paraview.simple" in sys.modules:
        # without this, leaving through sys.exit() aborts with a GLXBadContext X error (exit 1)
        sys.modules["paraview.simple"].Disconnect()
    sys.exit(code)
