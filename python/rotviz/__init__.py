# SPDX-License-Identifier: MIT
"""rotviz for notebooks: the analysis of a 3D rotation, its figures and animations.

    >>> import rotviz
    >>> rotviz.analyze(axis=[0, 0, 1], angle_deg=90)["angle_deg"]
    90.0
    >>> fig = rotviz.render("assets/scenes/cayley_rhombus.toml", width=640, height=360)
    >>> fig.shape, fig.dtype          # a numpy array; a notebook shows it inline
    ((360, 640, 3), dtype('uint8'))
    >>> fig.save("rhombus.png")       # the PNG `rotviz render` writes, remakable by `rotviz scene`
    >>> pdf = rotviz.render("assets/scenes/cayley_rhombus.toml", format="pdf")   # bytes, .alt_text
    >>> frames = list(rotviz.animate(frames_count=10, width=320, height=180))    # arrays
    >>> rotviz.compare(fig, "rhombus.png")["identical"]
    True

The module runs the command line's own code: `analyze` returns the object `rotviz analyze --json`
prints, `render` draws the pixels (or the PDF / SVG / EPS bytes) `rotviz render` writes, `animate`
writes what `rotviz animate` writes (or yields its frames), `compare` reports what `rotviz diff
--json` reports. Bad input raises rotviz.UsageError (a ValueError) and a failing environment (an output
that cannot be written, ffmpeg missing) rotviz.EnvironmentError (an OSError), each with the CLI's
one-line message. One GL context serves the whole process; the GIL is released while drawing.
"""

import os
from pathlib import Path

import numpy as np

from . import _rotviz
from ._rotviz import EnvironmentError, UsageError  # noqa: A004 (rotviz.EnvironmentError is an OSError)

__version__ = _rotviz.__version__
__all__ = ["analyze", "render", "animate", "compare", "load_png", "Figure", "VectorFigure", "UsageError", "EnvironmentError"]


def _numbers(value, name, count=None):
    """A sequence (list, tuple, numpy array, nested rows) as the CLI's comma-separated numbers."""
    if isinstance(value, str):
        return value
    flat = np.asarray(value, dtype=float).ravel()
    if count is not None and flat.size != count:
        raise UsageError(f"{name}: expected {count} numbers, got {flat.size}")
    return ",".join(repr(float(v)) for v in flat)


def _angle(deg, rad, name):
    if deg is not None and rad is not None:
        raise UsageError(f"{name}_deg and {name}_rad both give the angle; give only one")
    if deg is not None:
        return deg if isinstance(deg, str) else f"{float(deg)!r}deg"
    if rad is not None:
        return rad if isinstance(rad, str) else f"{float(rad)!r}rad"
    return None


def _euler(value):
    """'ZYX:30,20,10', or (order, angles) with the angles in degrees (or strings with units)."""
    if value is None or isinstance(value, str):
        return value
    order, angles = value
    return f"{order}:" + ",".join(a if isinstance(a, str) else f"{float(a)!r}deg" for a in angles)


def _rotation_forms(matrix=None, axis=None, angle_deg=None, angle_rad=None, quaternion=None, gibbs=None,
                    euler=None, rotvec=None):
    forms = {
        "matrix": None if matrix is None else _numbers(matrix, "matrix", 9),
        "axis": None if axis is None else _numbers(axis, "axis", 3),
        "angle": _angle(angle_deg, angle_rad, "angle"),
        "quaternion": None if quaternion is None else _numbers(quaternion, "quaternion", 4),
        "gibbs": None if gibbs is None else _numbers(gibbs, "gibbs", 3),
        "euler": _euler(euler),
        "rotvec": None if rotvec is None else _numbers(rotvec, "rotvec", 3),
    }
    return {k: v for k, v in forms.items() if v is not None}


