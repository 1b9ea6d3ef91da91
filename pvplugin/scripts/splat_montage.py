"""Montage and movie assembly for SplatSPH image batches (numpy + matplotlib, optional ffmpeg)."""
import os
import shutil
import subprocess

PANEL_LETTERS = "abcdefghijklmnopqrstuvwxyz"


def write_montage(images, path, columns=3):
    """Tile PNG files row by row with panel letters (a), (b), ... like the study's figures.

    `images` are same-sized PNG paths; the montage keeps their native resolution.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt

    if not images:
        raise ValueError("montage needs at least one image")
    tiles = [mpimg.imread(p) for p in images]
    h, w = tiles[0].shape[:2]
    columns = max(1, min(columns, len(tiles)))
    rows = (len(tiles) + columns - 1) // columns
    dpi = 100.0
    fig = plt.figure(figsize=(columns * w / dpi, rows * h / dpi), dpi=dpi, facecolor="white")
    for i, tile in enumerate(tiles):
        r, c = divmod(i, columns)
        ax = fig.add_axes([c / columns, 1.0 - (r + 1) / rows, 1.0 / columns, 1.0 / rows])
        ax.imshow(tile, interpolation="nearest")
        ax.set_axis_off()
        ax.text(0.985, 0.03, "(%s)" % PANEL_LETTERS[i % 26], transform=ax.transAxes, ha="right", va="bottom",
                fontsize=max(8, h / 28.0), color="black")
    fig.savefig(path, dpi=dpi, facecolor="white")
    plt.close(fig)
    return path


def write_movie(frame_dir, path, fps=10):
    """Encode the PNG frames of one view with ffmpeg; returns the path, or None without ffmpeg."""
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        return None
    cmd = [ffmpeg, "-y", "-loglevel", "error", "-framerate", str(fps), "-pattern_type", "glob",
           "-i", os.path.join(frame_dir, "frame_*.png"), "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2",
           "-pix_fmt", "yuv420p", "-c:v", "libx264", path]
    result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if result.returncode != 0:
        raise RuntimeError("ffmpeg failed (%d): %s" % (result.returncode, result.stderr.strip()))
    return path
