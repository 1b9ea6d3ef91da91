"""The ParaView pipeline behind splat_render.py: reader, droplet/substrate split, views, labels."""
import json
import sys

from paraview import simple as pv

from splat_camera import BOTTOM_BAND, PAD, TOP_BAND, Framing, ScaleBar
from splat_errors import EXIT_PLUGIN, RenderError

SUBSTRATE_COLOR = [0.55, 0.55, 0.55]
BACKGROUND = [1.0, 1.0, 1.0]
INK = [0.0, 0.0, 0.0]
VIEWS_2D = ("side", "section")  # a 2D run lies in the x-z plane: top and oblique show nothing useful


def _warn(message):
    print("splat-render: warning: " + message, file=sys.stderr)


def _field(source, name):
    if name not in source.FieldData.keys():
        raise RenderError("%s: field data '%s' missing (frame contract, docs/output-format.md)"
                          % (source.FileName, name))
    return source.FieldData[name].GetRange(0)[0]


def _threshold(source, array, lower, upper):
    return pv.Threshold(Input=source, Scalars=["POINTS", array], LowerThreshold=lower,
                        UpperThreshold=upper, ThresholdMethod="Between")


def apply_preset(lut, path, value_range=None):
    """Set a colour map from a shipped ParaView preset file.

    The JSON is applied directly rather than through ImportPresets, which would add a copy of the
    preset to the user's ParaView settings on every run.
    """
    with open(path) as f:
        preset = json.load(f)[0]
    if "IndexedColors" in preset:
        lut.InterpretValuesAsCategories = 1
        lut.IndexedColors = preset["IndexedColors"]
        lut.AnnotationsInitialized = 1
        lut.Annotations = preset["Annotations"]
    else:
        lo, hi = value_range
        pts = preset["RGBPoints"]
        x0, x1 = pts[0], pts[-4]
        lut.AutomaticRescaleRangeMode = "Never"
        lut.ColorSpace = preset.get("ColorSpace", "RGB")
        lut.RGBPoints = [v if k % 4 else lo + (v - x0) / (x1 - x0) * (hi - lo) for k, v in enumerate(pts)]
        # Marks the range as chosen: otherwise ColorBy() rescales a LUT it first meets to the data
        # range of that frame, and the range given here (or --temperature-range) is lost.
        lut.ScalarRangeInitialized = 1
    if "NanColor" in preset:
        lut.NanColor = preset["NanColor"]
    return lut