def analyze(matrix=None, axis=None, angle_deg=None, angle_rad=None, quaternion=None, gibbs=None, euler=None,
            point=None, rotvec=None, tolerance=None, nearest_rotation=False):
    """Every quantity of the notes for one rotation: the dict `rotviz analyze --json` prints.

    Give at most one form of the rotation (none: the reference rotation and point): `matrix` (3×3
    or 9 numbers, row-major), `axis` with `angle_deg` or `angle_rad`, `quaternion` (w, x, y, z),
    `gibbs`, `euler` ("ZYX:30,20,10" or ("ZYX", [30, 20, 10]) in degrees) or `rotvec` (degrees);
    `point` adds the rhombus; `tolerance` and `nearest_rotation` as in the CLI.
    """
    forms = _rotation_forms(matrix, axis, angle_deg, angle_rad, quaternion, gibbs, euler, rotvec)
    if point is not None:
        forms["point"] = _numbers(point, "point", 3)
    if tolerance is not None:
        forms["tolerance"] = repr(float(tolerance))
    return _rotviz.analyze(forms, bool(nearest_rotation))


class Figure(np.ndarray):
    """A rendered figure: a (height, width, 3) or (height, width, 4) uint8 numpy array that also
    keeps the scene text and flags it was drawn from. A notebook displays it inline (_repr_png_);
    save() writes the PNG `rotviz render` writes. Slices and arithmetic give plain arrays."""

    scene_text = ""
    flags = ""
    alt_text = ""  #: the figure described in words (the PNG's Description)

    def __array_finalize__(self, obj):
        self.scene_text = getattr(obj, "scene_text", "")
        self.flags = getattr(obj, "flags", "")
        self.alt_text = getattr(obj, "alt_text", "")

    def __array_wrap__(self, out, context=None, *args):
        return np.asarray(out)  # a computed array is no longer the figure

    def __getitem__(self, key):
        return np.asarray(self)[key]

    def png(self):
        """The PNG bytes, with the text chunks that let `rotviz scene` remake the figure."""
        return _rotviz.encode_png(np.asarray(self), self.scene_text, self.flags)

    def _repr_png_(self):
        return self.png()

    def save(self, path):
        """Writes the PNG to `path` (a temporary file renamed into place, as the CLI does)."""
        _write_atomically(Path(path), self.png())


class VectorFigure(bytes):
    """A figure as the bytes of a PDF, SVG or EPS file (render(format=...)): exactly what
    `rotviz render -o fig.pdf` writes. `alt_text` describes the figure in words (the SVG's
    <desc>, the PDF's Subject); save() writes the file. A notebook shows an SVG inline."""

    format = ""
    alt_text = ""

    def save(self, path):
        """Writes the file to `path` (a temporary file renamed into place)."""
        _write_atomically(Path(path), bytes(self))

    def _repr_svg_(self):
        return self.decode("utf-8") if self.format == "svg" else None


def _write_atomically(path, data):
    tmp = path.with_name(f".{path.name}.tmp.{os.getpid()}")
    try:
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _flag_args(flags):
    """Keyword arguments as the CLI's flags: no_overlay=True → --no-overlay, axis=[0, 0, 1] →
    --axis=0.0,0.0,1.0, allow_path=[a, b] → --allow-path=a --allow-path=b; False and None are left out."""
    flags = {k: v for k, v in flags.items() if v is not None and v is not False}
    rotation = {k: flags.pop(k) for k in ("matrix", "axis", "angle_deg", "angle_rad", "quaternion", "gibbs",
                                          "euler", "rotvec") if k in flags}
    args = [f"--{k}={v}" for k, v in _rotation_forms(**rotation).items()]
    for key, value in flags.items():
        name = "--" + key.replace("_", "-")
        if value is True:
            args.append(name)
        elif key == "allow_path":
            paths = [value] if isinstance(value, (str, os.PathLike)) else value
            args += [f"{name}={os.fspath(p)}" for p in paths]
        elif key == "point":
            args.append(f"{name}={_numbers(value, 'point', 3)}")
        else:
            args.append(f"{name}={value}")
    return args


