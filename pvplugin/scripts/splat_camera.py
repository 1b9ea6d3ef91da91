"""Camera framing and scale-bar geometry for SplatSPH image batches (no ParaView import).

All views use parallel projection, so one world length maps to one pixel length everywhere in the
image: the scale bar drawn in the view plane is exact for every view.
"""
import math

# direction from the focal point to the camera, and the view-up vector, per named view
VIEW_DIRECTIONS = {
    "side": ((0.0, -1.0, 0.0), (0.0, 0.0, 1.0)),      # looks along +y: the x-z plane
    "section": ((0.0, -1.0, 0.0), (0.0, 0.0, 1.0)),   # the slab around the x-z mid plane
    "top": ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0)),        # looks down -z: the substrate plane
    "oblique": ((0.55, -0.75, 0.55), (0.0, 0.0, 1.0)),
}

TOP_BAND = 0.11     # fraction of the image height kept free for the time label
BOTTOM_BAND = 0.13  # fraction kept free for the scale bar
PAD = 0.04          # margin around the data, fraction of its largest extent


def _sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def _add(a, b):
    return [a[i] + b[i] for i in range(3)]


def _scale(a, s):
    return [a[i] * s for i in range(3)]


def _dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _unit(a):
    n = math.sqrt(_dot(a, a))
    return [x / n for x in a]


class Framing:
    """Where the camera sits and how world coordinates map to the image.

    `toward` points from the focal point to the camera; `right` and `up` span the image plane.
    `width`, `height` are the visible world extents (m); `left`, `bottom` the image edges in
    (right, up) coordinates relative to the focal point.
    """

    def __init__(self, view, bounds, aspect):
        toward, up = VIEW_DIRECTIONS[view]
        self.toward = _unit(list(toward))
        self.up = _unit(_sub(list(up), _scale(self.toward, _dot(up, self.toward))))
        self.right = _cross(_scale(self.toward, -1.0), self.up)
        centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
        corners = [[bounds[i], bounds[2 + j], bounds[4 + k]] for i in (0, 1) for j in (0, 1) for k in (0, 1)]
        rs = [_dot(_sub(c, centre), self.right) for c in corners]
        us = [_dot(_sub(c, centre), self.up) for c in corners]
        extent = max(max(rs) - min(rs), max(us) - min(us), 1e-30)
        pad = PAD * extent
        free = 1.0 - TOP_BAND - BOTTOM_BAND
        self.height = max((max(us) - min(us) + 2 * pad) / free, (max(rs) - min(rs) + 2 * pad) / aspect)
        self.width = self.height * aspect
        r_mid = (max(rs) + min(rs)) / 2
        u_bottom = min(us) - pad - BOTTOM_BAND * self.height
        u_mid = u_bottom + self.height / 2
        self.focal = _add(centre, _add(_scale(self.right, r_mid), _scale(self.up, u_mid)))
        self.diagonal = math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3))) or extent
        self.left = -self.width / 2
        self.bottom = -self.height / 2

    def camera(self):
        """(position, focal point, view up, parallel scale) for a ParaView render view."""
        position = _add(self.focal, _scale(self.toward, 10.0 * self.diagonal))
        return position, self.focal, self.up, self.height / 2

    def world(self, x, y, depth=0.0):
        """World point at image-plane coordinates (x, y) from the focal point, `depth` toward the camera."""
        return _add(self.focal, _add(_add(_scale(self.right, x), _scale(self.up, y)), _scale(self.toward, depth)))

    def normalized(self, x, y):
        """Normalised viewport position (0..1) of image-plane coordinates (x, y)."""
        return (x - self.left) / self.width, (y - self.bottom) / self.height


def nice_length(max_length):
    """Largest 1, 2 or 5 x 10^k not above max_length (m)."""
    if max_length <= 0:
        raise ValueError("scale bar length must be positive")
    k = math.floor(math.log10(max_length))
    for m in (5.0, 2.0, 1.0):
        if m * 10 ** k <= max_length * (1 + 1e-12):
            return m * 10 ** k
    return 10 ** k


def format_micrometres(length):
    """'20 µm' for 2e-5; keeps one decimal only when needed."""
    um = length * 1e6
    return ("%g" % float("%.3g" % um)) + " \u00b5m"


class ScaleBar:
    """A bar of a nice length in the bottom-left band of a framing, with its label position."""

    def __init__(self, framing, fraction=0.22):
        self.length = nice_length(fraction * framing.width)
        x0 = framing.left + 0.05 * framing.width
        y0 = framing.bottom + 0.05 * framing.height
        depth = 2.0 * framing.diagonal  # in front of the data, so nothing hides it
        self.point1 = framing.world(x0, y0, depth)
        self.point2 = framing.world(x0 + self.length, y0, depth)
        self.label = format_micrometres(self.length)
        self.label_position = framing.normalized(x0, y0 + 0.012 * framing.height)