class Scene:
    """Builds the pipeline once; render_frame() updates the time and saves one PNG per view."""

    def __init__(self, args, plugin, find_preset):
        self.args = args
        self.plugin = None
        if plugin:
            try:
                pv.LoadPlugin(plugin, remote=False)
                self.plugin = plugin
            except Exception as e:  # ParaView raises RuntimeError with its own message
                if args.plugin:
                    raise RenderError("cannot load plugin %s: %s" % (plugin, e), EXIT_PLUGIN)
                _warn("plugin %s not loaded (%s); rendering without it" % (plugin, e))
        self.find_preset = find_preset
        self.reader = pv.PVDReader(FileName=args.run)
        self.reader.UpdatePipelineInformation()
        steps = self.reader.TimestepValues
        self.times = [float(t) for t in steps] if len(steps) else [0.0]
        self.reader.UpdatePipeline(self.times[0])
        arrays = self.reader.PointData.keys()
        for needed in ("Phase", "Kind", "Temperature"):
            if needed not in arrays:
                raise RenderError("%s: point array '%s' missing (frame contract, docs/output-format.md)"
                                  % (args.run, needed))
        self.dimension = int(round(_field(self.reader, "Dimension")))
        self.spacing = _field(self.reader, "ParticleSpacing")
        self.droplet = _threshold(self.reader, "Kind", -0.5, 0.5)
        self.substrate = _threshold(self.reader, "Kind", 0.5, 1.5)
        if args.views is None:  # the default: the study's oblique view in 3D, the x-z plane in 2D
            args.views = ["oblique"] if self.dimension == 3 else ["side"]
        self.views = [v for v in args.views if self.dimension == 3 or v in VIEWS_2D]
        for v in args.views:
            if v not in self.views:
                _warn("view '%s' shows nothing useful for a 2D run (x-z plane); skipped" % v)
        if not self.views:
            raise RenderError("no view left to render for a 2D run; use --views side or section")
        self.bounds = self._run_bounds()
        if args.size is None:
            args.size = self._default_size()
        self.lut = self._lookup_table()
        self.time_text = pv.Text(Text="")
        self.render_views = {}
        self.framings = {}
        for name in self.views:
            self._make_view(name)

    def _sampled_indices(self):
        n = len(self.times)
        return sorted({0, n // 4, n // 2, (3 * n) // 4, n - 1})

    def _default_size(self):
        """1280x720 in 3D; in 2D 1920 wide and as tall as the run's x-z extent needs (360..1080)."""
        if self.dimension != 2:
            return (1280, 720)
        b = self.bounds
        dx, dz = b[1] - b[0], b[5] - b[4]
        pad = 2.0 * PAD * max(dx, dz)  # as Framing pads
        free = 1.0 - TOP_BAND - BOTTOM_BAND
        return (1920, int(min(1080, max(360, round(1920 * (dz + pad) / free / max(dx + pad, 1e-30))))))

    def _run_bounds(self):
        """Union of the droplet bounds over a few frames, plus the top substrate layers.

        Particles the ejecta rule froze (Ejected = 1) do not set the frame where others remain: frozen
        where they left the ejecta box, they would outline the whole box and shrink the splat to a speck.
        """
        b = [float("inf"), float("-inf")] * 3
        self.temperature_range = [float("inf"), float("-inf")]
        kept = _threshold(self.droplet, "Ejected", -0.5, 0.5) if "Ejected" in self.reader.PointData.keys() else None
        for i in self._sampled_indices():
            self.droplet.UpdatePipeline(self.times[i])
            info = self.droplet.GetDataInformation()
            if info.GetNumberOfPoints() == 0:
                continue
            if kept is not None:
                kept.UpdatePipeline(self.times[i])
                if kept.GetDataInformation().GetNumberOfPoints() > 0:
                    info = kept.GetDataInformation()
            fb = info.GetBounds()
            for k in range(3):
                b[2 * k] = min(b[2 * k], fb[2 * k])
                b[2 * k + 1] = max(b[2 * k + 1], fb[2 * k + 1])
            tr = self.droplet.PointData["Temperature"].GetRange()
            self.temperature_range = [min(self.temperature_range[0], tr[0]), max(self.temperature_range[1], tr[1])]
            # The substrate's temperature is the bottom of the scale: a droplet that has hardly cooled
            # then shows as hot, not as noise stretched over a fraction of a kelvin.
            self.substrate.UpdatePipeline(self.times[i])
            if self.substrate.GetDataInformation().GetNumberOfPoints() > 0:
                sr = self.substrate.PointData["Temperature"].GetRange()
                self.temperature_range[0] = min(self.temperature_range[0], sr[0])
        if b[0] == float("inf"):
            raise RenderError("%s: no droplet particles (Kind == 0) in the run" % self.args.run)
        b[4] = min(b[4], -2.0 * self.spacing)
        if self.dimension == 2:
            b[2], b[3] = -self.spacing, self.spacing
        return b

    def _lookup_table(self):
        if self.args.color == "phase":
            return apply_preset(pv.GetColorTransferFunction("Phase"), self.find_preset("SplatSPH_Phase.json"))
        lo, hi = self.args.temperature_range or self.temperature_range
        if not hi - lo >= 1.0:
            # No substrate and an isothermal droplet: centre a 200 K window on it (never sub-kelvin noise).
            mid = 0.5 * (lo + hi)
            lo, hi = mid - 100.0, mid + 100.0
        self.temperature_range_used = [lo, hi]
        return apply_preset(pv.GetColorTransferFunction("Temperature"),
                            self.find_preset("SplatSPH_Temperature.json"), (lo, hi))

    def _section(self, source):
        """Particles within the slab |y - y0| <= w around the droplet's mid plane."""
        if self.dimension == 2:
            return source
        y0 = 0.5 * (self.bounds[2] + self.bounds[3])
        w = self.args.section_width or self.spacing
        dist = pv.Calculator(Input=source, AttributeType="Point Data", ResultArrayName="SectionDistance",
                             Function="abs(coordsY-(%.17g))" % y0)
        return _threshold(dist, "SectionDistance", 0.0, w)

    def _particles(self, source, view, colored):
        d = pv.Show(source, view, "GeometryRepresentation")
        d.SetRepresentationType("Point Gaussian")
        if colored:
            d.GaussianRadius = 0.5 * self.spacing
            d.ShaderPreset = "Sphere" if self.args.shading == "sphere" else "Plain circle"
            pv.ColorBy(d, ("POINTS", "Phase" if self.args.color == "phase" else "Temperature"))
            d.LookupTable = self.lut
            if self.args.color == "temperature":
                self.lut.RescaleTransferFunction(*self.temperature_range_used)
        else:
            # The substrate as one flat grey: unlit discs that overlap (radius 0.75 dx > the lattice's
            # half-diagonal), so its regular lattice draws no moire against the pixel grid.
            d.GaussianRadius = 0.75 * self.spacing
            d.ShaderPreset = "Plain circle"
            d.Ambient, d.Diffuse = 1.0, 0.0
            d.ColorArrayName = ["POINTS", ""]
            d.AmbientColor = SUBSTRATE_COLOR
            d.DiffuseColor = SUBSTRATE_COLOR
        return d

    def _make_view(self, name):
        w, h = self.args.size
        v = pv.CreateView("RenderView")
        v.ViewSize = [w, h]
        v.OrientationAxesVisibility = 0
        if hasattr(v, "UseColorPaletteForBackground"):
            v.UseColorPaletteForBackground = 0
        v.Background = BACKGROUND
        v.CameraParallelProjection = 1
        v.UseFXAA = 0  # FXAA smears the scale bar's ends and blends the phase colours
        droplet, substrate = self.droplet, self.substrate
        if name == "section":
            droplet, substrate = self._section(droplet), self._section(substrate)
        self._particles(substrate, v, False)
        self._particles(droplet, v, True)
        framing = Framing(name, self.bounds, float(w) / h)
        position, focal, up, scale = framing.camera()
        v.CameraPosition, v.CameraFocalPoint, v.CameraViewUp = position, focal, up
        v.CameraParallelScale = scale
        self._labels(v, framing, h)
        self.render_views[name] = v
        self.framings[name] = framing

    def _labels(self, view, framing, height):
        font = max(10, int(height / 32))
        td = pv.Show(self.time_text, view)
        td.WindowLocation = "Upper Left Corner"
        td.FontSize = font
        td.Color = INK
        bar = ScaleBar(framing)
        line = pv.Line(Point1=bar.point1, Point2=bar.point2)
        ld = pv.Show(line, view)
        ld.ColorArrayName = ["POINTS", ""]
        ld.AmbientColor = INK
        ld.DiffuseColor = INK
        ld.Ambient, ld.Diffuse = 1.0, 0.0
        ld.LineWidth = max(2.0, height / 240.0)
        label = pv.Text(Text=bar.label)
        lab = pv.Show(label, view)
        lab.WindowLocation = "Any Location"
        lab.Position = list(bar.label_position)
        lab.FontSize = font
        lab.Color = INK
        sb = pv.GetScalarBar(self.lut, view)
        sb.Title = "Phase" if self.args.color == "phase" else "Temperature (K)"
        sb.ComponentTitle = ""
        sb.Orientation = "Horizontal"
        sb.WindowLocation = "Upper Right Corner"
        sb.TitleColor = INK
        sb.LabelColor = INK
        sb.TitleFontSize = font
        sb.LabelFontSize = font
        sb.ScalarBarLength = 0.3
        sb.Visibility = 1
        self.scale_bar = bar

    def view_info(self, name):
        f = self.framings[name]
        w, h = self.args.size
        bar = ScaleBar(f)
        return {"width_m": f.width, "height_m": f.height, "metres_per_pixel": f.height / h,
                "scale_bar_m": bar.length, "scale_bar_label": bar.label, "size": [w, h]}

    def render_frame(self, t, path_for):
        self.time_text.Text = "t = %.2f \u00b5s" % (t * 1e6)
        files = {}
        for name in self.views:
            v = self.render_views[name]
            v.ViewTime = t
            path = path_for(name)
            pv.SaveScreenshot(path, v, ImageResolution=list(self.args.size))
            files[name] = path
        return files