def _scene_source(scene):
    """('default' | 'path' | 'text', value): a Path or a string naming a file is a path; a string
    holding a newline or '=' (TOML) is scene text."""
    if scene is None:
        return "default", ""
    if isinstance(scene, os.PathLike):
        return "path", os.fspath(scene)
    if not isinstance(scene, str):
        raise TypeError("scene: expected None, a path or TOML text")
    if "\n" in scene or ("=" in scene and not os.path.exists(scene)):
        return "text", scene
    return "path", scene


def render(scene=None, *, width=None, height=None, supersample=None, theme=None, transparent=False,
           colorblind=False, azimuth=None, elevation=None, projection=None, body=None, no_overlay=False,
           no_labels=False, label_font=None, vector_decoration=None, point=None, allow_path=None, matrix=None,
           axis=None, angle_deg=None, angle_rad=None, quaternion=None, gibbs=None, euler=None, rotvec=None,
           nearest_rotation=False, format="png"):
    """Draws a figure, as `rotviz render` draws it.

    scene: None (the built-in default figure), a path to a scene file, or TOML text.
    width, height: output pixels (1..8192; default 1280 × 720 or the scene's).
    supersample: render N× larger and downsample, 1..4 (print quality).
    theme: "light" (print) or "dark" (slides).
    transparent: a transparent background (an RGBA figure).
    colorblind: the colour-blind-safe palette (Okabe–Ito).
    azimuth, elevation: the camera, in degrees (azimuth from +x towards +y, elevation above xy).
    projection: "orthographic" or "perspective".
    body: "standard" or "reference_box".
    no_overlay, no_labels: leave out the analysis panel, the labels.
    label_font: the labels' font, a fontconfig family or a font file (default STIXGeneral).
    vector_decoration: how vector labels are marked: "plain", "arrow" or "bold".
    point: v₀, three numbers. allow_path: folders a scene's mesh may be read from.
    matrix, axis with angle_deg or angle_rad, quaternion, gibbs, euler, rotvec: the rotation,
    as in analyze(); nearest_rotation projects a non-orthogonal matrix onto the rotations.
    format: "png" returns a Figure (a numpy uint8 array, H × W × 3, or × 4 when transparent);
    "pdf", "svg" or "eps" return a VectorFigure (the file's bytes). Both carry alt_text.

    Bad input raises UsageError with the CLI's message.
    """
    flags = dict(width=None if width is None else int(width), height=None if height is None else int(height),
                 supersample=supersample, theme=theme, transparent=transparent, colorblind=colorblind,
                 azimuth=azimuth, elevation=elevation, projection=projection, body=body, no_overlay=no_overlay,
                 no_labels=no_labels, label_font=label_font, vector_decoration=vector_decoration, point=point,
                 allow_path=allow_path, matrix=matrix, axis=axis, angle_deg=angle_deg, angle_rad=angle_rad,
                 quaternion=quaternion, gibbs=gibbs, euler=euler, rotvec=rotvec, nearest_rotation=nearest_rotation)
    kind, value = _scene_source(scene)
    if format != "png":
        data, alt_text = _rotviz.render_vector(kind, value, _flag_args(flags), str(format))
        figure = VectorFigure(data)
        figure.format, figure.alt_text = str(format), alt_text
        return figure
    pixels, scene_text, recorded, alt_text = _rotviz.render(kind, value, _flag_args(flags))
    figure = pixels.view(Figure)
    figure.scene_text, figure.flags, figure.alt_text = scene_text, recorded, alt_text
    return figure


def animate(scene=None, output=None, *, frames_count=None, fps=None, path=None, easing=None, frames=None,
            shard=None, shard_layout=None, resume=False, video=None, format=None, quiet=True, **figure):
    """Runs `rotviz animate`: the frames (and manifest.json) exactly as the CLI writes them.

    scene: None (the built-in default) or a path to a scene file.
    output: the folder for the frames (created when missing); returns the manifest (a dict).
      Without it, animate() yields the frames instead, one numpy array each, in order (they are
      drawn into a temporary folder, which is removed afterwards).
    frames_count: N frames (1..100000); fps: frames per second of the video.
    path: "geodesic" or "cayley"; easing: "linear" or "ease-in-out".
    frames: a (first, end) slice of the frames, or "A:B"; shard: "K/N"; shard_layout:
      "interleaved" or "contiguous"; resume: keep the complete frames of an earlier run.
    video: also make a video ("clip.mp4", ".gif", or a multi-page ".pdf").
    format: the frames' format, "png" (default), "pdf" or "svg" (with output only).
    quiet: False prints the CLI's progress on stderr.
    **figure: the figure keywords of render() (width, height, theme, axis, angle_deg, …).

    Ctrl-C stops after the current frame, keeps the complete frames (as SIGINT does in the CLI)
    and raises KeyboardInterrupt.
    """
    flags = dict(frames_count=frames_count, fps=fps, path=path, easing=easing, frames=frames, shard=shard,
                 shard_layout=shard_layout, resume=resume, video=video, format=format, **figure)
    if output is None:
        if format not in (None, "png"):
            raise UsageError("format: frames are yielded as arrays (png); give output= for pdf or svg frames")
        return _frames(scene, flags, quiet)
    return _animate(scene, output, flags, quiet)


def _animate(scene, output, flags, quiet):
    import json

    if flags.get("frames") is not None and not isinstance(flags["frames"], str):
        a, b = flags["frames"]  # a (first, end) pair
        flags["frames"] = f"{'' if a is None else a}:{'' if b is None else b}"
    args = [] if scene is None else [os.fspath(scene)]
    args += [f"--output={os.fspath(output)}"] + _flag_args(flags)
    if quiet:
        args.append("--quiet")
    code = _rotviz.animate(args)
    manifests = sorted(Path(output).glob("manifest*.json"), key=lambda p: p.stat().st_mtime)
    if code == 130:
        raise KeyboardInterrupt("rotviz.animate stopped by SIGINT; the complete frames are listed in the manifest")
    if code != 0:
        raise EnvironmentError(f"rotviz animate stopped (exit code {code})")
    return json.loads(manifests[-1].read_text()) if manifests else {}


def _frames(scene, flags, quiet):
    """animate() without output: the frames as arrays (H × W × 3, or × 4 when transparent)."""
    import tempfile

    with tempfile.TemporaryDirectory(prefix="rotviz-frames-") as folder:
        manifest = _animate(scene, folder, flags, quiet)
        rgba = bool(flags.get("transparent"))
        for entry in manifest.get("frames", []):
            file = Path(folder) / entry["file"]
            pixels = load_png(file)
            file.unlink()  # one frame on disk and in memory at a time once yielded
            yield pixels if rgba else np.ascontiguousarray(pixels[:, :, :3])


def compare(expected, actual, *, max_delta=0, max_pixels=0, max_rms=None):
    """Compares two images as `rotviz diff EXPECTED ACTUAL --json` does and returns its object:
    identical, within_tolerance, max_delta (the largest seen), pixels_over, share (a fraction),
    rms, width, height.

    expected, actual: PNG paths or arrays (H × W × 3 or × 4, uint8; a Figure).
    max_delta: levels (0..255) a channel may differ by without the pixel counting.
    max_pixels: the percentage (0..100, or a string such as "0.5%") of pixels that may count.
    max_rms: also require the RMS difference (0..255 scale) to be at most this.
    """
    def pixels(image):
        if isinstance(image, (str, os.PathLike)):
            return load_png(image)
        return np.asarray(image)

    return _rotviz.compare(pixels(expected), pixels(actual), str(max_delta), str(max_pixels),
                           None if max_rms is None else str(max_rms))


def load_png(path):
    """A PNG file as an (H, W, 4) uint8 array (straight RGBA; alpha 255 where opaque)."""
    return _rotviz.load_png(os.fspath(path))
